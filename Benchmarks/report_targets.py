# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The issue's targets checked on the benchmark's results (how often each is met, and by
how much it is missed), and the headline table of our default beside the fastest and the
most accurate built-in."""
import statistics

from report_data import BUILTINS, MB, OURS_DEFAULT, fmt, measured, shading_name

SPEED_TARGET = "default >= 10x faster than the fastest built-in of equal error"
ERROR_TARGET = "lower error than every built-in at equal time"


def timed_with_error(run):
    return measured(run) and run.get("median_frame_s") and "error" in run


def target_speed(results, runs):
    """Our default against the fastest built-in that reaches its error (RMSE)."""
    ours = results.find(runs, *OURS_DEFAULT)
    if not ours or not measured(ours) or "error" not in ours:
        return None
    error = ours["error"]["rmse_255"]
    reaching = [run for run in runs if run["family"] in BUILTINS and timed_with_error(run)
                and run["error"]["rmse_255"] <= error]
    best = min(reaching, key=lambda run: run["median_frame_s"]) if reaching else None
    fastest = results.fastest_builtin(runs)
    return {"ours": ours, "reaching": best, "fastest": fastest,
            "speedup": best["median_frame_s"] / ours["median_frame_s"] if best else None,
            "speedup_fastest": (fastest["median_frame_s"] / ours["median_frame_s"]
                                if fastest else None)}


def target_error(runs):
    """Each built-in setting against our best error among settings at most as slow."""
    ours = [run for run in runs
            if run["family"].startswith("ours: mapper") and timed_with_error(run)]
    verdicts = []
    for run in runs:
        if run["family"] not in BUILTINS or not timed_with_error(run):
            continue
        faster = [o for o in ours if o["median_frame_s"] <= run["median_frame_s"]]
        if not faster:
            verdicts.append((run, None, "no setting of ours as fast"))
            continue
        best = min(faster, key=lambda o: o["error"]["rmse_255"])
        lower = best["error"]["rmse_255"] < run["error"]["rmse_255"]
        verdicts.append((run, best, "ours lower" if lower else "built-in lower"))
    return verdicts


class SpeedTally:
    """The speed target over all cases: how often met, and the ratios behind it."""

    def __init__(self):
        self.met = self.total = self.vacuous = 0
        self.reaching, self.fastest, self.first = [], [], []

    def case(self, results, runs, speed):
        """Counts one case; returns its result text and verdict."""
        self.total += 1
        ours, fastest = speed["ours"], speed["fastest"]
        fastest_first = results.fastest_builtin(runs, "first_frame_s")
        first_ratio = fastest_first["first_frame_s"] / ours["first_frame_s"]
        self.fastest.append(speed["speedup_fastest"])
        self.first.append(first_ratio)
        text = ("ours %s s/frame (RMSE %s); fastest built-in at any error: %s %s, %s s (RMSE %s): "
                "ours %sx faster; first frame %sx (%s)" % (
                    fmt(ours["median_frame_s"]), fmt(ours["error"]["rmse_255"]),
                    fastest["family"], fastest["label"], fmt(fastest["median_frame_s"]),
                    fmt(fastest["error"]["rmse_255"]), fmt(speed["speedup_fastest"]),
                    fmt(first_ratio), fastest_first["family"]))
        if speed["reaching"]:
            met = speed["speedup"] >= 10
            self.reaching.append(speed["speedup"])
            text += "; fastest built-in reaching our RMSE: %s %s, %s s: %sx" % (
                speed["reaching"]["family"], speed["reaching"]["label"],
                fmt(speed["reaching"]["median_frame_s"]), fmt(speed["speedup"]))
            verdict = "yes" if met else "**no** (%sx of 10x)" % fmt(speed["speedup"])
        else:
            met = True
            self.vacuous += 1
            text += "; no built-in setting reaches our RMSE"
            verdict = "yes (no built-in reaches our error)"
        self.met += met
        return text, verdict

    def summary(self):
        vacuous = (" (%d of them only because no built-in setting reaches our error)"
                   % self.vacuous if self.vacuous else "")
        if self.reaching:
            reaching = ("Where a built-in does reach our error, ours is %s times faster per "
                        "frame." % spread(self.reaching))
        else:
            reaching = "No built-in setting reaches our error in any case."
        verdict = ""
        if self.fastest and min(self.fastest) < 10:
            verdict = ("So a 10x lead per later frame over every built-in is **not** there: it "
                       "holds in %d of %d cases; the lead is in error and in first-frame time." % (
                           sum(r >= 10 for r in self.fastest), len(self.fastest)))
        return ("- **Default >= 10x faster than the fastest built-in that reaches the same "
                "error**: met in %d of %d (scene, size, shading) cases%s. %s The literal reading "
                "is generous where no built-in reaches our error: against the fastest built-in at "
                "*any* error, ours is %s times faster per later frame (below 1: the built-in is "
                "faster, at a larger error), and %s times faster to the first frame "
                "(tetrahedralization or resampling included). %s" % (
                    self.met, self.total, vacuous, reaching, spread(self.fastest),
                    spread(self.first), verdict))


def spread(values):
    if not values:
        return "-"
    return "%s to %s (median %s)" % (fmt(min(values)), fmt(max(values)),
                                     fmt(statistics.median(values)))


def targets(results):
    """The issue's targets, per (scene, size, shading) and summed up, with by how much
    they are missed: (summary lines, table lines)."""
    lines = ["| target | scene | size | shading | result | met |", "|---|---|---|---|---|---|"]
    speed_tally = SpeedTally()
    error_met = error_total = 0
    for scene, size, shaded in results.cases():
        runs = results.group(scene, size, shaded)
        case = "| %%s | %s | %d | %s | %%s | %%s |" % (scene, size, shading_name(shaded))
        speed = target_speed(results, runs)
        if speed and speed["fastest"]:
            text, verdict = speed_tally.case(results, runs, speed)
            lines.append(case % (SPEED_TARGET, text, verdict))
        verdicts = target_error(runs)
        if verdicts:
            wins = sum(v[2] == "ours lower" for v in verdicts)
            error_total += len(verdicts)
            error_met += wins
            losses = ["%s %s (%s)" % (run["family"], run["label"], why)
                      for run, _, why in verdicts if why != "ours lower"]
            result = "%d of %d built-in settings%s" % (
                wins, len(verdicts), ("; not: " + ", ".join(losses)) if losses else "")
            lines.append(case % (ERROR_TARGET, result,
                                 "yes" if wins == len(verdicts) else "**no**"))
    summary = [
        speed_tally.summary(),
        "- **Lower error than every built-in at equal time** (for each built-in setting, our "
        "best RMSE among our settings at most as slow per frame): %d of %d built-in settings "
        "beaten." % (error_met, error_total)]
    summary += large_target(results)
    return summary, lines


def large_target(results):
    """The large grid at 512 x 512: frame time and extra memory against the grid's own."""
    record = results.raw["scenes"].get("large")
    if not record:
        return ["- **Large grid at 512 x 512**: not measured in this run."]
    out = []
    scaling_stats = large_scaling_stats(results, record)
    if scaling_stats:
        out.append(large_scaling_line(record, scaling_stats))
    first_stats = scaling_stats[0][0] if scaling_stats else None
    grid_bytes = next((run["grid_bytes"] for run in results.runs if run["scene"] == "large"
                       and run.get("grid_bytes")),
                      first_stats["grid_bytes"] if first_stats else None)
    for shaded in (False, True):
        out.append(large_frame_line(results, record, shaded, grid_bytes))
    tetrahedra = record.get("tetrahedralize")
    if tetrahedra and tetrahedra.get("status") == "ok":
        out.append("- Tetrahedralizing the large grid alone (`vtkDataSetTriangleFilter`, rendered "
                   "array only) took %s s and %.0f MB of extra memory (%.1f times the grid) for "
                   "%d tetrahedra." % (fmt(tetrahedra["preprocess_s"]),
                                       tetrahedra["extra_bytes"] / MB,
                                       tetrahedra["extra_bytes"] / tetrahedra["grid_bytes"],
                                       tetrahedra["output_cells"]))
    elif tetrahedra:
        out.append("- Tetrahedralizing the large grid: %s after %.0f s (peak %.1f GiB)." % (
            tetrahedra["status"], tetrahedra["seconds"], tetrahedra["peak_rss_bytes"] / 1024 ** 3))
    return out


