# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Concurrency test of the ray caster (see TestConcurrentCasters.cxx); scripts/run-sanitizers.sh
# runs it under ThreadSanitizer. Included by CMake/CurvilinearSanitizers.cmake at the end
# of the top-level CMakeLists.txt, so paths are relative to CMAKE_CURRENT_LIST_DIR.
add_executable(TestConcurrentCasters "${CMAKE_CURRENT_LIST_DIR}/TestConcurrentCasters.cxx")
target_link_libraries(TestConcurrentCasters PRIVATE
  CurvilinearVolume::RayCast
  CurvilinearVolume::System
  Threads::Threads
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::RenderingCore)
add_test(NAME Concurrency.Casters COMMAND TestConcurrentCasters)
set_tests_properties(Concurrency.Casters PROPERTIES TIMEOUT 900)
