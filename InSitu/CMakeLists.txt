# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# In situ: the Catalyst adaptor and C/Fortran API (Adaptor/, Fortran/), the example
# simulation (Example/), its Catalyst scripts (Scripts/) and tests (Testing/).
# Built always; the tests only with BUILD_TESTING.

# ParaView's legacy Catalyst modules name targets their CMake code never looks for
# (platform notes). Nothing here uses these libraries directly: the ParaView libraries
# that need them bring them along as their own shared-library dependencies, so empty
# stand-ins are enough to link.
foreach (_cv_target IN ITEMS hdf5::hdf5 hdf5::hdf5_hl NetCDF::NetCDF LibXml2::LibXml2 Boost::boost)
  if (NOT TARGET ${_cv_target})
    add_library(${_cv_target} INTERFACE IMPORTED GLOBAL)
  endif ()
endforeach ()

vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Adaptor/vtk.module"
  REQUEST_MODULES  CurvilinearVolume::InSitu
  PROVIDES_MODULES curvilinear_insitu_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES        ${curvilinear_insitu_modules}
  PACKAGE        CurvilinearVolumeInSitu
  INSTALL_EXPORT CurvilinearVolumeInSitu)

# The Fortran binding and driver, when a Fortran compiler (gfortran) is there.
include(CheckLanguage)
check_language(Fortran)
if (CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  find_package(MPI COMPONENTS Fortran)
endif ()
if (CMAKE_Fortran_COMPILER AND MPI_Fortran_FOUND)
  add_subdirectory(Fortran)
else ()
  message(STATUS "InSitu: no Fortran compiler with MPI: the Fortran binding is not built")
endif ()

add_subdirectory(Example)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
