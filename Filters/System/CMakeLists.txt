# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCurvilinearSystem)

vtk_module_add_module(CurvilinearVolume::System
  CLASSES ${classes})
