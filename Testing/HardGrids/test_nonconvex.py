# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Non-convex grid: a C-shaped sector of a hollow cylinder (288 degrees, the gap facing +x),
so rays leave the grid and enter it again, through the hollow, the gap or both arms. Every
stretch inside must be sampled: a renderer that stops at the first exit, or walks across
the gap from one arm to the other, loses or invents emission.
"""
import numpy as np

import grids
import harness

case = "nonconvex"
folder = harness.case_folder(case)
# The arms end at +-36 degrees from the x axis.
points = grids.annulus(2.0, 4.0, 0.0, 2.0, 41, 6, 5, span=1.6 * np.pi, start=0.2 * np.pi)
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [0.7, 0.4, 0.5])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

up_z = [0.0, 0.0, 1.0]
cameras = {
    "axial_holes": {"position": [0.0, 0.0, 12.0], "focal_point": [0.0, 0.0, 1.0],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 4.4},
    "into_gap_field": {"position": [11.0, 0.5, 1.3], "focal_point": [0.0, 0.0, 1.0],
                       "view_up": up_z},
    "across_arms_holes": {"position": [1.5, 12.0, 1.0], "focal_point": [1.5, 0.0, 1.0],
                          "view_up": up_z, "parallel_projection": True, "parallel_scale": 4.6},
}
views = []
for name, camera in cameras.items():
    transfer = harness.transfer_for(name, unit_distance=2.0)
    scene = harness.scene(grid_file, "s", camera, (97, 97), transfer)
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.02))
harness.run_case(case, folder, views, reference_views=("into_gap_field",))
