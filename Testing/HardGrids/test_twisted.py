# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Twisted cells: a square column whose k-th layer is turned by 6 degrees more than the one
below (72 degrees in all), so every cell is a non-planar hexahedron and the side faces are
bilinear patches, not planes. Boundary crossings must follow the patches (a ray through
the sliver between a patch and its two triangles is inside the grid), and Newton in such
cells must converge.
"""
import numpy as np

import grids
import harness

case = "twisted"
folder = harness.case_folder(case)
points = grids.twisted(4.0, 6.0, 7, 13, 6.0)
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [0.5, 0.8, 0.3])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

oblique = {"position": [9.0, -8.0, 9.0], "focal_point": [0.0, 0.0, 3.0],
           "view_up": [0.0, 0.0, 1.0]}
cameras = {
    "oblique_holes": oblique,
    "oblique_field": oblique,
    "axial_holes": {"position": [0.0, 0.0, 15.0], "focal_point": [0.0, 0.0, 3.0],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 3.2},
    "side_holes": {"position": [0.0, -12.0, 3.0], "focal_point": [0.0, 0.0, 3.0],
                   "view_up": [0.0, 0.0, 1.0], "parallel_projection": True,
                   "parallel_scale": 3.4},
}
views = []
for name, camera in cameras.items():
    unit = 4.0 if name == "axial_holes" else 2.0  # axial: rays run 6 units inside
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, unit))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.02))
harness.run_case(case, folder, views, reference_views=("oblique_holes",))
