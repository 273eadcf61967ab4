"""Turns results.json (run_benchmarks.py) into the benchmark's README, full tables and charts.

    report.py RESULTS.json [--readme README.md] [--charts DIR] [--tables TABLES.md]

Everything written here is computed from results.json alone (plus the first-frame images
still in the work folder, for the galleries): the targets, the ratios to the fastest
built-in of the same scene, size and shading (measured side by side in one run), the
tables, and the PNG charts (matplotlib): time against error per scene (Pareto charts),
time and memory against grid size, and time against image size.
"""
import argparse
import json
import math
import os
import statistics

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import metrics  # noqa: E402
import scenes  # noqa: E402

MB = 1024.0 ** 2
OURS_DEFAULT = ("ours: mapper, cell walk", "step 1x")
BUILTINS = ("Bunyk (tetrahedra)", "projected tetrahedra", "ZSweep (tetrahedra)",
            "fixed point 128^3", "fixed point 256^3", "smart 128^3", "smart 256^3")
STYLE = {  # family: (colour, marker)
    "ours: mapper, cell walk": ("#d62728", "o"),
    "ours: mapper, cell walk, termination": ("#ff9896", "h"),
    "ours: mapper, heuristic widening": ("#ff7f0e", "s"),
    "ours: mapper, fixed step": ("#bcbd22", "D"),
    "ours: mapper, exhaustive": ("#8c564b", "X"),
    "ours: bare caster, cell walk": ("#e377c2", "o"),
    "Bunyk (tetrahedra)": ("#1f77b4", "^"),
    "projected tetrahedra": ("#17becf", "v"),
    "ZSweep (tetrahedra)": ("#7f7f7f", "<"),
    "fixed point 128^3": ("#2ca02c", "P"),
    "fixed point 256^3": ("#006400", "P"),
    "smart 128^3": ("#9467bd", "*"),
    "smart 256^3": ("#4b0082", "*"),
}


