# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's tables: every run of a scene, size and shading; the references; the
scaling runs; cvbench's Table 4.1; what the plan leaves out and which runs did not finish;
the full tables file (results/tables.md)."""
import os
import statistics

import numpy as np

from report_data import GIB, MB, fmt, measured, shading_name


def square_sizes(sizes):
    """'128 x 128 and 256 x 256'."""
    return " and ".join("%d x %d" % (s, s) for s in sizes)


HEADER = ("| method | setting | first frame s | frame s (n) | x fastest built-in (frame / first) | "
          "extra MB | RMSE | max | PSNR dB | alpha differs |\n"
          "|---|---|---|---|---|---|---|---|---|---|")


def row(run, fastest_frame, fastest_first):
    """One run: its times, ratios to the fastest built-in, memory and error (or why not)."""
    if not measured(run):
        return "| %s | %s | %s |  |  |  |  |  |  |  |" % (
            run["family"], run["label"],
            run["status"] + (": " + run["note"] if run.get("note") else ""))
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


def table(results, scene, size, shaded, defaults_only):
    """The runs of one scene, size and shading (only the default settings, or all)."""
    runs = results.group(scene, size, shaded)
    if not runs:
        return []
    fastest = results.fastest_builtin(runs)
    fastest_first = results.fastest_builtin(runs, "first_frame_s")
    loads = [run["load_average_start"] for run in runs
             if run.get("load_average_start") is not None]
    title = "**%s, %d x %d, %s** (load average during these runs: %s to %s)" % (
        results.raw["scenes"][scene]["title"], size, size, shading_name(shaded),
        fmt(min(loads)) if loads else "-", fmt(max(loads)) if loads else "-")
    lines = ["", title, "", HEADER]
    lines += [row(run, fastest, fastest_first) for run in runs
              if run.get("default") or not defaults_only]
    return lines


def reference_table(results):
    """The reference image of each case, and the fine cvrender image against cvreference."""
    lines = ["| scene | size | shading | reference used | cvreference step | its time s "
             "| fine cvrender step | against cvreference: RMSE | max | alpha differs |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for entry in results.raw["references"]:
        check = entry.get("fine_against_cvreference")
        ref = entry.get("cvreference", {})
        lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            entry["scene"], entry["size"], shading_name(entry["shaded"]),
            entry["used"], fmt(ref.get("step")),
            (fmt(ref.get("seconds")) + (" (cached)" if ref.get("cached") else "")) if ref else "-",
            fmt(entry["fine"].get("step")),
            fmt(check["rmse_255"]) if check else "-", fmt(check["max_255"]) if check else "-",
            "%.3f%%" % (100 * check["alpha_mismatch"]) if check else "-"))
    return lines


def scaling_tables(results):
    """cvrender on growing grids and images: times, work counters and memory."""
    rows = ["| grid | points | image | step | render s | prepare s | rays | samples "
            "| cells visited | boundary tests | samples per ray | cells per ray "
            "| ns per sample (x2 cores) | peak RSS MB | grid MB | acceleration MB |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for case in results.raw["scaling"]:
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
        rows.append(
            "| %s | %d | %d | %s (%s) | %s | %s | %d | %d | %d | %d | %.1f | %.1f | %.0f | %.0f "
            "| %.0f | %.1f |" % (
                "x".join(map(str, case["dimensions"])), case["points"], case["size"],
                case["step_mode"], fmt(stats[0]["sample_distance"]), fmt(render), fmt(prepare),
                counts["rays"], counts["samples"], counts["cells_visited"],
                counts["boundary_tests"], counts["samples"] / counts["rays"],
                counts["cells_visited"] / counts["rays"],
                1e9 * render / max(counts["samples"], 1), peak / MB,
                stats[0]["grid_bytes"] / MB, stats[0]["acceleration_bytes"] / MB))
    return rows


STAGES = ("rays", "first_sample", "walk", "colour", "shading", "fixed_steps")


def stage_table(results):
    """Where a frame's time goes (cvrender --stats stage_thread_s, the median repetition
    by render time): thread milliseconds per stage and their share."""
    rows = ["| grid | image | step | render s | " + " | ".join(
        "%s ms (share)" % stage.replace("_", " ") for stage in STAGES) + " |",
        "|---|---|---|---|" + "---|" * len(STAGES)]
    for case in results.raw["scaling"]:
        stats = sorted((rep["stats"] for rep in case["repetitions"]
                        if rep.get("stats") and "stage_thread_s" in rep["stats"]),
                       key=lambda s: s["time_s"]["render"])
        if not stats:
            continue
        median = stats[len(stats) // 2]
        stages = median["stage_thread_s"]
        total = sum(stages.values()) or 1.0
        rows.append("| %s | %d | %s | %s | %s |" % (
            "x".join(map(str, case["dimensions"])), case["size"], case["step_mode"],
            fmt(median["time_s"]["render"]),
            " | ".join("%.0f (%.0f%%)" % (1e3 * stages[k], 100 * stages[k] / total)
                       for k in STAGES)))
    return rows if len(rows) > 2 else []


def scaling_text(results):
    """How time and work grow with the grid at 512 x 512, automatic and fixed step."""
    cases = [c for c in results.raw["scaling"]
             if c["size"] == 512 and any(r.get("stats") for r in c["repetitions"])]
    automatic = sorted((c for c in cases if c["step_mode"] == "automatic"),
                       key=lambda c: c["points"])
    fixed = sorted((c for c in cases if c["step_mode"] == "fixed"), key=lambda c: c["points"])
    if len(automatic) < 2:
        return ""

    def render(case):
        return statistics.median(r["stats"]["time_s"]["render"] for r in case["repetitions"]
                                 if r.get("stats"))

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
                     1e9 * render(fixed[0]) / c["samples"],
                     1e9 * render(fixed[-1]) / d["samples"]))
    return text


def table_4_1(results):
    """cvbench's locator strategies and the report's Table 4.1, with cvbench's output."""
    table = results.raw.get("table_4_1")
    if not table or not table.get("rows"):
        return ["Not measured in this run" + (" (%s)." % table["status"] if table else ".")]
    lines = ["| image | locator | time s (here, 2 cores) | grid points compared "
             "| the report (2000, one vector processor) |",
             "|---|---|---|---|---|"]

    def at_128(locator):
        return [line for line in table["rows"]
                if line["size"] == 128 and line["locator"] == locator]

    for line in table["rows"]:
        paper = "61 s" if line["size"] == 128 and line["locator"] == "heuristic widening" else ""
        lines.append("| %d x %d | %s | %s | %d | %s |" % (
            line["size"], line["size"], line["locator"], fmt(line["seconds"]),
            line["points_compared"], paper))
    heuristic, walk = at_128("heuristic widening"), at_128("cell walk")
    notes = []
    if heuristic:
        notes.append("The report's method at 128 x 128 takes %s s here: %.0fx faster than its 61 s "
                     "(hardware, 2 cores and 24 years, not the method)." % (
                         fmt(heuristic[0]["seconds"]), 61.0 / heuristic[0]["seconds"]))
    if heuristic and walk:
        notes.append("Our default locator (cell walk) is a further %.0fx faster than heuristic "
                     "widening on the same machine and run." % (
                         heuristic[0]["seconds"] / walk[0]["seconds"]))
    lines += [""] + notes
    lines += ["", "The whole output of `%s` in this run (%s, %.0f s; load average %s at its "
              "start, %s at its end):" % (
                  table.get("command", "cvbench"), table["status"], table.get("seconds", 0),
                  fmt(table.get("load_average_start")), fmt(table.get("load_average_end"))),
              "", "```", table["output"].rstrip(), "```"]
    return lines


