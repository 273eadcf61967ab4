# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Far from the origin: grids offset by 1e6 in x, y and z, with float or double points,
each carrying the same field as float and as double scalars. At 1e6 a float has a
resolution of 1/16 and a double of about 1e-10, so any step that forms absolute
coordinates (ray origins, cell corners, Newton residuals) loses the digits a cell needs.
The box has integer coordinates, exact in float, and is compared with its exact image.
Each view is also rendered with grid and camera moved back to the origin (the
"_at_origin" twin), and the two images must agree: that isolates the offset from any
other error. The twisted column (non-planar cells, corners rounded to float at 1e6) is
checked against its twin only; its accuracy at the origin is test_twisted.py's business.

usage: test_far_origin.py float|double
"""
import sys

import numpy as np

import grids
import harness

variant = sys.argv[1]
point_type = {"float": np.float32, "double": np.float64}[variant]
case = f"far_origin_{variant}"
folder = harness.case_folder(case)
offset = np.array([1e6, 1e6, 1e6])
# Moving grid and camera changes only the rounding of absolute coordinates (1e-10
# relative in double): the twins must agree far more closely than the exact bounds ask.
TRANSLATION_BOUNDS = harness.Bounds(coverage_pixels=0, rmse=1e-5, max_error=1e-4,
                                    tie_band=0.1 * harness.THRESHOLD)
oblique_box = {"position": [26.0, -12.0, 18.0], "focal_point": [8.0, 8.0, 4.0],
               "view_up": [0.0, 0.0, 1.0]}
shapes = {  # points at the origin and (view, camera at the origin, array)
    "box": (grids.box(np.arange(17.0), np.arange(17.0), np.arange(9.0)), (
        ("oblique_field_float_scalars", oblique_box, "s_float"),
        ("oblique_field_double_scalars", oblique_box, "s_double"),
        ("axial_holes", {"position": [8.3, 8.1, 30.0], "focal_point": [8.3, 8.1, 4.0],
                         "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                         "parallel_scale": 9.0}, "s_float"))),
    "twisted": (grids.twisted(4.0, 6.0, 7, 13, 6.0), (
        ("twisted_field", {"position": [9.0, -8.0, 9.0], "focal_point": [0.0, 0.0, 3.0],
                           "view_up": [0.0, 0.0, 1.0]}, "s_double"),)),
}
views = []
for shape, (local, cameras) in shapes.items():
    far = (local + offset).astype(point_type).astype(np.float64)
    near = far - offset  # exact: the same cells, rounded alike
    print(f"{case} {shape}: {grids.describe_cells(near)}, {variant} points at {offset[0]:.0e}")
    for where, points, shift in (("at_origin", near, 0.0 * offset), ("far", far, offset)):
        values, field = harness.linear_field(points, [0.5, 0.3, 0.8])
        grid_file = f"{folder}/{case}_{shape}_{where}.vts"
        arrays = {"s_float": (values, np.float32), "s_double": (values, np.float64)}
        grids.write_grid(grid_file, points, point_type=point_type, point_arrays=arrays)
        for name, camera, array in cameras:
            camera = {**camera, "position": np.add(camera["position"], shift).tolist(),
                      "focal_point": np.add(camera["focal_point"], shift).tolist()}
            transfer = harness.transfer_for(name, 4.0)
            scene = harness.scene(grid_file, array, camera, (97, 97), transfer)
            twin = {"same_as": f"{name}_at_origin", "same_bounds": TRANSLATION_BOUNDS}
            if where == "at_origin":
                views.append(harness.View(f"{name}_at_origin", scene, sample_distance=0.05))
            elif shape == "twisted":
                views.append(harness.View(name, scene, sample_distance=0.05, **twin))
            else:
                views.append(harness.exact_view(name, scene, points, field,
                                                sample_distance=0.05, **twin))
harness.run_case(case, folder, views, reference_views=("oblique_field_float_scalars",))
