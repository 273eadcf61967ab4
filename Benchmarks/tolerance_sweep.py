# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Tolerance sweep: frame time against true error and the renderer's own estimate.

    tolerance_sweep.py --build BUILD [--work DIR] [--size N] [--repeats R] [--output MD]

For each scene (the example, unshaded and shaded, and the real PLOT3D datasets present in
Data/Real), renders with `cvrender` at a range of tolerances (render.tolerance, in 1/255
of premultiplied RGBA) and compares each image with `cvreference`'s converged one (at a
thirty-second of its automatic step). Prints one table per scene: the render time (the fastest of
R runs on 2 threads; compare rows of one table, not runs), the cells walked and the pieces
integrated, the true RMSE and largest error, and the estimate the renderer reports (stats
"estimated_error"). The estimate should bound the true error and stay within a few times
of it; the tolerance should bound the estimate's RMSE.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy

import scenes

TOLERANCES = (0.01, 0.05, 0.25, 1.0, 4.0, 16.0)
# cvreference samples segment midpoints (error O(h^2) in smooth parts, O(h) at jumps): its
# step here is its automatic one divided by this, so that its own error is well below the
# smallest tolerance's (the 0.01 row shows how far the two agree).
REFERENCE_REFINEMENT = 32  # as run_benchmarks.REFERENCE_FACTOR


def run(command):
    run_output(command)


def render(build, scene_file, tolerance, folder, repeats):
    """The fastest of `repeats` renders; returns (stats of that run, image)."""
    raw = os.path.join(folder, "tolerance_%g.npy" % tolerance)
    stats_file = os.path.join(folder, "tolerance_%g.json" % tolerance)
    best = None
    for _ in range(repeats):
        run([os.path.join(build, "bin", "cvrender"), scene_file, "--tolerance", str(tolerance),
             "--threads", "2", "--raw", raw, "--stats", stats_file])
        with open(stats_file) as f:
            stats = json.load(f)
        if best is None or stats["time_s"]["render"] < best["time_s"]["render"]:
            best = stats
    return best, numpy.load(raw).astype(numpy.float64)


def run_output(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit("failed: %s\n%s%s" % (" ".join(command), result.stdout, result.stderr))
    return result.stdout + result.stderr


def automatic_step(build, scene_file, folder):
    """cvreference's automatic step for the scene (it prints it), found on a tiny image."""
    with open(scene_file) as f:
        tiny = json.load(f)
    tiny["image"]["size"] = [4, 4]
    path = os.path.join(folder, "tiny.json")
    with open(path, "w") as f:
        json.dump(tiny, f)
    output = run_output([os.path.join(build, "bin", "cvreference"), path, "--raw",
                         os.path.join(folder, "tiny.npy")])
    match = re.search(r"step ([0-9.eE+-]+)", output)
    if not match:
        raise SystemExit("cvreference printed no step: " + output)
    return float(match.group(1))


def reference(build, scene_file, folder):
    raw = os.path.join(folder, "reference.npy")
    if not os.path.isfile(raw):
        step = automatic_step(build, scene_file, folder) / REFERENCE_REFINEMENT
        run([os.path.join(build, "bin", "cvreference"), scene_file, "--raw", raw + ".partial.npy",
             "--threads", "2", "--step", repr(step)])
        os.replace(raw + ".partial.npy", raw)
    return numpy.load(raw).astype(numpy.float64)


def sweep(build, scene_file, folder, repeats):
    exact = reference(build, scene_file, folder)
    rows = []
    for tolerance in TOLERANCES:
        stats, image = render(build, scene_file, tolerance, folder, repeats)
        difference = numpy.abs(image - exact) * 255.0
        counts, estimate = stats["counts"], stats["estimated_error"]
        rows.append("| %g | %.1f | %d | %d | %.4f | %.3f | %.4f | %.3f |" % (
            tolerance, stats["time_s"]["render"] * 1e3, counts["cells_visited"],
            counts["sub_pieces"], float(numpy.sqrt(numpy.mean(difference ** 2))),
            float(difference.max()), estimate["rmse"], estimate["max"]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--work", default="/tmp/curvilinear-tolerance-sweep")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--output", help="also write the tables to this Markdown file")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    example = scenes.terrain_scene(build, args.work, scenes.EXAMPLE_DIMENSIONS, "example",
                                   "example terrain plume")
    cases = [(example, False), (example, True)]
    cases += [(scenes.plot3d_scene(name), False) for name in scenes.available_plot3d()]
    header = ["| tolerance | render ms | cells | pieces | true RMSE | true max | "
              "estimated RMSE | estimated max |", "|---|---|---|---|---|---|---|---|"]
    lines = ["# Tolerance sweep", "",
             "`Benchmarks/tolerance_sweep.py`, %d x %d, cvrender on 2 threads (fastest of %d), "
             "errors in 1/255 of premultiplied RGBA against cvreference at 1/%d of "
             "its automatic step." % (
                 args.size, args.size, args.repeats, REFERENCE_REFINEMENT), ""]
    for scene, shaded in cases:
        title = "%s, %s" % (scene.title, "shaded" if shaded else "unshaded")
        folder = os.path.join(args.work, "%s_%s" % (scene.name, "shaded" if shaded else "plain"))
        scene_file = scenes.write_scene(scene, args.size, shaded, folder)
        table = ["## " + title, ""] + header + sweep(build, scene_file, folder, args.repeats)
        print("\n".join(table) + "\n", flush=True)
        lines += table + [""]
    if args.output:
        with open(args.output, "w") as f:
            f.write("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
