# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's results (results.json, written by run_benchmarks.py) as the report reads
them: the runs of one scene, image size and shading, the method families, our default and
the built-ins, and the number format of every table."""
import math
import os

import numpy as np

MB = 1024.0 ** 2
GIB = 1024 ** 3
OURS_DEFAULT = ("ours: mapper, cell walk", "step 1x")
BUILTINS = ("Bunyk (tetrahedra)", "projected tetrahedra", "ZSweep (tetrahedra)",
            "fixed point 128^3", "fixed point 256^3", "smart 128^3", "smart 256^3")


def fmt(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    if abs(value) >= 100:
        return "%.0f" % value
    return ("%%.%dg" % digits) % value


def shading_name(shaded):
    return "shaded" if shaded else "unshaded"


def measured(run):
    return run.get("status") == "ok" or (run.get("first_frame_s") is not None and "error" in run)


class Results:
    """results.json with the selections every part of the report makes."""

    def __init__(self, raw):
        self.raw = raw
        self.runs = raw["runs"]
        self.scene_names = raw.get("scene_order", list(raw["scenes"]))

    def group(self, scene, size, shaded):
        return [run for run in self.runs
                if (run["scene"], run["size"], run["shaded"]) == (scene, size, shaded)]

    def sizes(self, scene):
        return sorted({run["size"] for run in self.runs if run["scene"] == scene})

    def cases(self):
        """Every (scene, size, shaded) measured, scenes in their order, then by size."""
        return [(scene, size, shaded) for scene in self.scene_names
                for size in self.sizes(scene) for shaded in (False, True)]

    @staticmethod
    def find(runs, family, label):
        for run in runs:
            if (run["family"], run["label"]) == (family, label):
                return run
        return None

    @staticmethod
    def fastest_builtin(runs, key="median_frame_s"):
        candidates = [run for run in runs if run["family"] in BUILTINS and measured(run)
                      and run.get(key) is not None]
        return min(candidates, key=lambda run: run[key]) if candidates else None

    def reference_image(self, scene, size, shaded):
        """The reference's first frame (float RGBA) if the work folder still has it."""
        for entry in self.raw["references"]:
            if (entry["scene"], entry["size"], entry["shaded"]) == (scene, size, shaded):
                record = entry["cvreference"] if entry["used"] == "cvreference" else entry["fine"]
                if record.get("image") and os.path.isfile(record["image"]):
                    return np.load(record["image"])
        return None
