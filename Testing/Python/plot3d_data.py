# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The real PLOT3D datasets (Data/Real; its README.md says where they come from) and the
view the hard-grid tests, the ParaView tests and the benchmark take of them: a perspective
camera that sees the whole bounding sphere, and density through a transfer function
spanning the dataset's range. One place, so that all three render the same scene."""
import os

import numpy as np

# The datasets' folder in the repository.
FOLDER = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                       "Data", "Real"))

# Files and density range of each dataset.
DATASETS = {
    "bluntfin": ("bluntfinxyz.bin", "bluntfinq.bin", 0.193, 4.98),
    "combustor": ("combxyz.bin", "combq.bin", 0.198, 0.710),
}


def files(name):
    """(xyz, q) paths of a dataset in FOLDER."""
    xyz_name, q_name, _, _ = DATASETS[name]
    folder = os.path.join(FOLDER, name)
    return os.path.join(folder, xyz_name), os.path.join(folder, q_name)


def read_density(xyz, q):
    """The dataset's single grid, with the density array named "Density" (as ParaView's
    PLOT3D reader names it)."""
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    from vtkmodules.vtkParallelCore import vtkDummyController
    reader = vtkMultiBlockPLOT3DReader()
    # This process alone reads (under MPI the reader would otherwise read collectively
    # with the global controller, and wait for ranks that do not take part).
    reader.SetController(vtkDummyController())
    reader.SetXYZFileName(xyz)
    reader.SetQFileName(q)
    reader.SetByteOrderToBigEndian()
    reader.SetScalarFunctionNumber(100)
    reader.Update()
    return reader.GetOutput().GetBlock(0)


def bounding_sphere(grid):
    """Centre and radius of the grid's bounding box's sphere."""
    bounds = np.array(grid.GetBounds()).reshape(3, 2)
    return bounds.mean(axis=1), 0.5 * np.linalg.norm(np.ptp(bounds, axis=1))


def camera(centre, radius, direction, up):
    """Perspective camera (30 degrees) that sees the whole sphere from the direction."""
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    distance = 1.15 * radius / np.sin(np.radians(15.0))
    return {"position": (centre + distance * direction).tolist(), "focal_point": centre.tolist(),
            "view_up": up, "view_angle": 30.0}


# The oblique view of the tests' and the benchmark's scenes.
OBLIQUE = ([1.0, -1.2, 0.9], [0.0, 0.0, 1.0])


def field_transfer(name, radius):
    """Colour over the density range, opacity ramping up from its lowest tenth."""
    _, _, low, high = DATASETS[name]
    span = high - low
    return {
        "color": [[low, 0.1, 0.3, 1.0], [low + 0.5 * span, 0.2, 1.0, 0.3], [high, 1.0, 0.4, 0.1]],
        "opacity": [[low, 0.0], [low + 0.1 * span, 0.0], [high, 0.8]],
        "unit_distance": radius / 10}
