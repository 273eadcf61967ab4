# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in the paraview GUI under Xvfb: paraview starts with the plugin folder on
PV_PLUGIN_PATH, runs gui_script.py (--script) (the example grid shown as "Curvilinear Volume", the
array chosen by the representation) and exits. The test checks that the type was offered,
that the representation chose the grid's point array by itself, and compares the
screenshot with the command-line renderer's image of the same scene and with the baseline
of the pvpython test (TerrainPlume.png).

Environment (CMake sets it): PARAVIEW and those cvparaview.py reads. Exit 125 (skipped)
without a display or without the paraview executable.
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cvparaview as cv  # noqa: E402

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gui_script.py")
TIMEOUT_S = 180


def main():
    if not os.environ.get("DISPLAY"):
        cv.skip("no display (run the tests under xvfb-run, as scripts/run-tests.sh does)")
    paraview = os.environ.get("PARAVIEW", "")
    if not os.path.isfile(paraview):
        cv.skip("no paraview executable")
    folder = tempfile.mkdtemp(prefix="cv-gui-")
    out = os.path.join(folder, "gui")
    env = dict(os.environ, CURVILINEAR_GUI_OUT=out,
               PV_PLUGIN_PATH=os.path.dirname(cv.PLUGIN))
    # No settings or recent-files state from earlier runs or from the user's ParaView.
    command = [paraview, "--dr", f"--script={SCRIPT}", "--exit"]
    print("$", " ".join(command), flush=True)
    done = cv.run_with_display(command, env, TIMEOUT_S, "paraview")
    cv.check(os.path.isfile(out + ".json") and os.path.isfile(out + ".png"),
             f"paraview wrote no screenshot ({done.returncode}):\n{done.stdout[-3000:]}\n"
             f"{done.stderr[-3000:]}")
    with open(out + ".json") as f:
        report = json.load(f)
    print("paraview:", report, flush=True)
    cv.check(cv.TYPE in report["representation_types"],
             f"{cv.TYPE!r} is not among the representation types offered")
    scene = cv.terrain_scene()
    cv.check(report["chosen_array"] == scene["data"]["array"],
             f"the representation coloured by {report['chosen_array']!r}, not by the grid's "
             f"point array {scene['data']['array']!r}")
    image = cv.read_png(out + ".png")
    cv.check(cv.covered(image, scene["image"]["background"]) > 2000, "the volume is not visible")
    largest, rmse = cv.difference(image, cv.cvrender(scene, (300, 300)),
                                  "paraview against cvrender")
    cv.check(rmse <= 0.6 and largest <= 2.0,
             "the GUI's image differs from the command-line renderer's")
    cv.compare_baseline(image, "TerrainPlume", 2.0, 0.5)
    print("PASS")


if __name__ == "__main__":
    main()
