# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The regular-grid floor (issue 12): our cost per sample beside a plain regular-grid march.

    floor_benchmark.py --build BUILD [--work DIR] [--size N] [--threads T] [--rounds R]
                       [--repeats K] [--output MD]

For the example scene and the example terrain on the large grid (256^3, as
run_benchmarks.py makes it), unshaded, at N x N on T threads, each round runs cvrender
(the fastest of K processes) and cvfloor (Benchmarks/Floor/cvfloor.cxx, the fastest of K
frames per arithmetic) with cvrender's sample count: counts.samples, one sample per cell
piece integrated. cvfloor marches that many samples of the same rays through the grid's
array on a regular lattice over its bounding box, in double with the exact transfer
functions and expm1/log1p, and in float with a 1024-entry table. The two programs take
turns, the order swapped each round, so that each round's ratio is measured under one load.
The target (issue 12): our time per sample at most 1.5 times the double-exact floor's.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import scenes

TARGET = 1.5
LARGE_DIMENSIONS = (256, 256, 256)  # as run_benchmarks.py's "large" scene


def run_output(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit("failed: %s\n%s%s" % (" ".join(command), result.stdout, result.stderr))
    return result.stdout


def ours(build, scene_file, threads, repeats, folder):
    """cvrender's fastest of `repeats` processes: (render seconds, samples)."""
    stats_file = os.path.join(folder, "ours.json")
    best = None
    for _ in range(repeats):
        run_output([os.path.join(build, "bin", "cvrender"), scene_file, "--threads",
                    str(threads), "--stats", stats_file])
        with open(stats_file) as f:
            stats = json.load(f)
        if best is None or stats["time_s"]["render"] < best["time_s"]["render"]:
            best = stats
    return best["time_s"]["render"], best["counts"]["samples"]


def floor(build, scene_file, samples, threads, repeats, folder):
    """cvfloor's result (its JSON) for `samples` samples."""
    result_file = os.path.join(folder, "floor.json")
    run_output([os.path.join(build, "bin", "cvfloor"), scene_file, "--samples", str(samples),
                "--threads", str(threads), "--repeats", str(repeats), "--json", result_file])
    with open(result_file) as f:
        return json.load(f)


def per_sample(seconds, threads, samples):
    return 1e9 * seconds * threads / samples


def measure(build, scene_file, args, folder):
    """Rounds of cvrender and cvfloor, alternating which goes first; one dict per round."""
    _, samples = ours(build, scene_file, args.threads, 1, folder)  # the count to march
    rounds = []
    for number in range(args.rounds):
        floor_first = number % 2 == 1
        measured = {}
        for program in ("floor", "ours") if floor_first else ("ours", "floor"):
            if program == "ours":
                measured["ours"] = ours(build, scene_file, args.threads, args.repeats, folder)
            else:
                measured["floor"] = floor(build, scene_file, samples, args.threads,
                                          args.repeats, folder)
        render_s, counted = measured["ours"]
        if counted != samples:
            raise SystemExit("cvrender's sample count changed: %d, then %d" % (samples, counted))
        exact, table = measured["floor"]["double_exact"], measured["floor"]["float_table"]
        ns = per_sample(render_s, args.threads, samples)
        rounds.append({
            "order": "floor, ours" if floor_first else "ours, floor",
            "ours_frame_s": render_s, "ours_ns": ns,
            "double_frame_s": exact["frame_s"], "double_ns": exact["ns_per_sample_thread"],
            "float_frame_s": table["frame_s"], "float_ns": table["ns_per_sample_thread"],
            "ratio": ns / exact["ns_per_sample_thread"],
            "float_ratio": ns / table["ns_per_sample_thread"],
        })
        print("  round %d (%s): ours %.0f ns, floor %.1f / %.1f ns per sample per thread, "
              "ratio %.1f" % (number + 1, rounds[-1]["order"], ns, rounds[-1]["double_ns"],
                              rounds[-1]["float_ns"], rounds[-1]["ratio"]), flush=True)
    return samples, rounds


def median(rounds, key):
    return statistics.median(r[key] for r in rounds)


def summary_row(title, size, samples, rounds):
    ratios = [r["ratio"] for r in rounds]
    ratio = median(rounds, "ratio")
    return ("| %s | %d | %d | %.0f | %.1f | %.1f | %.1f (%.1f to %.1f) | %.1f | %.0f "
            "| %.1f / %.1f | %s |") % (
        title, size, samples, median(rounds, "ours_ns"), median(rounds, "double_ns"),
        median(rounds, "float_ns"), ratio, min(ratios), max(ratios),
        median(rounds, "float_ratio"), 1e3 * median(rounds, "ours_frame_s"),
        1e3 * median(rounds, "double_frame_s"), 1e3 * median(rounds, "float_frame_s"),
        "yes" if ratio <= TARGET else "no")


def round_rows(rounds):
    rows = ["| round | order | ours: frame ms, ns | floor double exact: frame ms, ns | "
            "floor float + table: frame ms, ns | ours / double exact |",
            "|---|---|---|---|---|---|"]
    for number, r in enumerate(rounds):
        rows.append("| %d | %s | %.1f, %.0f | %.1f, %.1f | %.1f, %.1f | %.1f |" % (
            number + 1, r["order"], 1e3 * r["ours_frame_s"], r["ours_ns"],
            1e3 * r["double_frame_s"], r["double_ns"], 1e3 * r["float_frame_s"], r["float_ns"],
            r["ratio"]))
    return rows


def commit():
    done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True, cwd=os.path.dirname(os.path.abspath(__file__)))
    return done.stdout.strip() or "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--work", default="/tmp/curvilinear-benchmarks",
                        help="the large grid is made in WORK/grids (shared with "
                             "run_benchmarks.py), the scenes in WORK/floor")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--output", help="also write the tables to this Markdown file")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    cases = [
        scenes.terrain_scene(build, args.work, scenes.EXAMPLE_DIMENSIONS, "example",
                             "example terrain plume %d x %d x %d" % scenes.EXAMPLE_DIMENSIONS),
        scenes.terrain_scene(build, args.work, LARGE_DIMENSIONS, "large",
                             "terrain plume %d x %d x %d (large)" % LARGE_DIMENSIONS),
    ]
    load_start = os.getloadavg()[0]
    started = time.time()
    summary, details = [], []
    for scene in cases:
        print(scene.title, flush=True)
        folder = os.path.join(args.work, "floor", scene.name)
        scene_file = scenes.write_scene(scene, args.size, False, folder)
        samples, rounds = measure(build, scene_file, args, folder)
        summary.append(summary_row(scene.title, args.size, samples, rounds))
        details += ["### " + scene.title, ""] + round_rows(rounds) + [""]
    lines = [
        "# The regular-grid floor",
        "",
        "`Benchmarks/floor_benchmark.py` (issue 12), %s, commit %s, %d threads, load average "
        "%.1f at the start and %.1f at the end (%.0f s). Unshaded, %d x %d. Each round: "
        "cvrender, the fastest of %d processes (its render time: rays, boundary, walk and "
        "integration; not loading or preparing the grid), and `cvfloor` with cvrender's "
        "sample count (one sample per cell piece integrated), the fastest of %d frames per "
        "arithmetic; the order swapped each round, %d rounds, medians below." % (
            time.strftime("%Y-%m-%d"), commit(), args.threads, load_start,
            os.getloadavg()[0], time.time() - started, args.size, args.size, args.repeats,
            args.repeats, args.rounds),
        "",
        "The floor copies the grid's array, point i, j, k to lattice point i, j, k, onto a "
        "regular lattice over the grid's bounding box, casts the same rays, clips them to "
        "the box and shares the samples out over them by their length inside it; each ray "
        "takes its share at equal steps, interpolates trilinearly and composites front to "
        "back, without early termination. *double exact*: double arithmetic, the transfer "
        "functions evaluated exactly (piecewise linear, binary search), opacity corrected "
        "with expm1/log1p, as ours; *float + table*: float arithmetic and a 1024-entry "
        "table of corrected colour and opacity. Its frame: rays made and clipped, samples "
        "shared out, rays marched. Times per sample are per thread: frame time x threads / "
        "samples. The target: ours at most %.1f times the double-exact floor." % TARGET,
        "",
        "| scene | image | samples | ours ns | floor double exact ns | floor float + table ns "
        "| ours / double exact (rounds' range) | ours / float + table | our frame ms "
        "| floor frame ms (double / float) | target met |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ] + summary + ["", "## Each round", ""] + details
    text = "\n".join(lines)
    print(text)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)


if __name__ == "__main__":
    sys.exit(main())
