# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# CurvilinearVolume::Rendering: the VTK volume mapper. It draws through
# vtkRayCastImageDisplayHelper (VTK::RenderingVolumeOpenGL2 provides it at run time) and
# makes no OpenGL calls of its own.
set(classes
  vtkCurvilinearVolumeMapper)

vtk_module_add_module(CurvilinearVolume::Rendering
  CLASSES ${classes}
  SOURCES vtkCurvilinearVolumeMapperSupport.cxx
  PRIVATE_HEADERS vtkCurvilinearVolumeMapperSupport.h)
