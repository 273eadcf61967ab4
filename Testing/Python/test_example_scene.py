# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The example scene renders: a finite image, a plume that covers part of it, and the
stats file with the keys the command-line interface promises."""
import os

from cvtest import BUILD, check, render

image, stats, _ = render(os.path.join(BUILD, "Data", "terrain_plume.json"))
check(image.shape == (512, 512, 4), f"image shape {image.shape}")
check(image.dtype.name == "float32", f"image dtype {image.dtype}")
check(not (image != image).any(), "NaN in the image")
alpha = image[..., 3]
covered = (alpha > 1.0 / 255).mean()
check(0.05 < covered < 0.9, f"plume covers {covered:.1%} of the image")
check((image[..., :3] <= alpha[..., None] + 1e-6).all(), "colour exceeds alpha (not premultiplied)")
for phase in ("load", "prepare", "render", "total"):
    check(stats["time_s"][phase] >= 0, f"missing time {phase}")
for count in ("rays", "samples", "rays_terminated_early", "cells_visited"):
    check(count in stats["counts"], f"missing count {count}")
check(stats["counts"]["rays"] == 512 * 512, "one ray per pixel")
check(stats["counts"]["samples"] > 0, "no samples taken")
stages = stats["stage_thread_s"]
names = ("rays", "first_sample", "walk", "colour", "shading", "fixed_steps")
check(sorted(stages) == sorted(names), f"stages {sorted(stages)}")
check(all(seconds >= 0 for seconds in stages.values()), f"negative stage time in {stages}")
# The cell walk integrates every ray of this unshaded grid without folds: walk and colour
# take time, shading and fixed steps none.
check(stages["walk"] > 0 and stages["colour"] > 0, f"walk or colour untimed: {stages}")
check(stages["shading"] == 0 and stages["fixed_steps"] == 0, f"stages not used timed: {stages}")
print("example scene: coverage %.1f%%, %d samples" % (100 * covered, stats["counts"]["samples"]))
