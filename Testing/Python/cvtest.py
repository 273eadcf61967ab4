# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the integration tests: run the renderer, load its outputs."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

CVRENDER = os.environ["CVRENDER"]
BUILD = os.environ["CURVILINEAR_BUILD"]
SOURCE = os.environ["CURVILINEAR_SOURCE"]
SKIP = 125


def check(condition, message):
    """Fails the test with a message (tests must be able to fail)."""
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


def render(scene, *options, expect_failure=False):
    """Renders a scene (path or dict) and returns (rgba, stats, completed process)."""
    with tempfile.TemporaryDirectory() as out:
        if isinstance(scene, dict):
            path = os.path.join(out, "scene.json")
            with open(path, "w") as f:
                json.dump(scene, f)
            scene = path
        raw, stats = os.path.join(out, "out.npy"), os.path.join(out, "stats.json")
        command = [CVRENDER, scene, "--raw", raw, "--stats", stats, *options]
        done = subprocess.run(command, capture_output=True, text=True)
        if expect_failure:
            return None, None, done
        check(done.returncode == 0, f"{' '.join(command)} failed: {done.stderr}")
        with open(stats) as f:
            return np.load(raw), json.load(f), done
