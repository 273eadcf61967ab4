# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# script-version: 2
"""Catalyst (version 2) script of the web view, added by the adaptor when the run has a web
address (cvplume --web, or CV_INSITU_WEB for any code using the four calls). It renders the
channel "input" with the "Curvilinear Volume" representation in a view of its own, as
the page's controls (the steering entries) ask, and hands each frame to the page's server
(web_server.py, started here by process 0 in the trame virtual environment).

Only the adaptor decides when there is a frame: it forces Catalyst's output every
`web_every` steps and when a control changes while the run is paused; on other steps this
script does nothing (RequestDataDescription asks for no data). All processes render (the
view composites their blocks); process 0 captures the image and sends it.

The run never waits for the page: frames go to the server over a local socket pair, and a
frame for which the socket has no room is dropped. The server drains the socket at once,
so that only happens when the server itself is stuck.

Environment (set by the adaptor, vtkCurvilinearInSituAdaptor::StartWeb):
  CV_INSITU_WEB           [HOST:]PORT to serve the page on (host default 127.0.0.1)
  CV_INSITU_WEB_CONTROLS  file where the server writes the page's controls (steering)
  CV_INSITU_WEB_SERVER    web_server.py;  CV_INSITU_WEB_PYTHON  the Python with trame
  CV_INSITU_WEB_PARAMETERS  the simulation's own parameters: "name low high value label;..."
  CV_INSITU_SIZE          "W H" default image size (else the scene's, else 512 x 512)
  CV_INSITU_SCENE         optional scene file (the project's format): camera, field,
                          transfer function; without one, the first point field, fitted
"""
import json
import os
import select
import socket
import subprocess
import time
from multiprocessing.connection import Connection

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, Render, ResetCamera, Show,
                             TrivialProducer, _DisableFirstRenderCameraReset)
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

#: Transfer function presets the page offers, by index (the steering entry web_tf_preset).
#: "Scene" is the scene file's own colours; the others are ParaView's presets.
PRESETS = ["Scene", "Viridis (matplotlib)", "Inferno (matplotlib)", "Cool to Warm",
           "Grayscale"]
#: Bytes the socket to the server may hold: a few 512 x 512 frames.
SEND_BUFFER = 8 << 20

_DisableFirstRenderCameraReset()
RANK = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()


def load_scene():
    name = os.environ.get("CV_INSITU_SCENE", "")
    if not name:
        return None
    with open(name) as f:
        return json.load(f)


SCENE = load_scene()
producer = TrivialProducer(registrationName="input")
view = CreateView("RenderView")
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
if "UseColorPaletteForBackground" in view.ListProperties():
    view.UseColorPaletteForBackground = 0
view.Background = SCENE["image"].get("background", [0, 0, 0]) if SCENE else [0.08, 0.08, 0.12]
view.CameraParallelProjection = 0
display = Show(producer, view)
display.SetRepresentationType("Curvilinear Volume")
if SCENE:
    display.ScalarOpacityUnitDistance = SCENE["transfer_function"].get("unit_distance", 1.0)
    if "sample_distance" in SCENE.get("render", {}):
        display.SampleDistance = SCENE["render"]["sample_distance"]


def field_names():
    """Point fields of the channel, the scene's first (the page's field list, by index)."""
    names = [producer.PointData.GetArray(n).GetName()
             for n in range(producer.PointData.GetNumberOfArrays())]
    names = [n for n in names if n != "vtkGhostType"]
    if SCENE and SCENE["data"]["array"] in names:
        names.remove(SCENE["data"]["array"])
        names.insert(0, SCENE["data"]["array"])
    return names


def default_camera():
    """The scene's camera, else the one that shows the whole grid."""
    if SCENE:
        c = SCENE["camera"]
        return {"position": c["position"], "focal_point": c["focal_point"],
                "view_up": c["view_up"], "view_angle": c.get("view_angle", 30.0)}
    ResetCamera(view)
    return {"position": list(view.CameraPosition), "focal_point": list(view.CameraFocalPoint),
            "view_up": list(view.CameraViewUp), "view_angle": view.CameraViewAngle}


def default_range(field):
    """The scene's transfer function range for its field, else the field's data range."""
    if SCENE and field == SCENE["data"]["array"]:
        rows = SCENE["transfer_function"]["color"]
        return [rows[0][0], rows[-1][0]]
    low, high = producer.PointData[field].GetRange()
    return [low, high if high > low else low + 1.0]


def normalised_rows():
    """The scene's colour and opacity rows over [0, 1] (a ramp without a scene)."""
    if not SCENE:
        return ([[0, 0.23, 0.30, 0.75], [1, 0.71, 0.02, 0.15]], [[0, 0], [1, 0.8]])
    tf = SCENE["transfer_function"]
    low, high = tf["color"][0][0], tf["color"][-1][0]

    def unit(s):
        return (s - low) / (high - low)

    return ([[unit(r[0])] + r[1:] for r in tf["color"]],
            [[unit(s), a] for s, a in tf["opacity"]])


class Server:
    """Process 0's link to the page's server: starts it, sends it frames, stops it."""

    def __init__(self):
        ours, theirs = socket.socketpair()
        ours.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, SEND_BUFFER)
        command = [os.environ.get("CV_INSITU_WEB_PYTHON", "python3"),
                   os.environ["CV_INSITU_WEB_SERVER"], "--address", os.environ["CV_INSITU_WEB"],
                   "--controls", os.environ["CV_INSITU_WEB_CONTROLS"],
                   "--frames", str(theirs.fileno())]
        # Its own session: a Ctrl-C meant for the run's terminal reaches the run, which
        # then stops the server itself.
        self.process = subprocess.Popen(command, pass_fds=[theirs.fileno()],
                                        start_new_session=True)
        theirs.close()
        self.connection = Connection(ours.detach())
        self.dropped = 0

    def send(self, header, payload=b""):
        """Sends one message unless the socket is full (then the frame is dropped)."""
        if self.process.poll() is not None:
            return False
        if not select.select([], [self.connection.fileno()], [], 0)[1]:
            self.dropped += 1
            return False
        try:
            self.connection.send_bytes(json.dumps(header).encode() + b"\n" + payload)
        except OSError:
            return False
        return True

    def stop(self):
        self.connection.close()
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        print(f"web: server stopped ({self.dropped} frame(s) dropped for want of room)",
              flush=True)


