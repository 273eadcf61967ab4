# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Boundary layer: a box grid whose cells next to the wall y = 0 are 1e-4 times as thick as
they are wide, growing geometrically away from it (aspect ratio 1e4 down to about 1).
Point location must converge in such flat cells and the walk must cross hundreds of them
without stalling; rays grazing the wall at a shallow angle run through the thinnest ones.
"""
import numpy as np

import grids
import harness

case = "boundary_layer"
folder = harness.case_folder(case)
width = 10.0 / 16
layers = grids.geometric_layers(1.0, 1e-4 * width, 30)
points = grids.box(np.linspace(0.0, 10.0, 17), layers, np.linspace(0.0, 10.0, 17))
thickness = np.diff(layers)
print(f"{case}: {grids.describe_cells(points)}, layers {thickness[0]:.2e} to "
      f"{thickness[-1]:.2e} thick, aspect ratio {width / thickness[0]:.0f}")
values, field = harness.linear_field(points, [0.05, 1.0, 0.05])
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})

oblique = {"position": [18.0, 9.0, -7.0], "focal_point": [5.0, 0.5, 5.0],
           "view_up": [0.0, 1.0, 0.0]}
cameras = {
    "oblique_holes": oblique,
    "oblique_field": oblique,
    "shallow_field": {"position": [-4.0, 0.05, 5.0], "focal_point": [10.0, 0.0, 5.0],
                      "view_up": [0.0, 1.0, 0.0], "view_angle": 20.0},
    "across_holes": {"position": [5.2, 6.0, 5.1], "focal_point": [5.2, 0.5, 5.1],
                     "view_up": [0.0, 0.0, 1.0], "parallel_projection": True,
                     "parallel_scale": 6.0},
}
views = []
for name, camera in cameras.items():
    unit = 1.0 if name == "across_holes" else 4.0  # across: rays cross only 1 unit
    scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, unit))
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.01))
harness.run_case(case, folder, views, reference_views=("shallow_field",))
