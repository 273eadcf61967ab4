# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Turns results.json (run_benchmarks.py) into the benchmark's README, full tables and charts.

    report.py RESULTS.json [--readme README.md]

Everything written here is computed from results.json alone (plus the first-frame images
still in the work folder, for the galleries): the targets, the ratios to the fastest
built-in of the same scene, size and shading (measured side by side in one run), the
tables, and the PNG charts (matplotlib): time against error per scene (Pareto charts),
time and memory against grid size, and time against image size. The parts: report_data
(the results and their selection), report_targets, report_tables, report_charts and
report_readme.
"""
import argparse
import json
import os

import report_charts
import report_readme
import report_tables
from report_data import Results, measured


def draw_charts(results, chart_folder):
    """Draws every chart the results allow; returns their paths relative to the README,
    by kind (and scene)."""
    charts = {}
    pareto = results.raw["plan"]["pareto_size"]
    for scene in results.scene_names:
        sizes = results.sizes(scene)
        if not sizes or not any(measured(run) for run in results.runs if run["scene"] == scene):
            continue
        size = pareto if pareto in sizes else max(sizes)
        name = "pareto_%s.png" % scene
        report_charts.pareto_chart(results, scene, size, os.path.join(chart_folder, name))
        charts[("pareto", scene)] = "charts/" + name
        if scene != results.scene_names[0]:
            continue  # one gallery: the charts stay small
        name = "gallery_%s.png" % scene
        if report_charts.gallery(results, scene, size, os.path.join(chart_folder, name)):
            charts[("gallery", scene)] = "charts/" + name
    if any(rep.get("stats") for case in results.raw["scaling"] for rep in case["repetitions"]):
        report_charts.scaling_chart(results, os.path.join(chart_folder, "scaling_grid.png"))
        report_charts.image_chart(results, os.path.join(chart_folder, "scaling_image.png"))
        charts["scaling"], charts["image"] = "charts/scaling_grid.png", "charts/scaling_image.png"
    if report_charts.methods_against_grid_chart(results,
                                                os.path.join(chart_folder, "methods_grid.png")):
        charts["methods_grid"] = "charts/methods_grid.png"
    return charts


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--readme", help="default: README.md beside the results folder")
    args = parser.parse_args()
    with open(args.results) as f:
        results = Results(json.load(f))
    top = os.path.dirname(os.path.dirname(os.path.abspath(args.results)))
    readme = args.readme or os.path.join(top, "README.md")
    top = os.path.dirname(os.path.abspath(readme))
    chart_folder = os.path.join(top, "charts")
    os.makedirs(chart_folder, exist_ok=True)
    charts = draw_charts(results, chart_folder)
    tables = os.path.join(top, "results", "tables.md")
    os.makedirs(os.path.dirname(tables), exist_ok=True)
    with open(tables, "w") as f:
        f.write(report_tables.full_tables(results) + "\n")
    with open(readme, "w") as f:
        f.write(report_readme.readme(results, charts, os.path.relpath(tables, top)) + "\n")
    print("wrote %s, %s and charts in %s" % (readme, tables, chart_folder))


if __name__ == "__main__":
    main()