class Controls:
    """The page's controls as the steering entries carry them (web_*, so that they steer
    this view and no other script's), applied to the view."""

    def __init__(self):
        self.fields = None
        self.camera = None
        self.applied = {}

    @staticmethod
    def values(steering, name):
        array = steering.GetArray(name) if steering is not None else None
        if array is None:
            return None
        return [array.GetValue(n) for n in range(array.GetNumberOfTuples())]

    def apply(self, steering):
        """Sets the view from the entries; returns the settings the frame is made with."""
        if self.fields is None:
            self.fields = field_names()
            self.camera = default_camera()

        def get(name, count, fallback):
            got = self.values(steering, name)
            return got if got is not None and len(got) == count else fallback

        field = self.fields[min(int(get("web_field", 1, [0])[0]), len(self.fields) - 1)]
        preset = PRESETS[min(int(get("web_tf_preset", 1, [0])[0]), len(PRESETS) - 1)]
        settings = {
            "field": field, "preset": preset,
            "opacity_scale": get("web_opacity_scale", 1, [1.0])[0],
            "color_range": get("web_color_range", 2, default_range(field)),
            "shade": int(get("web_shade", 1, [0])[0]),
            "size": [int(v) for v in get("web_image_size", 2, self.default_size())],
            "camera": {"position": get("web_camera_position", 3, self.camera["position"]),
                       "focal_point": get("web_camera_focal_point", 3, self.camera["focal_point"]),
                       "view_up": get("web_camera_view_up", 3, self.camera["view_up"]),
                       "view_angle": get("web_camera_view_angle", 1,
                                         [self.camera["view_angle"]])[0]},
        }
        self.set_view(settings)
        return settings

    @staticmethod
    def default_size():
        size = [int(v) for v in os.environ.get("CV_INSITU_SIZE", "").split()]
        return size if len(size) == 2 else SCENE["image"]["size"] if SCENE else [512, 512]

    def set_view(self, s):
        view.ViewSize = s["size"]
        camera = s["camera"]
        view.CameraPosition = camera["position"]
        view.CameraFocalPoint = camera["focal_point"]
        view.CameraViewUp = camera["view_up"]
        view.CameraViewAngle = camera["view_angle"]
        display.Shade = s["shade"]
        key = (s["field"], s["preset"], s["opacity_scale"], tuple(s["color_range"]))
        if self.applied.get("tf") != key:
            self.set_transfer_function(*key)
            self.applied["tf"] = key

    @staticmethod
    def set_transfer_function(field, preset, opacity_scale, color_range):
        ColorBy(display, ("POINTS", field))
        lut = GetColorTransferFunction(field)
        lut.ColorSpace = "RGB"
        lut.Discretize = 0
        lut.AutomaticRescaleRangeMode = "Never"
        low, high = color_range
        colours, opacities = normalised_rows()
        if preset == "Scene":
            lut.RGBPoints = [v for s, r, g, b in colours for v in (low + s * (high - low), r, g, b)]
        else:
            lut.ApplyPreset(preset, True)
            lut.RescaleTransferFunction(low, high)
        opacity = GetOpacityTransferFunction(field)
        opacity.Points = [v for s, a in opacities
                          for v in (low + s * (high - low), min(1.0, a * opacity_scale), 0.5, 0)]
        display.ScalarOpacityFunction = opacity


SERVER = Server() if RANK == 0 else None
CONTROLS = Controls()


def parameters():
    """The simulation's own parameters: [name, low, high, starting value, label] each."""
    result = []
    for item in os.environ.get("CV_INSITU_WEB_PARAMETERS", "").split(";"):
        words = item.split(None, 4)
        if len(words) == 5:
            result.append([words[0]] + [float(w) for w in words[1:4]] + [words[4]])
    return result


def RequestDataDescription(dataDescription):
    """Asks for nothing: the adaptor forces the output on the steps that get a frame."""


def catalyst_execute(info):
    if not info.dataDescription.GetForceOutput():
        return
    steering = info.dataDescription.GetUserData()
    if SERVER:
        SERVER.send({"type": "rendering", "step": info.timestep})
    start = time.perf_counter()
    settings = CONTROLS.apply(steering)
    Render(view)
    if not SERVER:
        return
    # After the (collective) render, process 0's window holds the composited image.
    capture = vtkWindowToImageFilter()
    capture.SetInput(view.GetRenderWindow())
    capture.ReadFrontBufferOn()
    capture.ShouldRerenderOff()
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(1)
    writer.WriteToMemoryOn()
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
    png = memoryview(writer.GetResult()).tobytes()
    steered = {name: CONTROLS.values(steering, name)
               for name in ["web_held", "web_every"] + [p[0] for p in parameters()]}
    SERVER.send({"type": "frame", "step": info.timestep, "time": info.time,
                 "seconds": time.perf_counter() - start, "settings": settings,
                 "fields": CONTROLS.fields, "presets": PRESETS, "parameters": parameters(),
                 "default_camera": CONTROLS.camera, "steering": steered}, png)


def catalyst_finalize():
    if SERVER:
        SERVER.stop()
