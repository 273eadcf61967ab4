# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""cvreference against closed-form answers on slabs (box-shaped and distorted grids):
alpha = 1 - exp(-sigma L) with sigma = -ln(1 - a) / unit_distance for constant fields,
parallel (head-on and oblique) and perspective cameras, cell data in two layers, every
kind of blanking, NaN values, shading with an exact linear field, and maximum / minimum
intensity. Tolerance 1e-5 (the output is float32)."""
import math
import os
import tempfile

import numpy as np

from reftest import box_points, check, reference, scene, write_grid

TOLERANCE = 1e-5
THICKNESS = 3.0
UNIT = 2.0
OPACITY = 0.3
COLOR = np.array([0.2, 0.5, 0.9])
SIZE = (24, 16)


def constant(values):
    """Transfer function rows giving the same values at every scalar."""
    return [[0.0, *values], [1.0, *values]]


def expected_alpha(path_length, opacity=OPACITY):
    sigma = -math.log(1.0 - opacity) / UNIT
    return 1.0 - np.exp(-sigma * np.asarray(path_length))


def check_close(name, actual, expected):
    error = float(np.max(np.abs(np.asarray(actual, dtype=np.float64) - expected)))
    check(error <= TOLERANCE, f"{name}: off by {error:.3g} (tolerance {TOLERANCE})")
    print(f"{name}: max error {error:.2g}")


def parallel_camera(scale=5.0, tilt_degrees=0.0):
    """Looks down -z at the slab's middle, tilted about x by tilt_degrees."""
    tilt = math.radians(tilt_degrees)
    return {"position": [0.0, -20.0 * math.sin(tilt), 0.5 * THICKNESS + 20.0 * math.cos(tilt)],
            "focal_point": [0.0, 0.0, 0.5 * THICKNESS],
            "view_up": [0.0, math.cos(tilt), math.sin(tilt)],
            "parallel_projection": True, "parallel_scale": scale}


PERSPECTIVE_ANGLE = 40.0
PERSPECTIVE_CAMERA = {"position": [0.0, 0.0, 10.0], "focal_point": [0.0, 0.0, 0.0],
                      "view_up": [0.0, 1.0, 0.0], "view_angle": PERSPECTIVE_ANGLE}


def render_slab(path, camera, color=constant(COLOR), opacity=constant([OPACITY]), options=(),
                **scene_options):
    return reference(scene(path, camera, color, opacity, UNIT, SIZE, **scene_options), *options)


def box_slab(nk=5):
    xs, ys = np.linspace(-10, 10, 7), np.linspace(-10, 10, 6)
    return box_points(xs, ys, np.linspace(0, THICKNESS, nk))


def distorted_slab():
    """Sheared and bent inside; top and bottom stay the planes z = 0 and z = THICKNESS."""
    points = box_slab()
    x, y, z = points[..., 0].copy(), points[..., 1].copy(), points[..., 2].copy()
    points[..., 0] = x + 0.4 * z + 0.6 * np.sin(0.5 * y) * np.sin(math.pi * z / THICKNESS)
    points[..., 1] = y + 0.3 * np.sin(0.4 * x + z)
    points[1:-1, ..., 2] = z[1:-1] + 0.2 * np.sin(0.7 * x[1:-1]) * np.cos(0.5 * y[1:-1])
    return points


def perspective_path_lengths():
    """Length inside the slab of each pixel's ray of PERSPECTIVE_CAMERA, rays as
    scene-format.md defines them (here d = -z, u = +y, r = +x)."""
    width, height = SIZE
    tangent = math.tan(math.radians(PERSPECTIVE_ANGLE) / 2.0)
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 1.0 - 2.0 * (np.arange(height) + 0.5) / height
    dx = x[None, :] * tangent * width / height
    dy = y[:, None] * tangent
    return THICKNESS * np.sqrt(dx ** 2 + dy ** 2 + 1.0)


def constant_field_cases(folder):
    for name, points in (("box", box_slab()), ("distorted", distorted_slab())):
        path = os.path.join(folder, f"{name}.vts")
        write_grid(path, points, point_arrays={"f": np.full(points.shape[:3], 0.5)})
        alpha = expected_alpha(THICKNESS)

        image = render_slab(path, parallel_camera())
        check_close(f"{name} slab, head-on parallel: alpha", image[..., 3], alpha)
        check_close(f"{name} slab, head-on parallel: colour", image[..., :3], COLOR * alpha)

        image = render_slab(path, parallel_camera(4.0, 30.0))
        check_close(f"{name} slab, parallel tilted 30 degrees: alpha", image[..., 3],
                    expected_alpha(THICKNESS / math.cos(math.radians(30.0))))

        image = render_slab(path, PERSPECTIVE_CAMERA)
        check_close(f"{name} slab, perspective: alpha", image[..., 3],
                    expected_alpha(perspective_path_lengths()))

    # Wider than the slab: the two outer columns on each side miss it (pixel centres at
    # x = +-11.5 and +-10.5), the others see all of it.
    image = render_slab(os.path.join(folder, "box.vts"), parallel_camera(8.0))
    expected = np.full(SIZE[::-1], expected_alpha(THICKNESS))
    expected[:, [0, 1, -2, -1]] = 0.0
    check_close("box slab, wider view: alpha", image[..., 3], expected)


