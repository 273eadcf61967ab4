# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Cell data, blanking and NaN on a box grid (cells of size 1), each seen down a tunnel of
empty cells so that every ray through it must come out empty and every ray beside it
covered:
  cell           cell data (association "cell"), constant in each cell
  hidden_cells   vtkGhostType cell array with HIDDENCELL (32) on a tunnel and one cell
  hidden_points  vtkGhostType point array with HIDDENPOINT (2) on a line of points and one
                 point: every cell with a hidden corner is empty (as VTK blanks them)
  nan_points     NaN point values at those points: the trilinear field is NaN in every
                 cell touching them, and NaN is empty space (scene-format: no value)
  nan_cells      cell data with NaN in the tunnel cells
All of these fields jump at cell faces, where sampling at a fixed step errs by up to
sigma * step / 2 per face crossed (first order, not second): with a step of 0.005 and
sigma at most 0.4 that is 1e-3 per face, and a ray crosses up to 14 faces, hence the
looser JUMP_BOUNDS. The exact image is integrated cell by cell, without that error.

usage: test_attributes.py cell|hidden_cells|hidden_points|nan_points|nan_cells
"""
import sys

import numpy as np

import grids
import harness

variant = sys.argv[1]
case = f"attributes_{variant}"
folder = harness.case_folder(case)
points = grids.box(np.arange(9.0), np.arange(9.0), np.arange(7.0))
cells_shape = tuple(n - 1 for n in points.shape[:3])

tunnel_cells = np.zeros(cells_shape, bool)  # indexed [k, j, i]
tunnel_cells[:, 2:5, 2:4] = True
tunnel_cells[2, 5, 5] = True
hidden_points = np.zeros(points.shape[:3], bool)
hidden_points[:, 2, 6] = True
hidden_points[3, 6, 3] = True
cells_of_points = np.zeros(cells_shape, bool)  # cells with a corner in hidden_points
for dk in (0, 1):
    for dj in (0, 1):
        for di in (0, 1):
            cells_of_points |= hidden_points[dk:cells_shape[0] + dk, dj:cells_shape[1] + dj,
                                             di:cells_shape[2] + di]

cell_values = np.random.default_rng(7).uniform(0.0, 1.0, cells_shape)
point_values, linear = harness.linear_field(points, [0.4, 0.7, 0.5])
empty = {"cell": np.zeros(cells_shape, bool), "hidden_cells": tunnel_cells,
         "hidden_points": cells_of_points, "nan_points": cells_of_points,
         "nan_cells": tunnel_cells}[variant]
association = "cell" if variant in ("cell", "nan_cells") else "point"
if association == "cell":
    arrays = {"cell_arrays": {"s": (np.where(empty, np.nan, cell_values), np.float32)}}
elif variant == "nan_points":
    arrays = {"point_arrays": {"s": (np.where(hidden_points, np.nan, point_values), np.float32)}}
else:
    arrays = {"point_arrays": {"s": (point_values, np.float32)}}
blanking = {"hidden_cells": {"hidden_cells": tunnel_cells},
            "hidden_points": {"hidden_points": hidden_points}}.get(variant, {})
grid_file = f"{folder}/{case}.vts"
grids.write_grid(grid_file, points, **arrays, **blanking)
print(f"{case}: {grids.describe_cells(points)}, {int(empty.sum())} empty cells")


def field(p):
    """The field as the grid defines it, NaN in empty cells (cells are unit cubes)."""
    index = tuple(np.clip(np.floor(p[..., axis]).astype(int), 0, cells_shape[2 - axis] - 1)
                  for axis in (2, 1, 0))  # (k, j, i)
    values = cell_values[index] if association == "cell" else linear(p)
    return np.where(empty[index], np.nan, values)


# Even image size with 1/8-unit pixels centred on (4, 4): no ray lies in a cell face.
cameras = {
    "axial_holes": {"position": [4.0, 4.0, 20.0], "focal_point": [4.0, 4.0, 3.0],
                    "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                    "parallel_scale": 6.0},
    "oblique_field": {"position": [15.0, -8.0, 12.0], "focal_point": [4.0, 4.0, 3.0],
                      "view_up": [0.0, 0.0, 1.0]},
}
JUMP_BOUNDS = harness.Bounds(coverage_pixels=0, rmse=5e-4, max_error=5e-3,
                             tie_band=0.1 * harness.THRESHOLD)
planes = [np.arange(9.0), np.arange(9.0), np.arange(7.0)]
views = []
for name, camera in cameras.items():
    transfer = harness.transfer_for(name, 4.0)
    scene = harness.scene(grid_file, "s", camera, (96, 96), transfer, association)
    views.append(harness.exact_view(name, scene, points, field, sample_distance=0.005,
                                    samples=16, planes=planes, exact_bounds=JUMP_BOUNDS))
harness.run_case(case, folder, views, reference_views=("axial_holes",))
