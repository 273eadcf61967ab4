# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""O-grid (hollow cylinder) with a periodic seam. The faces i = 0 and i = n-1 coincide,
exactly or, in the "rounded" variant, only up to the rounding of cos/sin(2 pi) (up to
1e-15). The seam is a pair of boundary faces of the structured grid but no boundary of the
region, so rays that cross it and rays that lie in it (the middle row of the axial view)
must come out as if it were not there: no crack, no double counting.

usage: test_oseam.py exact|rounded
"""
import sys

import numpy as np

import grids
import harness

variant = sys.argv[1]
case = f"oseam_{variant}"
folder = harness.case_folder(case)
points = grids.annulus(2.0, 4.0, 0.0, 1.5, 49, 6, 5, seam=variant)
seam_gap = np.abs(points[:, :, -1] - points[:, :, 0]).max()
print(f"{case}: {grids.describe_cells(points)}, largest seam difference {seam_gap:.1e}")
values, field = harness.linear_field(points, [0.6, 0.3, 0.2])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

# Odd image size: the middle row of the axial view lies exactly in the plane y = 0 of the
# seam faces (y = 1 - 2 (j + 0.5) / H is exactly 0 there).
oblique = {"position": [9.0, -2.0, 5.0], "focal_point": [0.0, 0.0, 0.75],
           "view_up": [0.0, 0.0, 1.0]}
cameras = {
    "axial_holes": {"position": [0.0, 0.0, 10.0], "focal_point": [0.0, 0.0, 0.75],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 4.4},
    "oblique_holes": oblique,
    "oblique_field": oblique,
}
views = []
for name, camera in cameras.items():
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 1.0))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.02))
harness.run_case(case, folder, views, reference_views=("axial_holes",))