def limits(results):
    """Preprocessing and runs that were not made or stopped, each with its reason."""
    lines = []
    for name, record in results.raw["scenes"].items():
        for step in ("tetrahedralize", "resample_128", "resample_256"):
            entry = record.get(step)
            if entry and entry["status"] != "ok":
                lines.append("- %s: %s stopped (%s) after %.0f s, peak %.1f GiB." % (
                    name, step, entry["status"], entry["seconds"],
                    entry["peak_rss_bytes"] / GIB))
    for run in results.runs:
        if run["status"] != "ok" and not run.get("note", "").startswith("ignores Shade"):
            if run.get("note"):
                why = ": " + run["note"]
            else:
                why = " after %.0f s (peak %.1f GiB)" % (
                    run.get("process_s", 0), run.get("process_peak_rss_bytes", 0) / GIB)
            lines.append("- %s %d %s, %s %s: %s%s" % (
                run["scene"], run["size"], shading_name(run["shaded"]), run["family"],
                run["label"], run["status"], why))
    return lines or ["- none"]


def plan_omissions(results):
    """What the plan leaves out by design, so that the run fits its time budget."""
    plan, limit = results.raw["plan"], results.raw["limits"]
    out = [
        "- The whole run is budgeted (%.0f minutes, of which %.0f are kept for the scaling and "
        "cvbench; a run that would start later in the scenes is listed below as not run). "
        "Each (method, setting) has a %.0f s and %.0f GiB limit; a method whose first render "
        "at a smaller image, scaled by the pixel count (plus its tetrahedralization), predicts "
        "more than a quarter of the time limit (a run renders at least four times: the first "
        "frame, two read-backs, one later frame) is not started at the larger image (listed "
        "below with the prediction)." % (
            limit.get("budget_minutes", 0), limit.get("reserve_minutes", 0), limit["time_s"],
            limit["memory_bytes"] / GIB),
        "- Orbit: %d later frames at most, or %.0f s of frames (at least one). ZSweep (tens of "
        "seconds per frame at 128 x 128) only on %s, with one later frame and a time limit of "
        "%.0f s." % (plan["frames"], plan["orbit_budget_s"],
                     ", ".join(plan["zsweep"]) if isinstance(plan["zsweep"], list)
                     else "every scene",
                     1.5 * limit["time_s"]),
        "- Sweeps (our sample distance beyond the default, our termination thresholds, the image "
        "mappers' explicit steps) at every image size for our sample distance, at %d x %d only "
        "for the termination thresholds and the built-ins' steps." % (
            plan["pareto_size"], plan["pareto_size"]),
        "- The report's locators (heuristic widening, fixed step) at %s unshaded only (10 times "
        "slower than the cell walk or more); exhaustive search (hundreds of times slower) at "
        "%s. On the example scene cvbench measures the cell walk, heuristic widening and fixed "
        "step at %s, shaded and unshaded, and exhaustive search in Table 4.1." % (
            square_sizes(plan.get("report_locator_sizes", [])),
            square_sizes(plan["exhaustive_sizes"]) or "no size in this driver",
            square_sizes(plan.get("cvbench_sizes", [128]))),
        "- Bunyk, projected tetrahedra and ZSweep ignore Shade: their shaded rows reuse the "
        "unshaded render (compared with the shaded reference)%s." % (
            ", checked once on the first scene at the smallest size"
            if plan.get("verify_shading") else ""),
        "- Scenes at %s; the large grid at %s only, with our sweeps at its largest size; on "
        "the large grid the tetrahedra mappers are predicted, not run, from their measured "
        "memory and time per tetrahedron on the example grid (below)%s." % (
            square_sizes(plan["sizes"]), square_sizes(plan["large_sizes"]),
            "" if plan.get("large_builtins") else "; no built-in at all on the large grid"),
        "- The independent reference (`cvreference`) at %d x %d and below; beyond, the "
        "fine-step `cvrender` (agreement with cvreference where both ran: the References "
        "table)." % (
            plan["cvreference_max_size"], plan["cvreference_max_size"]),
    ]
    return out


