# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The example scene: the grid is generated at build time (no binaries in the repository),
# the scene files are copied beside it so that their relative paths resolve.
set(example_dir "${CMAKE_BINARY_DIR}/Data")
add_custom_command(
  OUTPUT  "${example_dir}/terrain_plume.vts"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${example_dir}"
  COMMAND cvexample "${example_dir}/terrain_plume.vts"
  DEPENDS cvexample
  COMMENT "Generating the example terrain-plume grid")
foreach (scene IN ITEMS terrain_plume.json terrain_plume_shaded.json)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${scene}" "${example_dir}/${scene}" COPYONLY)
endforeach ()
add_custom_target(example-data ALL DEPENDS "${example_dir}/terrain_plume.vts")
