# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Domain split against ray split, and an ocean model's grid size (issue 12):

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 \\
        Benchmarks/parallel_scale.py --build BUILD [--work DIR] [--output MD]
        [--repeats R] [--frames N] [--skip-split] [--skip-scale]

1. Split: the example scene (Data/terrain_plume.json: camera, transfer function,
   unshaded) on the 256^3 example grid at 512 x 512, rendered by the "Curvilinear Volume"
   representation in pvbatch (parallel_worker.py, the grid split into extents over the
   ranks as the ParaView.MPI tests split theirs) as (a) 2 MPI ranks with 1 thread each
   (domain split), (b) 1 rank with 1 thread, (c) 1 rank with 2 threads (ray split).
   The three run one after the other, R times, so that each repeat's ratios come from
   runs made under the same load. Each run times a first frame, then N later frames with
   the camera turned by 1 degree of azimuth each (still renders); the frame rate is one
   over the median later frame. The 2-rank and 2-thread images (the scene's camera) are
   compared with the 1-rank, 1-thread image.
2. Scale: the example grid at 1442 x 1021 x 50 points (the size of an ocean model's
   tripolar grid, about 74 million points) at 512 x 512, beside the 256^3 grid: cvrender
   on 2 threads (load, prepare and render from --stats, peak resident set from
   /usr/bin/time -f %M), then the VTK mapper in a render window (Benchmarks/worker.py:
   first frame, later frames of an orbit). The 256^3 run is made first and its peak
   memory, scaled by the number of points, must fit in the memory available, or the large
   grid is not run. Every process runs under a time and a memory limit (supervise.py);
   what did not finish is reported with its reason.

Grids are written with cvexample into the work folder (default under /tmp), once; the
scene and the grids come from scenes.py as for run_benchmarks.py. Needs a display
(pvbatch and the render window), mpiexec and the build's plugin and libexpat shim.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy

import scenes
from supervise import supervise

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Testing", "ParaView"))
import cvparaview  # noqa: E402  (its PNG reader, as the ParaView tests read their images)

SPLIT_DIMENSIONS = (256, 256, 256)
SCALE_DIMENSIONS = (1442, 1021, 50)
SIZE = 512
WRITTEN = {}  # dimensions -> (seconds, peak bytes) of the grids this run wrote
TARGET_SPEEDUP = 1.6  # issue 12: 2 ranks at least 1.6 times the frame rate of 1 rank
# (label, MPI ranks, threads per rank); the first is what the others are divided by
CONFIGURATIONS = (("1 rank x 1 thread", 1, 1), ("2 ranks x 1 thread", 2, 1),
                  ("1 rank x 2 threads", 1, 2))


def uptime():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def available_bytes():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    return 0


def commit():
    done = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                          capture_output=True, text=True)
    return done.stdout.strip() or "unknown"


def difference(a, b):
    """(largest, RMS) difference of two RGB images in 1/255."""
    error = numpy.abs(a - b) * 255.0
    return float(round(error.max(), 6)), float(numpy.sqrt(numpy.mean(error ** 2)))


def write_grid(args, build, dimensions, log_folder):
    """The example grid at `dimensions`, written by scenes.example_grid (cvexample, then a
    legacy binary .vtk) in its own process, so that the conversion's memory is not kept
    here; returns (path, seconds, peak bytes), the last two None when the file was there,
    or (None, why, None)."""
    path = os.path.join(args.work, "grids", "terrain_plume_%dx%dx%d.vtk" % dimensions)
    if os.path.isfile(path):
        return (path, *WRITTEN.get(dimensions, (None, None)))
    code = "import sys, scenes; scenes.example_grid(sys.argv[1], sys.argv[2], %r)" % (
        dimensions,)
    os.makedirs(log_folder, exist_ok=True)
    log = os.path.join(log_folder, "grid_%dx%dx%d.log" % dimensions)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.join(build, "python"), HERE]))
    print("writing the %d x %d x %d grid" % dimensions, flush=True)
    outcome = supervise([sys.executable, "-c", code, build, args.work], log, args.time_limit,
                        int(0.8 * available_bytes()), env)
    if outcome.status != "ok" or not os.path.isfile(path):
        return None, "writing the grid: %s after %.0f s" % (outcome.status, outcome.seconds), None
    WRITTEN[dimensions] = outcome.seconds, outcome.peak_rss_bytes
    return path, outcome.seconds, outcome.peak_rss_bytes


