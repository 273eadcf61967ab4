# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# CURVILINEAR_SANITIZER: builds the project's own code (modules, command-line tools, tests)
# with a sanitizer, and adds the hardening tests (Testing/Fuzz, Testing/Concurrency).
#
# Included at the end of the top-level CMakeLists.txt, when every target exists:
#   include(CMake/CurvilinearSanitizers.cmake)
#
#   ""        (default) no sanitizer; the fuzz targets are built as corpus replayers
#   address   AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer
#   thread    ThreadSanitizer
#   fuzzer    libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer (clang only)
#
# The flags are added to every target the project builds (walked at the end of the
# configure step, so it does not matter where this file is included). ParaView's and
# VTK's libraries are not instrumented: ASan still sees every allocation (malloc is
# intercepted) and every access our code makes; TSan sees the locks they take but not
# their atomics (see Testing/Concurrency/tsan.supp). Use a separate build folder per
# value. scripts/run-sanitizers.sh and scripts/run-fuzz.sh drive these builds.
include_guard(GLOBAL)

set(CURVILINEAR_SANITIZER "" CACHE STRING
  "Sanitizer for the project's code: empty, address, thread or fuzzer")
set_property(CACHE CURVILINEAR_SANITIZER PROPERTY STRINGS "" address thread fuzzer)

set(_curvilinear_undefined
  "-fsanitize=undefined,float-cast-overflow" "-fno-sanitize-recover=undefined,float-cast-overflow")
if (CURVILINEAR_SANITIZER STREQUAL "address")
  set(_curvilinear_sanitizer_flags "-fsanitize=address" ${_curvilinear_undefined})
elseif (CURVILINEAR_SANITIZER STREQUAL "thread")
  set(_curvilinear_sanitizer_flags "-fsanitize=thread")
elseif (CURVILINEAR_SANITIZER STREQUAL "fuzzer")
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CURVILINEAR_SANITIZER=fuzzer needs clang (libFuzzer): configure with "
      "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif ()
  # Coverage counters everywhere; only the fuzz targets link libFuzzer's main().
  set(_curvilinear_sanitizer_flags "-fsanitize=fuzzer-no-link,address" ${_curvilinear_undefined})
elseif (NOT CURVILINEAR_SANITIZER STREQUAL "")
  message(FATAL_ERROR "CURVILINEAR_SANITIZER is '${CURVILINEAR_SANITIZER}'; "
    "expected empty, address, thread or fuzzer")
endif ()

if (_curvilinear_sanitizer_flags)
  message(STATUS "Curvilinear Volume: building with ${_curvilinear_sanitizer_flags}")
endif ()

# Adds the sanitizer flags to every compiled target defined in `dir` and below.
function (curvilinear_sanitize_directory dir)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach (target IN LISTS targets)
    get_target_property(type "${target}" TYPE)
    if (type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY|STATIC_LIBRARY|OBJECT_LIBRARY)$")
      set_property(TARGET "${target}" APPEND PROPERTY COMPILE_OPTIONS
        ${_curvilinear_sanitizer_flags} -fno-omit-frame-pointer -g)
      if (NOT type MATCHES "^(STATIC_LIBRARY|OBJECT_LIBRARY)$")
        set_property(TARGET "${target}" APPEND PROPERTY LINK_OPTIONS ${_curvilinear_sanitizer_flags})
      endif ()
    endif ()
  endforeach ()
  get_property(subdirectories DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach (subdirectory IN LISTS subdirectories)
    curvilinear_sanitize_directory("${subdirectory}")
  endforeach ()
endfunction ()

# The hardening tests need the project's targets, which exist only at the end of the
# top-level CMakeLists.txt; deferred calls may not add subdirectories, so their
# CMakeLists.txt are included (they use CMAKE_CURRENT_LIST_DIR, never _SOURCE_DIR).
function (curvilinear_add_hardening_tests)
  if (BUILD_TESTING)
    include("${CMAKE_SOURCE_DIR}/Testing/Fuzz/CMakeLists.txt")
    include("${CMAKE_SOURCE_DIR}/Testing/Concurrency/CMakeLists.txt")
  endif ()
  if (NOT _curvilinear_sanitizer_flags)
    return ()
  endif ()
  curvilinear_sanitize_directory("${CMAKE_SOURCE_DIR}")
  # cvreference is the hard-grid tests' brute-force oracle, not product code: instrumented,
  # it exceeds their 450 s limit. Its own objects are built without the sanitizer (it
  # still links the runtime, for the instrumented IO module it uses).
  if (TARGET cvreference)
    get_target_property(options cvreference COMPILE_OPTIONS)
    list(REMOVE_ITEM options ${_curvilinear_sanitizer_flags})
    set_property(TARGET cvreference PROPERTY COMPILE_OPTIONS ${options})
  endif ()
endfunction ()
cmake_language(DEFER CALL curvilinear_add_hardening_tests)
