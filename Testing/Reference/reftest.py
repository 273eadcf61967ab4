# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers for the reference renderer's tests: run cvreference, write small structured
grids as .vts, build scenes and measure the difference between two images."""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from cvtest import BUILD, SKIP, check, render  # noqa: E402,F401 (re-exported for the tests)

CVREFERENCE = os.environ["CVREFERENCE"]


def example_scene(name, size):
    """The build's example scene `name` at another image size, with an absolute data path
    so that it can be written anywhere."""
    source = os.path.join(BUILD, "Data", name)
    with open(source) as f:
        result = json.load(f)
    result["image"]["size"] = list(size)
    data = result["data"]
    data["file"] = os.path.abspath(os.path.join(os.path.dirname(source), data["file"]))
    return result


def run_reference(scene, *options):
    """Renders a scene (path or dict) with cvreference; returns (rgba, completed process).
    rgba is None when cvreference failed."""
    with tempfile.TemporaryDirectory() as out:
        if isinstance(scene, dict):
            path = os.path.join(out, "scene.json")
            with open(path, "w") as f:
                json.dump(scene, f)
            scene = path
        raw = os.path.join(out, "out.npy")
        done = subprocess.run([CVREFERENCE, scene, "--raw", raw, *options],
                              capture_output=True, text=True)
        return (np.load(raw) if done.returncode == 0 else None), done


def reference(scene, *options):
    """Renders with cvreference and fails the test if it does not succeed."""
    image, done = run_reference(scene, *options)
    check(image is not None, f"cvreference failed: {done.stderr}")
    return image


def write_grid(path, points, point_arrays=None, cell_arrays=None):
    """Writes a structured grid as .vts. points has shape (nk, nj, ni, 3) (i fastest in
    VTK's order); arrays are numpy arrays of one value per point or per cell, in the same
    order. Inline binary, so that no XML reader meets appended data."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter

    nk, nj, ni, _ = points.shape
    grid = vtkStructuredGrid()
    grid.SetDimensions(ni, nj, nk)
    vtk_points = vtkPoints()
    coordinates = np.ascontiguousarray(points.reshape(-1, 3), dtype=np.float64)
    vtk_points.SetData(numpy_to_vtk(coordinates, deep=True))
    grid.SetPoints(vtk_points)
    for arrays, attributes in ((point_arrays, grid.GetPointData()),
                               (cell_arrays, grid.GetCellData())):
        for name, values in (arrays or {}).items():
            values = np.ascontiguousarray(np.ravel(values))
            array = numpy_to_vtk(values, deep=True)
            array.SetName(name)
            attributes.AddArray(array)
    writer = vtkXMLStructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()
    check(writer.Write() == 1, f"cannot write {path}")


def box_points(xs, ys, zs):
    """Points of a box-shaped grid with the given coordinates along i, j and k."""
    z, y, x = np.meshgrid(zs, ys, xs, indexing="ij")
    return np.stack([x, y, z], axis=-1)


def scene(grid_file, camera, color, opacity, unit_distance, size=(24, 16), array="f",
          association="point", shading=None):
    """A scene dict; camera is the scene's camera object."""
    result = {
        "version": 1,
        "data": {"file": grid_file, "array": array, "association": association},
        "image": {"size": list(size), "background": [0.0, 0.0, 0.0]},
        "camera": camera,
        "transfer_function": {"color": color, "opacity": opacity, "unit_distance": unit_distance},
    }
    if shading:
        result["shading"] = shading
    return result


def compare(reference_image, image):
    """RMSE, largest absolute difference (both in units of 1/255), PSNR in dB (peak 1) and
    the fraction of pixels whose alpha differs by more than 1/255."""
    difference = image.astype(np.float64) - reference_image.astype(np.float64)
    rmse = math.sqrt(float(np.mean(difference ** 2)))
    return {
        "rmse_255": 255.0 * rmse,
        "max_255": 255.0 * float(np.max(np.abs(difference))),
        "psnr_db": float("inf") if rmse == 0.0 else -20.0 * math.log10(rmse),
        "alpha_fraction": float(np.mean(np.abs(difference[..., 3]) > 1.0 / 255.0)),
    }