def shading_check(results):
    """The tetrahedra mappers' shaded renders against their unshaded ones, where both ran."""
    lines = []
    for run in results.runs:
        if run["shaded"] and run["method"] in ("bunyk", "projected_tetrahedra", "zsweep") \
                and not run.get("note") and run.get("raw"):
            other = next((o for o in results.runs
                          if not o["shaded"] and o["scene"] == run["scene"]
                          and o["size"] == run["size"] and o["method"] == run["method"]), None)
            if other and other.get("raw") and os.path.isfile(other["raw"]) \
                    and os.path.isfile(run["raw"]):
                difference = np.abs(np.load(run["raw"]) - np.load(other["raw"])).max()
                lines.append("%s: shaded and unshaded renders differ by at most %.3g" % (
                    run["family"], difference))
    return lines


def full_tables(results):
    """results/tables.md: every run of every scene, size and shading."""
    out = ["# Every benchmark run", "",
           "Generated by `Benchmarks/report.py` from results/results.json. Columns as in "
           "[README.md](README.md).", ""]
    for scene in results.scene_names:
        for size in results.sizes(scene):
            for shaded in (False, True):
                out += table(results, scene, size, shaded, defaults_only=False)
        out.append("")
    notes = sorted({"%s: %s" % (run["family"], run["note"]) for run in results.runs
                    if run.get("note")})
    out += ["## Notes on runs", ""] + ["- " + note for note in notes]
    return "\n".join(out)
