# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Camera inside the grid (perspective): rays start inside a cell instead of entering
through the boundary, so the first cell must be found without a boundary crossing. Three
positions: inside a box grid, exactly on one of its grid points (shared by eight cells),
and inside the wall of an O-grid looking along it, so that rays leave the wall into the
hollow and enter it again.
"""
import numpy as np

import grids
import harness

case = "camera_inside"
folder = harness.case_folder(case)
box = grids.box(np.linspace(0.0, 6.0, 13), np.linspace(0.0, 4.0, 9), np.linspace(0.0, 3.0, 7))
wall = grids.annulus(2.0, 4.0, 0.0, 1.5, 49, 6, 5)
print(f"{case}: box {grids.describe_cells(box)}; O-grid {grids.describe_cells(wall)}")
in_wall = np.array([3.0 * np.cos(0.3), 3.0 * np.sin(0.3), 0.7])
along_wall = np.array([-np.sin(0.3), np.cos(0.3), 0.0])
up_z = [0.0, 0.0, 1.0]
grids_and_cameras = {
    "box": (box, {
        "in_box_field": {"position": [1.3, 1.7, 1.1], "focal_point": [5.0, 3.0, 2.0],
                         "view_up": up_z, "view_angle": 90.0},
        "on_grid_point_holes": {"position": [3.0, 2.0, 1.5], "focal_point": [6.0, 3.0, 2.5],
                                "view_up": up_z, "view_angle": 90.0}}),
    "wall": (wall, {
        "in_wall_field": {"position": in_wall.tolist(),
                          "focal_point": (in_wall + along_wall).tolist(),
                          "view_up": up_z, "view_angle": 70.0}}),
}
views = []
for grid_name, (points, cameras) in grids_and_cameras.items():
    values, field = harness.linear_field(points, [0.5, 0.7, 0.4])
    grid_file = f"{folder}/{case}_{grid_name}.vts"
    grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})
    for name, camera in cameras.items():
        scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 2.0))
        views.append(harness.exact_view(name, scene, points, field, sample_distance=0.02))
harness.run_case(case, folder, views, reference_views=("on_grid_point_holes",))
