# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Rays grazing boundary faces. A perspective camera placed exactly in the plane of the top
face of a box grid (the middle row of the odd-sized image runs along that face); a
parallel camera looking along the faces, with pixel rows and columns lying in the face
planes; and the same for a box turned by 30 degrees, where "in the plane" holds only up to
rounding. A ray lying in a boundary face is inside the closed grid but crosses no cell
interior, so either answer is right there: those pixels are ambiguous (exact.py finds
them by moving each delicate ray by 1e-7) and left out. Every other pixel must match, in
particular the rows just inside the faces, which must neither be lost nor leak.
"""
import numpy as np

import grids
import harness

case = "grazing"
folder = harness.case_folder(case)
box = grids.box(np.linspace(0.0, 6.0, 13), np.linspace(0.0, 4.0, 9), np.linspace(0.0, 3.0, 7))
angle = np.radians(30.0)
turn = np.array([[np.cos(angle), 0.0, np.sin(angle)], [0.0, 1.0, 0.0],
                 [-np.sin(angle), 0.0, np.cos(angle)]])  # about the y axis
print(f"{case}: {grids.describe_cells(box)}")
# Pixels of 1/24 with the middle one at (y, z) = (2, 1.5): rows at z = 0 and 3 and columns
# at y = 0 and 4 lie in the box's faces.
along = {"position": [-5.0, 2.0, 1.5], "focal_point": [3.0, 2.0, 1.5],
         "view_up": [0.0, 0.0, 1.0], "parallel_projection": True, "parallel_scale": 48.5 / 24}
in_top_plane = {"position": [-5.0, 2.3, 3.0], "focal_point": [3.0, 2.0, 3.0],
                "view_up": [0.0, 0.0, 1.0], "view_angle": 40.0}
turned_along = {**along, "position": (turn @ along["position"]).tolist(),
                "focal_point": (turn @ along["focal_point"]).tolist(),
                "view_up": (turn @ along["view_up"]).tolist()}
grids_and_cameras = {
    "box": (box, {"along_faces_holes": along, "in_top_plane_holes": in_top_plane,
                  "in_top_plane_field": in_top_plane}),
    "turned": (box @ turn.T, {"turned_along_faces_holes": turned_along}),
}
views = []
for grid_name, (points, cameras) in grids_and_cameras.items():
    values, field = harness.linear_field(points, [0.4, 0.6, 0.8])
    grid_file = f"{folder}/{case}_{grid_name}.vts"
    grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})
    for name, camera in cameras.items():
        scene = harness.scene(grid_file, "s", camera, (97, 97), harness.transfer_for(name, 2.0))
        views.append(harness.exact_view(name, scene, points, field, sample_distance=0.02))
harness.run_case(case, folder, views, reference_views=("in_top_plane_field",))