def large_scaling_stats(results, record):
    """(stats, peak RSS) of every cvrender scaling run of the large grid at 512 x 512 with
    the automatic step."""
    return [(rep["stats"], rep["peak_rss_bytes"]) for case in results.raw["scaling"]
            if case["points"] == record["points"] and case["size"] == 512
            and case["step_mode"] == "automatic"
            for rep in case["repetitions"] if rep.get("stats")]


def large_scaling_line(record, scaling_stats):
    """cvrender in the scaling runs: one frame, unshaded, no window."""
    stats = scaling_stats[0][0]
    render = statistics.median(s["time_s"]["render"] for s, _ in scaling_stats)
    peak = max(peak for _, peak in scaling_stats)
    acceleration, grid = stats["acceleration_bytes"], stats["grid_bytes"]
    return ("- **Large grid (%d points) at 512 x 512, cvrender** (scaling runs, unshaded, "
            "one frame, no window): render %s s (target 1 s per frame: %s), preparation "
            "%s s; acceleration structures %.0f MB = %.2f of the grid's %.0f MB (target "
            "extra memory at most 0.5: %s); peak RSS of the whole process %.0f MB." % (
                record["points"], fmt(render),
                "met" if render <= 1.0 else "**missed by %.1fx**" % render,
                fmt(stats["time_s"]["prepare"]), acceleration / MB, acceleration / grid, grid / MB,
                "met" if acceleration <= 0.5 * grid else "**missed**", peak / MB))


