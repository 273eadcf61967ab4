# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: one module, CurvilinearVolume::Representation (the representation,
# its server-manager proxy class and XML). Qt-free, so it loads in paraview, pvpython,
# pvbatch, pvserver and Catalyst alike.
paraview_add_plugin(CurvilinearVolumePlugin
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES CurvilinearVolume::Representation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
