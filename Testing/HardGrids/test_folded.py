# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Folded cells: one interior point of a box grid is pushed through the opposite face of
its neighbouring cells, so the Jacobian of those cells changes sign and the cells around
the point overlap. The region the grid covers is still the box and the field is linear in
position, so the image must be that of the box: every point counted once (no hole where a
cell is inverted, no double emission where cells overlap), and no walk stuck in a loop.
The "along_fold" view sends its middle ray exactly through the displaced point.
"""
import numpy as np

import grids
import harness

case = "folded"
folder = harness.case_folder(case)
points = grids.box(np.arange(9.0), np.arange(9.0), np.arange(9.0))
points[4, 4, 4] += [1.5, 0.0, 0.0]  # (4, 4, 4) to (5.5, 4, 4), through the face x = 5
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [1.0, 0.4, 0.3])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

oblique = {"position": [17.0, -9.0, 13.0], "focal_point": [4.0, 4.0, 4.0],
           "view_up": [0.0, 0.0, 1.0]}
cameras = {
    "oblique_holes": oblique,
    "oblique_field": oblique,
    "axial_holes": {"position": [4.3, 4.1, 20.0], "focal_point": [4.3, 4.1, 4.0],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 2.0},
    "along_fold_field": {"position": [-6.0, 4.0, 4.0], "focal_point": [4.0, 4.0, 4.0],
                         "view_up": [0.0, 0.0, 1.0], "parallel_projection": True,
                         "parallel_scale": 2.0},
}
views = []
for name, camera in cameras.items():
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 4.0))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.05))
# At the defaults the rays that pass the fold's box are stepped and each step integrated to
# the tolerance, with its error estimate: the image must meet the tolerance's targets
# (RMSE 0.5/255, no value more than 1/255 off) and the estimate must bound its error.
scene = harness.scene(grid_file, "s", oblique, (97, 97), harness.transfer_for("field", 4.0))
views.append(harness.exact_view(
    "oblique_field_defaults", scene, points, field, sample_distance=0.05, pieces=True,
    defaults=True,
    exact_bounds=harness.Bounds(coverage_pixels=0, rmse=0.5 / 255, max_error=1.0 / 255,
                                tie_band=0.1 * harness.THRESHOLD)))
harness.run_case(case, folder, views, reference_views=("oblique_field",))