def large_frame_line(results, record, shaded, grid_bytes):
    """Our default on the large grid at 512 x 512: frame time, other steps, memory."""
    runs = results.group("large", 512, shaded)
    label = shading_name(shaded)
    mapper = results.find(runs, *OURS_DEFAULT)
    caster = results.find(runs, "ours: bare caster, cell walk", "step 1x")
    others = sorted((run for run in runs if run["family"] == OURS_DEFAULT[0] and measured(run)
                     and run.get("median_frame_s") and run["label"] != OURS_DEFAULT[1]),
                    key=lambda run: run["label"])
    if mapper and measured(mapper):
        primary, what = mapper, "through the mapper in a window"
    elif caster and measured(caster):
        primary, what = caster, "with the bare caster (the mapper's default: %s)" % (
            (mapper["status"] + ": " + mapper.get("note", "")) if mapper else "not measured")
    else:
        return "- **Large grid at 512 x 512, %s**: our default not measured." % label
    frame = primary["median_frame_s"]
    parts = ["- **Large grid (%d points) at 512 x 512, %s**: %s s per later frame %s (first "
             "frame %s s); target 1 s: %s" % (
                 record["points"], label, fmt(frame), what, fmt(primary["first_frame_s"]),
                 "met" if frame <= 1.0 else "**missed by %.1fx**" % frame)]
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
    return "; ".join(parts) + "."


def headline(results):
    """Per scene, size and shading: our default beside the fastest and the most accurate
    built-in (by median frame time and RMSE)."""
    lines = ["| scene | image | shading | ours (default): frame s, RMSE, alpha differs "
             "| fastest built-in: frame s, RMSE, alpha differs "
             "| most accurate built-in: frame s, RMSE | ours faster than the fastest by "
             "| ours more accurate than the most accurate by |",
             "|---|---|---|---|---|---|---|---|"]
    for scene, size, shaded in results.cases():
        runs = results.group(scene, size, shaded)
        ours = results.find(runs, *OURS_DEFAULT)
        if not ours or not measured(ours) or "error" not in ours:
            continue
        builtins = [run for run in runs if run["family"] in BUILTINS and timed_with_error(run)]
        if not builtins:
            continue
        fastest = min(builtins, key=lambda run: run["median_frame_s"])
        accurate = min(builtins, key=lambda run: run["error"]["rmse_255"])
        lines.append("| %s | %d | %s | %s, %s, %.1f%% | %s | %s | %sx | %sx |" % (
            scene, size, shading_name(shaded), fmt(ours["median_frame_s"]),
            fmt(ours["error"]["rmse_255"]), 100 * ours["error"]["alpha_mismatch"],
            describe(fastest), describe(accurate, alpha=False),
            fmt(fastest["median_frame_s"] / ours["median_frame_s"]),
            fmt(accurate["error"]["rmse_255"] / ours["error"]["rmse_255"])))
    return lines


def describe(run, alpha=True):
    """A built-in's setting, frame time and RMSE (and share of alpha that differs)."""
    text = "%s %s: %s, %s" % (run["family"], run["label"], fmt(run["median_frame_s"]),
                              fmt(run["error"]["rmse_255"]))
    return text + (", %.1f%%" % (100 * run["error"]["alpha_mismatch"]) if alpha else "")
