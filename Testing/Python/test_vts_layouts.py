# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Every layout VTK's XML writer gives a .vts file reads, and reads the same: ASCII, inline
binary, appended raw and appended base64 data; no compressor, zlib, LZ4 and LZMA; 32- and
64-bit headers; both byte orders; one block and many (64-byte blocks). Each file is
rendered by cvrender, once for a point array and once for a cell array, and each image
must equal, bit for bit, the one of the ASCII file. The checks our reader makes before
VTK parses a file (block headers against the file and array sizes, component counts)
must not refuse any of them."""
import itertools
import os
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter

from cvtest import check, render

NI, NJ, NK = 6, 5, 4


def grid():
    """A bent box with a float32 and a float64 point array and a float32 cell array."""
    k, j, i = np.meshgrid(np.arange(NK), np.arange(NJ), np.arange(NI), indexing="ij")
    x = i + 0.2 * np.sin(j + k)
    y = j + 0.15 * np.cos(i * 0.7)
    z = k + 0.1 * i * j / (NI * NJ)
    points = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    result = vtkStructuredGrid()
    result.SetDimensions(NI, NJ, NK)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points.astype(np.float64), deep=True))
    result.SetPoints(vtk_points)
    arrays = (("f", np.float32, result.GetPointData(), np.sin(points @ [0.3, 0.5, 0.7]) ** 2),
              ("d", np.float64, result.GetPointData(), points[:, 0] / NI),
              ("c", np.float32, result.GetCellData(),
               np.linspace(0.0, 1.0, (NI - 1) * (NJ - 1) * (NK - 1))))
    for name, kind, attributes, values in arrays:
        array = numpy_to_vtk(np.ascontiguousarray(values, kind), deep=True)
        array.SetName(name)
        attributes.AddArray(array)
    return result


def write(data, path, mode, compressor="None", header="UInt32", big_endian=False, block=None):
    writer = vtkXMLStructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    if mode == "ascii":
        writer.SetDataModeToAscii()
    elif mode == "inline":
        writer.SetDataModeToBinary()
    else:
        writer.SetDataModeToAppended()
        writer.SetEncodeAppendedData(mode == "appended_base64")
    getattr(writer, f"SetCompressorTypeTo{compressor}")()
    getattr(writer, f"SetHeaderTypeTo{header}")()
    if big_endian:
        writer.SetByteOrderToBigEndian()
    else:
        writer.SetByteOrderToLittleEndian()
    if block:
        writer.SetBlockSize(block)
    check(writer.Write() == 1, f"VTK could not write {path}")


def scene(path, array, association):
    return {
        "version": 1,
        "data": {"file": path, "array": array, "association": association},
        "image": {"size": [24, 20]},
        "camera": {"position": [12.0, -9.0, 10.0], "focal_point": [2.5, 2.0, 1.5],
                   "view_up": [0.0, 0.0, 1.0]},
        "transfer_function": {"color": [[0.0, 0.0, 0.2, 1.0], [1.0, 1.0, 0.8, 0.1]],
                              "opacity": [[0.0, 0.1], [1.0, 0.7]], "unit_distance": 2.0},
    }


def images(path):
    return [render(scene(path, array, association), "--sample-distance", "0.05")[0]
            for array, association in (("f", "point"), ("c", "cell"))]


data = grid()
with tempfile.TemporaryDirectory() as folder:
    ascii_path = os.path.join(folder, "ascii.vts")
    write(data, ascii_path, "ascii")
    expected = images(ascii_path)
    check(all((image[..., 3] > 0.1).mean() > 0.2 for image in expected),
          "the grid covers too little of the images to compare them")
    layouts = []
    for mode, compressor, header, big_endian, block in itertools.product(
            ("inline", "appended_raw", "appended_base64"), ("None", "ZLib", "LZ4", "LZMA"),
            ("UInt32", "UInt64"), (False, True), (None, 64)):
        if compressor == "None" and block:
            continue  # blocks are a compressor's
        endianness = "big" if big_endian else "little"
        name = f"{mode}_{compressor}_{header}_{endianness}_{block or 'default'}"
        path = os.path.join(folder, name + ".vts")
        write(data, path, mode, compressor, header, big_endian, block)
        for got, want, array in zip(images(path), expected, ("f", "c")):
            check(got.tobytes() == want.tobytes(),
                  f"{name}: the image of array {array} differs from the ASCII file's by up to "
                  f"{np.abs(got - want).max():.3g}")
        layouts.append(name)
print(f"{len(layouts) + 1} layouts read and rendered alike (2 arrays each)")
