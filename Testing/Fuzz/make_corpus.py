# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpora of the fuzz targets into corpus/<target>/ (run with pvpython:
VTK's writers make the .vts and .vtk seeds). The seeds are committed; run this again only
to change them. Every seed is small (a few kB at most) and deterministic.

    pvpython Testing/Fuzz/make_corpus.py
"""
import json
import math
import os
import random
import struct

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
from vtkmodules.vtkIOLegacy import vtkStructuredGridWriter
from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter

HERE = os.path.dirname(os.path.abspath(__file__))


def folder(target):
    path = os.path.join(HERE, "corpus", target)
    os.makedirs(path, exist_ok=True)
    return path


def write(target, name, data):
    with open(os.path.join(folder(target), name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def grid_points(nx, ny, nz):
    """Points of a gently curved grid on [0,1]^3 and the point field, like FuzzCommon.h."""
    points, field = [], []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                u, v, w = i / (nx - 1), j / (ny - 1), k / (nz - 1)
                points.append((u + 0.1 * math.sin(3 * v), v + 0.1 * u * w, w + 0.05 * u * v))
                field.append(0.5 + 0.5 * math.sin(4 * u + 2 * v - w))
    return points, field


def vtk_grid(nx, ny, nz, ghosts=False):
    points, field = grid_points(nx, ny, nz)
    grid = vtkStructuredGrid()
    grid.SetDimensions(nx, ny, nz)
    p = vtkPoints()
    for x in points:
        p.InsertNextPoint(*x)
    grid.SetPoints(p)
    f = vtkFloatArray()
    f.SetName("f")
    for v in field:
        f.InsertNextValue(v)
    grid.GetPointData().SetScalars(f)
    c = vtkFloatArray()
    c.SetName("c")
    for n in range(grid.GetNumberOfCells()):
        c.InsertNextValue((n % 7) / 6.0)
    grid.GetCellData().SetScalars(c)
    if ghosts:
        g = vtkUnsignedCharArray()
        g.SetName("vtkGhostType")
        for n in range(grid.GetNumberOfCells()):
            g.InsertNextValue(32 if n % 5 == 0 else 0)  # HIDDENCELL
        grid.GetCellData().AddArray(g)
    return grid


def read(path):
    with open(path, "rb") as f:
        data = f.read()
    os.remove(path)
    return data


def vts_seeds():
    tmp = os.path.join(folder("fuzz_grid_vts"), "tmp.vts")
    for name, mode, compress, dims, ghosts in [
        ("ascii.vts", "ascii", False, (3, 3, 2), False),
        ("binary.vts", "binary", False, (3, 2, 2), False),
        ("appended.vts", "appended", False, (2, 3, 2), True),
        ("appended_base64.vts", "appended64", False, (2, 2, 3), False),
        ("zlib.vts", "binary", True, (4, 3, 2), False),
    ]:
        writer = vtkXMLStructuredGridWriter()
        writer.SetInputData(vtk_grid(*dims, ghosts=ghosts))
        writer.SetFileName(tmp)
        if mode == "ascii":
            writer.SetDataModeToAscii()
        elif mode == "binary":
            writer.SetDataModeToBinary()
        else:
            writer.SetDataModeToAppended()
            writer.SetEncodeAppendedData(mode == "appended64")
        if not compress:
            writer.SetCompressorTypeToNone()
        writer.Write()
        write("fuzz_grid_vts", name, read(tmp))


def legacy_seeds():
    tmp = os.path.join(folder("fuzz_grid_legacy"), "tmp.vtk")
    for name, binary, dims, ghosts in [
        ("ascii.vtk", False, (3, 3, 2), True),
        ("binary.vtk", True, (3, 2, 2), False),
    ]:
        writer = vtkStructuredGridWriter()
        writer.SetInputData(vtk_grid(*dims, ghosts=ghosts))
        writer.SetFileName(tmp)
        if binary:
            writer.SetFileTypeToBinary()
        writer.Write()
        write("fuzz_grid_legacy", name, read(tmp))
    # Written by hand: the smallest grid, a FIELD block, a lookup table.
    write("fuzz_grid_legacy", "hand.vtk",
          "# vtk DataFile Version 3.0\nhand\nASCII\nDATASET STRUCTURED_GRID\n"
          "DIMENSIONS 2 2 2\nPOINTS 8 double\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\n"
          "POINT_DATA 8\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n"
          "FIELD extra 1\nv 2 8 float\n0 0 1 1 2 2 3 3 4 4 5 5 6 6 7 7\n"
          "CELL_DATA 1\nSCALARS c int 1\nLOOKUP_TABLE default\n3\n")
    # Field data in the geometry section, named as VTK's writers name it ("FieldData").
    write("fuzz_grid_legacy", "field_data.vtk",
          "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_GRID\nFIELD FieldData 1\n"
          "TIME 1 1 double\n2.5\nDIMENSIONS 2 2 2\nPOINTS 8 float\n"
          "0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\nPOINT_DATA 8\nSCALARS f float 1\n"
          "LOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n")


def plot3d(dims, points, q=None, double=False, records=False, multi=False, iblank=False):
    """PLOT3D geometry and solution bytes (little-endian)."""
    real = "d" if double else "f"

    def record(payload):
        if not records:
            return payload
        mark = struct.pack("<i", len(payload))
        return mark + payload + mark

    header = (record(struct.pack("<i", 1)) if multi else b"") + record(struct.pack("<3i", *dims))
    coords = b"".join(struct.pack("<%d%s" % (len(points), real), *[p[a] for p in points])
                      for a in range(3))
    if iblank:
        coords += struct.pack("<%di" % len(points), *[1] * len(points))
    xyz = header + record(coords)
    if q is None:
        return xyz, b""
    n = len(points)
    values = b"".join(struct.pack("<%d%s" % (n, real), *q[c]) for c in range(5))
    solution = header + record(struct.pack("<4" + real, 0.5, 10.0, 1e5, 0.0)) + record(values)
    return xyz, solution


def plot3d_seeds():
    dims = (3, 3, 2)
    points, field = grid_points(*dims)
    n = len(points)
    q = [[0.5 + v for v in field], [0.1] * n, [0.2] * n, [0.3] * n, [2.5] * n]
    for name, mode, kwargs in [
        ("geometry_only", 0, {}),
        ("density", 1, {"q": q}),
        ("pressure", 1 | (1 << 1), {"q": q}),
        ("double_records", 1, {"q": q, "double": True, "records": True}),
        ("multi_iblank", 1, {"q": q, "multi": True, "iblank": True}),
    ]:
        xyz, solution = plot3d(dims, points, **kwargs)
        write("fuzz_grid_plot3d", name,
              bytes([mode]) + struct.pack("<H", len(xyz)) + xyz + solution)


def scene(**changes):
    base = {
        "version": 1,
        "data": {"file": "grid.vts", "array": "f", "association": "point"},
        "image": {"size": [12, 10], "background": [0.1, 0.1, 0.1]},
        "camera": {"position": [2.5, -1.5, 2.0], "focal_point": [0.5, 0.5, 0.5],
                   "view_up": [0.0, 0.0, 1.0], "view_angle": 35.0},
        "transfer_function": {
            "color": [[0.0, 0.0, 0.0, 1.0], [0.5, 0.0, 1.0, 0.0], [1.0, 1.0, 0.0, 0.0]],
            "opacity": [[0.0, 0.0], [0.3, 0.2], [1.0, 0.9]], "unit_distance": 0.2},
    }
    for path, value in changes.items():
        node = base
        keys = path.split("__")
        for key in keys[:-1]:
            node = node.setdefault(key, {})
        if value is None:
            node.pop(keys[-1], None)
        else:
            node[keys[-1]] = value
    return json.dumps(base, indent=1)


def scene_seeds():
    seeds = {
        "vts.json": scene(),
        "legacy_cells.json": scene(data={"file": "grid.vtk", "array": "c", "association": "cell"}),
        "plot3d.json": scene(data={"plot3d": {"xyz": "grid.xyz", "q": "grid.q", "function": 100}}),
        "builtin_shaded.json": scene(data={"file": "elsewhere.vts", "array": "f"},
                                     shading={"enabled": True, "ambient": 0.2, "diffuse": 0.6,
                                              "specular": 0.3, "specular_power": 20.0}),
        "parallel.json": scene(camera__parallel_projection=True, camera__parallel_scale=0.8,
                               render={"sample_distance": 0.05}),
        "minimal.json": scene(image__background=None, camera__view_angle=None,
                              transfer_function__unit_distance=None, data__association=None),
        "one_row.json": scene(transfer_function__color=[[0.5, 1.0, 1.0, 1.0]],
                              transfer_function__opacity=[[0.5, 0.5]]),
        "duplicate_rows.json": scene(
            transfer_function__opacity=[[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [1.0, 1.0]]),
        "inside.json": scene(camera__position=[0.5, 0.4, 0.5], camera__focal_point=[0.6, 1.0, 0.5]),
        "unsorted.json": scene(transfer_function__opacity=[[1.0, 0.0], [0.0, 1.0]]),
        "unknown_key.json": scene(camera__zoom=2.0),
        "not_json.json": '{"version": 1, "data": ',
    }
    for name, text in seeds.items():
        write("fuzz_scene", name, text)


def byte_seeds(target, count, length, seed, found_bugs=()):
    """Random seeds; those numbered in found_bugs hit a bug when first run and live in
    regressions/<target>/ instead (README.md)."""
    rng = random.Random(seed)
    for n in range(count):
        data = bytes(rng.randrange(256) for _ in range(length))
        if n not in found_bugs:
            write(target, "random_%02d" % n, data)
    write(target, "zeros", bytes(length))


if __name__ == "__main__":
    vts_seeds()
    legacy_seeds()
    plot3d_seeds()
    scene_seeds()
    byte_seeds("fuzz_structured_grid", 24, 160, 1)
    byte_seeds("fuzz_transfer_function", 16, 96, 5, found_bugs=(5, 6, 8, 12, 14))