def layered_cases(folder):
    """Two cell layers, z in [0, 1] (value 0) and [1, 3] (value 1), seen from above with
    step 0.25, which puts no sample on the interface."""
    points = box_points(np.linspace(-10, 10, 7), np.linspace(-10, 10, 6), [0.0, 1.0, 3.0])
    cells = np.zeros((2, 5, 6))
    cells[1] = 1.0
    red, blue = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    top = (1.0 - 0.6) ** (2.0 / UNIT)
    bottom = (1.0 - 0.2) ** (1.0 / UNIT)

    def render(name, point_arrays=None, cell_arrays=None, association="cell"):
        path = os.path.join(folder, f"{name}.vts")
        write_grid(path, points, point_arrays=point_arrays, cell_arrays=cell_arrays)
        return render_slab(path, parallel_camera(), [[0.0, *red], [1.0, *blue]],
                           [[0.0, 0.2], [1.0, 0.6]], ("--step", "0.25"), association=association)

    image = render("layers", cell_arrays={"f": cells})
    check_close("cell data, two layers: alpha", image[..., 3], 1.0 - top * bottom)
    check_close("cell data, two layers: colour", image[..., :3],
                blue * (1.0 - top) + top * red * (1.0 - bottom))

    top_layer = np.zeros((2, 5, 6), dtype=np.uint8)
    for name, bit in (("hidden", 32), ("duplicate", 1)):
        top_layer[1] = bit
        image = render(name, cell_arrays={"f": cells, "vtkGhostType": top_layer})
        case = f"cell data, top layer blanked ({name} cell)"
        check_close(f"{case}: alpha", image[..., 3], 1.0 - bottom)
        check_close(f"{case}: colour", image[..., :3], red * (1.0 - bottom))

    top_points = np.zeros((3, 6, 7), dtype=np.uint8)
    top_points[2] = 2
    image = render("hidden_points", cell_arrays={"f": cells},
                   point_arrays={"vtkGhostType": top_points})
    check_close("cell data, top points hidden: alpha", image[..., 3], 1.0 - bottom)

    values = np.zeros((3, 6, 7))
    values[2] = np.nan
    image = render("nan", point_arrays={"f": values}, association="point")
    check_close("point data, NaN on the top points: alpha", image[..., 3], 1.0 - bottom)


def shading_cases(folder):
    """f = 0.5 + g.x is exactly trilinear on any grid, so its gradient is g everywhere;
    the headlight looks down -z, so |N.L| = |N.H| = g_z / |g|."""
    points = distorted_slab()
    gradient = np.array([0.03, 0.04, 0.05])
    path = os.path.join(folder, "linear.vts")
    write_grid(path, points, point_arrays={"f": 0.5 + points @ gradient,
                                           "c": np.full(points.shape[:3], 0.5)})
    color = np.array([0.9, 0.5, 0.2])
    shading = {"enabled": True, "ambient": 0.5, "diffuse": 0.9, "specular": 0.5,
               "specular_power": 1.0}
    alpha = expected_alpha(THICKNESS)

    image = render_slab(path, parallel_camera(), constant(color), shading=shading)
    cosine = gradient[2] / np.linalg.norm(gradient)
    lit = np.clip(color * (0.5 + 0.9 * cosine) + 0.5 * cosine, 0.0, 1.0)
    check(lit[0] == 1.0 and lit[2] < 1.0, "the case should clamp red only")
    check_close("shaded linear field: alpha", image[..., 3], alpha)
    check_close("shaded linear field: colour", image[..., :3], lit * alpha)

    image = render_slab(path, parallel_camera(), constant(color), array="c", shading=shading)
    check_close("shaded constant field: ambient only", image[..., :3], color * 0.5 * alpha)


def extreme_cases(folder):
    """f = z / THICKNESS; with step 0.25 the samples nearest the faces are 0.125 inside."""
    points = box_slab()
    path = os.path.join(folder, "ramp.vts")
    write_grid(path, points, point_arrays={"f": points[..., 2] / THICKNESS})
    color = [[0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 0.0, 0.0]]
    for blend, value in (("maximum", 1.0 - 0.125 / THICKNESS), ("minimum", 0.125 / THICKNESS)):
        image = render_slab(path, parallel_camera(), color, [[0.0, 0.0], [1.0, 1.0]],
                            ("--step", "0.25", "--blend", blend))
        check_close(f"{blend} intensity: alpha", image[..., 3], value)
        check_close(f"{blend} intensity: colour", image[..., :3],
                    np.array([value, 0.0, 1.0 - value]) * value)


with tempfile.TemporaryDirectory() as folder:
    constant_field_cases(folder)
    layered_cases(folder)
    shading_cases(folder)
    extreme_cases(folder)
print("all analytic cases pass")