class Split:
    """Part 1: the three configurations, alternating, in pvbatch."""

    def __init__(self, args, build, folder):
        self.args, self.folder = args, folder
        os.makedirs(folder, exist_ok=True)
        self.dimensions = args.split_dimensions
        path, why, _ = write_grid(args, build, self.dimensions, folder)
        if path is None:
            raise SystemExit("parallel_scale: the %d x %d x %d grid: %s" % (*self.dimensions, why))
        scene = scenes.terrain_scene(build, args.work, self.dimensions)
        self.build, self.grid_path, self.scene = build, path, scene
        self.scene_file = scenes.write_scene(scene, SIZE, False, folder)
        self.points = scene.points
        plugin = os.path.join(build, "lib", "paraview-5.11", "plugins",
                              "CurvilinearVolumePlugin", "CurvilinearVolumePlugin.so")
        self.env = dict(os.environ, CURVILINEAR_PLUGIN=plugin,
                        PYTHONPATH=os.path.join(build, "python"), PYTHONDONTWRITEBYTECODE="1")
        # Preloaded into the ranks only (not into the X server): ParaView's data movement
        # between ranks parses VTK XML, which Debian 12's libexpat breaks without it.
        self.shim = os.path.join(build, "lib", "libCurvilinearExpatShim.so")
        self.memory_limit = int(0.8 * available_bytes())

    def command(self, ranks, threads, out):
        env = dict(self.env, VTK_SMP_MAX_THREADS=str(threads), LD_PRELOAD=self.shim)
        command = ["pvbatch", os.path.join(HERE, "parallel_worker.py"), self.scene_file, out,
                   "--frames", str(self.args.frames), "--step", "1"]
        if ranks > 1:
            exported = ["VTK_SMP_MAX_THREADS", "LD_PRELOAD", "PYTHONPATH", "CURVILINEAR_PLUGIN",
                        "DISPLAY", "XAUTHORITY"]
            command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
                       "-np", str(ranks)] + [a for v in exported if v in env
                                             for a in ("-x", v)] + command
        return command, env

    def run_one(self, repeat, label, ranks, threads):
        out = os.path.join(self.folder, "r%d_%dx%d.json" % (repeat, ranks, threads))
        if os.path.exists(out):
            os.remove(out)
        command, env = self.command(ranks, threads, out)
        load = os.getloadavg()[0]
        outcome = supervise(command, out + ".log", self.args.time_limit, self.memory_limit, env)
        if outcome.status != "ok" or not os.path.isfile(out):
            print("%s, repeat %d: %s\n%s" % (label, repeat, outcome.status, outcome.log),
                  flush=True)
            return {"label": label, "status": outcome.status, "load_start": load}
        with open(out) as f:
            report = json.load(f)
        later = [frame["wall_s"] for frame in report["later"]]
        result = {"label": label, "status": "ok", "load_start": load,
                  "load_end": os.getloadavg()[0], "ranks": report["ranks"],
                  "parallel": report["parallel"], "threads": report["threads"],
                  "update_s": report["update_s"], "first_s": report["first"]["wall_s"],
                  "later_s": later, "median_s": statistics.median(later),
                  "mapper_s": statistics.median(f["mapper_s"] for f in report["later"]),
                  "sizes": sorted({tuple(f["image_size"]) for f in report["later"]}),
                  "rank0_extent": report["rank0_extent"], "peak_bytes": outcome.peak_rss_bytes,
                  "png": os.path.splitext(out)[0] + ".png"}
        print("%s, repeat %d: later frames %s s (median %.3f s), first %.2f s, load %.2f" % (
            label, repeat, ", ".join("%.3f" % s for s in later), result["median_s"],
            result["first_s"], load), flush=True)
        return result

    def run(self):
        rows = []
        for repeat in range(self.args.repeats):
            rows.append([self.run_one(repeat, *c) for c in CONFIGURATIONS])
        return rows

    def halves(self, rows):
        """Where a 2-rank frame's time goes: cvrender on 1 thread on the whole grid and on
        each rank's extent alone (written as grids of their own), alternating, twice. The
        slower half bounds what splitting the domain can give before any compositing."""
        extents = [r.get("rank0_extent") for row in rows for r in row
                   if r["status"] == "ok" and r["ranks"] == 2]
        if not extents:
            return None
        first = extents[0]
        whole = [0, self.dimensions[0] - 1, 0, self.dimensions[1] - 1, 0, self.dimensions[2] - 1]
        axis = next((a for a in range(3) if first[2 * a:2 * a + 2] != whole[2 * a:2 * a + 2]),
                    None)
        if axis is None:
            return None
        second = list(whole)
        second[2 * axis] = first[2 * axis + 1]  # the pieces share the plane between them
        code = "\n".join([
            "import sys",
            "from vtkmodules.vtkFiltersExtraction import vtkExtractGrid",
            "from vtkmodules.vtkIOLegacy import vtkStructuredGridReader, vtkStructuredGridWriter",
            "reader = vtkStructuredGridReader()",
            "reader.SetFileName(sys.argv[1])",
            "for voi, path in ((%r, sys.argv[2]), (%r, sys.argv[3])):" % (first, second),
            "    extract = vtkExtractGrid()",
            "    extract.SetInputConnection(reader.GetOutputPort())",
            "    extract.SetVOI(*voi)",
            "    writer = vtkStructuredGridWriter()",
            "    writer.SetInputConnection(extract.GetOutputPort())",
            "    writer.SetFileTypeToBinary()",
            "    writer.SetFileName(path)",
            "    writer.Write()"])
        stem = os.path.join(self.folder, "half")
        paths = [stem + "0.vtk", stem + "1.vtk"]
        outcome = supervise([sys.executable, "-c", code, self.grid_path, *paths],
                            stem + "s.log", self.args.time_limit, self.memory_limit, self.env)
        if outcome.status != "ok":
            return {"error": "writing the halves: " + outcome.status}
        scene_files = [self.scene_file]
        for index, path in enumerate(paths):
            with open(self.scene_file) as f:
                content = json.load(f)
            content["data"]["file"] = path
            scene_files.append(stem + "%d.json" % index)
            with open(scene_files[-1], "w") as f:
                json.dump(content, f, indent=1)
        times = [[], [], []]
        for _ in range(2):
            for index, scene_file in enumerate(scene_files):
                stats = stem + "_stats.json"
                done = subprocess.run([os.path.join(self.build, "bin", "cvrender"), scene_file,
                                       "--threads", "1", "--stats", stats],
                                      capture_output=True, text=True, env=self.env)
                if done.returncode != 0:
                    return {"error": "cvrender: " + done.stderr[-500:]}
                with open(stats) as f:
                    times[index].append(json.load(f)["time_s"]["render"])
        for path in paths:
            os.remove(path)
        return {"extents": [whole, first, second], "seconds": [min(t) for t in times],
                "axis": "ijk"[axis]}

    def halves_lines(self, halves):
        if not halves:
            return []
        if "error" in halves:
            return ["Halves alone: not measured (%s)." % halves["error"], ""]
        whole, lower, upper = halves["seconds"]
        return [
            "Where the 2-rank frame's time goes: ParaView split the grid along %s into the "
            "extents %s (rank 0) and %s (rank 1). cvrender on 1 thread, the faster of 2 "
            "alternating runs, renders the whole grid in %.2f s, rank 0's extent alone in "
            "%.2f s and rank 1's in %.2f s (sum %.2f s): the slower half bounds the 2-rank "
            "frame from below, so splitting alone could give at most %.2f times the 1-rank "
            "frame rate on an idle machine, before gathering and compositing the fragments "
            "on rank 0." % (halves["axis"], halves["extents"][1], halves["extents"][2], whole,
                            lower, upper, lower + upper, whole / max(lower, upper)), ""]

    def lines(self, rows):
        labels = [c[0] for c in CONFIGURATIONS]
        out = [
            "## 1. Domain split against ray split", "",
            "The example scene (camera, transfer function, unshaded) on the %d x %d x %d "
            "example grid (%.1f M points) at %d x %d, rendered by the \"Curvilinear Volume\" "
            "representation in pvbatch (`Benchmarks/parallel_worker.py`): one structured "
            "grid that ParaView splits into extents, one per rank, as in the "
            "ParaView.MPI.TerrainExtents test (each rank reads the file and keeps its "
            "extent). Threads per rank set with `VTK_SMP_MAX_THREADS`; 2 ranks run with "
            "`mpiexec --bind-to none`. Each run renders a first frame and then %d later "
            "frames, the camera turned by 1 degree of azimuth about the vertical before each "
            "(still renders, wall time on rank 0 around `Render()`, compositing included); "
            "its frame rate is one over the median later frame. Runs alternate (1 rank x 1 "
            "thread, 2 ranks, 1 rank x 2 threads, then again), %d repeats, so that each "
            "repeat's ratios were measured under the same load." % (
                *self.dimensions, self.points / 1e6, SIZE, SIZE, self.args.frames,
                self.args.repeats), "",
            "| repeat | load at start | " + " | ".join(
                "%s: frames/s (median later frame)" % label for label in labels)
            + " | 2 ranks / 1 rank | 2 threads / 1 thread |",
            "|---|---|" + "---|" * (len(labels) + 2)]
        ratios = {1: [], 2: []}
        for repeat, row in enumerate(rows):
            cells = []
            for result in row:
                if result["status"] == "ok":
                    cells.append("%.3f (%.2f s)" % (1.0 / result["median_s"], result["median_s"]))
                else:
                    cells.append(result["status"])
            for index in (1, 2):
                if row[0]["status"] == row[index]["status"] == "ok":
                    ratios[index].append(row[0]["median_s"] / row[index]["median_s"])
                    cells.append("%.2f" % ratios[index][-1])
                else:
                    cells.append("-")
            out.append("| %d | %.2f | %s |" % (repeat + 1, row[0]["load_start"], " | ".join(cells)))
        out.append("")
        ok = [[r for r in row if r["status"] == "ok"] for row in zip(*rows)]
        if ratios[1]:
            speedup, threads = statistics.median(ratios[1]), (
                statistics.median(ratios[2]) if ratios[2] else float("nan"))
            out += [
                "Median over the repeats: **2 ranks x 1 thread renders %.2f times the frame "
                "rate of 1 rank x 1 thread** (parallel efficiency %.0f%%; target: at least "
                "%.1f times, %s; per repeat %s); 1 rank x 2 threads renders %.2f times it "
                "(efficiency %.0f%%; per repeat %s)." % (
                    speedup, 50 * speedup, TARGET_SPEEDUP,
                    "met" if speedup >= TARGET_SPEEDUP else "not met",
                    ", ".join("%.2f" % r for r in ratios[1]), threads, 50 * threads,
                    ", ".join("%.2f" % r for r in ratios[2])), ""]
        out += ["| configuration | median later frame (all repeats) | first frame | "
                "pipeline update | mapper's time per later frame | image | threads (rank 0) | "
                "rank 0's extent | peak RSS of the run |", "|---|---|---|---|---|---|---|---|---|"]
        for label, results in zip(labels, ok):
            if not results:
                out.append("| %s | not measured | | | | | | | |" % label)
                continue
            frames = [s for r in results for s in r["later_s"]]
            out.append("| %s | %.3f s | %.2f s | %.2f s | %.3f s | %s | %d | %s | %.1f GiB |" % (
                label, statistics.median(frames), statistics.median(r["first_s"] for r in results),
                statistics.median(r["update_s"] for r in results),
                statistics.median(r["mapper_s"] for r in results),
                ", ".join("%d x %d" % s for s in results[0]["sizes"]), results[0]["threads"],
                results[0]["rank0_extent"], max(r["peak_bytes"] for r in results) / 1024 ** 3))
        out += ["", "The first frame includes the delivery of the data to the representation "
                "and the preparation of the grid (boundary, fold check); the pipeline update "
                "is each rank reading the file and extracting its extent. Peak RSS is the "
                "largest over the processes of a run (pvbatch, or mpiexec and its ranks). "
                "The mapper's time is rank 0's (on 2 ranks: its own rays, then gathering "
                "and compositing both ranks' fragments).", ""]
        out += self.halves_lines(self.halves(rows))
        out += self.image_lines(rows)
        return out

    def image_lines(self, rows):
        """The same picture: each run's image at the scene's camera against the first
        repeat's 1-rank, 1-thread image."""
        reference = rows[0][0]
        if reference["status"] != "ok":
            return ["Images not compared: the 1-rank, 1-thread run did not finish.", ""]
        base = cvparaview.read_png(reference["png"])
        checks = []
        for repeat, row in enumerate(rows):
            for result in row[1:]:
                if result["status"] == "ok":
                    largest, rmse = difference(cvparaview.read_png(result["png"]), base)
                    checks.append("%s (repeat %d): max %.0f/255, RMSE %.3f/255" % (
                        result["label"], repeat + 1, largest, rmse))
        covered = int((numpy.abs(base - numpy.asarray(scenes.BACKGROUND)).max(axis=2)
                       > 10 / 255.0).sum())
        return ["Same picture: each image (8-bit RGB as ParaView saves it, at the scene's "
                "camera) against the 1 rank x 1 thread image of repeat 1, which covers %d "
                "pixels of %d (more than 10/255 from the background): %s." % (
                    covered, SIZE * SIZE, "; ".join(checks)), ""]


