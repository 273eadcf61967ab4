# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The web view's page: a trame application started by the web view's Catalyst script
(web_view.py) on process 0 of a run, in the Python of the trame virtual environment
(scripts/setup.sh). A process of its own, so that the simulation's embedded Python (whose
main thread holds the interpreter lock while the simulation computes) never has to run a
web server, and a page that misbehaves cannot reach the simulation's memory.

    frames:   the Catalyst script -> a socket pair -> a reader thread here, which keeps the
              newest frame only and hands it to trame's event loop; every page gets it by
              push (trame's shared state), a page that connects late gets it at once.
    controls: a page -> trame (checked here: type, range, known name) -> the controls
              file, which the adaptor reads as its steering overlay before every step, so
              every rank sees a change at the same step.

Access: the page and its socket need the token printed at start (trame's --authKey: the
page's URL carries it as ?secret=..., trame turns it into a cookie for the socket); a
request without it is refused and logged. The page names no file, script or code: the
controls are numbers and names from fixed lists.

    python web_server.py --address [HOST:]PORT --controls FILE --frames FD
"""
import argparse
import asyncio
import base64
import json
import math
import os
import secrets
import sys
import threading
from multiprocessing.connection import Connection

from aiohttp import web
from trame.app import get_server
from trame.ui.vuetify3 import SinglePageWithDrawerLayout
from trame.widgets import html
from trame.widgets import vuetify3 as v3
from trame_server import auth
from wslink.websocket import LinkProtocol

#: Image sizes the page offers (square, pixels).
SIZES = [256, 384, 512, 768, 1024]
#: Degrees of orbit per pixel of drag, and the zoom per wheel notch (100 units of deltaY).
DEGREES_PER_PIXEL = 0.4
ZOOM_PER_NOTCH = 1.1
#: Seconds the server may take to stop once its run has ended.
STOP_SECONDS = 5.0
#: Pages that are the application itself (the rest are its public scripts and styles).
PAGES = ("/", "/index.html")


def parse_address(text):
    host, _, port = text.rpartition(":")
    return host or "127.0.0.1", int(port)


# --- camera arithmetic (the page's drag and wheel) -------------------------------------
def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalise(a):
    length = math.sqrt(dot(a, a))
    return scale(a, 1.0 / length)


def rotate(v, axis, degrees):
    """v rotated about the unit vector axis (Rodrigues)."""
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    return add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1 - c)))


def orbit(camera, dx, dy):
    """The camera after a drag of (dx, dy) pixels: about the view-up axis through the
    focal point for dx, about the horizontal axis for dy (as VTK's Azimuth, Elevation)."""
    focal, up = camera["focal_point"], normalise(camera["view_up"])
    offset = sub(camera["position"], focal)
    offset = rotate(offset, up, -dx * DEGREES_PER_PIXEL)
    right = normalise(cross(scale(offset, -1.0), up))
    offset = rotate(offset, right, -dy * DEGREES_PER_PIXEL)
    up = normalise(cross(right, scale(offset, -1.0)))
    return dict(camera, position=add(focal, offset), view_up=up)


def zoom(camera, delta_y):
    """The camera moved towards (wheel up) or away from the focal point."""
    factor = ZOOM_PER_NOTCH ** (delta_y / 100.0)
    offset = scale(sub(camera["position"], camera["focal_point"]), factor)
    return dict(camera, position=add(camera["focal_point"], offset))


# --- checking what a page sends --------------------------------------------------------
class Refused(ValueError):
    """A value from a page that is not accepted; its message goes to the page."""


def number(value, low, high, name, integer=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise Refused(f"{name}: {value!r} is not a number") from None
    if not math.isfinite(value) or not low <= value <= high:
        raise Refused(f"{name}: {value!r} is outside {low:g} to {high:g}")
    if integer and value != int(value):
        raise Refused(f"{name}: {value!r} is not a whole number")
    return int(value) if integer else float(value)


def choice(value, names, name):
    if not isinstance(value, str) or value not in names:
        raise Refused(f"{name}: {value!r} is not one of {', '.join(names)}")
    return names.index(value)


class Controls:
    """The accepted controls, written as steering entries (name = numbers) to one file,
    replaced whole (written beside it, then renamed) so the adaptor never reads half."""

    def __init__(self, path):
        self.path = path
        self.entries = {}

    def set(self, name, values):
        self.update({name: values})

    def update(self, changes, removed=()):
        """Several entries in one write: the adaptor sees them at the same step."""
        for name, values in changes.items():
            self.entries[name] = [float(v) for v in values]
        for name in removed:
            self.entries.pop(name, None)
        text = "".join(f"{key} = {' '.join(repr(v) for v in vals)}\n"
                       for key, vals in sorted(self.entries.items()))
        temporary = self.path + ".new"
        with open(temporary, "w") as f:
            f.write(text)
        os.replace(temporary, self.path)


class ViewerCounter(LinkProtocol):
    """Counts the page's sockets as wslink opens and closes them: a browser that dies
    without a word is counted out when its connection drops."""

    def __init__(self, changed):
        super().__init__()
        self.changed = changed

    def onConnect(self, request, client_id):
        self.changed(+1)

    def onClose(self, client_id):
        self.changed(-1)


class Viewer:
    """The trame application: state, controls and the frames' reader."""

    def __init__(self, args):
        self.server = get_server("cvweb", client_type="vue3")
        self.state, self.ctrl = self.server.state, self.server.controller
        self.controls = Controls(args.controls)
        self.frames = Connection(args.frames)
        self.host, self.port = parse_address(args.address)
        self.token = secrets.token_urlsafe(24)
        self.loop = None
        self.newest = None
        self.lock = threading.Lock()
        self.publishing = False
        self.viewers = 0
        self.info = None      # the latest frame's header: fields, presets, defaults
        self.camera = None
        self.accepted = {}
        self.init_state()
        self.build_page()
        self.bind()

    # --- state and page ----------------------------------------------------------------
    def init_state(self):
        s = self.state
        s.trame__title = "Curvilinear Volume: live view"
        s.frame = ""
        s.step, s.sim_time, s.frame_seconds, s.frames_shown = 0, 0.0, 0.0, 0
        s.rendering, s.rendering_step, s.paused, s.viewers, s.message = False, 0, False, 0, ""
        s.fields, s.presets, s.sizes, s.parameters = [], [], SIZES, []
        s.field, s.preset, s.opacity_scale, s.color_low, s.color_high = "", "", 1.0, 0.0, 1.0
        s.shade, s.image_size, s.web_every = False, 512, 10
        s.parameter_values = {}
        s.drag = None
        # trame calls the change handlers once at start: nothing has changed then.
        for name in ("field", "preset", "opacity_scale", "color_low", "color_high", "shade",
                     "image_size", "web_every"):
            self.accepted[name] = s[name]

    def build_page(self):
        with SinglePageWithDrawerLayout(self.server) as layout:
            layout.title.set_text("Curvilinear Volume: live view")
            with layout.toolbar:
                v3.VSpacer()
                html.Span("step {{ step }} | t = {{ sim_time.toFixed(1) }} s | "
                          "frame {{ (1000 * frame_seconds).toFixed(0) }} ms | "
                          "{{ viewers }} viewer(s)", id="status", classes="mx-2")
                # A still badge, not an animation: a page that repaints continuously
                # costs its machine a fair share of a core.
                v3.VChip("rendering step {{ rendering_step }}", v_show="rendering",
                         id="progress", color="primary", size="small", classes="mx-2")
            with layout.drawer:
                self.build_controls()
            with layout.content:
                with html.Div(style="display: flex; justify-content: center; padding: 8px"):
                    html.Img(
                        id="frame", src=("frame",), draggable="false",
                        style="cursor: grab; user-select: none",
                        mousedown="drag = [$event.clientX, $event.clientY]",
                        mouseup="drag && trigger('orbit', [$event.clientX - drag[0], "
                                "$event.clientY - drag[1]]); drag = null",
                        mouseleave="drag = null",
                        wheel="$event.preventDefault(); trigger('zoom', [$event.deltaY])")

    def build_controls(self):
        with v3.VContainer(classes="pa-2"):
            v3.VAlert(v_if="message", text=("message",), type="warning", density="compact",
                      id="message", closable=True)
            with v3.VRow(dense=True, classes="ma-0"):
                v3.VBtn("Pause", id="pause", click="trigger('pause', [!paused])",
                        v_if="!paused", size="small", classes="mr-1")
                v3.VBtn("Resume", id="resume", click="trigger('pause', [false])",
                        v_if="paused", size="small", classes="mr-1")
                v3.VBtn("Step", id="single", click="trigger('single_step', [])",
                        disabled=("!paused",), size="small", classes="mr-1")
                v3.VBtn("Reset camera", id="reset", click="trigger('reset_camera', [])",
                        size="small")
            v3.VSelect(label="Field", v_model=("field",), items=("fields",), id="field",
                       density="compact", classes="mt-3")
            v3.VSelect(label="Colours", v_model=("preset",), items=("presets",), id="preset",
                       density="compact")
            v3.VSlider(label="Opacity x", v_model=("opacity_scale",), min=0.1, max=10,
                       step=0.1, thumb_label=True, id="opacity", density="compact")
            with v3.VRow(dense=True, classes="ma-0"):
                v3.VTextField(label="Range from", v_model_number=("color_low",), type="number",
                              id="color_low", density="compact", classes="mr-1")
                v3.VTextField(label="to", v_model_number=("color_high",), type="number",
                              id="color_high", density="compact")
            v3.VSwitch(label="Shading", v_model=("shade",), id="shade", density="compact",
                       hide_details=True)
            v3.VSelect(label="Image size", v_model=("image_size",), items=("sizes",),
                       id="size", density="compact")
            v3.VTextField(label="Frame every N steps", v_model_number=("web_every",),
                          type="number", id="every", density="compact")
            html.Div("Simulation", classes="text-subtitle-2 mt-2")
            v3.VTextField(
                v_for="p in parameters", key=("p[0]",), label=("p[4]",),
                model_value=("parameter_values[p[0]]",), type="number", step="any",
                id=("'parameter_' + p[0]",), density="compact",
                change="trigger('parameter', [p[0], $event.target.value])")

    # --- controls ----------------------------------------------------------------------
    def bind(self):
        self.ctrl.add("on_server_bind")(self.guard)
        self.ctrl.add("on_server_ready")(self.ready)
        for name in ("orbit", "zoom", "reset_camera", "pause", "single_step", "parameter"):
            self.ctrl.trigger(name)(self.checked(getattr(self, "on_" + name)))
        for name in ("field", "preset", "opacity_scale", "color_low", "color_high", "shade",
                     "image_size", "web_every"):
            self.state.change(name)(self.checked(getattr(self, "on_" + name), name))

    def checked(self, handler, name=None):
        """Runs a control's handler; a refused value leaves everything as it was (the
        widget goes back to the accepted value) and tells the page why."""

        def run(*args, **kwargs):
            try:
                if name is None:
                    handler(*args)
                elif self.state[name] != self.accepted.get(name):
                    handler(self.state[name])
                    self.accepted[name] = self.state[name]
                    self.state.message = ""
            except Refused as refusal:
                print(f"web: refused a control: {refusal}", flush=True)
                self.state.message = str(refusal)
                if name is not None and name in self.accepted:
                    self.state[name] = self.accepted[name]
            except (TypeError, ValueError, KeyError) as error:
                print(f"web: refused a malformed control: {error!r}", flush=True)
                self.state.message = "malformed control"

        return run

    def need_frame(self):
        if self.info is None:
            raise Refused("no frame yet: the controls open with the first frame")

    def on_orbit(self, dx, dy):
        self.need_frame()
        self.set_camera(orbit(self.camera, number(dx, -1e4, 1e4, "drag x"),
                              number(dy, -1e4, 1e4, "drag y")))

    def on_zoom(self, delta):
        self.need_frame()
        self.set_camera(zoom(self.camera, number(delta, -1e4, 1e4, "wheel")))

    def on_reset_camera(self):
        self.need_frame()
        self.set_camera(self.info["default_camera"])

    def set_camera(self, camera):
        self.camera = camera
        changes = {"web_camera_" + key: camera[key]
                   for key in ("position", "focal_point", "view_up")}
        self.controls.update(dict(changes, web_camera_view_angle=[camera["view_angle"]]))

    def resumes(self):
        return [self.controls.entries.get("resumes", [0])[0] + 1]

    def on_pause(self, paused):
        """Pause: the run holds after its current step. Resume: a held run goes on."""
        if not isinstance(paused, bool):
            raise Refused(f"pause: {paused!r} is not true or false")
        if paused:
            self.controls.set("paused", [1])
        else:
            self.controls.update({"paused": [0], "resumes": self.resumes()})

    def on_single_step(self):
        """One step more, then the run holds again."""
        if not self.state.paused:
            raise Refused("single step: the run is not paused")
        self.controls.update({"paused": [0], "web_pause_at_step": [self.state.step + 1],
                              "resumes": self.resumes()})

    def on_parameter(self, name, value):
        known = {p[0]: p for p in self.state.parameters}
        if not isinstance(name, str) or name not in known:
            raise Refused(f"parameter: {name!r} is not one of {', '.join(known)}")
        _, low, high, _, label = known[name]
        accepted = number(value, low, high, label)
        self.controls.set(name, [accepted])
        self.state.parameter_values = dict(self.state.parameter_values, **{name: accepted})

    def on_field(self, value):
        self.need_frame()
        # A new field starts with its own range (the script's default for it).
        self.controls.update({"web_field": [choice(value, self.info["fields"], "field")]},
                             removed=["web_color_range"])

    def on_preset(self, value):
        self.need_frame()
        self.controls.set("web_tf_preset", [choice(value, self.info["presets"], "colours")])

    def on_opacity_scale(self, value):
        self.controls.set("web_opacity_scale", [number(value, 0.01, 100, "opacity scale")])

    def on_color_low(self, value):
        self.set_range(number(value, -1e30, 1e30, "range from"), self.state.color_high)

    def on_color_high(self, value):
        self.set_range(self.state.color_low, number(value, -1e30, 1e30, "range to"))

    def set_range(self, low, high):
        low, high = number(low, -1e30, 1e30, "range from"), number(high, -1e30, 1e30, "range to")
        if not low < high:
            raise Refused(f"colour range: {low:g} is not below {high:g}")
        self.controls.set("web_color_range", [low, high])

    def on_shade(self, value):
        if not isinstance(value, bool):
            raise Refused(f"shading: {value!r} is not on or off")
        self.controls.set("web_shade", [int(value)])

    def on_image_size(self, value):
        if value not in SIZES or isinstance(value, bool):
            raise Refused(f"image size: {value!r} is not one of {SIZES}")
        self.controls.set("web_image_size", [value, value])

    def on_web_every(self, value):
        self.controls.set("web_every", [number(value, 1, 100000, "frame every", integer=True)])

    # --- viewers and access --------------------------------------------------------------
    def count_viewers(self, change):
        self.viewers = max(0, self.viewers + change)
        print(f"web: {self.viewers} viewer(s)", flush=True)
        with self.state:
            self.state.viewers = self.viewers
        if self.viewers == 0 and self.state.paused:
            # Nobody is left to resume: the run goes on.
            self.on_pause(False)
            print("web: the last viewer left a paused run: resumed", flush=True)

    def guard(self, wslink_server):
        """Refuses the page and its socket without the token (before trame and wslink see
        the request)."""
        secret = self.server.protocol.secret if self.server.protocol else self.token

        @web.middleware
        async def token_required(request, handler):
            if request.path in PAGES or request.path.startswith("/ws"):
                given = request.query.get(auth.SECRET_PARAM)
                if not (auth.check_secret(secret, given)
                        or auth.check_cookie(secret, request.headers, self.server.port)):
                    print(f"web: refused {request.method} {request.path} from {request.remote}:"
                          f" {'wrong' if given else 'missing'} token", flush=True)
                    raise web.HTTPForbidden(text="access token missing or wrong\n")
            return await handler(request)

        wslink_server.app.middlewares.insert(0, token_required)
        self.server.protocol.registerLinkProtocol(ViewerCounter(self.count_viewers))

    def ready(self, **_):
        self.loop = asyncio.get_event_loop()
        print(f"web: page at http://{self.host}:{self.server.port}/?{auth.SECRET_PARAM}="
              f"{self.token}", flush=True)
        threading.Thread(target=self.read_frames, daemon=True).start()

    # --- frames ------------------------------------------------------------------------
    def read_frames(self):
        """Drains the socket from the simulation; keeps only the newest frame. Stops the
        server when the run closes its end (or sends what cannot be read)."""
        try:
            self.drain()
        finally:
            print("web: the run ended; stopping the page's server", flush=True)
            self.loop.call_soon_threadsafe(lambda: asyncio.ensure_future(self.server.stop()))
            # Whatever the pages still hold open: the server does not outlive its run.
            threading.Timer(STOP_SECONDS, os._exit, (0,)).start()

    def drain(self):
        while True:
            try:
                message = self.frames.recv_bytes()
            except (EOFError, OSError):
                return
            header, _, payload = message.partition(b"\n")
            header = json.loads(header)
            if header["type"] == "rendering":
                self.loop.call_soon_threadsafe(self.show_rendering, header["step"])
                continue
            with self.lock:
                self.newest = (header, payload)
                if self.publishing:
                    continue
                self.publishing = True
            self.loop.call_soon_threadsafe(self.publish)

    def show_rendering(self, step):
        with self.state:
            self.state.rendering, self.state.rendering_step = True, step

    def publish(self):
        with self.lock:
            header, payload = self.newest
            self.publishing = False
        first = self.info is None
        self.info = header
        s = self.state
        with s:
            s.frame = "data:image/png;base64," + base64.b64encode(payload).decode()
            s.step, s.sim_time, s.frame_seconds = header["step"], header["time"], header["seconds"]
            s.frames_shown += 1
            s.rendering = False
            s.camera = header["settings"]["camera"]
            s.settings = header["settings"]
            s.paused = bool((header["steering"].get("web_held") or [0])[0])
            # The range the frame was made with (a new field brings its own).
            s.color_low, s.color_high = header["settings"]["color_range"]
            self.accepted.update(color_low=s.color_low, color_high=s.color_high)
            if first:
                self.adopt(header)

    def adopt(self, header):
        """The first frame tells what the controls offer and where they start."""
        s, settings = self.state, header["settings"]
        self.camera = settings["camera"]
        s.fields, s.presets, s.parameters = header["fields"], header["presets"], \
            header["parameters"]
        s.field, s.preset = settings["field"], settings["preset"]
        s.opacity_scale, s.shade = settings["opacity_scale"], bool(settings["shade"])
        s.color_low, s.color_high = settings["color_range"]
        s.image_size = settings["size"][0]
        steered = header["steering"]
        s.parameter_values = {p[0]: (steered.get(p[0]) or [p[3]])[0] for p in s.parameters}
        s.web_every = int((steered.get("web_every") or [10])[0])
        for name in ("field", "preset", "opacity_scale", "color_low", "color_high", "shade",
                     "image_size", "web_every"):
            self.accepted[name] = s[name]

    def start(self):
        # The token goes to trame in a file only this user can read (a command line is
        # visible to every user of the node).
        key_file = os.path.join(os.path.dirname(self.controls.path), "token")
        with open(os.open(key_file, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), "w") as f:
            f.write(self.token)
        sys.argv = sys.argv[:1] + ["--authKeyFile", key_file, "--server"]
        try:
            # timeout 0: no shutdown while nobody watches, the run may be long.
            self.server.start(host=self.host, port=self.port, open_browser=False,
                              show_connection_info=False, timeout=0, disable_logging=True)
        finally:
            os.remove(key_file)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--address", required=True)
    parser.add_argument("--controls", required=True)
    parser.add_argument("--frames", type=int, required=True)
    args = parser.parse_args()
    # trame reads the command line too: it gets only what it needs (Viewer.start).
    sys.argv = sys.argv[:1]
    Viewer(args).start()


if __name__ == "__main__":
    main()
