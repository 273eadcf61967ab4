"""The benchmark scenes: which grids, cameras and transfer functions every method renders.

Writes scene files (../shared/scene-format.md) that cvrender, cvreference and the worker
(worker.py, for our mapper and ParaView's built-in mappers) all read, so that every method
sees the same camera, transfer functions, background and shading coefficients. Grids that
do not come with the build (the large and the scaling grids) are written with cvexample
into the work folder, once.
"""
import json
import os
import subprocess
from dataclasses import dataclass

import numpy as np

SHARED_DATA = os.environ.get("CURVILINEAR_SHARED_DATA", "/work/shared/data")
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


PLOT3D = {  # files and density range (../shared/data/README.md)
    "bluntfin": ("bluntfinxyz.bin", "bluntfinq.bin", 0.193, 4.98),
    "combustor": ("combxyz.bin", "combq.bin", 0.198, 0.710),
}


def plot3d_scene(name):
    """A real PLOT3D dataset (density), framed and coloured as Testing/HardGrids/
    test_real_data.py does it: an oblique perspective view of the whole bounding sphere and
    an opacity ramp over the density range, transparent in its lowest tenth."""
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader

    xyz_name, q_name, low, high = PLOT3D[name]
    folder = os.path.join(SHARED_DATA, name)
    xyz, q = os.path.join(folder, xyz_name), os.path.join(folder, q_name)
    reader = vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(xyz)
    reader.SetQFileName(q)
    reader.SetByteOrderToBigEndian()
    reader.SetScalarFunctionNumber(100)
    reader.Update()
    grid = reader.GetOutput().GetBlock(0)
    bounds = np.array(grid.GetBounds()).reshape(3, 2)
    centre, radius = bounds.mean(axis=1), 0.5 * np.linalg.norm(np.ptp(bounds, axis=1))
    direction = np.array([1.0, -1.2, 0.9])
    direction /= np.linalg.norm(direction)
    distance = 1.15 * radius / np.sin(np.radians(15.0))
    span = high - low
    base = {
        "version": 1,
        "data": {"plot3d": {"xyz": xyz, "q": q, "function": 100}, "array": "Density",
                 "association": "point"},
        "image": {"size": [128, 128], "background": BACKGROUND},
        "camera": {"position": (centre + distance * direction).tolist(),
                   "focal_point": centre.tolist(), "view_up": [0.0, 0.0, 1.0],
                   "view_angle": 30.0, "parallel_projection": False, "parallel_scale": 1.0},
        "transfer_function": {
            "color": [[low, 0.1, 0.3, 1.0], [low + 0.5 * span, 0.2, 1.0, 0.3], [high, 1.0, 0.4, 0.1]],
            "opacity": [[low, 0.0], [low + 0.1 * span, 0.0], [high, 0.8]],
            "unit_distance": radius / 10},
    }
    return Scene(name, name, grid.GetNumberOfPoints(), base, cells=grid.GetNumberOfCells())


def available_plot3d():
    """The real datasets present in SHARED_DATA (the benchmark reports missing ones)."""
    present = []
    for name, (xyz, q, _, _) in PLOT3D.items():
        if all(os.path.isfile(os.path.join(SHARED_DATA, name, f)) for f in (xyz, q)):
            present.append(name)
    return present


def write_scene(scene, size, shaded, folder):
    """Writes the scene at one image size, shaded or not; returns the file's path."""
    content = json.loads(json.dumps(scene.base))
    content["image"]["size"] = [size, size]
    content["shading"] = {"enabled": shaded, **SHADING}
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "%s_%d_%s.json" % (scene.name, size, "shaded" if shaded else "unshaded"))
    with open(path, "w") as f:
        json.dump(content, f, indent=1)
    return path
