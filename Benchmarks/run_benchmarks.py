# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Speed against error, side by side with ParaView's built-in volume renderers.

    run_benchmarks.py --build BUILD [--quick] [--work DIR] [--output DIR] [--scenes A,B]
                      [--time-limit S] [--memory-limit GIB] [--budget-minutes M]

Renders every scene (scenes.py) with our ray caster (through vtkCurvilinearVolumeMapper in
a render window, and bare) for each locator strategy and a sweep of sample distances and
early-termination thresholds, and with VTK's built-in mappers on the same data: the grid
tetrahedralized (Bunyk ray casting, projected tetrahedra, ZSweep) and resampled to images
(fixed-point ray casting, the smart mapper, which picks the GPU ray caster on Mesa
llvmpipe here). Each (method, setting) runs alone in its process (worker.py) under a time
and a memory limit (supervise.py); a method that hits a limit is not tried at larger image
sizes of the same scene, nor is one whose first frame, scaled by the pixels, predicts more
than a quarter of the limit. The tetrahedra mappers on the large grid are predicted from
their memory and time per tetrahedron on the example grid and not run where that passes a
limit. Once --budget-minutes (less the time kept for the scaling and cvbench) are spent, no
further run is started in the scenes (each is listed as not run). The methods of one
scene, size and shading run one after the other, so their ratios are measured under the
same machine load. Every first frame is compared with a converged reference of the exact
trilinear field (cvreference, cached on disk by content; a fine-step cvrender where
cvreference would be too slow, checked against cvreference where both run). Then the
scaling of our renderer with grid and image size (cvrender --stats) and cvbench (its
locator table and the report's Table 4.1). Results go to OUTPUT/results.json after every
step; report.py writes the README, tables and charts.

Needs a display for the OpenGL mappers: scripts/run-benchmarks.sh runs it under Xvfb.
"""
import argparse
import datetime
import hashlib
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field

import numpy as np

import metrics
import scenes
from supervise import supervise

HERE = os.path.dirname(os.path.abspath(__file__))
GIB = 1024 ** 3


@dataclass
class Plan:
    """What a run covers: the full benchmark or the quick one."""
    sizes: list
    pareto_size: int  # the size with every sweep (the Pareto charts)
    step_factors: list  # our sample distance, in multiples of the automatic one
    terminations: list  # our early-termination thresholds swept (Pareto size)
    resolutions: list  # resampled images, points per axis
    builtin_step_factors: list  # explicit steps for the image mappers (Pareto size)
    exhaustive_sizes: list  # sizes where the EXHAUSTIVE locator is tried (small grids, unshaded)
    exhaustive_frames: int  # its later frames (a frame takes tens of seconds)
    report_locator_sizes: list  # sizes where the report's other two locators are tried
    frames: int  # later frames of the orbit
    orbit_budget_s: float
    large_dimensions: tuple
    large_sizes: list
    large_step_factors: list  # our sweep on the large grid, at its largest image size
    large_builtins: bool  # the resampled-image mappers on the large grid
    # measure tetrahedralizing the large grid (its renderers are predicted)
    large_tetrahedralize: bool
    large_reference_check: bool  # cvreference on the large grid at its smallest size
    scaling_dimensions: list
    scaling_image_sizes: list
    scaling_repetitions: int
    cvreference_max_size: int  # larger images use the fine-step cvrender reference
    table_4_1: bool
    cvbench_sizes: list  # cvbench's own table (the core's benchmark command)
    cvbench_frames: int
    zsweep: list  # scenes with the slowest built-in (tens of seconds per frame even at 128 x 128)
    verify_shading: bool  # run the tetrahedra mappers shaded once, to show Shade changes nothing


# The full plan is budgeted to 60 minutes on the shared 2-core machine (--budget-minutes):
# once they are spent (less 12 kept for the scaling and cvbench), no new run is started in
# the scenes, and the report lists what was not run and why.
FULL = Plan(sizes=[128, 256, 512], pareto_size=256, step_factors=[2.0, 1.0, 0.5, 0.25],
            terminations=[0.9, 0.98, 1.0], resolutions=[128, 256],
            builtin_step_factors=[0.5], exhaustive_sizes=[], exhaustive_frames=1,
            report_locator_sizes=[128], frames=4,
            orbit_budget_s=6.0, large_dimensions=(256, 256, 256), large_sizes=[128, 512],
            large_step_factors=[2.0, 1.0, 0.5], large_builtins=True, large_tetrahedralize=True,
            large_reference_check=False,
            scaling_dimensions=[(67, 47, 37), (134, 94, 74), (268, 188, 148), (256, 256, 256)],
            scaling_image_sizes=[128, 256, 512, 1024], scaling_repetitions=2,
            cvreference_max_size=128, table_4_1=True, cvbench_sizes=[128, 256, 512],
            cvbench_frames=3, zsweep=["terrain"], verify_shading=True)
QUICK = Plan(sizes=[128], pareto_size=128, step_factors=[2.0, 1.0, 0.5], terminations=[0.98],
             resolutions=[128], builtin_step_factors=[0.5], exhaustive_sizes=[],
             exhaustive_frames=1,
             report_locator_sizes=[128], frames=2,
             orbit_budget_s=4.0, large_dimensions=(256, 256, 256), large_sizes=[128],
             large_step_factors=[1.0], large_builtins=False, large_tetrahedralize=False,
             large_reference_check=False, scaling_dimensions=[(67, 47, 37), (134, 94, 74)],
             scaling_image_sizes=[128, 512], scaling_repetitions=1, cvreference_max_size=128,
             table_4_1=True, cvbench_sizes=[128], cvbench_frames=1, zsweep=["terrain"],
             verify_shading=False)

REFERENCE_FACTOR = 32  # cvreference's step: the automatic step / 32 (its boundary error is O(h))
LARGE_REFERENCE_FACTOR = 8  # the same check on the large grid, coarser so that it finishes
FINE_FACTOR = 16  # the fine-step cvrender reference: sub-pieces of at most the automatic step / 16,
FINE_OPTIONS = ("--early-termination", "1", "--tolerance", "0.01")  # no early termination
BUILTIN_FAMILIES = ("Bunyk (tetrahedra)", "projected tetrahedra", "ZSweep (tetrahedra)",
                    "fixed point 128^3", "fixed point 256^3", "smart 128^3", "smart 256^3")
UNSHADED_ONLY = ("bunyk", "projected_tetrahedra", "zsweep")  # they ignore Shade


@dataclass
class Spec:
    """One (method, setting) of a scene, size and shading."""
    family: str
    label: str
    method: str
    options: dict = field(default_factory=dict)
    default: bool = False  # the method's default setting
    frames: int = None  # later frames, where not the plan's
    time_limit: float = None  # seconds, where not the run's

    def slug(self):
        return re.sub(r"[^A-Za-z0-9.]+", "_", "%s_%s" % (self.family, self.label)).strip("_")


class Benchmark:
    def __init__(self, args, plan):
        self.args, self.plan = args, plan
        self.build = os.path.abspath(args.build)
        self.work = os.path.abspath(args.work)
        self.output = os.path.abspath(args.output)
        self.cache = os.path.abspath(args.cache)
        for folder in (self.work, self.output, self.cache):
            os.makedirs(folder, exist_ok=True)
        self.env = dict(os.environ)
        self.env["PYTHONPATH"] = os.pathsep.join(
            [os.path.join(self.build, "python"), HERE, self.env.get("PYTHONPATH", "")])
        self.limit_s = args.time_limit
        if args.budget_minutes is None:
            args.budget_minutes = 15.0 if args.quick else 60.0
        self.reserve_minutes = 3.0 if args.quick else 12.0
        self.memory_limit = int(args.memory_limit * GIB)
        self.hashes = {}
        self.failed = {}  # (scene, shaded, family, label) -> why, for larger sizes
        self.previous = {}  # (scene, shaded, family, label) -> (size, first frame s)
        self.started = time.monotonic()
        self.results = {"quick": args.quick, "machine": machine(), "plan": plan.__dict__,
                        "limits": {"time_s": self.limit_s, "memory_bytes": self.memory_limit,
                                   "preprocess_time_s": args.preprocess_time_limit,
                                   "budget_minutes": args.budget_minutes,
                                   "reserve_minutes": self.reserve_minutes},
                        "scenes": {}, "runs": [], "references": [], "scaling": [],
                        "table_4_1": None, "notes": [],
                        "reference_factors": {"cvreference": REFERENCE_FACTOR,
                                              "cvreference_large": LARGE_REFERENCE_FACTOR,
                                              "fine_cvrender": FINE_FACTOR}}

    # -- bookkeeping ---------------------------------------------------------------------
    def save(self):
        self.results["elapsed_s"] = time.monotonic() - self.started
        self.results["load_average_end"] = os.getloadavg()
        path = os.path.join(self.output, "results.json")
        with open(path + ".partial", "w") as f:
            json.dump(self.results, f, indent=1, default=float)
        os.replace(path + ".partial", path)

    def log(self, message):
        print("[%6.0f s] %s" % (time.monotonic() - self.started, message), flush=True)

    def tool(self, name):
        return os.path.join(self.build, "bin", name)

    def content_hash(self, path):
        if path not in self.hashes:
            digest = hashlib.sha256()
            with open(path, "rb") as f:
                for block in iter(lambda: f.read(1 << 22), b""):
                    digest.update(block)
            self.hashes[path] = digest.hexdigest()
        return self.hashes[path]

    def scene_key(self, scene_path, *extra):
        """A cache key for a scene file: its content with data files replaced by hashes."""
        with open(scene_path) as f:
            content = json.load(f)
        data = content["data"]
        if "file" in data:
            data["file"] = self.content_hash(data["file"])
        else:
            for key in ("xyz", "q"):
                data["plot3d"][key] = self.content_hash(data["plot3d"][key])
        text = json.dumps([content, *extra], sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:24]

    # -- our command-line tools ------------------------------------------------------------
    def cvrender(self, scene_path, raw, *options, stats=None):
        """Runs cvrender under the limits; returns (outcome, stats dict or None)."""
        stats = stats or raw + ".stats.json"
        command = [self.tool("cvrender"), scene_path, "--raw", raw, "--stats", stats, *options]
        outcome = supervise(command, raw + ".log", self.limit_s, self.memory_limit, self.env)
        if outcome.status != "ok":
            return outcome, None
        with open(stats) as f:
            return outcome, json.load(f)

    def automatic_step(self, scene, scene_path):
        """The grid's automatic step, half its median cell size (cached): what the report's
        strategies sample at, and the unit of the steps swept. The cell walk has no step of
        its own (a sample distance only caps its sub-pieces), so it is read from a render
        with the heuristic locator."""
        key = self.scene_key(scene_path, "automatic step", "heuristic")
        path = os.path.join(self.cache, key + ".step.json")
        if not os.path.isfile(path):
            outcome, stats = self.cvrender(scene_path,
                                           os.path.join(self.work, scene.name + "_step.npy"),
                                           "--locator", "heuristic")
            if stats is None:
                raise SystemExit("cvrender failed on %s: %s" % (scene_path, outcome.log))
            with open(path, "w") as f:
                json.dump(stats, f)
        with open(path) as f:
            return json.load(f)["sample_distance"]

    def reference(self, scene_path, tool, step):
        """A cached reference image: cvreference at `step`, or cvrender at `step` without
        early termination. Returns (image or None, record)."""
        key = self.scene_key(scene_path, tool, step, *FINE_OPTIONS)
        image_path = os.path.join(self.cache, key + ".npy")
        record_path = image_path + ".json"
        cached = os.path.isfile(image_path)
        if not cached:
            partial = os.path.join(self.work, key + ".partial.npy")
            if tool == "cvreference":
                command = [self.tool("cvreference"), scene_path, "--raw", partial,
                           "--step", repr(step)]
            else:
                command = [self.tool("cvrender"), scene_path, "--raw", partial, "--sample-distance",
                           repr(step), *FINE_OPTIONS]
            outcome = supervise(command, partial + ".log", self.args.reference_time_limit,
                                self.memory_limit, self.env)
            record = {"tool": tool, "step": step, "status": outcome.status,
                      "seconds": outcome.seconds, "peak_rss_bytes": outcome.peak_rss_bytes,
                      "measured": datetime.datetime.now().isoformat(timespec="seconds"),
                      "image": image_path}
            if outcome.status != "ok":
                record["log"] = outcome.log
                return None, record
            with open(record_path, "w") as f:
                json.dump(record, f)
            shutil.move(partial, image_path)
        with open(record_path) as f:
            record = json.load(f)
        record["cached"] = cached
        return np.load(image_path), record

    # -- one scene ---------------------------------------------------------------------------
    def specs(self, scene, size, shaded, step):
        """The (method, setting) list of one scene, image size and shading."""
        plan, pareto = self.plan, size == self.plan.pareto_size
        specs = []
        factors = plan.step_factors
        locators = (("heuristic", "heuristic widening"), ("fixed-step", "fixed step"))
        if size not in plan.report_locator_sizes or shaded:  # ten times slower than the cell walk
            locators = ()
        if scene.large:  # sweeps at the target size; the slower locators at the smallest, unshaded
            pareto = False
            factors = plan.large_step_factors if size == max(plan.large_sizes) else [1.0]
            locators = locators if size == min(plan.large_sizes) and not shaded else ()
        for factor in factors:
            distance = 0.0 if factor == 1.0 else factor * step
            specs.append(Spec("ours: mapper, cell walk", "step %gx" % factor, "mapper",
                              {"locator": "walk", "sample-distance": distance},
                              default=factor == 1.0))
        if pareto:
            for threshold in plan.terminations:
                specs.append(Spec("ours: mapper, cell walk, termination", "%g" % threshold,
                                  "mapper", {"locator": "walk", "early-termination": threshold}))
        for locator, name in locators:
            specs.append(Spec("ours: mapper, " + name, "default", "mapper", {"locator": locator},
                              default=True))
        if size in plan.exhaustive_sizes and not shaded and not scene.large and (
                scene.name != "terrain" or not plan.table_4_1):  # cvbench measures it there
            specs.append(Spec("ours: mapper, exhaustive", "default", "mapper",
                              {"locator": "exhaustive"}, default=True,
                              frames=plan.exhaustive_frames))
        for factor in factors:
            distance = 0.0 if factor == 1.0 else factor * step
            specs.append(Spec("ours: bare caster, cell walk", "step %gx" % factor, "caster",
                              {"locator": "walk", "sample-distance": distance},
                              default=factor == 1.0))
        if scene.large and not plan.large_builtins:
            return specs
        specs += [Spec("Bunyk (tetrahedra)", "default", "bunyk", default=True),
                  Spec("projected tetrahedra", "default", "projected_tetrahedra", default=True)]
        if scene.name in plan.zsweep:
            specs.append(Spec("ZSweep (tetrahedra)", "default", "zsweep", default=True, frames=1,
                              time_limit=1.5 * self.limit_s))
        for resolution in plan.resolutions:
            for method, name in (("fixed_point", "fixed point"), ("smart", "smart")):
                family = "%s %d^3" % (name, resolution)
                specs.append(Spec(family, "default", method, {"resolution": resolution},
                                  default=True))
                if pareto:
                    for factor in plan.builtin_step_factors:
                        specs.append(Spec(family, "step %gx" % factor, method,
                                          {"resolution": resolution,
                                           "sample-distance": factor * step}))
        return specs

    def preprocess(self, scene, scene_path):
        """Tetrahedralization and resampling of the scene's grid, each in its own process:
        their time and memory, and the resampled images the image mappers render."""
        record = self.results["scenes"][scene.name]
        if scene.large and not self.plan.large_builtins:
            return
        folder = os.path.join(self.work, "preprocessed")
        os.makedirs(folder, exist_ok=True)
        jobs = [("resample", r) for r in self.plan.resolutions]
        if not scene.large or self.plan.large_tetrahedralize:
            jobs.insert(0, ("tetrahedralize", None))
        for method, resolution in jobs:
            name = method if resolution is None else "resample_%d" % resolution
            out = os.path.join(folder, "%s_%s.json" % (scene.name, name))
            command = [sys.executable, os.path.join(HERE, "worker.py"), scene_path, method,
                       "--out", out]
            if resolution:
                command += ["--resolution", str(resolution), "--image",
                            os.path.join(folder, "%s_%d.npz" % (scene.name, resolution))]
            self.log("%s: %s" % (scene.name, name))
            outcome = supervise(command, out + ".log", self.args.preprocess_time_limit,
                                self.memory_limit, self.env)
            entry = {"status": outcome.status, "seconds": outcome.seconds,
                     "peak_rss_bytes": outcome.peak_rss_bytes}
            if os.path.isfile(out):
                with open(out) as f:
                    entry.update(json.load(f))
            if outcome.status != "ok":
                entry["log"] = outcome.log
            record[name] = entry
            self.save()

    def preprocessing_problem(self, scene, spec):
        """Why a built-in cannot run on this scene (its preprocessing failed), or None."""
        record = self.results["scenes"][scene.name]
        if spec.method in UNSHADED_ONLY:
            entry = record.get("tetrahedralize")
            what = "tetrahedralization"
        elif spec.method in ("fixed_point", "smart"):
            entry = record.get("resample_%d" % spec.options["resolution"])
            what = "resampling to %d^3" % spec.options["resolution"]
        else:
            return None
        if entry and entry["status"] == "ok":
            return None
        if not entry:
            return what + " not run"
        return "%s stopped: %s after %.0f s (peak %.1f GiB)" % (
            what, entry["status"], entry["seconds"], entry["peak_rss_bytes"] / GIB)

    def run_spec(self, scene, scene_path, size, shaded, spec, reference, folder):
        """Runs one (method, setting) and records its measurements and error."""
        run = {"scene": scene.name, "size": size, "shaded": shaded, "family": spec.family,
               "label": spec.label, "method": spec.method, "options": spec.options,
               "default": spec.default}
        key = (scene.name, shaded, spec.family, spec.label)
        reuse = shaded and spec.method in UNSHADED_ONLY and not self.verify_shading_ignored(
            scene, size, spec.method)
        why = None if reuse else (
            self.over_budget() or self.failed.get(key) or self.preprocessing_problem(scene, spec)
            or self.too_slow(key, size) or self.tetrahedra_prediction(scene, spec, size))
        if why:
            run.update(status="not run", note=why)
            self.results["runs"].append(run)
            return run
        if reuse:
            unshaded = self.find_run(scene.name, size, False, spec.family, spec.label)
            if unshaded is not None:
                run.update({k: v for k, v in unshaded.items() if k not in run and k != "error"})
                run["note"] = ("ignores Shade: the unshaded render, compared with the shaded "
                               "reference")
                if unshaded.get("status") != "ok" and unshaded.get("note"):
                    run["note"] = "ignores Shade; unshaded: " + unshaded["note"]
                run["status"] = unshaded["status"]
                raw = unshaded.get("raw")
                if raw and os.path.isfile(raw) and reference is not None:
                    run["error"] = metrics.compare(np.load(raw), reference)
                self.results["runs"].append(run)
                return run
        raw = os.path.join(folder, spec.slug() + ".npy")
        out = os.path.join(folder, spec.slug() + ".json")
        command = [sys.executable, os.path.join(HERE, "worker.py"), scene_path, spec.method,
                   "--out", out, "--raw", raw, "--frames", str(spec.frames or self.plan.frames),
                   "--orbit-budget", str(self.plan.orbit_budget_s)]
        options = dict(spec.options)
        resolution = options.pop("resolution", None)
        if resolution:
            entry = self.results["scenes"][scene.name]["resample_%d" % resolution]
            image = os.path.join(self.work, "preprocessed", "%s_%d.npz" % (scene.name, resolution))
            command += ["--image", image,
                        "--preprocess-seconds", repr(entry["preprocess_s"])]
            run["resample_extra_bytes"] = entry["extra_bytes"]
        for option, value in options.items():
            command += ["--" + option, str(value)]
        self.log("%s %d %s: %s, %s" % (scene.name, size, "shaded" if shaded else "unshaded",
                                       spec.family, spec.label))
        for stale in (raw, out):
            if os.path.exists(stale):
                os.remove(stale)
        outcome = supervise(command, out + ".log", spec.time_limit or self.limit_s,
                            self.memory_limit, self.env)
        run.update(status=outcome.status, process_s=outcome.seconds,
                   process_peak_rss_bytes=outcome.peak_rss_bytes)
        if os.path.isfile(out):
            with open(out) as f:
                run.update(json.load(f))
        if outcome.status != "ok":
            run["log"] = outcome.log
            self.failed[key] = "%s at %d x %d (%s after %.0f s)" % (
                "stopped" if "limit" in outcome.status else "failed", size, size,
                outcome.status, outcome.seconds)
            if outcome.status == "failed" and spec.method in ("mapper", "caster"):
                self.save_bug(scene_path, command, outcome)
        elif run.get("first_render_s") is not None:
            # what of this process's time grows with the pixels (the render), and what does not
            # (tetrahedralization in the process; resampling is done before it, not counted).
            # Our first render includes the grid's acceleration structures, which do not grow
            # with the pixels: ours are predicted from a later frame.
            fixed = run["preprocess_s"] if spec.method in UNSHADED_ONLY else 0.0
            per_pixel = run["first_render_s"]
            if spec.method in ("mapper", "caster") and run.get("median_frame_s"):
                per_pixel = run["median_frame_s"]
            self.previous[key] = (size, per_pixel, fixed)
        if os.path.isfile(raw):
            run["raw"] = raw
            if reference is not None:
                run["error"] = metrics.compare(np.load(raw), reference)
        self.results["runs"].append(run)
        self.save()
        return run

    def over_budget(self):
        """Why nothing more is started in the scenes: the run's time budget is spent (less
        what the scaling and Table 4.1 need), or None."""
        spent = (time.monotonic() - self.started) / 60.0
        if spent <= self.args.budget_minutes - self.reserve_minutes:
            return None
        return ("the run's time budget was spent (%.0f of %.0f minutes, %.0f kept for the scaling "
                "and Table 4.1)" % (spent, self.args.budget_minutes, self.reserve_minutes))

    def tetrahedra_prediction(self, scene, spec, size):
        """Why a tetrahedra mapper is not run on the large grid: its extra memory and first
        frame extrapolated linearly in the number of tetrahedra from the same mapper on the
        example grid measured in this run (same image size where measured), when either
        passes its limit; None otherwise."""
        if not scene.large or spec.method not in UNSHADED_ONLY:
            return None
        small = [run for run in self.results["runs"] if run["scene"] == "terrain"
                 and run["method"] == spec.method and run.get("status") == "ok"
                 and run.get("tetrahedra") and run.get("first_frame_s") and not run.get("note")]
        if not small:
            return None
        run = min(small, key=lambda r: abs(r["size"] - size))
        record = self.results["scenes"][scene.name]
        tetrahedra = record.get("tetrahedralize", {}).get("output_cells") or 5 * record["cells"]
        factor = tetrahedra / run["tetrahedra"]
        memory = max(run.get("extra_bytes", 0), run.get("process_peak_rss_bytes", 0) - run.get(
            "baseline_rss_bytes", 0)) * factor
        first = run["first_frame_s"] * factor
        if memory <= self.memory_limit and first <= self.limit_s:
            return None
        return ("predicted extra memory %.0f GiB and first frame %.0f s, over the limits "
                "(%.0f GiB, %.0f s): the example grid's %s (%d x %d, %d tetrahedra: %.0f MB, "
                "%.1f s) scaled linearly to %d tetrahedra" % (
                    memory / GIB, first, self.memory_limit / GIB, self.limit_s, spec.family,
                    run["size"], run["size"], run["tetrahedra"],
                    run.get("extra_bytes", 0) / 1024 ** 2,
                    run["first_frame_s"], tetrahedra))

    def too_slow(self, key, size):
        """Why a run is not tried at this size: its first frame at a smaller size, scaled by
        the number of pixels, predicts more than a quarter of the time limit (a run renders
        at least four times: the first frame, its two read-backs, one later frame)."""
        if key not in self.previous:
            return None
        smaller, seconds, fixed = self.previous[key]
        predicted = fixed + seconds * (size / smaller) ** 2
        if predicted <= 0.25 * self.limit_s:
            return None
        tetrahedralization = ", plus %.1f s tetrahedralization" % fixed if fixed else ""
        return ("predicted first render %.0f s (%.1f s at %d x %d, times the pixels%s), over a "
                "quarter of the time limit" % (predicted, seconds, smaller, smaller,
                                               tetrahedralization))

    def verify_shading_ignored(self, scene, size, method):
        """True where the shaded tetrahedra renders are run (not reused): once, on the
        first scene at the smallest size, to show that they equal the unshaded ones."""
        return (self.plan.verify_shading and scene.name == self.results["scene_order"][0]
                and size == self.plan.sizes[0] and method != "zsweep")

    def display_floor(self, scene, size, shaded):
        """Our mapper's window image against our caster's float image at the same (default)
        setting: what reading an image back from an 8-bit window alone costs in error."""
        window = self.find_run(scene.name, size, shaded, "ours: mapper, cell walk", "step 1x")
        bare = self.find_run(scene.name, size, shaded, "ours: bare caster, cell walk", "step 1x")
        if window and bare and window.get("raw") and bare.get("raw"):
            window["display_against_caster"] = metrics.compare(np.load(window["raw"]),
                                                               np.load(bare["raw"]))

    def find_run(self, scene, size, shaded, family, label):
        for run in self.results["runs"]:
            if (run["scene"], run["size"], run["shaded"], run["family"], run["label"]) == (
                    scene, size, shaded, family, label):
                return run
        return None

    def save_bug(self, scene_path, command, outcome):
        """A reproducer for a crash or failure of our renderer, under /tmp/bench-bugs."""
        stamp = datetime.datetime.now().strftime("%H%M%S")
        folder = os.path.join("/tmp/bench-bugs",
                              "%s_%s" % (os.path.basename(scene_path)[:-5], stamp))
        os.makedirs(folder, exist_ok=True)
        shutil.copy(scene_path, folder)
        with open(os.path.join(folder, "README.txt"), "w") as f:
            f.write("exit status %d (%s)\ncommand (PYTHONPATH=%s):\n  %s\n\nlast output:\n%s\n" % (
                outcome.returncode, outcome.status, self.env["PYTHONPATH"], " ".join(command),
                outcome.log))
        self.results["notes"].append("renderer failure saved in " + folder)
        self.log("renderer failure: reproducer in " + folder)

    def scene(self, scene, sizes):
        self.log("scene %s (%d points)" % (scene.name, scene.points))
        folder = os.path.join(self.work, "scenes")
        first = scenes.write_scene(scene, sizes[0], False, folder)
        step = self.automatic_step(scene, first)
        self.results["scenes"][scene.name] = {"title": scene.title, "points": scene.points,
                                              "cells": scene.cells, "large": scene.large,
                                              "automatic_step": step}
        self.preprocess(scene, first)
        for size in sizes:
            for shaded in (False, True):
                scene_path = scenes.write_scene(scene, size, shaded, folder)
                if self.over_budget():  # its runs are listed as not run, with the reason
                    reference = None
                else:
                    reference, record = self.reference_for(scene, scene_path, size, shaded, step)
                images = os.path.join(self.work, "images", scene.name, "%d_%s" % (
                    size, "shaded" if shaded else "unshaded"))
                os.makedirs(images, exist_ok=True)
                for spec in self.specs(scene, size, shaded, step):
                    self.run_spec(scene, scene_path, size, shaded, spec, reference, images)
                self.display_floor(scene, size, shaded)
                self.save()

    def reference_for(self, scene, scene_path, size, shaded, step):
        """The reference of one scene, size and shading; where cvreference runs, the fine
        cvrender image is compared with it too (the check that justifies using the latter
        where cvreference is too slow)."""
        use_reference = not scene.large and size <= self.plan.cvreference_max_size
        check_large = (scene.large and size == min(self.plan.large_sizes)
                       and self.plan.large_reference_check)
        self.log("%s %d %s: reference" % (scene.name, size, "shaded" if shaded else "unshaded"))
        fine, fine_record = self.reference(scene_path, "cvrender", step / FINE_FACTOR)
        entry = {"scene": scene.name, "size": size, "shaded": shaded, "fine": fine_record}
        independent = None
        if use_reference or check_large:
            factor = LARGE_REFERENCE_FACTOR if scene.large else REFERENCE_FACTOR
            independent, entry["cvreference"] = self.reference(scene_path, "cvreference",
                                                               step / factor)
            if independent is not None and fine is not None:
                entry["fine_against_cvreference"] = metrics.compare(fine, independent)
        independent_used = use_reference and independent is not None
        entry["used"] = "cvreference" if independent_used else "cvrender fine"
        self.results["references"].append(entry)
        self.save()
        return (independent if entry["used"] == "cvreference" else fine), entry

    # -- scaling and Table 4.1 -------------------------------------------------------------
    def scaling(self, terrain_step):
        """cvrender (one frame, stats counters, peak memory) as the grid and the image grow."""
        plan = self.plan
        folder = os.path.join(self.work, "scaling")
        cases = []
        for dimensions in plan.scaling_dimensions:
            for step_mode in ("automatic", "fixed"):
                cases.append((dimensions, 512, step_mode))
        for dimensions in (plan.scaling_dimensions[0], plan.scaling_dimensions[-1]):
            for size in plan.scaling_image_sizes:
                if size != 512:
                    cases.append((dimensions, size, "automatic"))
        for dimensions, size, step_mode in cases:
            scene = scenes.terrain_scene(self.build, self.work, dimensions)
            scene_path = scenes.write_scene(scene, size, False, folder)
            options = ["--sample-distance", repr(terrain_step)] if step_mode == "fixed" else []
            self.log("scaling %s at %d, %s step" % (scene.name, size, step_mode))
            repetitions = []
            for _ in range(plan.scaling_repetitions):
                outcome, stats = self.cvrender(scene_path,
                                               os.path.join(folder, scene.name + ".npy"), *options)
                repetitions.append({"status": outcome.status,
                                    "peak_rss_bytes": outcome.peak_rss_bytes,
                                    "load_average": os.getloadavg()[0], "stats": stats})
                if stats is None:
                    break
            self.results["scaling"].append({"dimensions": dimensions, "points": scene.points,
                                            "size": size, "step_mode": step_mode,
                                            "repetitions": repetitions})
            self.save()

    def table_4_1(self):
        """cvbench, the core's benchmark command: its locator table for the example scene and
        the report's Table 4.1, kept verbatim and parsed."""
        plan = self.plan
        command = [self.tool("cvbench"), "--sizes", ",".join(map(str, plan.cvbench_sizes)),
                   "--frames", str(plan.cvbench_frames), "--table-4-1"]
        self.log("cvbench: " + " ".join(command[1:]))
        log = os.path.join(self.work, "cvbench.log")
        load_start = os.getloadavg()[0]
        outcome = supervise(command, log, self.args.cvbench_time_limit, self.memory_limit, self.env)
        with open(log) as f:
            text = f.read()
        locators, shading = [], None
        head, _, section = text.partition("Table 4.1 re-measured")
        for line in head.splitlines():
            if line.strip() in ("shaded", "unshaded"):
                shading = line.strip()
            match = re.match(r"^\s+(\d+)x(\d+)\s+(.+?)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+(\d+)"
                             r"\s+([\d.]+)\s+([\d.]+)\s+([\d.inf]+)\s*$", line)
            if match and shading:
                locators.append({"shading": shading, "size": int(match.group(1)),
                                 "locator": match.group(3), "step": float(match.group(4)),
                                 "first_ms": float(match.group(5)),
                                 "frame_ms": float(match.group(6)),
                                 "samples": int(match.group(7)),
                                 "rmse_255": float(match.group(8)),
                                 "max_255": float(match.group(9)),
                                 "psnr_db": float(match.group(10))})
        rows = []
        for match in re.finditer(r"^\s+(\d+)x(\d+)\s+(.+?)\s+([\d.]+)\s+(\d+)\s*$", section, re.M):
            rows.append({"size": int(match.group(1)), "locator": match.group(3),
                         "seconds": float(match.group(4)), "points_compared": int(match.group(5))})
        self.results["table_4_1"] = {"status": outcome.status, "seconds": outcome.seconds,
                                     "command": "cvbench " + " ".join(command[1:]),
                                     "peak_rss_bytes": outcome.peak_rss_bytes, "rows": rows,
                                     "locators": locators, "load_average_start": load_start,
                                     "load_average_end": os.getloadavg()[0], "output": text}
        self.save()

    def run(self):
        plan = self.plan
        terrain = scenes.terrain_scene(self.build, self.work, scenes.EXAMPLE_DIMENSIONS,
                                       name="terrain", title="terrain plume 67 x 47 x 37 (example)")
        work_list = [(terrain, plan.sizes)]
        for name in scenes.plot3d_data.DATASETS:
            if name in scenes.available_plot3d():
                work_list.append((scenes.plot3d_scene(name), plan.sizes))
            else:
                self.results["notes"].append("%s: no data in %s, not measured"
                                             % (name, scenes.plot3d_data.FOLDER))
        large = scenes.terrain_scene(
            self.build, self.work, plan.large_dimensions, name="large",
            title="terrain plume %d x %d x %d (large)" % plan.large_dimensions)
        # before the real datasets: its target matters
        work_list.insert(1, (large, plan.large_sizes))
        if self.args.scenes is not None:
            chosen = self.args.scenes.split(",")
            work_list = [(s, sizes) for s, sizes in work_list if s.name in chosen]
        self.results["scene_order"] = [s.name for s, _ in work_list]
        for scene, sizes in work_list:
            self.scene(scene, sizes)
        if "terrain" not in self.results["scenes"]:
            self.results["scenes"]["terrain"] = {
                "title": terrain.title, "points": terrain.points, "cells": terrain.cells,
                "large": False, "measured": False, "automatic_step": self.automatic_step(
                    terrain,
                    scenes.write_scene(terrain, 128, False, os.path.join(self.work, "scenes")))}
        self.scaling(self.results["scenes"]["terrain"]["automatic_step"])
        if plan.table_4_1:
            self.table_4_1()
        self.save()
        self.log("done; results in %s" % os.path.join(self.output, "results.json"))


