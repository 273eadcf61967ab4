# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Curvilinear Volume: direct ray casting of vtkStructuredGrid for VTK and ParaView.
#
# Built against ParaView 5.11's bundled VTK (Debian's paraview-dev). The VTK modules
# under Filters/ and Data/ are scanned and built here; the ParaView plugin under Plugin/
# wraps them. Command-line tools live in Apps/ (the floor benchmark's in Benchmarks/Floor/),
# integration tests in Testing/.
cmake_minimum_required(VERSION 3.16)
project(CurvilinearVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# ParaView's CMake config needs Python's targets before it is found (platform notes).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews Catalyst PythonCatalyst)

include(CTest)
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")

# curvilinear_add_python_test and the environment of the test scripts.
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/CurvilinearTesting.cmake")

vtk_module_find_modules(curvilinear_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Data")
vtk_module_scan(
  MODULE_FILES     ${curvilinear_module_files}
  REQUEST_MODULES  CurvilinearVolume::RayCast
                   CurvilinearVolume::IO
                   CurvilinearVolume::ExampleData
                   CurvilinearVolume::Rendering
  PROVIDES_MODULES curvilinear_modules
  ENABLE_TESTS     "${BUILD_TESTING}")
vtk_module_build(
  MODULES                   ${curvilinear_modules}
  INSTALL_EXPORT            CurvilinearVolume
  TEST_DATA_TARGET          CurvilinearVolume-data
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data")

# Python: `from curvilinear_volume import vtkCurvilinearVolumeMapper` (pvpython, or
# /usr/bin/python3 with the build's python folder on PYTHONPATH).
vtk_module_wrap_python(
  MODULES            ${curvilinear_modules}
  TARGET             CurvilinearVolume::Python
  PYTHON_PACKAGE     curvilinear_volume
  MODULE_DESTINATION "python"
  CMAKE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}/cmake/CurvilinearVolume"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS    OFF)
file(WRITE "${CMAKE_BINARY_DIR}/python/curvilinear_volume/__init__.py"
  "\"\"\"Curvilinear Volume: direct ray casting of vtkStructuredGrid (VTK modules).\"\"\"\n")

add_subdirectory(Apps)
add_subdirectory(Benchmarks/Floor)
add_subdirectory(Data)

# The ParaView plugin (Plugin/), built into lib/paraview-5.11/plugins/CurvilinearVolumePlugin.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  curvilinear_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${curvilinear_plugins}
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME    "curvilinear_volume.plugins.xml")
add_subdirectory(InSitu)

if (BUILD_TESTING)
  add_subdirectory(Testing)
  ExternalData_add_target(CurvilinearVolume-data)
endif ()

# Hardening (Testing/Fuzz/README.md): the CURVILINEAR_SANITIZER option, the fuzz targets
# (corpus replayers in an ordinary build), the memory-bound and concurrency tests.
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/CurvilinearSanitizers.cmake")
