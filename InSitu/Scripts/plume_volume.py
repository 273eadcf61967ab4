# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# script-version: 2
"""Catalyst (version 2) script of the example simulation: shows the pollutant
concentration "conc" of the channel "input" with the "Curvilinear Volume" representation
and writes a PNG every N steps. Camera, image size and transfer function come from a
scene file in the project's scene format (plume_view.json beside this script), so the
same view can be rendered outside Catalyst with cvrender.

Settings (environment, set by cvplume from its command line):
  CV_INSITU_OUTPUT  folder for the images (default "insitu"); files plume_<step>.png
  CV_INSITU_EVERY   image every N steps (default 50)
  CV_INSITU_SIZE    "W H" image size (default: the scene's)
  CV_INSITU_SCENE   scene file (cvplume: plume_view.json beside this script)
  CV_INSITU_LIVE    HOST:PORT of a ParaView GUI to connect to with Catalyst Live

Steering: the adaptor passes the steering file's entries as field data of the data
description; this script reads
  opacity_scale = S        multiplies every opacity of the transfer function
  color_range = LOW HIGH   maps the scene's transfer function onto [LOW, HIGH]
and applies them from the step they appear in.

The Curvilinear Volume plugin is loaded by the adaptor (vtkCurvilinearInSituAdaptor)
before this script runs.
"""
import json
import os

from paraview import catalyst
from paraview.simple import (ColorBy, CreateExtractor, CreateView,
                             GetColorTransferFunction, GetOpacityTransferFunction, Show,
                             TrivialProducer, _DisableFirstRenderCameraReset)

# (Inside legacy Catalyst __file__ is the bare file name and get_script_filename() is
# None, so the example passes the scene's path; from the script's folder it is found.)
with open(os.environ.get("CV_INSITU_SCENE", "plume_view.json")) as f:
    SCENE = json.load(f)
ARRAY = SCENE["data"]["array"]
EVERY = int(os.environ.get("CV_INSITU_EVERY", "50"))
SIZE = [int(v) for v in os.environ.get("CV_INSITU_SIZE", "").split()] or SCENE["image"]["size"]

options = catalyst.Options()
# Only every EVERY-th step reaches this script at all (catalyst_execute below would
# otherwise make Catalyst run the pipeline on every step).
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY
options.ExtractsOutputDirectory = os.environ.get("CV_INSITU_OUTPUT", "insitu")
if os.environ.get("CV_INSITU_LIVE"):
    options.EnableCatalystLive = 1
    options.CatalystLiveURL = os.environ["CV_INSITU_LIVE"]
    options.CatalystLiveTrigger = "TimeStep"

_DisableFirstRenderCameraReset()

# The adaptor's channel: one block of the curvilinear grid per MPI rank.
producer = TrivialProducer(registrationName="input")

view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
if "UseColorPaletteForBackground" in view.ListProperties():
    view.UseColorPaletteForBackground = 0
view.Background = SCENE["image"].get("background", [0.0, 0.0, 0.0])
camera = SCENE["camera"]
view.CameraPosition = camera["position"]
view.CameraFocalPoint = camera["focal_point"]
view.CameraViewUp = camera["view_up"]
view.CameraViewAngle = camera.get("view_angle", 30.0)
view.CameraParallelProjection = 0

display = Show(producer, view)
display.SetRepresentationType("Curvilinear Volume")
ColorBy(display, ("POINTS", ARRAY))
transfer = SCENE["transfer_function"]
lut = GetColorTransferFunction(ARRAY)
lut.ColorSpace = "RGB"
lut.Discretize = 0
lut.AutomaticRescaleRangeMode = "Never"
opacity = GetOpacityTransferFunction(ARRAY)
display.ScalarOpacityUnitDistance = transfer.get("unit_distance", 1.0)
if "sample_distance" in SCENE.get("render", {}):
    display.SampleDistance = SCENE["render"]["sample_distance"]

png = CreateExtractor("PNG", view, registrationName="plume_png")
png.Trigger = "TimeStep"
png.Trigger.Frequency = EVERY
png.Writer.FileName = "plume_{timestep:06d}.png"
png.Writer.ImageResolution = SIZE

_applied = None


def apply_transfer_function(opacity_scale, color_range):
    """The scene's transfer function, scaled in opacity and mapped onto color_range."""
    rows_c, rows_o = transfer["color"], transfer["opacity"]
    low, high = rows_c[0][0], rows_c[-1][0]
    new_low, new_high = color_range if color_range else (low, high)

    def place(s):
        return new_low + (s - low) * (new_high - new_low) / (high - low)

    lut.RGBPoints = [v for s, r, g, b in rows_c for v in (place(s), r, g, b)]
    opacity.Points = [v for s, a in rows_o
                      for v in (place(s), min(1.0, a * opacity_scale), 0.5, 0.0)]


def catalyst_execute(info):
    """Applies steering entries that changed (the data description's field data)."""
    global _applied
    steering = info.dataDescription.GetUserData()
    scale, color_range = 1.0, None
    if steering is not None:
        array = steering.GetArray("opacity_scale")
        if array is not None and array.GetNumberOfTuples() > 0:
            scale = array.GetValue(0)
        array = steering.GetArray("color_range")
        if array is not None and array.GetNumberOfTuples() > 1:
            color_range = (array.GetValue(0), array.GetValue(1))
    if _applied != (scale, color_range):
        apply_transfer_function(scale, color_range)
        if _applied is not None:
            print("steering: step %d transfer function opacity_scale %g color_range %s"
                  % (info.timestep, scale, color_range), flush=True)
        _applied = (scale, color_range)
