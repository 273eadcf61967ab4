# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets of every input the project parses (README.md in this folder), and the
# memory-bound test. Included by CMake/CurvilinearSanitizers.cmake at the end of the
# top-level CMakeLists.txt, so paths are relative to CMAKE_CURRENT_LIST_DIR.
#
# With CURVILINEAR_SANITIZER=fuzzer each target is a libFuzzer binary; otherwise it links
# FuzzReplayMain.cxx. Either way its seed corpus (corpus/<target>) and its regression
# inputs (regressions/<target>, inputs that found bugs) are ctest tests.
set(curvilinear_fuzz_dir "${CMAKE_CURRENT_LIST_DIR}")

function (curvilinear_add_fuzz_target name source)
  if (CURVILINEAR_SANITIZER STREQUAL "fuzzer")
    add_executable(${name} "${curvilinear_fuzz_dir}/${source}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(${name} "${curvilinear_fuzz_dir}/${source}" "${curvilinear_fuzz_dir}/FuzzReplayMain.cxx")
  endif ()
  target_compile_definitions(${name} PRIVATE ${ARGN})
  target_link_libraries(${name} PRIVATE
    CurvilinearVolume::IO
    CurvilinearVolume::RayCast
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::IOLegacy
    VTK::IOXML
    VTK::RenderingCore
    VTK::nlohmannjson)
  # Fuzz.<target>.Corpus replays the seeds and must pass; each regression input (one that
  # found a bug, README.md) is a test of its own, Fuzz.<target>.<input>, which fails until
  # that bug is fixed.
  set(corpus "${curvilinear_fuzz_dir}/corpus/${name}")
  file(GLOB regressions CONFIGURE_DEPENDS "${curvilinear_fuzz_dir}/regressions/${name}/*")
  foreach (input IN ITEMS "${corpus}" ${regressions})
    if (input STREQUAL corpus)
      set(test "Fuzz.${name}.Corpus")
    else ()
      get_filename_component(base "${input}" NAME)
      set(test "Fuzz.${name}.${base}")
    endif ()
    if (CURVILINEAR_SANITIZER STREQUAL "fuzzer")
      add_test(NAME "${test}" COMMAND ${name} -runs=0 -timeout=60 "${input}")
    else ()
      add_test(NAME "${test}" COMMAND ${name} "${input}")
    endif ()
    set_tests_properties("${test}" PROPERTIES TIMEOUT 900)
  endforeach ()
endfunction ()

curvilinear_add_fuzz_target(fuzz_scene fuzz_scene.cxx)
target_include_directories(fuzz_scene PRIVATE "${CMAKE_SOURCE_DIR}/Apps") # CurvilinearSceneCaster.h
curvilinear_add_fuzz_target(fuzz_grid_vts fuzz_grid_file.cxx CURVILINEAR_FUZZ_FORMAT=1)
curvilinear_add_fuzz_target(fuzz_grid_legacy fuzz_grid_file.cxx CURVILINEAR_FUZZ_FORMAT=2)
curvilinear_add_fuzz_target(fuzz_grid_plot3d fuzz_grid_file.cxx CURVILINEAR_FUZZ_FORMAT=3)
curvilinear_add_fuzz_target(fuzz_structured_grid fuzz_structured_grid.cxx)
curvilinear_add_fuzz_target(fuzz_transfer_function fuzz_transfer_function.cxx)

# Memory bounds of the caster (TestCasterMemory.cxx): the formula and the peak of a render,
# and the clear errors expected when an image or a grid's structures do not fit.
add_executable(TestCasterMemory "${curvilinear_fuzz_dir}/TestCasterMemory.cxx")
target_link_libraries(TestCasterMemory PRIVATE
  CurvilinearVolume::RayCast
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::RenderingCore)
add_test(NAME Memory.Bounds COMMAND TestCasterMemory)
add_test(NAME Memory.Limits COMMAND TestCasterMemory --limits)
set_tests_properties(Memory.Bounds Memory.Limits PROPERTIES TIMEOUT 600)
