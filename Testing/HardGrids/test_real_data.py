# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The real curvilinear datasets (Data/Real, PLOT3D, density): bluntfin (the
fin cut out of the domain, so rays leave and re-enter; a collapsed edge along the fin-plate
junction; cell volumes varying by 3e8) and combustor (an annular sector with two folded
cells near k = 0, i = 39). There is no exact image here, so cvreference is the judge;
cameras frame the whole grid from its bounding box, transfer functions span the density
range.

usage: test_real_data.py bluntfin|combustor
"""
import os
import sys

import harness
import plot3d_data  # Testing/Python, on the path harness sets

variant = sys.argv[1]
_, _, low, high = plot3d_data.DATASETS[variant]
xyz, q = plot3d_data.files(variant)
if not (os.path.isfile(xyz) and os.path.isfile(q)):
    print(f"FAIL: {variant}: no {xyz} or {q}")
    sys.exit(1)

case = f"real_{variant}"
folder = harness.case_folder(case)
grid = plot3d_data.read_density(xyz, q)
centre, radius = plot3d_data.bounding_sphere(grid)
dimensions = [0, 0, 0]
grid.GetDimensions(dimensions)
print(f"{case}: {' x '.join(map(str, dimensions))} points, bounds "
      f"{[round(b, 3) for b in grid.GetBounds()]}")

field_transfer = plot3d_data.field_transfer(variant, radius)
holes_transfer = {**field_transfer, "opacity": [[low, 0.5], [high, 0.5]]}
views = []
for name, direction, up, transfer in (
        ("oblique_holes", [1.0, -1.2, 0.9], [0.0, 0.0, 1.0], holes_transfer),
        ("oblique_field", [1.0, -1.2, 0.9], [0.0, 0.0, 1.0], field_transfer),
        ("other_side_field", [-0.8, 1.0, -0.6], [0.0, 0.0, 1.0], field_transfer)):
    scene = harness.plot3d_scene(xyz, q, plot3d_data.camera(centre, radius, direction, up),
                                 (96, 96), transfer)
    views.append(harness.View(name, scene, sample_distance=radius / 1000))  # as cvreference's
harness.run_case(case, folder, views, reference_views=("oblique_holes", "other_side_field"))
