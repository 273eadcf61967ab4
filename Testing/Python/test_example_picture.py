# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The example's picture (scripts/example_picture.py, the README's picture): the terrain
and the outline are drawn, and the plume is the command-line renderer's: wherever the
picture shows neither terrain nor outline, it equals cvrender's image of the same scene
(over the same background) within 8-bit rounding; and where a hill is in front of the
plume (a dense part of cvrender's plume, which draws no terrain), the picture is the
terrain alone, unchanged by the volume: the mapper's rays end at the opaque geometry."""
import os
import subprocess
import sys
import tempfile

import numpy as np

from cvtest import BUILD, SKIP, SOURCE, check, render

if not os.environ.get("DISPLAY"):
    print("no display (run the tests under xvfb-run, as scripts/run-tests.sh does): skipped")
    sys.exit(SKIP)

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

scene_path = os.path.join(BUILD, "Data", "terrain_plume.json")


def picture_of(*options):
    """example_picture.py's PNG as RGB in [0, 1], row 0 at the top."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "picture.png")
        done = subprocess.run([sys.executable,
                               os.path.join(SOURCE, "scripts", "example_picture.py"),
                               scene_path, out, *options], capture_output=True, text=True)
        check(done.returncode == 0, f"example_picture.py failed: {done.stderr}")
        reader = vtkPNGReader()
        reader.SetFileName(out)
        reader.Update()
        width, height, _ = reader.GetOutput().GetDimensions()
        values = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
        return values.reshape(height, width, -1)[::-1, :, :3].astype(float) / 255.0


picture = picture_of()
geometry = picture_of("--geometry-only")
rgba, _, _ = render(scene_path)
check(picture.shape[:2] == rgba.shape[:2], f"picture {picture.shape} and image {rgba.shape}")
background = np.array([0.08, 0.08, 0.12])
plume = rgba[..., :3] + (1.0 - rgba[..., 3:4]) * background

# Terrain and outline: pixels cvrender leaves as background but the picture does not.
empty = rgba[..., 3] < 1.0 / 255
drawn = empty & (np.abs(picture - background).max(axis=2) > 10.0 / 255)
# The rest of the picture: no geometry in front of the volume (pixels the picture shows
# as background or plume only, with the terrain nowhere on the ray: judged by the rows
# above the terrain's highest point in each column).
first_drawn = np.argmax(drawn, axis=0)
above = np.arange(picture.shape[0])[:, None] < first_drawn[None, :] - 2
sky = above & drawn.any(axis=0)[None, :]
difference = np.abs(picture - plume)[sky].max() if sky.any() else np.inf
# Behind a hill: where cvrender's plume is dense, the picture is the terrain unchanged.
hidden = (rgba[..., 3] > 0.3) & (np.abs(picture - geometry).max(axis=2) <= 2.0 / 255)
print(f"terrain and outline on {drawn.mean():.1%} of the picture; above them "
      f"({sky.mean():.1%}) largest difference to cvrender {255 * difference:.2f}/255; "
      f"dense plume pixels hidden behind the terrain: {int(hidden.sum())}")
check(drawn.mean() > 0.2, "the terrain covers a good part of the picture")
check(sky.mean() > 0.1, "there is sky above the terrain")
check(difference <= 3.0 / 255, "above the terrain the picture is cvrender's plume")
check(hidden.sum() > 100, "the terrain hides part of the plume (depth intermixed)")
