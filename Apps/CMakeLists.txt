# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Command-line tools. None of them needs a display.
add_executable(cvrender cvrender.cxx)
target_link_libraries(cvrender PRIVATE
  CurvilinearVolume::IO
  CurvilinearVolume::RayCast
  CurvilinearVolume::System
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem)

add_executable(cvexample cvexample.cxx)
target_link_libraries(cvexample PRIVATE
  CurvilinearVolume::ExampleData
  VTK::IOXML)

# Benchmark (prints figures; not a test).
add_executable(cvbench cvbench.cxx)
target_link_libraries(cvbench PRIVATE
  CurvilinearVolume::ExampleData
  CurvilinearVolume::RayCast
  CurvilinearVolume::System
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem
  VTK::RenderingCore)
