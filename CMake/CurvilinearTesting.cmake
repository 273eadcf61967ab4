# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The one helper for the project's script tests (command line, Python wrapping, reference,
# hard grids, ParaView, in situ), included by the top-level CMakeLists.txt:
#
#   curvilinear_add_python_test(NAME SCRIPT [ARGUMENT...]
#     [TIMEOUT SECONDS] [PROCESSORS N] [LABELS LABEL...] [ENVIRONMENT VARIABLE=VALUE...])
#
# runs SCRIPT (relative to the calling CMakeLists.txt's folder) with the Python the project
# was configured with, the ARGUMENTs after it. ENVIRONMENT defaults to
# curvilinear_test_env, below. Exit status 125 means skipped (a prerequisite is missing:
# no display, no MPI, a program not built), never passed.
include_guard(GLOBAL)

# What the test scripts find their programs and data by (Testing/Python/cvtest.py).
set(curvilinear_test_env
  "CVRENDER=$<TARGET_FILE:cvrender>"
  "CVEXAMPLE=$<TARGET_FILE:cvexample>"
  "CVREFERENCE=$<TARGET_FILE:cvreference>"
  "CURVILINEAR_BUILD=${CMAKE_BINARY_DIR}"
  "CURVILINEAR_SOURCE=${CMAKE_SOURCE_DIR}"
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1")

function (curvilinear_add_python_test name script)
  cmake_parse_arguments(PARSE_ARGV 2 test "" "TIMEOUT;PROCESSORS" "LABELS;ENVIRONMENT")
  if (NOT IS_ABSOLUTE "${script}")
    set(script "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  endif ()
  if (NOT test_ENVIRONMENT)
    set(test_ENVIRONMENT ${curvilinear_test_env})
  endif ()
  add_test(NAME "${name}" COMMAND "${Python3_EXECUTABLE}" "${script}" ${test_UNPARSED_ARGUMENTS})
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${test_ENVIRONMENT}"
    SKIP_RETURN_CODE 125)
  foreach (property IN ITEMS TIMEOUT PROCESSORS LABELS)
    if (DEFINED test_${property})
      set_tests_properties("${name}" PROPERTIES ${property} "${test_${property}}")
    endif ()
  endforeach ()
endfunction ()
