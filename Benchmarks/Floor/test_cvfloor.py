# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""cvfloor on the example scene at 32 x 32, given cvrender's sample count as floor_benchmark.py
gives it: both variants march exactly that many samples and composite the same non-empty
image, early termination marches fewer, and a bad option fails."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.environ["CURVILINEAR_SOURCE"], "Testing", "Python"))
from cvtest import BUILD, check, render  # noqa: E402

CVFLOOR = os.environ["CVFLOOR"]


def floor(scene_path, samples, *options):
    with tempfile.TemporaryDirectory() as out:
        path = os.path.join(out, "floor.json")
        command = [CVFLOOR, scene_path, "--samples", str(samples), "--repeats", "1",
                   "--json", path, *options]
        done = subprocess.run(command, capture_output=True, text=True)
        check(done.returncode == 0, f"{' '.join(command)} failed: {done.stderr}")
        with open(path) as f:
            return json.load(f)


with open(os.path.join(BUILD, "Data", "terrain_plume.json")) as f:
    scene = json.load(f)
scene["data"]["file"] = os.path.join(BUILD, "Data", "terrain_plume.vts")
scene["image"]["size"] = [32, 32]
with tempfile.TemporaryDirectory() as folder:
    scene_path = os.path.join(folder, "scene.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f)
    _, stats, _ = render(scene_path)
    samples = stats["counts"]["samples"]
    check(samples > 0, "cvrender took no samples")

    result = floor(scene_path, samples, "--threads", "2")
    check(result["rays"] == 32 * 32, f"{result['rays']} rays, not one per pixel")
    check(0 < result["rays_in_box"] <= 32 * 32, f"{result['rays_in_box']} rays in the box")
    for variant in ("double_exact", "float_table"):
        marched = result[variant]["samples"]
        check(marched == samples, f"{variant} marched {marched} samples, asked {samples}")
        check(result[variant]["ns_per_sample_thread"] > 0, f"{variant}: no time per sample")
        coverage = result[variant]["coverage"]
        check(0.02 < coverage < 0.98, f"{variant}: plume covers {coverage:.1%} of the image")
    difference = result["largest_difference"]
    check(difference < 0.05, f"the variants' images differ by up to {difference}")

    single = floor(scene_path, samples, "--threads", "1")
    for variant in ("double_exact", "float_table"):
        check(single[variant]["mean_alpha"] == result[variant]["mean_alpha"],
              f"{variant}: the image depends on the thread count")
    stopped = floor(scene_path, samples, "--early-termination", "0.3")
    check(stopped["double_exact"]["samples"] < samples, "early termination stopped no ray")

    done = subprocess.run([CVFLOOR, scene_path, "--samples", "0"], capture_output=True, text=True)
    check(done.returncode == 1 and "--samples" in done.stderr,
          f"--samples 0 accepted (status {done.returncode}): {done.stderr}")
print("cvfloor: %d samples, coverage %.1f%%, variants within %.4f" % (
    samples, 100 * result["double_exact"]["coverage"], difference))