class Scale:
    """Part 2: cvrender and the mapper on part 1's grid, then on the ocean-model-sized one."""

    def __init__(self, args, build, folder):
        self.args, self.build, self.folder = args, build, folder
        os.makedirs(folder, exist_ok=True)
        self.env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"),
                        PYTHONDONTWRITEBYTECODE="1")
        self.notes = []

    def cvrender(self, scene_file, stem):
        stats, memory = stem + "_stats.json", stem + "_time.txt"
        command = ["/usr/bin/time", "-f", "%M", "-o", memory,
                   os.path.join(self.build, "bin", "cvrender"), scene_file, "--threads", "2",
                   "--stats", stats, "--png", stem + ".png"]
        load = os.getloadavg()[0]
        outcome = supervise(command, stem + "_cvrender.log", self.args.time_limit,
                            int(0.8 * available_bytes()), self.env)
        if outcome.status != "ok":
            return {"status": outcome.status, "seconds": outcome.seconds, "load": load}
        with open(stats) as f:
            result = json.load(f)
        with open(memory) as f:
            result["peak_bytes"] = int(f.read().split()[-1]) * 1024
        result.update(status="ok", load=load, wall_s=outcome.seconds)
        return result

    def mapper(self, scene_file, stem):
        out = stem + "_mapper.json"
        command = [sys.executable, os.path.join(HERE, "worker.py"), scene_file, "mapper",
                   "--out", out, "--frames", str(self.args.scale_frames),
                   "--orbit-budget", str(self.args.time_limit)]
        load = os.getloadavg()[0]
        outcome = supervise(command, out + ".log", self.args.time_limit,
                            int(0.8 * available_bytes()), self.env)
        result = {"status": outcome.status, "load": load, "peak_bytes": outcome.peak_rss_bytes}
        if os.path.isfile(out):
            with open(out) as f:
                result.update(json.load(f))
        return result

    def case(self, dimensions):
        path, grid_s, grid_bytes = write_grid(self.args, self.build, dimensions, self.folder)
        if path is None:
            self.notes.append("%d x %d x %d: %s" % (*dimensions, grid_s))
            return None
        scene = scenes.terrain_scene(self.build, self.args.work, dimensions)
        scene_file = scenes.write_scene(scene, SIZE, False, self.folder)
        stem = os.path.join(self.folder, "%dx%dx%d" % dimensions)
        print("scale %d x %d x %d: cvrender" % dimensions, flush=True)
        render = self.cvrender(scene_file, stem)
        print("scale %d x %d x %d: mapper" % dimensions, flush=True)
        mapper = self.mapper(scene_file, stem) if render["status"] == "ok" else None
        return {"dimensions": dimensions, "points": scene.points,
                "file_bytes": os.path.getsize(path),
                "grid_s": grid_s, "grid_peak_bytes": grid_bytes, "cvrender": render,
                "mapper": mapper}

    def run(self):
        cases = [self.case(self.args.split_dimensions)]
        small = cases[0]
        large_points = int(numpy.prod(self.args.scale_dimensions))
        available = available_bytes()
        if small and small["cvrender"]["status"] == "ok":
            peaks = [small["cvrender"]["peak_bytes"]]
            if small["mapper"] and small["mapper"].get("peak_bytes"):
                peaks.append(small["mapper"]["peak_bytes"])
            estimate = max(peaks) * large_points / small["points"]
            self.notes.append(
                "Memory check before the large grid: the %d x %d x %d runs' largest peak "
                "(%.1f GiB) scaled by the points (x %.1f) predicts %.1f GiB; %.1f GiB were "
                "available." % (*small["dimensions"], max(peaks) / 1024 ** 3,
                                large_points / small["points"], estimate / 1024 ** 3,
                                available / 1024 ** 3))
            if estimate > 0.8 * available:
                self.notes.append("The large grid was not run: the prediction exceeds 80% of "
                                  "the available memory.")
                return cases
        cases.append(self.case(self.args.scale_dimensions))
        return cases

    def lines(self, cases):
        out = [
            "## 2. Scale: an ocean model's grid size", "",
            "The example grid at %d x %d x %d points (the size of an ocean model's tripolar "
            "grid), beside the %d x %d x %d grid of part 1, at %d x %d, unshaded, the example "
            "scene's camera and transfer function. cvrender on 2 threads: its --stats times "
            "(load: reading the legacy binary .vtk that scenes.example_grid converts "
            "cvexample's output to; prepare: the acceleration structures; render: the "
            "frame), its peak resident set from `/usr/bin/time -f %%M`. Then the VTK mapper "
            "in a render window (`Benchmarks/worker.py mapper`): the first frame "
            "(preparation included) and later frames of an orbit (45 degrees of azimuth "
            "each), peak resident set of the process. Each process under a %.0f s limit." % (
                *self.args.scale_dimensions, *self.args.split_dimensions, SIZE, SIZE,
                self.args.time_limit), "",
            "| grid | points | .vtk file | writing the grid | cvrender load | prepare | "
            "render | cvrender peak RSS | mapper first frame | mapper later frames | "
            "mapper peak RSS | load average at start |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for case in cases:
            if case is None:
                continue
            render, mapper = case["cvrender"], case["mapper"]
            grid = "%.0f s, %.1f GiB" % (case["grid_s"], case["grid_peak_bytes"] / 1024 ** 3) \
                if case["grid_s"] is not None else "(written before)"
            cells = ["%d x %d x %d" % case["dimensions"], "%.1f M" % (case["points"] / 1e6),
                     "%.2f GB" % (case["file_bytes"] / 1e9), grid]
            if render["status"] == "ok":
                times = render["time_s"]
                cells += ["%.1f s" % times["load"], "%.2f s" % times["prepare"],
                          "%.2f s" % times["render"],
                          "%.1f GiB" % (render["peak_bytes"] / 1024 ** 3)]
            else:
                cells += ["%s after %.0f s" % (render["status"], render["seconds"]), "", "", ""]
            if mapper and mapper.get("first_frame_s") is not None:
                cells += ["%.2f s" % mapper["first_frame_s"],
                          ", ".join("%.2f s" % s for s in mapper["frame_s"]) or "-",
                          "%.1f GiB" % (mapper["peak_bytes"] / 1024 ** 3)]
                if mapper["status"] != "ok":
                    cells[-2] += " (%s)" % mapper["status"]
            else:
                cells += [mapper["status"] if mapper else "not run", "", ""]
            cells.append("%.2f" % render["load"])
            out.append("| " + " | ".join(cells) + " |")
        out += [""] + ["- " + note for note in self.notes] + [""]
        return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--work", default="/tmp/curvilinear-parallel-scale")
    parser.add_argument("--output", help="also write the report to this Markdown file")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--frames", type=int, default=4, help="later frames per split run")
    parser.add_argument("--scale-frames", type=int, default=2,
                        help="later frames of the mapper on the scale grids")
    parser.add_argument("--time-limit", type=float, default=900.0, help="seconds per process")
    parser.add_argument("--split-dimensions", type=int, nargs=3, default=SPLIT_DIMENSIONS)
    parser.add_argument("--scale-dimensions", type=int, nargs=3, default=SCALE_DIMENSIONS)
    parser.add_argument("--skip-split", action="store_true")
    parser.add_argument("--skip-scale", action="store_true")
    args = parser.parse_args()
    if not os.environ.get("DISPLAY"):
        raise SystemExit("parallel_scale: needs a display (run it under xvfb-run)")
    build = os.path.abspath(args.build)
    args.work = os.path.abspath(args.work)
    args.split_dimensions = tuple(args.split_dimensions)
    args.scale_dimensions = tuple(args.scale_dimensions)
    started, before = time.time(), uptime()
    body = []
    if not args.skip_split:
        split = Split(args, build, os.path.join(args.work, "split"))
        body += split.lines(split.run())
    if not args.skip_scale:
        scale = Scale(args, build, os.path.join(args.work, "scale"))
        body += scale.lines(scale.run())
    lines = ["# Domain split against ray split, and an ocean model's grid size", "",
             "`Benchmarks/parallel_scale.py` (issue 12), %s, commit %s, %d cores, %.0f GiB; "
             "%.0f minutes. The machine is shared: `uptime` before: `%s`; after: `%s`. "
             "Compare the ratios of one table (runs made one after the other), not absolute "
             "times across runs." % (
                 time.strftime("%Y-%m-%d"), commit(), os.cpu_count(),
                 os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 1024 ** 3,
                 (time.time() - started) / 60, before, uptime()), ""] + body
    text = "\n".join(lines)
    print(text, flush=True)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)


if __name__ == "__main__":
    sys.exit(main())
