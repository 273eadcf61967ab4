# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Scenes that fixed steps get wrong, rendered at the renderer's default settings (its
default tolerance, its early termination, the scene's sample distance as the longest
step) and compared with their exact images, integrated piece by piece between the
transfer functions' nodes (exact.integrate_pieces): no step of the exact computation can
step over a feature. Each view also checks that the frame's error estimate bounds its
true error within three times.

  thin_layer    a boundary-layer grid whose first cell is 1e-5 of the domain, with the
                transfer function's opaque band inside that layer; the scene's sample
                distance is 100 times the layer (oblique, grazing and inside views)
  cell_jumps    cell data jumping between nearly transparent and dense cells
  holes_dense   hidden cells and NaN cells inside a dense region
  narrow_peak   a curved grid, a linear field and a transfer function whose opacity is a
                narrow peak, 0.02 -> 0.98 -> 0.02 over 2% of the scalar range
  tf_step       the same with a step of opacity and colour
  saturation    cameras inside a dense region: every ray saturates, and early
                termination must leave out no more than the tolerance
  opaque        opacity 1 above a scalar: rays are opaque where they reach it

Bounds (the targets the renderer is built to): RMSE 0.5/255 and no value more than 1/255
off, and 0.1/255 RMSE for cell data; no pixel's coverage differs.

usage: test_integration.py thin_layer|cell_jumps|holes_dense|narrow_peak|tf_step|
                           saturation|opaque
"""
import sys

import numpy as np

import grids
import harness

variant = sys.argv[1]
case = f"integration_{variant}"
folder = harness.case_folder(case)
SIZE = (64, 64)
BOUNDS = harness.Bounds(coverage_pixels=0, rmse=0.5 / 255, max_error=1.0 / 255,
                        tie_band=0.1 * harness.THRESHOLD)
CELL_BOUNDS = harness.Bounds(coverage_pixels=0, rmse=0.1 / 255, max_error=1.0 / 255,
                             tie_band=0.1 * harness.THRESHOLD)
COLORS = [[0.0, 0.1, 0.3, 1.0], [0.5, 0.2, 1.0, 0.3], [1.0, 1.0, 0.4, 0.1]]


def view(name, grid_file, array, camera, transfer, points, field, step, association="point",
         planes=None, bounds=BOUNDS):
    """A view at default settings with the scene's sample distance `step`."""
    scene = harness.scene(grid_file, array, camera, SIZE, transfer, association)
    scene["render"] = {"sample_distance": step}
    return harness.exact_view(name, scene, points, field, sample_distance=step, planes=planes,
                              pieces=True, exact_bounds=bounds, defaults=True)


def curved_grid():
    """A curved, sheared, stretched grid with a positive Jacobian everywhere."""
    n = (14, 11, 9)
    k, j, i = np.meshgrid(*(np.arange(m) / (m - 1.0) for m in n[::-1]), indexing="ij")
    radius = 1.0 + 0.8 * i * i
    angle = 0.9 * j + 0.25 * k
    return np.stack([radius * np.cos(angle), radius * np.sin(angle) + 0.2 * k,
                     0.3 * k + 0.6 * k * k + 0.1 * i + 0.15 * np.sin(3 * j)], axis=-1)


def thin_layer():
    width = 1.0 / 12
    layers = grids.geometric_layers(1.0, 1e-5, 30)
    points = grids.box(np.linspace(0.0, 1.0, 13), layers, np.linspace(0.0, 1.0, 13))
    values, field = harness.linear_field(points, [0.0, 1.0, 0.0])  # s = y
    grid_file = f"{folder}/{case}.vts"
    grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})
    print(f"{case}: {grids.describe_cells(points)}, first layer {layers[1]:.1e} thick, "
          f"cells {width:.3f} wide")
    # The opaque band is s in [2e-6, 8e-6], inside the first layer; the rest is faint.
    transfer = {"color": [[0.0, 1.0, 0.9, 0.2], [5e-6, 1.0, 0.2, 0.1], [1e-5, 0.1, 0.3, 1.0],
                          [1.0, 0.2, 0.8, 0.9]],
                "opacity": [[0.0, 0.0], [2e-6, 0.0], [5e-6, 0.98], [8e-6, 0.0], [1e-4, 0.01],
                            [1.0, 0.05]],
                "unit_distance": 1e-5}
    step = 100 * layers[1]
    cameras = {
        "oblique": {"position": [1.8, 0.9, -0.7], "focal_point": [0.5, 0.0, 0.5],
                    "view_up": [0.0, 1.0, 0.0]},
        "grazing": {"position": [-0.5, 0.02, 0.45], "focal_point": [1.0, 0.0, 0.55],
                    "view_up": [0.0, 1.0, 0.0], "view_angle": 20.0},
        "inside": {"position": [0.45, 0.3, 0.55], "focal_point": [0.5, 0.0, 0.5],
                   "view_up": [0.0, 0.0, 1.0], "view_angle": 60.0},
    }
    return [view(name, grid_file, "s", camera, transfer, points, field, step)
            for name, camera in cameras.items()]


