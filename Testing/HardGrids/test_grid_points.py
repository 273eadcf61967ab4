# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Rays through grid points. A rectilinear grid with integer coordinates and cameras whose
rays run exactly (up to the rounding of the pixel-centre formula) along grid lines and
through grid points: an axial parallel view with 1/8-unit pixels, so that every 8th ray
runs down a line of vertices shared by 4 cells and the rays between lie in interior
faces; and a perspective view down the body diagonal, whose middle ray passes through the
vertices (i, i, i) shared by 8 cells. Point location and the cell walk must not lose or
double a sample there. Rays along the outer faces are ambiguous (see test_grazing.py).
"""
import numpy as np

import grids
import harness

case = "grid_points"
folder = harness.case_folder(case)
points = grids.box(np.arange(9.0), np.arange(9.0), np.arange(9.0))
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [0.3, 0.5, 1.0])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

# 97 pixels of 1/8 centred on (4, 4): pixel i is at x = 4 + (i - 48) / 8.
axial = {"position": [4.0, 4.0, 20.0], "focal_point": [4.0, 4.0, 4.0],
         "view_up": [0.0, 1.0, 0.0], "parallel_projection": True, "parallel_scale": 97.0 / 16}
diagonal = {"position": [-4.0, -4.0, -4.0], "focal_point": [4.0, 4.0, 4.0],
            "view_up": [0.0, 0.0, 1.0], "view_angle": 30.0}
cameras = {"axial_holes": axial, "axial_field": axial, "diagonal_holes": diagonal,
           "diagonal_field": diagonal}
views = []
for name, camera in cameras.items():
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 4.0))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.05))
harness.run_case(case, folder, views, reference_views=("diagonal_field",))
