# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Collapsed poles: a spherical shell whose layers j = 0 and j = n-1 collapse to points on
the z axis, so every cell touching a pole has a zero Jacobian along a whole face (and the
azimuthal seam i = 0 / i = n-1 meets both poles). The axial views send the middle pixel's
ray exactly through both poles and the middle row exactly along the seam faces; point
location must neither fail nor divide by zero there, and no pixel may be lost.
"""
import numpy as np

import grids
import harness

case = "pole"
folder = harness.case_folder(case)
points = grids.sphere_shell(1.0, 2.0, 25, 13, 3)
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [0.2, 0.3, 1.0])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

cameras = {
    "axial_holes": {"position": [0.0, 0.0, 8.0], "focal_point": [0.0, 0.0, 0.0],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 2.2},
    "down_the_axis_field": {"position": [0.0, 0.0, 7.0], "focal_point": [0.0, 0.0, 0.0],
                            "view_up": [0.0, 1.0, 0.0], "view_angle": 40.0},
    "oblique_field": {"position": [5.0, -6.0, 4.0], "focal_point": [0.0, 0.0, 0.0],
                      "view_up": [0.0, 0.0, 1.0]},
}
views = []
for name, camera in cameras.items():
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 1.0))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.01))
harness.run_case(case, folder, views, reference_views=("down_the_axis_field",))
