# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The example simulation: C++ and MPI, instrumented only through the C API.
add_executable(cvplume cvplume.cxx PlumeModel.cxx)
target_link_libraries(cvplume PRIVATE CurvilinearVolume::InSitu MPI::MPI_C)
target_compile_definitions(cvplume PRIVATE
  "CVPLUME_DEFAULT_SCRIPT=\"${CMAKE_CURRENT_SOURCE_DIR}/../Scripts/plume_volume.py\""
  "CVPLUME_DEFAULT_SCENE=\"${CMAKE_CURRENT_SOURCE_DIR}/../Scripts/plume_view.json\"")

# The short Fortran driver of the Fortran binding.
if (TARGET CurvilinearVolumeInSituFortran)
  add_executable(cvplume_fortran cvplume_fortran.f90)
  target_link_libraries(cvplume_fortran PRIVATE CurvilinearVolumeInSituFortran MPI::MPI_Fortran)
endif ()
