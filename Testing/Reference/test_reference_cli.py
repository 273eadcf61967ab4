# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""cvreference's command line: every misuse is one error message and exit status 1, the
PNG is written on request, and the image does not depend on the thread count or the SMP
backend."""
import json
import os
import subprocess
import tempfile

import numpy as np

from reftest import BUILD, CVREFERENCE, check, example_scene, reference

EXAMPLE = os.path.join(BUILD, "Data", "terrain_plume.json")


def expect_error(arguments, what, env=None):
    done = subprocess.run([CVREFERENCE, *arguments], capture_output=True, text=True, env=env)
    check(done.returncode == 1, f"{what}: exit status {done.returncode}, expected 1")
    check(done.stderr.startswith("cvreference: error: "), f"{what}: stderr is {done.stderr!r}")
    check(done.stderr.count("error") == 1, f"{what}: more than one message: {done.stderr!r}")
    print(f"{what}: {done.stderr.splitlines()[0]}")


with tempfile.TemporaryDirectory() as folder:
    raw = os.path.join(folder, "out.npy")
    expect_error([], "no arguments")
    expect_error([EXAMPLE], "no --raw")
    expect_error([os.path.join(folder, "missing.json"), "--raw", raw], "missing scene")
    expect_error([EXAMPLE, "--raw", raw, "--frobnicate"], "unknown option")
    expect_error([EXAMPLE, "--raw", raw, "--step", "-1"], "negative step")
    expect_error([EXAMPLE, "--raw", raw, "--step"], "step without a value")
    expect_error([EXAMPLE, "--raw", raw, "--threads", "0"], "zero threads")
    expect_error([EXAMPLE, "--raw", raw, "--blend", "average"], "unknown blend")
    expect_error([EXAMPLE, EXAMPLE, "--raw", raw], "two scenes")
    # Small and coarse: only failures and equality matter here.
    scene = example_scene("terrain_plume.json", (40, 30))
    scene["data"]["array"] = "no_such_array"
    bad = os.path.join(folder, "bad.json")
    with open(bad, "w") as f:
        json.dump(scene, f)
    expect_error([bad, "--raw", raw], "missing array")
    check(not os.path.exists(raw), "a failed run left an output file")
    nowhere = os.path.join(folder, "no", "such", "folder")
    expect_error([EXAMPLE, "--raw", nowhere + ".npy"], "unwritable --raw")
    expect_error([EXAMPLE, "--raw", raw, "--png", nowhere + ".png"], "unwritable --png")

    scene["data"]["array"] = "conc"
    png = os.path.join(folder, "out.png")
    one = reference(scene, "--step", "20", "--threads", "1", "--png", png)
    with open(png, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", "--png did not write a PNG")
    check(one.shape == (30, 40, 4), f"image shape {one.shape}")
    check(one.dtype.name == "float32", f"image type {one.dtype}")
    check((one[..., 3] > 1.0 / 255).mean() > 0.05, "the small image is empty")
    two = reference(scene, "--step", "20", "--threads", "2")
    check(np.array_equal(one, two), "1 and 2 threads give different images")
    os.environ["VTK_SMP_BACKEND_IN_USE"] = "Sequential"
    sequential = reference(scene, "--step", "20")
    check(np.array_equal(one, sequential), "the Sequential backend gives a different image")
print("command line and thread independence pass")
