# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCurvilinearGridFileReader
  vtkCurvilinearImageWriter
  vtkCurvilinearScene
  vtkCurvilinearXMLStructuredGridReader)

# The reader's format checks, one file per format (private).
set(sources
  vtkCurvilinearLegacyCheck.cxx
  vtkCurvilinearPlot3DCheck.cxx)
set(private_headers
  vtkCurvilinearLegacyCheck.h
  vtkCurvilinearPlot3DCheck.h)

vtk_module_add_module(CurvilinearVolume::IO
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(CurvilinearVolume::IO PRIVATE ${CMAKE_DL_LIBS})
