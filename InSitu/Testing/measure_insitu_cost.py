# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Measures the in-situ cost of a 512 x 512 frame against the core's frame time (the
target of InSitu/README.md: at most the core's frame time + 10%).

  in situ     cvplume renders a frame every 10 steps up to step 130 through Catalyst;
              the cost of a frame is the whole cv_insitu_execute call of that step
              (steering file, Catalyst, the representation, the ray caster, the PNG),
              the median of the last three frames (steps 110 to 130; the first frame also
              the first step Catalyst runs on, step 1, imports the script and ParaView's
              Python and is reported apart).
  core        cvrender on the grid and field cvplume dumped at step 130, same camera,
              transfer function, sample distance and size: prepare + render, the median
              of five runs (the machine may be shared: cvrender runs before and after the
              simulation, so that both see the same load on average).

usage: measure_insitu_cost.py [--size N] [--coordinates separate|interleaved]   (environment as for test_insitu.py;
run under xvfb-run). Prints both times and their ratio, and writes insitu_cost.json in the
current folder.
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "Scripts", "plume_view.json")


def core_times(cvrender, scene, folder, runs):
    """prepare + render of cvrender on `scene`, `runs` times."""
    path = os.path.join(folder, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    times = []
    for _ in range(runs):
        stats = os.path.join(folder, "stats.json")
        subprocess.run([cvrender, path, "--png", os.path.join(folder, "core.png"),
                        "--stats", stats], check=True, capture_output=True)
        with open(stats) as f:
            seconds = json.load(f)["time_s"]
        times.append(seconds["prepare"] + seconds["render"])
    return times


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--coordinates", default="interleaved",
                        choices=["separate", "interleaved"])
    args = parser.parse_args()
    cvplume, cvrender = os.environ["CVPLUME"], os.environ["CVRENDER"]
    with open(SCENE) as f:
        scene = json.load(f)
    scene["image"]["size"] = [args.size, args.size]
    with tempfile.TemporaryDirectory(prefix="insitu-cost-") as folder:
        dump, summary = os.path.join(folder, "plume.vts"), os.path.join(folder, "summary.json")
        command = [cvplume, "--steps", "130", "--every", "10", "--size", str(args.size),
                   str(args.size), "--output", folder, "--coordinates", args.coordinates,
                   "--summary", summary]
        # A first run only writes the step-130 grid for cvrender.
        subprocess.run(command + ["--steps", "130", "--every", "1000", "--dump", "130", dump],
                       check=True, capture_output=True)
        scene["data"]["file"] = dump
        core = core_times(cvrender, scene, folder, 3)
        subprocess.run(command, check=True, capture_output=True)
        core += core_times(cvrender, scene, folder, 2)
        with open(summary) as f:
            run = json.load(f)
    frames = run["catalyst_step_s"]
    first = frames[0]
    insitu = statistics.median(seconds for _, seconds in frames[-3:])
    core = statistics.median(core)
    result = {"size": args.size, "coordinates": args.coordinates, "insitu_frame_s": insitu,
              "core_frame_s": core, "ratio": insitu / core, "first_catalyst_step_s": first[1],
              "simulation_s_per_step": run["simulation_s"] / run["steps"], "frames": frames}
    print(f"{args.size} x {args.size}, {args.coordinates} coordinates: in situ {insitu:.3f} s "
          f"per frame (median of steps {', '.join(str(s) for s, _ in frames[-3:])}), core "
          f"{core:.3f} s (cvrender prepare + render, median of 5): ratio {insitu / core:.3f}; "
          f"first Catalyst step (import, no image) {first[1]:.2f} s; simulation "
          f"{1000 * result['simulation_s_per_step']:.1f} ms per step")
    with open("insitu_cost.json", "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
