"""The real curvilinear datasets (CURVILINEAR_SHARED_DATA, PLOT3D, density): bluntfin (the
fin cut out of the domain, so rays leave and re-enter; a collapsed edge along the fin-plate
junction; cell volumes varying by 3e8) and combustor (an annular sector with two folded
cells near k = 0, i = 39). There is no exact image here, so cvreference is the judge;
cameras frame the whole grid from its bounding box, transfer functions span the density
range. Skipped (125) when the data folder is missing.

usage: test_real_data.py bluntfin|combustor
"""
import os
import sys

import numpy as np
from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader

import harness

DATASETS = {  # files and density range (README in the data folder)
    "bluntfin": ("bluntfinxyz.bin", "bluntfinq.bin", 0.193, 4.98),
    "combustor": ("combxyz.bin", "combq.bin", 0.198, 0.710),
}
variant = sys.argv[1]
xyz_name, q_name, low, high = DATASETS[variant]
data = os.path.join(harness.SHARED_DATA, variant)
xyz, q = os.path.join(data, xyz_name), os.path.join(data, q_name)
if not (os.path.isfile(xyz) and os.path.isfile(q)):
    print(f"{variant}: no data in {data!r} (CURVILINEAR_SHARED_DATA): skipped")
    sys.exit(harness.SKIP)

case = f"real_{variant}"
folder = harness.case_folder(case)
reader = vtkMultiBlockPLOT3DReader()
reader.SetXYZFileName(xyz)
reader.SetQFileName(q)
reader.SetByteOrderToBigEndian()
reader.SetScalarFunctionNumber(100)
reader.Update()
grid = reader.GetOutput().GetBlock(0)
bounds = np.array(grid.GetBounds()).reshape(3, 2)
centre, radius = bounds.mean(axis=1), 0.5 * np.linalg.norm(np.ptp(bounds, axis=1))
dimensions = [0, 0, 0]
grid.GetDimensions(dimensions)
print(f"{case}: {' x '.join(map(str, dimensions))} points, bounds {bounds.round(3).tolist()}")


def camera(direction, up):
    """Perspective camera seeing the whole bounding sphere from the given direction."""
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    distance = 1.15 * radius / np.sin(np.radians(15.0))
    return {"position": (centre + distance * direction).tolist(), "focal_point": centre.tolist(),
            "view_up": up, "view_angle": 30.0}


span = high - low
unit = radius / 10
field_transfer = {
    "color": [[low, 0.1, 0.3, 1.0], [low + 0.5 * span, 0.2, 1.0, 0.3], [high, 1.0, 0.4, 0.1]],
    "opacity": [[low, 0.0], [low + 0.1 * span, 0.0], [high, 0.8]], "unit_distance": unit}
holes_transfer = {**field_transfer, "opacity": [[low, 0.5], [high, 0.5]]}
views = []
for name, direction, up, transfer in (
        ("oblique_holes", [1.0, -1.2, 0.9], [0.0, 0.0, 1.0], holes_transfer),
        ("oblique_field", [1.0, -1.2, 0.9], [0.0, 0.0, 1.0], field_transfer),
        ("other_side_field", [-0.8, 1.0, -0.6], [0.0, 0.0, 1.0], field_transfer)):
    scene = harness.plot3d_scene(xyz, q, camera(direction, up), (96, 96), transfer)
    views.append(harness.View(name, scene, sample_distance=radius / 1000))  # as cvreference's
harness.run_case(case, folder, views, reference_views=("oblique_holes", "other_side_field"))
