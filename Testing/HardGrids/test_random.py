# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Random grids and scenes, for what the hand-made cases did not think of.

Each scene is drawn from a seed: a box of 2-12 points per side with uniform or
geometrically stretched spacing, bent by a few random smooth waves (one grid in five as it
comes, cells folded or not; the others redrawn smaller until no cell folds), turned,
scaled along each axis by up to 100x and moved; a camera looking at it from a random side
(perspective or parallel, now and then from inside the grid's box); a random transfer
function (2-5 rows, their scalars partly outside the field's
range) and unit distance. Views of a field linear in position are compared with the exact
image (exact.py), or with cvreference where cells fold; views of a random smooth field
(point or cell data, shaded or not; the linear field again where cells fold) with
cvreference. The bounds are harness.py's, with the reference's scaled to the transfer
function's largest extinction (REFERENCE_BOUNDS assume sigma_max * step of about 1e-2).
ctest runs 8 scenes; Testing/HardGrids/README.md records a longer sweep.

usage: test_random.py FIRST_SEED COUNT   (the scenes FIRST_SEED .. FIRST_SEED + COUNT - 1)
"""
import sys
from dataclasses import replace

import numpy as np

import grids
import harness

SIZE = (40, 30)


def rotation(rng):
    """A uniformly random rotation matrix."""
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def coordinates(rng, n):
    """n coordinates from 0 to 1, uniform or geometrically stretched."""
    if rng.random() < 0.5:
        return np.linspace(0.0, 1.0, n)
    steps = rng.uniform(0.5, 2.0) ** np.arange(n - 1)
    return np.concatenate([[0.0], np.cumsum(steps)]) / steps.sum()


def bent_box(rng):
    """Points (nk, nj, ni, 3) of a random bent, turned, stretched and moved box."""
    ni, nj, nk = rng.integers(2, 13, size=3)
    points = grids.box(coordinates(rng, ni), coordinates(rng, nj), coordinates(rng, nk))
    waves = [(rng.normal(size=3), rng.normal(size=3) * rng.uniform(1.0, 6.0), rng.uniform(0, 6.3))
             for _ in range(rng.integers(1, 4))]
    amplitude = rng.uniform(0.0, 0.3)
    folds = rng.random() < 0.2  # else bent less until no cell folds
    while True:
        bent = points.copy()
        for direction, frequency, phase in waves:
            bent += amplitude * direction * np.sin(points @ frequency + phase)[..., None]
        jacobians = grids.corner_jacobians(bent)
        if folds or (jacobians > 1e-9 * np.abs(jacobians).max()).all():
            break
        amplitude *= 0.5
    scale = 10.0 ** rng.uniform(-1.0, 1.0, size=3)
    offset = rng.normal(size=3) * 10.0 ** rng.uniform(0.0, 3.0)
    return (bent * scale) @ rotation(rng).T + offset


def smooth_field(rng, points):
    """A random smooth function of position, scaled to [0, 1] over the points."""
    low, high = points.reshape(-1, 3).min(axis=0), points.reshape(-1, 3).max(axis=0)
    unit = (points - low) / np.maximum(high - low, 1e-300)
    values = sum(rng.normal() * np.sin(unit @ (rng.normal(size=3) * 4.0) + rng.uniform(0, 6.3))
                 for _ in range(3))
    return (values - values.min()) / max(np.ptp(values), 1e-300)


def transfer(rng, diagonal):
    """A random transfer function dict for scalars around [0, 1]."""
    rows = np.sort(rng.uniform(-0.2, 1.2, size=rng.integers(2, 6)))
    opacity = [[float(s), float(a)] for s, a in zip(rows, rng.uniform(0.0, 0.95, len(rows)))]
    stops = np.sort(rng.uniform(-0.2, 1.2, size=rng.integers(2, 5)))
    color = [[float(s), *map(float, rng.random(3))] for s in stops]
    return {"color": color, "opacity": opacity,
            "unit_distance": float(diagonal * 10.0 ** rng.uniform(-1.5, -0.3))}


def camera(rng, points):
    """A random camera that sees the grid (or stands inside its box)."""
    flat = points.reshape(-1, 3)
    centre = 0.5 * (flat.min(axis=0) + flat.max(axis=0))
    radius = 0.5 * np.linalg.norm(np.ptp(flat, axis=0))
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    inside = rng.random() < 0.1
    distance = radius * (rng.uniform(0.0, 0.3) if inside else rng.uniform(1.5, 4.0))
    focal = centre + rng.normal(size=3) * 0.2 * radius
    position = focal + distance * direction if not inside else centre + distance * direction
    if inside:
        focal = position - direction * radius
    # Outside, the grid's sphere fills 60-150% of the image height.
    angle = rng.uniform(30.0, 90.0) if inside else np.degrees(
        2.0 * np.arctan(radius / rng.uniform(0.6, 1.5) / distance))
    result = {"position": position.tolist(), "focal_point": focal.tolist(),
              "view_up": rng.normal(size=3).tolist(), "view_angle": float(angle)}
    if not inside and rng.random() < 0.25:
        result["parallel_projection"] = True
        result["parallel_scale"] = float(radius * rng.uniform(0.5, 1.2))
    return result


def largest_extinction(transfer_function):
    """sigma_max of a transfer function (scene-format.md)."""
    alpha = max(a for _, a in transfer_function["opacity"])
    return -np.log1p(-min(alpha, 1.0 - 1e-12)) / transfer_function["unit_distance"]


def views_of(seed, folder):
    """The grid file of one seed and its two views: exact and reference."""
    rng = np.random.default_rng(seed)
    points = bent_box(rng)
    linear, field = harness.linear_field(points, rng.normal(size=3))
    smooth = smooth_field(rng, points)
    corners = [smooth[k:k + points.shape[0] - 1, j:j + points.shape[1] - 1,
                      i:i + points.shape[2] - 1] for k in (0, 1) for j in (0, 1) for i in (0, 1)]
    grid_file = f"{folder}/random_{seed}.vts"
    grids.write_grid(grid_file, points, point_arrays={"linear": (linear, np.float64),
                                                      "smooth": (smooth, np.float64)},
                     cell_arrays={"cells": (np.mean(corners, axis=0), np.float64)})
    diagonal = float(np.linalg.norm(np.ptp(points.reshape(-1, 3), axis=0)))
    # Small enough that the midpoint rule's error (step^2) stays well within the exact
    # bounds for the sharpest transfer functions drawn (at diagonal / 1000 one view of a
    # 60-seed sweep exceeded them, and its error fell 16-fold per 4-fold smaller step), and
    # that the error at the jumps of cell data (sigma_max * step / 2 per face) stays well
    # below the reference's.
    step = diagonal / 4000.0
    print(f"seed {seed}: {points.shape[2]}x{points.shape[1]}x{points.shape[0]} points, "
          f"{grids.describe_cells(points)}, diagonal {diagonal:.3g}")

    linear_scene = harness.scene(grid_file, "linear", camera(rng, points), SIZE,
                                 transfer(rng, diagonal))
    jacobians = grids.corner_jacobians(points)
    tiny = 1e-12 * np.abs(jacobians).max()
    folds = (jacobians > tiny).any() and (jacobians < -tiny).any()
    if folds:
        # Where folded cells reach out through the boundary faces, exact.py's count of
        # boundary crossings is not where the cells are: cvreference judges instead.
        linear = harness.View(f"{seed}_linear_reference", linear_scene, step,
                              reference_bounds=reference_bounds(linear_scene, diagonal))
    else:
        linear = harness.exact_view(f"{seed}_exact", linear_scene, points, field, step)

    association = "cell" if rng.random() < 0.3 else "point"
    array = "cells" if association == "cell" else "smooth"
    if folds:
        # Where cells overlap, the smooth and cell fields take a value per cell, and which
        # one counts is a convention (cvreference: the lowest cell id); the linear field
        # is the same in all of them.
        array, association = "linear", "point"
    reference_scene = harness.scene(grid_file, array, camera(rng, points), SIZE,
                                    transfer(rng, diagonal), association=association)
    if rng.random() < 0.5:
        reference_scene["shading"] = {"enabled": True, "ambient": 0.2, "diffuse": 0.6,
                                      "specular": 0.3, "specular_power": 20.0}
    reference = harness.View(f"{seed}_reference", reference_scene, step,
                             reference_bounds=reference_bounds(reference_scene, diagonal))
    return linear, reference


def reference_bounds(scene, diagonal):
    """harness.REFERENCE_BOUNDS scaled to the scene: each boundary or cell-face crossing is
    placed by cvreference to within its step, diagonal / 2000, an error of sigma_max times
    that per crossing, and the bounds assume 1e-2."""
    stretch = max(1.0, 100.0 * largest_extinction(scene["transfer_function"]) * diagonal / 2000.0)
    bounds = harness.REFERENCE_BOUNDS
    return replace(bounds, rmse=bounds.rmse * stretch, max_error=bounds.max_error * stretch)


first, count = int(sys.argv[1]), int(sys.argv[2])
folder = harness.case_folder(f"random_{first}_{count}")
views = [view for seed in range(first, first + count) for view in views_of(seed, folder)]
harness.run_case(f"random_{first}_{count}", folder, views,
                 reference_views=[view.name for view in views if view.exact is None])