def box_case(empty_of, association, transfer_of):
    """A box grid of unit cells with cell data or a linear field, cells `empty_of` empty."""
    points = grids.box(np.arange(9.0), np.arange(9.0), np.arange(7.0))
    cells = tuple(n - 1 for n in points.shape[:3])
    rng = np.random.default_rng(11)
    cell_values = np.where(rng.random(cells) < 0.5, 0.05, 0.95) + rng.uniform(-0.04, 0.04, cells)
    point_values, linear = harness.linear_field(points, [0.4, 0.7, 0.5])
    empty = empty_of(cells)
    arrays, blanking = {}, {}
    if association == "cell":
        arrays["cell_arrays"] = {"s": (cell_values, np.float64)}
    else:
        nan_cells = empty & (np.arange(cells[2])[None, None, :] % 2 == 0)
        hidden = empty & ~nan_cells
        # NaN cells as cell data on a second array would change the association: NaN
        # corner values instead (a NaN corner empties every cell around it).
        nan_points = np.zeros(points.shape[:3], bool)
        nan_points[:-1, :-1, :-1] |= nan_cells
        arrays["point_arrays"] = {"s": (np.where(nan_points, np.nan, point_values), np.float64)}
        blanking["hidden_cells"] = hidden
        around = np.zeros(cells, bool)
        for dk in (0, 1):
            for dj in (0, 1):
                for di in (0, 1):
                    around |= nan_points[dk:cells[0] + dk, dj:cells[1] + dj, di:cells[2] + di]
        empty = empty | around
    grid_file = f"{folder}/{case}.vts"
    grids.write_grid(grid_file, points, **arrays, **blanking)
    print(f"{case}: {grids.describe_cells(points)}, {int(empty.sum())} empty cells")

    def field(p):
        index = tuple(np.clip(np.floor(p[..., axis]).astype(int), 0, cells[2 - axis] - 1)
                      for axis in (2, 1, 0))
        values = cell_values[index] if association == "cell" else linear(p)
        return np.where(empty[index], np.nan, values)

    planes = [np.arange(9.0), np.arange(9.0), np.arange(7.0)]
    cameras = {
        "axial": {"position": [4.1, 3.9, 20.0], "focal_point": [4.1, 3.9, 3.0],
                  "view_up": [0.0, 1.0, 0.0], "parallel_projection": True,
                  "parallel_scale": 6.0},
        "oblique": {"position": [15.0, -8.0, 12.0], "focal_point": [4.0, 4.0, 3.0],
                    "view_up": [0.0, 0.0, 1.0]},
    }
    bounds = CELL_BOUNDS if association == "cell" else BOUNDS
    return [view(name, grid_file, "s", camera, transfer_of(), points, field, 0.5, association,
                 planes, bounds) for name, camera in cameras.items()]


def dense_transfer():
    return {"color": COLORS, "opacity": [[0.0, 0.02], [0.5, 0.6], [1.0, 0.9]],
            "unit_distance": 2.0}


def curved_case(transfer, cameras=None):
    points = curved_grid()
    values, field = harness.linear_field(points, [3.0, 0.0, 1.0])
    grid_file = f"{folder}/{case}.vts"
    grids.write_grid(grid_file, points, point_arrays={"s": (values, np.float64)})
    print(f"{case}: {grids.describe_cells(points)}")
    cameras = cameras or {
        "oblique": {"position": [5.0, -3.0, 4.0], "focal_point": [0.8, 0.9, 0.4],
                    "view_up": [0.0, 0.0, 1.0]},
        "side": {"position": [0.8, 6.0, 0.4], "focal_point": [0.8, 0.9, 0.4],
                 "view_up": [0.0, 0.0, 1.0], "parallel_projection": True,
                 "parallel_scale": 1.3},
    }
    return [view(name, grid_file, "s", camera, transfer, points, field, 0.1)
            for name, camera in cameras.items()]


variants = {
    "thin_layer": thin_layer,
    "cell_jumps": lambda: box_case(lambda cells: np.zeros(cells, bool), "cell", lambda: {
        "color": COLORS, "opacity": [[0.0, 0.0], [0.1, 0.01], [0.9, 0.7], [1.0, 0.8]],
        "unit_distance": 1.0}),
    "holes_dense": lambda: box_case(lambda cells: np.pad(
        np.ones((cells[0], 4, 2), bool), ((0, 0), (2, cells[1] - 6), (3, cells[2] - 5))),
        "point", dense_transfer),
    "narrow_peak": lambda: curved_case({
        "color": [[0.0, 0.2, 0.3, 1.0], [0.49, 0.2, 0.3, 1.0], [0.5, 1.0, 0.9, 0.1],
                  [0.51, 0.2, 0.3, 1.0], [1.0, 0.2, 0.3, 1.0]],
        "opacity": [[0.0, 0.0], [0.49, 0.02], [0.5, 0.98], [0.51, 0.02], [1.0, 0.0]],
        "unit_distance": 0.5}),
    "tf_step": lambda: curved_case({
        "color": [[0.0, 0.1, 0.4, 1.0], [0.5, 0.1, 0.4, 1.0], [0.5, 1.0, 0.6, 0.1],
                  [1.0, 1.0, 0.6, 0.1]],
        "opacity": [[0.0, 0.05], [0.5, 0.05], [0.5, 0.9], [1.0, 0.9]], "unit_distance": 0.5}),
    "saturation": lambda: curved_case(
        {"color": COLORS, "opacity": [[0.0, 0.9], [1.0, 0.95]], "unit_distance": 0.2},
        {"inside": {"position": [0.0, 1.6, 0.3], "focal_point": [1.5, 0.9, 0.6],
                    "view_up": [0.0, 0.0, 1.0], "view_angle": 60.0},
         "inside_back": {"position": [0.9, 1.2, 0.35], "focal_point": [-0.5, 1.4, 0.3],
                         "view_up": [0.0, 0.0, 1.0], "view_angle": 60.0}}),
    "opaque": lambda: curved_case({
        "color": COLORS, "opacity": [[0.0, 0.0], [0.4, 0.05], [0.6, 1.0], [1.0, 1.0]],
        "unit_distance": 0.5}),
}
harness.run_case(case, folder, variants[variant](), reference_views=())
