# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The Fortran binding (module curvilinear_insitu) as a small library over the C API.
add_library(CurvilinearVolumeInSituFortran CurvilinearInSitu.f90)
target_link_libraries(CurvilinearVolumeInSituFortran PUBLIC CurvilinearVolume::InSitu)
set_target_properties(CurvilinearVolumeInSituFortran PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/modules")
target_include_directories(CurvilinearVolumeInSituFortran
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/modules>")
