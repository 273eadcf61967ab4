# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# cvfloor, the regular-grid floor of issue 12 (Benchmarks/floor_benchmark.py runs it beside
# cvrender). A benchmark: it links the scene reader, not the ray-casting core.
add_executable(cvfloor cvfloor.cxx)
target_link_libraries(cvfloor PRIVATE
  CurvilinearVolume::IO
  CurvilinearVolume::System
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::RenderingCore)

if (BUILD_TESTING)
  # It marches what it is asked to and composites an image, on the example scene.
  curvilinear_add_python_test(Benchmark.Floor test_cvfloor.py
    TIMEOUT 120
    ENVIRONMENT ${curvilinear_test_env} "CVFLOOR=$<TARGET_FILE:cvfloor>")
endif ()
