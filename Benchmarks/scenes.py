# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark scenes: which grids, cameras and transfer functions every method renders.

Writes scene files (Docs/scene-format.md) that cvrender, cvreference and the worker
(worker.py, for our mapper and ParaView's built-in mappers) all read, so that every method
sees the same camera, transfer functions, background and shading coefficients. Grids that
do not come with the build (the large and the scaling grids) are written with cvexample
into the work folder, once.
"""
import json
import os
import subprocess
import sys
from dataclasses import dataclass

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing",
                                "Python"))
import plot3d_data  # noqa: E402  (the real datasets and their view, shared with the tests)

BACKGROUND = [0.08, 0.08, 0.12]
SHADING = {"ambient": 0.2, "diffuse": 0.7, "specular": 0.1, "specular_power": 10.0}
EXAMPLE_DIMENSIONS = (67, 47, 37)


@dataclass(frozen=True)
class Scene:
    """One benchmark scene; `base` is its scene dict without image size and shading."""
    name: str
    title: str
    points: int
    base: dict
    large: bool = False  # the scaling-sized grid: built-ins that tetrahedralize may not fit
    cells: int = 0


def _terrain_base(build, grid_file):
    with open(os.path.join(build, "Data", "terrain_plume.json")) as f:
        base = json.load(f)
    base["data"]["file"] = grid_file
    base.pop("shading", None)
    base["image"]["background"] = BACKGROUND
    return base


def example_grid(build, work, dimensions):
    """The example terrain-plume grid at the given dimensions, written once: cvexample's
    .vts, converted to a legacy binary .vtk, which loads several times faster (the large
    grid is loaded once per measured process)."""
    if tuple(dimensions) == EXAMPLE_DIMENSIONS:
        return os.path.join(build, "Data", "terrain_plume.vts")
    from vtkmodules.vtkIOLegacy import vtkStructuredGridWriter
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader

    stem = os.path.join(work, "grids", "terrain_plume_%dx%dx%d" % tuple(dimensions))
    path = stem + ".vtk"
    if not os.path.isfile(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        subprocess.run([os.path.join(build, "bin", "cvexample"), stem + ".vts", "--dimensions",
                        *map(str, dimensions)], check=True)
        reader = vtkXMLStructuredGridReader()  # cvexample writes inline data, which it reads
        reader.SetFileName(stem + ".vts")
        writer = vtkStructuredGridWriter()
        writer.SetInputConnection(reader.GetOutputPort())
        writer.SetFileTypeToBinary()
        writer.SetFileName(path + ".partial")
        if not writer.Write():
            raise SystemExit("cannot write " + path)
        os.replace(path + ".partial", path)
        os.remove(stem + ".vts")
    return path


def terrain_scene(build, work, dimensions, name=None, title=None):
    """The example scene (Data/terrain_plume.json) on the example grid of any size."""
    nx, ny, nz = dimensions
    return Scene(name or "terrain_%dx%dx%d" % (nx, ny, nz),
                 title or "terrain plume %d x %d x %d" % (nx, ny, nz), nx * ny * nz,
                 _terrain_base(build, example_grid(build, work, dimensions)),
                 large=nx * ny * nz > 4_000_000, cells=(nx - 1) * (ny - 1) * (nz - 1))


def plot3d_scene(name):
    """A real PLOT3D dataset (density) in the view the tests take of it
    (Testing/Python/plot3d_data.py)."""
    xyz, q = plot3d_data.files(name)
    grid = plot3d_data.read_density(xyz, q)
    centre, radius = plot3d_data.bounding_sphere(grid)
    base = {
        "version": 1,
        "data": {"plot3d": {"xyz": xyz, "q": q, "function": 100}, "array": "Density",
                 "association": "point"},
        "image": {"size": [128, 128], "background": BACKGROUND},
        "camera": {**plot3d_data.camera(centre, radius, *plot3d_data.OBLIQUE),
                   "parallel_projection": False, "parallel_scale": 1.0},
        "transfer_function": plot3d_data.field_transfer(name, radius),
    }
    return Scene(name, name, grid.GetNumberOfPoints(), base, cells=grid.GetNumberOfCells())


def available_plot3d():
    """The real datasets present in Data/Real (the benchmark reports missing ones)."""
    return [name for name in plot3d_data.DATASETS
            if all(os.path.isfile(f) for f in plot3d_data.files(name))]


def write_scene(scene, size, shaded, folder):
    """Writes the scene at one image size, shaded or not; returns the file's path."""
    content = json.loads(json.dumps(scene.base))
    content["image"]["size"] = [size, size]
    content["shading"] = {"enabled": shaded, **SHADING}
    os.makedirs(folder, exist_ok=True)
    shading = "shaded" if shaded else "unshaded"
    path = os.path.join(folder, "%s_%d_%s.json" % (scene.name, size, shading))
    with open(path, "w") as f:
        json.dump(content, f, indent=1)
    return path
