# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCurvilinearRayCaster)

set(sources
  vtkCurvilinearBoundarySurface.cxx
  vtkCurvilinearFrame.cxx
  vtkCurvilinearPreintegration.cxx
  vtkCurvilinearPreparedGrid.cxx
  vtkCurvilinearTileBins.cxx
  vtkCurvilinearTransferFunction.cxx)

set(private_headers
  vtkCurvilinearBlockTracer.h
  vtkCurvilinearBoundarySurface.h
  vtkCurvilinearBricks.h
  vtkCurvilinearCellLocator.h
  vtkCurvilinearCellMarcher.h
  vtkCurvilinearCellWalk.h
  vtkCurvilinearFrame.h
  vtkCurvilinearGridView.h
  vtkCurvilinearMarchCounters.h
  vtkCurvilinearPieceIntegrator.h
  vtkCurvilinearPreintegration.h
  vtkCurvilinearPreparedGrid.h
  vtkCurvilinearRayCamera.h
  vtkCurvilinearRayMarcher.h
  vtkCurvilinearShading.h
  vtkCurvilinearStepIntegrator.h
  vtkCurvilinearTileBins.h
  vtkCurvilinearTransferFunction.h
  vtkCurvilinearTrilinearCell.h)

vtk_module_add_module(CurvilinearVolume::RayCast
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})

# The watertight ray-triangle test relies on a shared edge's edge function being the exact
# negative in both triangles; fused multiply-adds would break that.
set_source_files_properties(vtkCurvilinearBoundarySurface.cxx
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
