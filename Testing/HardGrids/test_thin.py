# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""A grid one cell thick (nk = 2): a flat slab and a bent sheet (half a cylinder shell).
Every ray crosses a single layer of cells, entering and leaving through faces of the same
cell, and the edge-on views run rays for a long way inside that one layer: the first
sample must not be skipped, the walk must not step out of the grid sideways, and the
empty-space bricks of a one-cell-thick grid must still contain its cells.

usage: test_thin.py flat|bent
"""
import sys

import numpy as np

import grids
import harness

variant = sys.argv[1]
case = f"thin_{variant}"
folder = harness.case_folder(case)
up_z = [0.0, 0.0, 1.0]
if variant == "flat":
    points = grids.box(np.linspace(0.0, 8.0, 17), np.linspace(0.0, 8.0, 17), [0.0, 0.25])
    cameras = {
        "normal_holes": {"position": [4.1, 3.9, 10.0], "focal_point": [4.1, 3.9, 0.0],
                         "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                         "parallel_scale": 4.5},
        "oblique_field": {"position": [13.0, -6.0, 7.0], "focal_point": [4.0, 4.0, 0.0],
                          "view_up": up_z},
        "edge_on_holes": {"position": [-4.0, 4.0, 0.6], "focal_point": [8.0, 4.0, 0.0],
                          "view_up": up_z, "view_angle": 20.0},
    }
    reference_views = ("edge_on_holes",)
else:
    # k runs across the sheet (2 points), j along the axis, i around it.
    points = grids.annulus(3.0, 3.2, 0.0, 4.0, 25, 2, 9, span=np.pi).transpose(1, 0, 2, 3)
    cameras = {
        "from_axis_holes": {"position": [0.0, -0.5, 2.0], "focal_point": [0.0, 3.0, 2.0],
                            "view_up": up_z, "view_angle": 60.0},
        "oblique_field": {"position": [9.0, 9.0, 7.0], "focal_point": [0.0, 1.5, 2.0],
                          "view_up": up_z},
        "edge_on_holes": {"position": [-3.1, -6.0, 2.0], "focal_point": [-3.1, 0.0, 2.0],
                          "view_up": up_z, "view_angle": 30.0},
    }
    reference_views = ("oblique_field",)
print(f"{case}: {grids.describe_cells(points)}")
values, field = harness.linear_field(points, [0.6, 0.5, 0.4])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})
views = []
for name, camera in cameras.items():
    unit = 1.0 if name.endswith("_holes") else 0.5  # the field view crosses 0.25 only
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, unit))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.01))
harness.run_case(case, folder, views, reference_views=reference_views)