def machine():
    """What the numbers were measured on."""
    info = {"date": datetime.datetime.now().isoformat(timespec="seconds"),
            "cores": os.cpu_count(), "load_average_start": os.getloadavg(),
            "kernel": platform.release(), "python": platform.python_version()}
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        info["cpu"] = re.search(r"Model name:\s*(.+)", lscpu).group(1).strip()
    except (OSError, AttributeError):
        info["cpu"] = platform.processor()
    git = ["git", "-C", os.path.dirname(HERE)]
    commit = subprocess.run(git + ["rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    changed = subprocess.run(git + ["status", "--porcelain", "--untracked-files=no"],
                             capture_output=True, text=True)
    info["commit"] = commit.stdout.strip() + (" with uncommitted changes to %d files" % len(
        changed.stdout.splitlines()) if changed.stdout.strip() else "")
    with open("/proc/meminfo") as f:
        info["memory_bytes"] = int(f.readline().split()[1]) * 1024
    probe = ("import vtkmodules.vtkRenderingOpenGL2; "
             "from vtkmodules.vtkCommonCore import vtkVersion;"
             "from vtkmodules.vtkRenderingCore import vtkRenderWindow; w = vtkRenderWindow();"
             "w.SetOffScreenRendering(1); w.Render(); print(vtkVersion.GetVTKVersion());"
             "print(w.ReportCapabilities())")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    lines = done.stdout.splitlines()
    info["vtk"] = lines[0] if lines else "unknown"
    info["opengl"] = "; ".join(line.strip() for line in lines[1:]
                               if re.match(r"\s*OpenGL (vendor|renderer|version) string", line))
    return info


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the project's build folder")
    parser.add_argument("--quick", action="store_true", help="a reduced run (about 10 minutes)")
    parser.add_argument("--work", default="/tmp/curvilinear-benchmarks",
                        help="grids, images and logs (default %(default)s)")
    parser.add_argument("--cache",
                        default=os.path.expanduser("~/.cache/curvilinear-volume-benchmarks"),
                        help="reference images, kept between runs (default %(default)s)")
    parser.add_argument("--output", help="results.json (default: Benchmarks/results, "
                        "or WORK/quick for --quick)")
    parser.add_argument("--scenes", help="comma-separated scene names to measure (default: "
                        "terrain, bluntfin, combustor, large); the scaling and Table 4.1 run "
                        "anyway")
    parser.add_argument("--time-limit", type=float, default=200.0, help="seconds per method")
    parser.add_argument("--reference-time-limit", type=float, default=1800.0,
                        help="seconds per reference image")
    parser.add_argument("--memory-limit", type=float, default=8.0, help="GiB per method")
    parser.add_argument("--cvbench-time-limit", type=float, default=1200.0,
                        help="seconds for cvbench (its locator table and Table 4.1)")
    parser.add_argument("--preprocess-time-limit", type=float, default=300.0,
                        help="seconds per tetrahedralization or resampling")
    parser.add_argument("--budget-minutes", type=float, default=None,
                        help="no new run in the scenes after this many minutes, less the time kept "
                        "for the scaling and Table 4.1 (default 60, --quick 15)")
    args = parser.parse_args()
    if not args.output:
        if args.quick:
            args.output = os.path.join(args.work, "quick", "results")
        else:
            args.output = os.path.join(HERE, "results")
    Benchmark(args, QUICK if args.quick else FULL).run()


if __name__ == "__main__":
    main()