def fmt(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    if abs(value) >= 100:
        return "%.0f" % value
    return ("%%.%dg" % digits) % value


def measured(run):
    return run.get("status") == "ok" or (run.get("first_frame_s") is not None and "error" in run)


class Report:
    def __init__(self, results):
        self.r = results
        self.runs = results["runs"]
        self.scene_names = results.get("scene_order", list(results["scenes"]))

    # -- selection ---------------------------------------------------------------------------
    def group(self, scene, size, shaded):
        return [run for run in self.runs
                if (run["scene"], run["size"], run["shaded"]) == (scene, size, shaded)]

    def sizes(self, scene):
        return sorted({run["size"] for run in self.runs if run["scene"] == scene})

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

    # -- targets -----------------------------------------------------------------------------
    def target_speed(self, runs):
        """Our default against the fastest built-in that reaches its error (RMSE)."""
        ours = self.find(runs, *OURS_DEFAULT)
        if not ours or not measured(ours) or "error" not in ours:
            return None
        error = ours["error"]["rmse_255"]
        reaching = [run for run in runs if run["family"] in BUILTINS and measured(run)
                    and run.get("median_frame_s") and "error" in run
                    and run["error"]["rmse_255"] <= error]
        best = min(reaching, key=lambda run: run["median_frame_s"]) if reaching else None
        fastest = self.fastest_builtin(runs)
        return {"ours": ours, "reaching": best, "fastest": fastest,
                "speedup": best["median_frame_s"] / ours["median_frame_s"] if best else None,
                "speedup_fastest": (fastest["median_frame_s"] / ours["median_frame_s"]
                                    if fastest else None)}

    def target_error(self, runs):
        """Each built-in setting against our best error among settings at most as slow."""
        ours = [run for run in runs if run["family"].startswith("ours: mapper") and measured(run)
                and run.get("median_frame_s") and "error" in run]
        verdicts = []
        for run in runs:
            if run["family"] not in BUILTINS or not measured(run) or "error" not in run \
                    or not run.get("median_frame_s"):
                continue
            faster = [o for o in ours if o["median_frame_s"] <= run["median_frame_s"]]
            if not faster:
                verdicts.append((run, None, "no setting of ours as fast"))
                continue
            best = min(faster, key=lambda o: o["error"]["rmse_255"])
            verdicts.append((run, best, "ours lower" if best["error"]["rmse_255"] < run["error"]["rmse_255"]
                             else "built-in lower"))
        return verdicts

    def targets(self):
        """The issue's targets, per (scene, size, shading) and summed up, with by how much
        they are missed."""
        lines = ["| target | scene | size | shading | result | met |", "|---|---|---|---|---|---|"]
        speed_met = speed_total = vacuous = 0
        error_met = error_total = 0
        ratios_reaching, ratios_fastest, ratios_first = [], [], []
        for scene in self.scene_names:
            for size in self.sizes(scene):
                for shaded in (False, True):
                    runs = self.group(scene, size, shaded)
                    speed = self.target_speed(runs)
                    case = "| %%s | %s | %d | %s | %%s | %%s |" % (scene, size, "shaded" if shaded else "unshaded")
                    if speed and speed["fastest"]:
                        speed_total += 1
                        ours = speed["ours"]
                        fastest_first = self.fastest_builtin(runs, "first_frame_s")
                        first_ratio = fastest_first["first_frame_s"] / ours["first_frame_s"]
                        ratios_fastest.append(speed["speedup_fastest"])
                        ratios_first.append(first_ratio)
                        text = "ours %s s/frame (RMSE %s); fastest built-in at any error: %s %s, %s s (RMSE %s): ours %sx faster; first frame %sx (%s)" % (
                            fmt(ours["median_frame_s"]), fmt(ours["error"]["rmse_255"]),
                            speed["fastest"]["family"], speed["fastest"]["label"],
                            fmt(speed["fastest"]["median_frame_s"]), fmt(speed["fastest"]["error"]["rmse_255"]),
                            fmt(speed["speedup_fastest"]), fmt(first_ratio), fastest_first["family"])
                        if speed["reaching"]:
                            met = speed["speedup"] >= 10
                            ratios_reaching.append(speed["speedup"])
                            text += "; fastest built-in reaching our RMSE: %s %s, %s s: %sx" % (
                                speed["reaching"]["family"], speed["reaching"]["label"],
                                fmt(speed["reaching"]["median_frame_s"]), fmt(speed["speedup"]))
                            verdict = "yes" if met else "**no** (%sx of 10x)" % fmt(speed["speedup"])
                        else:
                            met = True
                            vacuous += 1
                            text += "; no built-in setting reaches our RMSE"
                            verdict = "yes (no built-in reaches our error)"
                        speed_met += met
                        lines.append(case % ("default >= 10x faster than the fastest built-in of equal error", text, verdict))
                    verdicts = self.target_error(runs)
                    if verdicts:
                        wins = sum(v[2] == "ours lower" for v in verdicts)
                        error_total += len(verdicts)
                        error_met += wins
                        losses = ["%s %s (%s)" % (run["family"], run["label"], why)
                                  for run, _, why in verdicts if why != "ours lower"]
                        lines.append(case % ("lower error than every built-in at equal time",
                                             "%d of %d built-in settings%s" % (
                                                 wins, len(verdicts), ("; not: " + ", ".join(losses)) if losses else ""),
                                             "yes" if wins == len(verdicts) else "**no**"))

        def spread(values):
            return "%s to %s (median %s)" % (fmt(min(values)), fmt(max(values)), fmt(statistics.median(values))) if values else "-"

        summary = [
            "- **Default >= 10x faster than the fastest built-in that reaches the same error**: "
            "met in %d of %d (scene, size, shading) cases%s. %s The literal reading is generous "
            "where no built-in reaches our error: against the fastest built-in at *any* "
            "error, ours is %s times faster per later frame (below 1: the built-in is faster, at "
            "a larger error), and %s times faster to the first frame (tetrahedralization or "
            "resampling included). %s" % (
                speed_met, speed_total,
                " (%d of them only because no built-in setting reaches our error)" % vacuous if vacuous else "",
                ("Where a built-in does reach our error, ours is %s times faster per frame." % spread(ratios_reaching))
                if ratios_reaching else "No built-in setting reaches our error in any case.",
                spread(ratios_fastest), spread(ratios_first),
                "So a 10x lead per later frame over every built-in is **not** there: it holds in "
                "%d of %d cases; the lead is in error and in first-frame time." % (
                    sum(r >= 10 for r in ratios_fastest), len(ratios_fastest))
                if ratios_fastest and min(ratios_fastest) < 10 else ""),
            "- **Lower error than every built-in at equal time** (for each built-in setting, our "
            "best RMSE among our settings at most as slow per frame): %d of %d built-in settings "
            "beaten." % (error_met, error_total)]
        summary += self.large_target()
        return summary, lines

    def large_target(self):
        """The large grid at 512 x 512: frame time and extra memory against the grid's own."""
        out = []
        record = self.r["scenes"].get("large")
        if not record:
            return ["- **Large grid at 512 x 512**: not measured in this run."]
        scaling = [c for c in self.r["scaling"] if c["points"] == record["points"] and c["size"] == 512
                   and c["step_mode"] == "automatic" and any(r.get("stats") for r in c["repetitions"])]
        stats = next((r["stats"] for c in scaling for r in c["repetitions"] if r.get("stats")), None)
        if stats:  # cvrender in the scaling runs: one frame, unshaded, no window
            renders = [r["stats"]["time_s"]["render"] for c in scaling for r in c["repetitions"] if r.get("stats")]
            peak = max(r["peak_rss_bytes"] for c in scaling for r in c["repetitions"] if r.get("stats"))
            render = statistics.median(renders)
            out.append("- **Large grid (%d points) at 512 x 512, cvrender** (scaling runs, unshaded, "
                       "one frame, no window): render %s s (target 1 s per frame: %s), preparation "
                       "%s s; acceleration structures %.0f MB = %.2f of the grid's %.0f MB (target "
                       "extra memory at most 0.5: %s); peak RSS of the whole process %.0f MB." % (
                           record["points"], fmt(render),
                           "met" if render <= 1.0 else "**missed by %.1fx**" % render,
                           fmt(stats["time_s"]["prepare"]), stats["acceleration_bytes"] / MB,
                           stats["acceleration_bytes"] / stats["grid_bytes"], stats["grid_bytes"] / MB,
                           "met" if stats["acceleration_bytes"] <= 0.5 * stats["grid_bytes"] else "**missed**",
                           peak / MB))
        grid_bytes = next((run["grid_bytes"] for run in self.runs if run["scene"] == "large"
                           and run.get("grid_bytes")), stats["grid_bytes"] if stats else None)
        for shaded in (False, True):
            runs = self.group("large", 512, shaded)
            label = "shaded" if shaded else "unshaded"
            mapper = self.find(runs, *OURS_DEFAULT)
            caster = self.find(runs, "ours: bare caster, cell walk", "step 1x")
            others = sorted((run for run in runs if run["family"] == OURS_DEFAULT[0] and measured(run)
                             and run.get("median_frame_s") and run["label"] != OURS_DEFAULT[1]),
                            key=lambda run: run["label"])
            parts = []
            if mapper and measured(mapper):
                primary, what = mapper, "through the mapper in a window"
            elif caster and measured(caster):
                primary, what = caster, "with the bare caster (the mapper's default: %s)" % (
                    (mapper["status"] + ": " + mapper.get("note", "")) if mapper else "not measured")
            else:
                out.append("- **Large grid at 512 x 512, %s**: our default not measured." % label)
                continue
            frame = primary["median_frame_s"]
            parts.append("- **Large grid (%d points) at 512 x 512, %s**: %s s per later frame %s (first "
                         "frame %s s); target 1 s: %s" % (
                             record["points"], label, fmt(frame), what, fmt(primary["first_frame_s"]),
                             "met" if frame <= 1.0 else "**missed by %.1fx**" % frame))
            if primary is mapper and caster and measured(caster):
                parts.append("bare caster %s s" % fmt(caster["median_frame_s"]))
            if others:
                parts.append("the mapper at other steps: " + ", ".join(
                    "%s %s s" % (run["label"], fmt(run["median_frame_s"])) for run in others))
            memory_run = caster if caster and measured(caster) else primary
            extra = memory_run["extra_bytes"]
            if grid_bytes:
                parts.append("extra memory (peak RSS above the loaded grid, %s) %.0f MB = %.2f of the "
                             "grid's %.0f MB (target 0.5: %s)" % (
                                 "bare caster" if memory_run is caster else "mapper", extra / MB,
                                 extra / grid_bytes, grid_bytes / MB,
                                 "met" if extra <= 0.5 * grid_bytes else "**missed by %.1fx**" % (
                                     extra / (0.5 * grid_bytes))))
                window = [run for run in [mapper] + others if run and measured(run)]
                if window:
                    parts.append("through the mapper in a window %.0f MB (%.2f; OpenGL and image "
                                 "buffers included)" % (window[0]["extra_bytes"] / MB,
                                                         window[0]["extra_bytes"] / grid_bytes))
            out.append("; ".join(parts) + ".")
        tetrahedra = record.get("tetrahedralize")
        if tetrahedra and tetrahedra.get("status") == "ok":
            out.append("- Tetrahedralizing the large grid alone (`vtkDataSetTriangleFilter`, rendered "
                       "array only) took %s s and %.0f MB of extra memory (%.1f times the grid) for "
                       "%d tetrahedra." % (fmt(tetrahedra["preprocess_s"]), tetrahedra["extra_bytes"] / MB,
                                          tetrahedra["extra_bytes"] / tetrahedra["grid_bytes"],
                                          tetrahedra["output_cells"]))
        elif tetrahedra:
            out.append("- Tetrahedralizing the large grid: %s after %.0f s (peak %.1f GiB)." % (
                tetrahedra["status"], tetrahedra["seconds"], tetrahedra["peak_rss_bytes"] / 1024 ** 3))
        return out

    def headline(self):
        """Per scene, size and shading: our default beside the fastest and the most accurate
        built-in (by median frame time and RMSE)."""
        lines = ["| scene | image | shading | ours (default): frame s, RMSE, alpha differs | fastest built-in: frame s, RMSE, alpha differs | most accurate built-in: frame s, RMSE | ours faster than the fastest by | ours more accurate than the most accurate by |",
                 "|---|---|---|---|---|---|---|---|"]
        for scene in self.scene_names:
            for size in self.sizes(scene):
                for shaded in (False, True):
                    runs = self.group(scene, size, shaded)
                    ours = self.find(runs, *OURS_DEFAULT)
                    if not ours or not measured(ours) or "error" not in ours:
                        continue
                    builtins = [run for run in runs if run["family"] in BUILTINS and measured(run)
                                and run.get("median_frame_s") and "error" in run]
                    if not builtins:
                        continue
                    fastest = min(builtins, key=lambda run: run["median_frame_s"])
                    accurate = min(builtins, key=lambda run: run["error"]["rmse_255"])

                    def describe(run, alpha=True):
                        text = "%s %s: %s, %s" % (run["family"], run["label"], fmt(run["median_frame_s"]),
                                                  fmt(run["error"]["rmse_255"]))
                        return text + (", %.1f%%" % (100 * run["error"]["alpha_mismatch"]) if alpha else "")

                    lines.append("| %s | %d | %s | %s, %s, %.1f%% | %s | %s | %sx | %sx |" % (
                        scene, size, "shaded" if shaded else "unshaded", fmt(ours["median_frame_s"]),
                        fmt(ours["error"]["rmse_255"]), 100 * ours["error"]["alpha_mismatch"],
                        describe(fastest), describe(accurate, alpha=False),
                        fmt(fastest["median_frame_s"] / ours["median_frame_s"]),
                        fmt(accurate["error"]["rmse_255"] / ours["error"]["rmse_255"])))
        return lines

    # -- tables ------------------------------------------------------------------------------
    HEADER = ("| method | setting | first frame s | frame s (n) | x fastest built-in (frame / first) | "
              "extra MB | RMSE | max | PSNR dB | alpha differs |\n"
              "|---|---|---|---|---|---|---|---|---|---|")

    def row(self, run, fastest_frame, fastest_first):
        if not measured(run):
            return "| %s | %s | %s |  |  |  |  |  |  |  |" % (
                run["family"], run["label"], run["status"] + (": " + run["note"] if run.get("note") else ""))
        error = run.get("error", {})
        ratio = "-"
        if fastest_frame and run.get("median_frame_s"):
            ratio = "%s / %s" % (fmt(run["median_frame_s"] / fastest_frame["median_frame_s"]),
                                 fmt(run["first_frame_s"] / fastest_first["first_frame_s"]))
        extra = run.get("extra_bytes", 0)
        if run.get("resample_extra_bytes") is not None:
            extra = max(extra, run["resample_extra_bytes"])
        note = ""
        if run.get("status") != "ok":
            note = " (%s)" % run["status"]
        elif run.get("note"):
            note = " *"
        return "| %s | %s%s | %s | %s (%d) | %s | %.0f | %s | %s | %s | %s |" % (
            run["family"], run["label"], note, fmt(run.get("first_frame_s")),
            fmt(run.get("median_frame_s")), len(run.get("frame_s", [])), ratio, extra / MB,
            fmt(error.get("rmse_255")), fmt(error.get("max_255")), fmt(error.get("psnr_db")),
            "%.2f%%" % (100 * error["alpha_mismatch"]) if error else "-")

    def table(self, scene, size, shaded, defaults_only):
        runs = self.group(scene, size, shaded)
        if not runs:
            return []
        fastest = self.fastest_builtin(runs)
        fastest_first = self.fastest_builtin(runs, "first_frame_s")
        loads = [run["load_average_start"] for run in runs if run.get("load_average_start") is not None]
        title = "**%s, %d x %d, %s** (load average during these runs: %s to %s)" % (
            self.r["scenes"][scene]["title"], size, size, "shaded" if shaded else "unshaded",
            fmt(min(loads)) if loads else "-", fmt(max(loads)) if loads else "-")
        lines = ["", title, "", self.HEADER]
        lines += [self.row(run, fastest, fastest_first) for run in runs
                  if run.get("default") or not defaults_only]
        return lines

    def reference_table(self):
        lines = ["| scene | size | shading | reference used | cvreference step | its time s | fine cvrender step | against cvreference: RMSE | max | alpha differs |",
                 "|---|---|---|---|---|---|---|---|---|---|"]
        for entry in self.r["references"]:
            check = entry.get("fine_against_cvreference")
            ref = entry.get("cvreference", {})
            lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                entry["scene"], entry["size"], "shaded" if entry["shaded"] else "unshaded",
                entry["used"], fmt(ref.get("step")),
                (fmt(ref.get("seconds")) + (" (cached)" if ref.get("cached") else "")) if ref else "-",
                fmt(entry["fine"].get("step")),
                fmt(check["rmse_255"]) if check else "-", fmt(check["max_255"]) if check else "-",
                "%.3f%%" % (100 * check["alpha_mismatch"]) if check else "-"))
        return lines

    def scaling_tables(self):
        rows = ["| grid | points | image | step | render s | prepare s | rays | samples | cells visited | boundary tests | samples per ray | cells per ray | ns per sample (x2 cores) | peak RSS MB | grid MB | acceleration MB |",
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for case in self.r["scaling"]:
            stats = [rep["stats"] for rep in case["repetitions"] if rep.get("stats")]
            if not stats:
                rows.append("| %s | %d | %d | %s | %s |  |  |  |  |  |  |  |  |  |  |  |" % (
                    "x".join(map(str, case["dimensions"])), case["points"], case["size"],
                    case["step_mode"], case["repetitions"][0]["status"]))
                continue
            render = statistics.median(s["time_s"]["render"] for s in stats)
            prepare = statistics.median(s["time_s"]["prepare"] for s in stats)
            counts = stats[0]["counts"]
            peak = max(rep["peak_rss_bytes"] for rep in case["repetitions"])
            rows.append("| %s | %d | %d | %s (%s) | %s | %s | %d | %d | %d | %d | %.1f | %.1f | %.0f | %.0f | %.0f | %.1f |" % (
                "x".join(map(str, case["dimensions"])), case["points"], case["size"], case["step_mode"],
                fmt(stats[0]["sample_distance"]), fmt(render), fmt(prepare), counts["rays"],
                counts["samples"], counts["cells_visited"], counts["boundary_tests"],
                counts["samples"] / counts["rays"], counts["cells_visited"] / counts["rays"],
                1e9 * render / max(counts["samples"], 1), peak / MB, stats[0]["grid_bytes"] / MB,
                stats[0]["acceleration_bytes"] / MB))
        return rows

    def table_4_1(self):
        table = self.r.get("table_4_1")
        if not table or not table.get("rows"):
            return ["Not measured in this run" + (" (%s)." % table["status"] if table else ".")]
        lines = ["| image | locator | time s (here, 2 cores) | grid points compared | the report (2000, one vector processor) |",
                 "|---|---|---|---|---|"]
        for row in table["rows"]:
            paper = "61 s" if row["size"] == 128 and row["locator"] == "heuristic widening" else ""
            lines.append("| %d x %d | %s | %s | %d | %s |" % (row["size"], row["size"], row["locator"],
                                                              fmt(row["seconds"]), row["points_compared"], paper))
        heuristic = [row for row in table["rows"] if row["size"] == 128 and row["locator"] == "heuristic widening"]
        walk = [row for row in table["rows"] if row["size"] == 128 and row["locator"] == "cell walk"]
        notes = []
        if heuristic:
            notes.append("The report's method at 128 x 128 takes %s s here: %.0fx faster than its 61 s "
                         "(hardware, 2 cores and 24 years, not the method)." % (
                             fmt(heuristic[0]["seconds"]), 61.0 / heuristic[0]["seconds"]))
        if heuristic and walk:
            notes.append("Our default locator (cell walk) is a further %.0fx faster than heuristic widening "
                         "on the same machine and run." % (heuristic[0]["seconds"] / walk[0]["seconds"]))
        lines += [""] + notes
        lines += ["", "The whole output of `%s` in this run (%s, %.0f s; load average %s at its start, "
                  "%s at its end):" % (table.get("command", "cvbench"), table["status"], table.get("seconds", 0),
                                       fmt(table.get("load_average_start")), fmt(table.get("load_average_end"))),
                  "", "```", table["output"].rstrip(), "```"]
        return lines

    def limits(self):
        lines = []
        for name, record in self.r["scenes"].items():
            for step in ("tetrahedralize", "resample_128", "resample_256"):
                entry = record.get(step)
                if entry and entry["status"] != "ok":
                    lines.append("- %s: %s stopped (%s) after %.0f s, peak %.1f GiB." % (
                        name, step, entry["status"], entry["seconds"], entry["peak_rss_bytes"] / 1024 ** 3))
        for run in self.runs:
            if run["status"] not in ("ok",) and not (run.get("note", "").startswith("ignores Shade")):
                lines.append("- %s %d %s, %s %s: %s%s" % (
                    run["scene"], run["size"], "shaded" if run["shaded"] else "unshaded", run["family"],
                    run["label"], run["status"], (": " + run["note"]) if run.get("note") else
                    (" after %.0f s (peak %.1f GiB)" % (run.get("process_s", 0), run.get("process_peak_rss_bytes", 0) / 1024 ** 3))))
        return lines or ["- none"]

    def plan_omissions(self):
        """What the plan leaves out by design, so that the run fits its time budget."""
        plan, limits = self.r["plan"], self.r["limits"]
        all_sizes = " and ".join("%d x %d" % (s, s) for s in plan["sizes"])
        out = [
            "- The whole run is budgeted (%.0f minutes, of which %.0f are kept for the scaling and "
            "cvbench; a run that would start later in the scenes is listed below as not run). "
            "Each (method, setting) has a %.0f s and %.0f GiB limit; a method whose first render "
            "at a smaller image, scaled by the pixel count (plus its tetrahedralization), predicts "
            "more than a quarter of the time limit (a run renders at least four times: the first "
            "frame, two read-backs, one later frame) is not started at the larger image (listed "
            "below with the prediction)." % (
                limits.get("budget_minutes", 0), limits.get("reserve_minutes", 0), limits["time_s"],
                limits["memory_bytes"] / 1024 ** 3),
            "- Orbit: %d later frames at most, or %.0f s of frames (at least one). ZSweep (tens of "
            "seconds per frame at 128 x 128) only on %s, with one later frame and a time limit of "
            "%.0f s." % (plan["frames"], plan["orbit_budget_s"],
                         ", ".join(plan["zsweep"]) if isinstance(plan["zsweep"], list) else "every scene",
                         1.5 * limits["time_s"]),
            "- Sweeps (our sample distance beyond the default, our termination thresholds, the image "
            "mappers' explicit steps) at every image size for our sample distance, at %d x %d only for "
            "the termination thresholds and the built-ins' steps." % (plan["pareto_size"], plan["pareto_size"]),
            "- The report's locators (heuristic widening, fixed step) at %s unshaded only (10 times "
            "slower than the cell walk or more); exhaustive search (hundreds of times slower) at "
            "%s. On the example scene cvbench measures the cell walk, heuristic widening and fixed "
            "step at %s, shaded and unshaded, and exhaustive search in Table 4.1." % (
                " and ".join("%d x %d" % (s, s) for s in plan.get("report_locator_sizes", [])),
                " and ".join("%d x %d" % (s, s) for s in plan["exhaustive_sizes"]) or
                "no size in this driver",
                " and ".join("%d x %d" % (s, s) for s in plan.get("cvbench_sizes", [128]))),
            "- Bunyk, projected tetrahedra and ZSweep ignore Shade: their shaded rows reuse the "
            "unshaded render (compared with the shaded reference)%s." % (
                ", checked once on the first scene at the smallest size" if plan.get("verify_shading") else ""),
            "- Scenes at %s; the large grid at %s only, with our sweeps at its largest size; on "
            "the large grid the tetrahedra mappers are predicted, not run, from their measured "
            "memory and time per tetrahedron on the example grid (below)%s." % (
                all_sizes, " and ".join("%d x %d" % (s, s) for s in plan["large_sizes"]),
                "" if plan.get("large_builtins") else "; no built-in at all on the large grid"),
            "- The independent reference (`cvreference`) at %d x %d and below; beyond, the fine-step "
            "`cvrender` (agreement with cvreference where both ran: the References table)." % (
                plan["cvreference_max_size"], plan["cvreference_max_size"]),
        ]
        return out

    def shading_check(self):
        """The tetrahedra mappers' shaded renders against their unshaded ones, where both ran."""
        lines = []
        for run in self.runs:
            if run["shaded"] and run["method"] in ("bunyk", "projected_tetrahedra", "zsweep") \
                    and not run.get("note") and run.get("raw"):
                other = next((o for o in self.runs if not o["shaded"] and o["scene"] == run["scene"]
                              and o["size"] == run["size"] and o["method"] == run["method"]), None)
                if other and other.get("raw") and os.path.isfile(other["raw"]) and os.path.isfile(run["raw"]):
                    difference = np.abs(np.load(run["raw"]) - np.load(other["raw"])).max()
                    lines.append("%s: shaded and unshaded renders differ by at most %.3g" % (
                        run["family"], difference))
        return lines

    # -- charts ------------------------------------------------------------------------------
    def pareto_chart(self, scene, size, path):
        """Top row: median later frame against RMSE; bottom row: first frame (preprocessing
        included) against RMSE; unshaded left, shaded right."""
        fig, grid = plt.subplots(2, 2, figsize=(13, 8.6))
        for row, key, xlabel in ((0, "median_frame_s", "median later frame over the orbit, s (log)"),
                                 (1, "first_frame_s", "first frame incl. tetrahedralization/resampling, s (log)")):
            for axis, shaded in zip(grid[row], (False, True)):
                runs = [run for run in self.group(scene, size, shaded) if measured(run)
                        and run.get(key) and "error" in run]
                families = []
                for run in runs:
                    if run["family"] not in families:
                        families.append(run["family"])
                for family in families:
                    points = sorted(((run[key], max(run["error"]["rmse_255"], 1e-3), run)
                                     for run in runs if run["family"] == family), key=lambda p: p[0])
                    colour, marker = STYLE.get(family, ("k", "o"))
                    axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker, color=colour,
                              label=family, linestyle="-" if len(points) > 1 else "none", markersize=7)
                    for time_s, error, run in points:
                        if run.get("default"):
                            axis.plot(time_s, error, marker=marker, color=colour, markersize=13,
                                      markeredgecolor="black", linestyle="none")
                ours = self.find(self.group(scene, size, shaded), *OURS_DEFAULT)
                if ours and ours.get("display_against_caster"):
                    axis.axhline(ours["display_against_caster"]["rmse_255"], color="grey", linestyle=":",
                                 label="8-bit read-back alone (our window vs our float image)")
                axis.set_xscale("log")
                axis.set_yscale("log")
                axis.set_xlabel(xlabel)
                axis.set_ylabel("RMSE against the reference, 1/255 (log)")
                axis.set_title("%s, %d x %d, %s" % (self.r["scenes"][scene]["title"], size, size,
                                                    "shaded" if shaded else "unshaded"), fontsize=10)
                axis.grid(True, which="both", alpha=0.3)
        handles, labels = [], []
        for axis in grid.flat:
            for handle, label in zip(*axis.get_legend_handles_labels()):
                if label not in labels:
                    handles.append(handle)
                    labels.append(label)
        fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8)
        fig.suptitle("Time against error (large marker: the method's default; lower left is better)")
        fig.tight_layout(rect=(0, 0.08, 1, 0.97))
        fig.savefig(path, dpi=60)
        plt.close(fig)

    def scaling_chart(self, path):
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
        size = 512
        for step_mode, style in (("automatic", "-o"), ("fixed", "--s")):
            cases = [c for c in self.r["scaling"] if c["size"] == size and c["step_mode"] == step_mode
                     and any(rep.get("stats") for rep in c["repetitions"])]
            cases.sort(key=lambda c: c["points"])
            if not cases:
                continue
            points = [c["points"] for c in cases]
            stats = [[rep["stats"] for rep in c["repetitions"] if rep.get("stats")] for c in cases]
            render = [statistics.median(s["time_s"]["render"] for s in group) for group in stats]
            prepare = [statistics.median(s["time_s"]["prepare"] for s in group) for group in stats]
            label = "automatic step (half the median cell)" if step_mode == "automatic" else "fixed step (the example's)"
            axes[0].plot(points, render, style, label="render, " + label)
            axes[0].plot(points, prepare, style, alpha=0.5, label="prepare, " + label)
            axes[2].plot(points, [g[0]["counts"]["samples"] for g in stats], style, label="samples, " + label)
            axes[2].plot(points, [g[0]["counts"]["cells_visited"] for g in stats], style, alpha=0.5,
                         label="cells visited, " + label)
            axes[2].plot(points, [g[0]["counts"]["boundary_tests"] for g in stats], style, alpha=0.3,
                         label="boundary tests, " + label)
            if step_mode == "automatic":
                axes[1].plot(points, [max(r["peak_rss_bytes"] for r in c["repetitions"]) / MB for c in cases],
                             "-o", label="cvrender peak RSS")
                axes[1].plot(points, [g[0]["grid_bytes"] / MB for g in stats], "-s", label="grid (whole dataset)")
                axes[1].plot(points, [g[0]["acceleration_bytes"] / MB for g in stats], "-^",
                             label="acceleration structures")
        for axis, ylabel in zip(axes, ("seconds (one frame, 512 x 512)", "MB", "count per frame")):
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.set_xlabel("grid points (log)")
            axis.set_ylabel(ylabel)
            axis.grid(True, which="both", alpha=0.3)
            axis.legend(fontsize=7)
        axes[0].set_title("time against grid size")
        axes[1].set_title("memory against grid size")
        axes[2].set_title("work counters (cvrender --stats)")
        fig.tight_layout()
        fig.savefig(path, dpi=70)
        plt.close(fig)

    def methods_against_grid_chart(self, path):
        """Every method's default on the example grid and on the large grid at 512 x 512,
        unshaded: first frame (preprocessing included) and later frames against grid points."""
        scenes_ = [name for name in ("terrain", "large") if name in self.r["scenes"]]
        if len(scenes_) < 2:
            return False
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
        drawn = False
        for family in [OURS_DEFAULT[0], "ours: bare caster, cell walk"] + list(BUILTINS):
            label = "step 1x" if family.startswith("ours") else "default"
            points, first, later = [], [], []
            for name in scenes_:
                run = self.find(self.group(name, 512, False), family, label)
                if run and measured(run) and run.get("median_frame_s"):
                    points.append(self.r["scenes"][name]["points"])
                    first.append(run["first_frame_s"])
                    later.append(run["median_frame_s"])
            if not points:
                continue
            colour, marker = STYLE.get(family, ("k", "o"))
            axes[0].plot(points, first, "-" + marker, color=colour, label=family)
            axes[1].plot(points, later, "-" + marker, color=colour, label=family)
            drawn = True
        if not drawn:
            plt.close(fig)
            return False
        for axis, title in zip(axes, ("first frame (tetrahedralization or resampling included)",
                                      "median later frame")):
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.set_xlabel("grid points (log)")
            axis.set_ylabel("seconds at 512 x 512, unshaded (log)")
            axis.set_title(title, fontsize=10)
            axis.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.suptitle("Time against grid size, every method that ran on both grids")
        fig.tight_layout()
        fig.savefig(path, dpi=70)
        plt.close(fig)
        return True

    def image_chart(self, path):
        fig, axis = plt.subplots(figsize=(6.5, 4.6))
        for points in sorted({c["points"] for c in self.r["scaling"]}):
            cases = sorted((c for c in self.r["scaling"] if c["points"] == points and c["step_mode"] == "automatic"
                            and any(rep.get("stats") for rep in c["repetitions"])), key=lambda c: c["size"])
            if len(cases) < 2:
                continue
            pixels = [c["size"] ** 2 for c in cases]
            render = [statistics.median(r["stats"]["time_s"]["render"] for r in c["repetitions"] if r.get("stats"))
                      for c in cases]
            axis.plot(pixels, render, "-o", label="%d points" % points)
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("pixels (log)")
        axis.set_ylabel("render seconds, one frame (log)")
        axis.set_title("time against image size (cvrender, automatic step)")
        axis.grid(True, which="both", alpha=0.3)
        axis.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=70)
        plt.close(fig)

    def reference_image(self, scene, size, shaded):
        for entry in self.r["references"]:
            if (entry["scene"], entry["size"], entry["shaded"]) == (scene, size, shaded):
                record = entry["cvreference"] if entry["used"] == "cvreference" else entry["fine"]
                if record.get("image") and os.path.isfile(record["image"]):
                    return np.load(record["image"])
        return None

    def gallery(self, scene, size, path):
        """First frames of the default settings beside the reference, with |error| maps."""
        shown = [OURS_DEFAULT] + [(family, "default") for family in BUILTINS]
        rows = []
        for shaded in (False, True):
            reference = self.reference_image(scene, size, shaded)
            runs = self.group(scene, size, shaded)
            entries = [self.find(runs, family, label) for family, label in shown]
            entries = [run for run in entries if run and run.get("raw") and os.path.isfile(run["raw"])]
            if reference is not None and entries:
                rows.append((shaded, reference, entries))
        if not rows:
            return False
        columns = 1 + max(len(entries) for _, _, entries in rows)
        fig, axes = plt.subplots(2 * len(rows), columns, figsize=(2.0 * columns, 4.3 * len(rows)),
                                 squeeze=False)
        for index, (shaded, reference, entries) in enumerate(rows):
            top, bottom = axes[2 * index], axes[2 * index + 1]
            top[0].imshow(metrics.over_background(reference, scenes.BACKGROUND))
            top[0].set_title("reference\n%s" % ("shaded" if shaded else "unshaded"), fontsize=7)
            for column, run in enumerate(entries, start=1):
                image = np.load(run["raw"])
                top[column].imshow(metrics.over_background(image, scenes.BACKGROUND))
                top[column].set_title(run["family"].replace("ours: ", "ours:\n"), fontsize=7)
                error = 255.0 * np.abs(image.astype(float) - reference).max(axis=2)
                bottom[column].imshow(np.clip(error / 16.0, 0.0, 1.0), cmap="inferno", vmin=0, vmax=1)
                bottom[column].set_title("RMSE %s, alpha differs\n%.1f%% (|error| 16/255 = white)" % (
                    fmt(run["error"]["rmse_255"]), 100 * run["error"]["alpha_mismatch"]), fontsize=6)
            for axis in list(top) + list(bottom):
                axis.axis("off")
        fig.tight_layout()
        fig.savefig(path, dpi=60)
        plt.close(fig)
        return True

    # -- the README --------------------------------------------------------------------------
    def machine_lines(self):
        m = self.r["machine"]
        loads = [run["load_average_start"] for run in self.runs if run.get("load_average_start") is not None]
        return [
            "| | |", "|---|---|",
            "| date | %s |" % m["date"],
            "| source | commit %s |" % m.get("commit", "unknown"),
            "| CPU | %s, %d cores, %.0f GiB |" % (m["cpu"], m["cores"], m["memory_bytes"] / 1024 ** 3),
            "| load average (1 min) at start / end | %s / %s |" % (
                fmt(m["load_average_start"][0]), fmt(self.r.get("load_average_end", [None])[0])),
            "| load average at the start of each run: min / median / max | %s / %s / %s |" % (
                fmt(min(loads)), fmt(statistics.median(loads)), fmt(max(loads))) if loads else "| load | - |",
            "| software | VTK %s (ParaView 5.11, Debian 12), Python %s, kernel %s |" % (
                m["vtk"], m["python"], m["kernel"]),
            "| OpenGL | %s |" % m["opengl"],
            "| run | %s, %.0f minutes wall time (budget %s minutes); limits per method: %.0f s, %.0f GiB |" % (
                "quick (--quick)" if self.r["quick"] else "full", self.r.get("elapsed_s", 0) / 60,
                fmt(self.r["limits"].get("budget_minutes")),
                self.r["limits"]["time_s"], self.r["limits"]["memory_bytes"] / 1024 ** 3),
        ]

    def readme(self, charts, tables_name):
        plan, factors = self.r["plan"], self.r["reference_factors"]
        pareto = plan["pareto_size"]
        summary, target_rows = self.targets()
        out = [
            "# Benchmarks: speed against error, beside ParaView's built-in volume renderers",
            "",
            "Generated by `scripts/run-benchmarks.sh` (`Benchmarks/run_benchmarks.py`, then "
            "`Benchmarks/report.py`); do not edit by hand. All tables of every setting: "
            "[%s](%s). Raw numbers: [results/results.json](results/results.json)." % (tables_name, tables_name),
            "",
            "## Machine",
            "",
        ] + self.machine_lines() + [
            "",
            "The machine is shared with other builds: compare ratios within one table (its runs "
            "were made one after the other, under the load shown), not absolute times across runs.",
            "",
            "## Targets",
            "",
        ] + summary + ["", "<details><summary>per scene, size and shading</summary>", ""] + target_rows + [
            "", "</details>", "",
            "## Our default beside the built-ins",
            "",
            "Median frame time over the orbit and error of the first frame; the built-ins with any "
            "of their measured settings.",
            "",
        ] + self.headline() + [
            "",
            "## What is measured",
            "",
            "- **Ours**: `vtkCurvilinearVolumeMapper` in a render window (display cost included, as for "
            "the built-ins) and the bare `vtkCurvilinearRayCaster` (no window, float image), with the "
            "default locator (cell walk) at sample distances of %s times the automatic one (half the "
            "median cell size), early-termination thresholds %s (at %d x %d), and the report's "
            "locators (heuristic widening, fixed step) at their defaults at %s, unshaded (exhaustive "
            "search, which compares every grid point for every sample, only in cvbench's Table "
            "4.1). On the large grid: the step sweep (%s) at its largest image only, the report's "
            "locators at its smallest, unshaded." % (
                ", ".join("%g" % f for f in plan["step_factors"]),
                ", ".join("%g" % t for t in plan["terminations"]), pareto, pareto,
                " and ".join("%d x %d" % (e, e) for e in plan.get("report_locator_sizes", [pareto])),
                ", ".join("%g" % f for f in plan["large_step_factors"])),
            "- **Built-ins** on the same data: the grid tetrahedralized (`vtkDataSetTriangleFilter`, 5 "
            "tetrahedra per hexahedron) and rendered with `vtkUnstructuredGridVolumeRayCastMapper` "
            "(Bunyk), `vtkProjectedTetrahedraMapper` and `vtkUnstructuredGridVolumeZSweepMapper`; the "
            "grid resampled to an image (`vtkResampleToImage` at 128^3 and 256^3, ParaView's \"Resample "
            "To Image\" mode; only the rendered array is resampled) and rendered with "
            "`vtkFixedPointVolumeRayCastMapper` (sample distance locked to the input spacing, as "
            "`vtkSmartVolumeMapper` sets it up) and `vtkSmartVolumeMapper` (defaults; it picks the GPU "
            "ray caster, which runs on Mesa llvmpipe here). Both with their defaults and, at %d x %d, "
            "with explicit sample distances of %s times our automatic one." % (
                pareto, pareto, ", ".join("%g" % f for f in plan["builtin_step_factors"])),
            "- **Same scene for all**: camera, transfer functions, background and shading coefficients "
            "come from one scene file per case, read by `vtkCurvilinearScene` for every method; linear "
            "interpolation; the renderer's automatic headlight. Lighting differs where the mappers "
            "differ: ours and the reference use the exact gradient of the trilinear field, two-sided "
            "(|N.L|); the fixed-point mapper shades with quantized finite-difference normals of the "
            "resampled image; the GPU mapper with finite differences of the 3D texture; Bunyk, "
            "projected tetrahedra and ZSweep do not shade at all (their shaded rows are their unshaded "
            "renders compared with the shaded reference; checked once to be identical).",
            "- **Opacity convention**: the scene format (and our renderer, the fixed-point and the GPU "
            "mapper through their opacity correction 1 - (1 - a)^(step / unit distance)) takes the "
            "opacity function's value a as the opacity of one unit distance, an extinction of "
            "-ln(1 - a) / unit distance. VTK's unstructured-grid ray integrators, which Bunyk and "
            "ZSweep use (`vtkUnstructuredGridLinearRayIntegrator`, `...PartialPreIntegration`), take "
            "a / unit distance as the attenuation coefficient (its source says so), so with the same "
            "vtkVolumeProperty they render a thinner volume; much of their error is this convention "
            "as ParaView applies it, not discretization. Their images are compared as they come out "
            "(what a ParaView user sees); a variant with the opacity function pre-transformed was "
            "not measured.",
            "- **Times**: first frame (tetrahedralization or resampling included; resampling is "
            "measured once per grid and resolution in its own process and added), then the median of "
            "the later frames of a camera orbit (45 degrees of azimuth per frame, up to %d frames or "
            "%.0f s); each frame is `Render()` plus `WaitForCompletion()`. The ratio columns divide by "
            "the fastest built-in of the same table (its median frame, and its first frame)." % (
                plan["frames"], plan["orbit_budget_s"]),
            "- **Memory**: every (method, setting) runs in its own process; *extra MB* is the peak "
            "resident set (VmHWM, reset once the data is loaded and the window is up) minus the resident "
            "set at that point: what the method adds to the loaded grid (tetrahedra, resampled image "
            "and the resampling's own peak, acceleration structures, images).",
            "- **Error** of the first frame against a converged render of the exact trilinear field, "
            "in premultiplied RGBA: RMSE and max in 1/255, PSNR, and the share of pixels whose alpha "
            "differs by more than 1/255 (holes, cracks, coverage). The window methods are read back "
            "over black (colour) and white (alpha) in 8 bits, so their errors include 8-bit "
            "quantization (an RMSE floor around 0.1/255 on these scenes); the bare caster's float "
            "image shows our renderer's own error. The reference is `cvreference` (independent, "
            "brute force) with a step of 1/%d of the automatic one up to %d x %d, and `cvrender` with "
            "1/%d of the automatic step and no early termination beyond (larger images and the large "
            "grid), justified by the agreement table below (the fine cvrender image against "
            "cvreference where both ran)." % (
                factors["cvreference"], plan["cvreference_max_size"], plan["cvreference_max_size"],
                factors["fine_cvrender"]),
            "",
            "## Time against error",
            "",
            "At %d x %d (the size with every sweep): RMSE of the first frame against the median "
            "later frame (top) and against the first frame with its tetrahedralization or "
            "resampling (bottom); every measured setting, defaults ringed." % (pareto, pareto),
            "",
        ]
        for scene in self.scene_names:
            chart = charts.get(("pareto", scene))
            if chart:
                out += ["![time against error, %s](%s)" % (scene, chart), ""]
        out += ["## Default settings, %d x %d (every size and setting: [%s](%s))" % (
            pareto, pareto, tables_name, tables_name)]
        for scene in self.scene_names:
            sizes = self.sizes(scene)
            if not sizes:
                continue
            size = pareto if pareto in sizes else max(sizes)
            for shaded in (False, True):
                out += self.table(scene, size, shaded, defaults_only=True)
            if scene == "large" and 512 in sizes and size != 512:
                for shaded in (False, True):
                    out += self.table(scene, 512, shaded, defaults_only=True)
        out += ["", "`*`: a note in the full tables (e.g. a render reused from the unshaded run).", ""]
        for scene in self.scene_names:
            chart = charts.get(("gallery", scene))
            if chart:
                out += ["![first frames, %s](%s)" % (scene, chart), ""]
        out += ["## Scaling of our renderer (cvrender, one frame, unshaded)", ""]
        if charts.get("scaling"):
            out += ["![time and memory against grid size](%s)" % charts["scaling"], ""]
        if charts.get("methods_grid"):
            out += ["![every method against grid size](%s)" % charts["methods_grid"], ""]
        if charts.get("image"):
            out += ["![time against image size](%s)" % charts["image"], ""]
        out += self.scaling_tables() + ["", self.scaling_text(), ""]
        out += ["## References", ""] + self.reference_table() + [""]
        checks = self.shading_check()
        if checks:
            out += ["Tetrahedra mappers and Shade: " + "; ".join(checks) + ".", ""]
        out += ["## cvbench: locator strategies on the example scene, and the report's Table 4.1", ""]
        out += self.table_4_1() + [""]
        out += ["## Left out of this run, and why", ""] + self.plan_omissions() + [
            "", "Runs not made or stopped (each with its reason):", ""] + self.limits() + [""]
        if self.r.get("notes"):
            out += ["## Notes", ""] + ["- " + note for note in self.r["notes"]] + [""]
        return "\n".join(out)

    def scaling_text(self):
        cases = [c for c in self.r["scaling"] if c["size"] == 512 and any(r.get("stats") for r in c["repetitions"])]
        automatic = sorted((c for c in cases if c["step_mode"] == "automatic"), key=lambda c: c["points"])
        fixed = sorted((c for c in cases if c["step_mode"] == "fixed"), key=lambda c: c["points"])
        if len(automatic) < 2:
            return ""

        def render(case):
            return statistics.median(r["stats"]["time_s"]["render"] for r in case["repetitions"] if r.get("stats"))

        def counts(case):
            return next(r["stats"]["counts"] for r in case["repetitions"] if r.get("stats"))

        first, last = automatic[0], automatic[-1]
        growth = last["points"] / first["points"]
        a, b = counts(first), counts(last)
        time_ratio, sample_ratio = render(last) / render(first), b["samples"] / a["samples"]
        per_sample = (1e9 * render(first) / a["samples"], 1e9 * render(last) / b["samples"])
        text = ("From %d to %d points (%.0fx) at 512 x 512 with the automatic step (half the median "
                "cell, so it shrinks as the grid is refined), the render time grows %.1fx, samples "
                "%.1fx, cells visited %.1fx and boundary tests %.2fx; the time per sample goes from "
                "%.0f to %.0f ns (wall time over all threads)." % (
                    first["points"], last["points"], growth, time_ratio, sample_ratio,
                    b["cells_visited"] / a["cells_visited"],
                    b["boundary_tests"] / max(a["boundary_tests"], 1), per_sample[0], per_sample[1]))
        if len(fixed) >= 2:
            c, d = counts(fixed[0]), counts(fixed[-1])
            text += (" With the step fixed at the example's automatic one, samples change %.2fx and "
                     "the time %.1fx, %.0f to %.0f ns per sample." % (
                         d["samples"] / c["samples"], render(fixed[-1]) / render(fixed[0]),
                         1e9 * render(fixed[0]) / c["samples"], 1e9 * render(fixed[-1]) / d["samples"]))
        return text

    def full_tables(self):
        out = ["# Every benchmark run", "",
               "Generated by `Benchmarks/report.py` from results/results.json. Columns as in "
               "[README.md](README.md).", ""]
        for scene in self.scene_names:
            for size in self.sizes(scene):
                for shaded in (False, True):
                    out += self.table(scene, size, shaded, defaults_only=False)
            out.append("")
        notes = sorted({"%s: %s" % (run["family"], run["note"]) for run in self.runs if run.get("note")})
        out += ["## Notes on runs", ""] + ["- " + note for note in notes]
        return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--readme", help="default: README.md beside the results folder")
    args = parser.parse_args()
    with open(args.results) as f:
        results = json.load(f)
    top = os.path.dirname(os.path.dirname(os.path.abspath(args.results)))
    readme = args.readme or os.path.join(top, "README.md")
    top = os.path.dirname(os.path.abspath(readme))
    chart_folder = os.path.join(top, "charts")
    os.makedirs(chart_folder, exist_ok=True)
    report = Report(results)
    charts = {}
    pareto = results["plan"]["pareto_size"]
    for scene in report.scene_names:
        sizes = report.sizes(scene)
        if not sizes or not any(measured(run) for run in report.runs if run["scene"] == scene):
            continue
        size = pareto if pareto in sizes else max(sizes)
        name = "pareto_%s.png" % scene
        report.pareto_chart(scene, size, os.path.join(chart_folder, name))
        charts[("pareto", scene)] = "charts/" + name
        if scene != report.scene_names[0]:
            continue  # one gallery: the charts stay small
        name = "gallery_%s.png" % scene
        if report.gallery(scene, size, os.path.join(chart_folder, name)):
            charts[("gallery", scene)] = "charts/" + name
    if any(rep.get("stats") for case in results["scaling"] for rep in case["repetitions"]):
        report.scaling_chart(os.path.join(chart_folder, "scaling_grid.png"))
        report.image_chart(os.path.join(chart_folder, "scaling_image.png"))
        charts["scaling"], charts["image"] = "charts/scaling_grid.png", "charts/scaling_image.png"
    if report.methods_against_grid_chart(os.path.join(chart_folder, "methods_grid.png")):
        charts["methods_grid"] = "charts/methods_grid.png"
    tables = os.path.join(top, "results", "tables.md")
    os.makedirs(os.path.dirname(tables), exist_ok=True)
    with open(tables, "w") as f:
        f.write(report.full_tables() + "\n")
    with open(readme, "w") as f:
        f.write(report.readme(charts, os.path.relpath(tables, top)) + "\n")
    print("wrote %s, %s and charts in %s" % (readme, tables, chart_folder))


if __name__ == "__main__":
    main()
