# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the in-situ module (ctest labels: InSitu). The image tests need a display
# (scripts/run-tests.sh runs ctest under Xvfb) and skip (exit 125) without one.
add_executable(TestCurvilinearInSituAPI TestCurvilinearInSituAPI.c)
target_link_libraries(TestCurvilinearInSituAPI PRIVATE CurvilinearVolume::InSitu MPI::MPI_C)

add_test(NAME InSitu.CAPI
  COMMAND TestCurvilinearInSituAPI "${CMAKE_CURRENT_SOURCE_DIR}/empty_pipeline.py"
          "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(InSitu.CAPI PROPERTIES
  LABELS InSitu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "PASS: 0 failure"
  ENVIRONMENT "CURVILINEAR_PLUGIN=$<TARGET_FILE:CurvilinearVolumePlugin>")

find_program(CURVILINEAR_PVPYTHON pvpython DOC "pvpython, for the Catalyst Live test")
set(_cv_insitu_env
  "PVPYTHON=${CURVILINEAR_PVPYTHON}"
  "CVPLUME=$<TARGET_FILE:cvplume>"
  "CVRENDER=$<TARGET_FILE:cvrender>"
  "CURVILINEAR_PLUGIN=$<TARGET_FILE:CurvilinearVolumePlugin>"
  "CURVILINEAR_SOURCE=${PROJECT_SOURCE_DIR}"
  "CURVILINEAR_BUILD=${PROJECT_BINARY_DIR}"
  "MPIEXEC=${MPIEXEC_EXECUTABLE}"
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
if (TARGET cvplume_fortran)
  list(APPEND _cv_insitu_env "CVPLUME_FORTRAN=$<TARGET_FILE:cvplume_fortran>")
endif ()

foreach (_cv_case IN ITEMS serial mpi fortran steering live)
  curvilinear_add_python_test(InSitu.${_cv_case} test_insitu.py ${_cv_case}
    LABELS InSitu TIMEOUT 180 ENVIRONMENT ${_cv_insitu_env})
endforeach ()

# The web view in a real browser (label Web): headless Chromium driven by playwright from
# the trame virtual environment (scripts/setup.sh installs both).
find_program(CURVILINEAR_CHROMIUM chromium DOC "Chromium, for the web view's browser tests")
foreach (_cv_case IN ITEMS viewers controls mpi)
  curvilinear_add_python_test(Web.${_cv_case} test_web.py ${_cv_case}
    LABELS Web TIMEOUT 240 ENVIRONMENT ${_cv_insitu_env}
      "CURVILINEAR_WEB_PYTHON=${CURVILINEAR_WEB_PYTHON}"
      "CHROMIUM=${CURVILINEAR_CHROMIUM}")
endforeach ()
