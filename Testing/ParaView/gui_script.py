# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the paraview GUI (paraview --script=gui_script.py --exit, see
test_paraview_gui.py): the plugin was loaded at startup from PV_PLUGIN_PATH. Shows the
example grid, switches it to "Curvilinear Volume" as a user picks it in the
representation menu, without choosing an array, and saves a screenshot. Writes
$CURVILINEAR_GUI_OUT.png and $CURVILINEAR_GUI_OUT.json (the array the representation chose,
the representation types offered).
"""
import json
import os
import sys

# The GUI runs the script without __file__: the folder comes from the environment.
sys.path.insert(0, os.path.join(os.environ["CURVILINEAR_SOURCE"], "Testing", "ParaView"))
import cvparaview as cv  # noqa: E402
from paraview import simple  # noqa: E402


def main():
    out = os.environ["CURVILINEAR_GUI_OUT"]
    # The scene's camera, not one reset to the data on the first render.
    simple._DisableFirstRenderCameraReset()
    scene = cv.terrain_scene()
    source = cv.extent_source("terrain")
    view = simple.GetActiveViewOrCreate("RenderView")
    # The view's widget at the screenshot's size, so that the camera frames the same image.
    simple.GetLayout(view).SetSize(300, 300)
    view.OrientationAxesVisibility = 0
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0
    view.Background = scene["image"]["background"]
    view.UseFXAA = 0
    display = simple.Show(source, view)
    types = list(display.GetProperty("Representation").Available)
    display.SetRepresentationType(cv.TYPE)
    chosen = display.ColorArrayName[1]
    # The scene's transfer functions on the array the representation chose by itself.
    cv.show_volume(source, view, scene)
    cv.set_camera(view, scene["camera"])
    simple.Render(view)
    simple.SaveScreenshot(out + ".png", view, ImageResolution=[300, 300])
    with open(out + ".json", "w") as f:
        json.dump({"chosen_array": chosen, "representation_types": types}, f)


main()
