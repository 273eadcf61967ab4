# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's PNG charts (matplotlib): time against error per scene (Pareto charts),
time and memory against grid size, every method against grid size, time against image
size, and a gallery of first frames beside the reference."""
import os
import statistics

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import metrics  # noqa: E402
import scenes  # noqa: E402
from report_data import BUILTINS, MB, OURS_DEFAULT, fmt, measured, shading_name  # noqa: E402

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


def pareto_chart(results, scene, size, path):
    """Top row: median later frame against RMSE; bottom row: first frame (preprocessing
    included) against RMSE; unshaded left, shaded right."""
    fig, grid = plt.subplots(2, 2, figsize=(13, 8.6))
    rows = ((0, "median_frame_s", "median later frame over the orbit, s (log)"),
            (1, "first_frame_s", "first frame incl. tetrahedralization/resampling, s (log)"))
    for row, key, xlabel in rows:
        for axis, shaded in zip(grid[row], (False, True)):
            runs = [run for run in results.group(scene, size, shaded) if measured(run)
                    and run.get(key) and "error" in run]
            families = []
            for run in runs:
                if run["family"] not in families:
                    families.append(run["family"])
            for family in families:
                points = sorted(((run[key], max(run["error"]["rmse_255"], 1e-3), run)
                                 for run in runs if run["family"] == family), key=lambda p: p[0])
                colour, marker = STYLE.get(family, ("k", "o"))
                axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker,
                          color=colour, label=family,
                          linestyle="-" if len(points) > 1 else "none", markersize=7)
                for time_s, error, run in points:
                    if run.get("default"):
                        axis.plot(time_s, error, marker=marker, color=colour, markersize=13,
                                  markeredgecolor="black", linestyle="none")
            ours = results.find(results.group(scene, size, shaded), *OURS_DEFAULT)
            if ours and ours.get("display_against_caster"):
                axis.axhline(ours["display_against_caster"]["rmse_255"], color="grey",
                             linestyle=":",
                             label="8-bit read-back alone (our window vs our float image)")
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.set_xlabel(xlabel)
            axis.set_ylabel("RMSE against the reference, 1/255 (log)")
            axis.set_title("%s, %d x %d, %s" % (results.raw["scenes"][scene]["title"], size, size,
                                                shading_name(shaded)), fontsize=10)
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


def scaling_chart(results, path):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    size = 512
    for step_mode, style in (("automatic", "-o"), ("fixed", "--s")):
        cases = [c for c in results.raw["scaling"]
                 if c["size"] == size and c["step_mode"] == step_mode
                 and any(rep.get("stats") for rep in c["repetitions"])]
        cases.sort(key=lambda c: c["points"])
        if not cases:
            continue
        points = [c["points"] for c in cases]
        stats = [[rep["stats"] for rep in c["repetitions"] if rep.get("stats")] for c in cases]
        render = [statistics.median(s["time_s"]["render"] for s in group) for group in stats]
        prepare = [statistics.median(s["time_s"]["prepare"] for s in group) for group in stats]
        if step_mode == "automatic":
            label = "automatic step (half the median cell)"
        else:
            label = "fixed step (the example's)"
        axes[0].plot(points, render, style, label="render, " + label)
        axes[0].plot(points, prepare, style, alpha=0.5, label="prepare, " + label)
        axes[2].plot(points, [g[0]["counts"]["samples"] for g in stats], style,
                     label="samples, " + label)
        axes[2].plot(points, [g[0]["counts"]["cells_visited"] for g in stats], style, alpha=0.5,
                     label="cells visited, " + label)
        axes[2].plot(points, [g[0]["counts"]["boundary_tests"] for g in stats], style, alpha=0.3,
                     label="boundary tests, " + label)
        if step_mode == "automatic":
            peaks = [max(r["peak_rss_bytes"] for r in c["repetitions"]) / MB for c in cases]
            axes[1].plot(points, peaks, "-o", label="cvrender peak RSS")
            axes[1].plot(points, [g[0]["grid_bytes"] / MB for g in stats], "-s",
                         label="grid (whole dataset)")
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


def methods_against_grid_chart(results, path):
    """Every method's default on the example grid and on the large grid at 512 x 512,
    unshaded: first frame (preprocessing included) and later frames against grid points."""
    scenes_ = [name for name in ("terrain", "large") if name in results.raw["scenes"]]
    if len(scenes_) < 2:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    drawn = False
    for family in [OURS_DEFAULT[0], "ours: bare caster, cell walk"] + list(BUILTINS):
        label = "step 1x" if family.startswith("ours") else "default"
        points, first, later = [], [], []
        for name in scenes_:
            run = results.find(results.group(name, 512, False), family, label)
            if run and measured(run) and run.get("median_frame_s"):
                points.append(results.raw["scenes"][name]["points"])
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


def image_chart(results, path):
    fig, axis = plt.subplots(figsize=(6.5, 4.6))
    for points in sorted({c["points"] for c in results.raw["scaling"]}):
        cases = sorted((c for c in results.raw["scaling"]
                        if c["points"] == points and c["step_mode"] == "automatic"
                        and any(rep.get("stats") for rep in c["repetitions"])),
                       key=lambda c: c["size"])
        if len(cases) < 2:
            continue
        pixels = [c["size"] ** 2 for c in cases]
        render = [statistics.median(r["stats"]["time_s"]["render"] for r in c["repetitions"]
                                    if r.get("stats"))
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


def gallery(results, scene, size, path):
    """First frames of the default settings beside the reference, with |error| maps."""
    shown = [OURS_DEFAULT] + [(family, "default") for family in BUILTINS]
    rows = []
    for shaded in (False, True):
        reference = results.reference_image(scene, size, shaded)
        runs = results.group(scene, size, shaded)
        entries = [results.find(runs, family, label) for family, label in shown]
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
        top[0].set_title("reference\n%s" % shading_name(shaded), fontsize=7)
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
