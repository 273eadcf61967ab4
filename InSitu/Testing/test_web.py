# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Browser tests of the web view (cvplume --web), in headless Chromium (Debian's) driven by
playwright. Each case starts a run held after step 1 by its steering file (paused = 1), so
that the browsers are there before the frames they look for; the page resumes it.

  viewers   access: the page and its socket without the token or with a wrong one are
            refused (and logged), with it the page loads; frames arrive by push and change
            as steps advance, with a progress badge while one renders; held at step 100,
            two browsers show the same frame, equal to the run's own PNG of that step;
            pause in one browser, resume in the other; a third browser, stalled
            (stopped) and then killed mid-run, leaves the run going on and finishing
            normally with all its images.
  controls  held at step 40: an out-of-range value and malformed messages change nothing
            (a message in the page, nothing re-rendered); a drag re-renders the step
            with a new camera, and that image equals cvrender's for the camera on the
            grid the run dumped; Reset camera gives the original view back and the same
            drag the same image; a colour range the wrong way round is refused; an
            opacity change, the colour range, the preset, the field, shading and the
            image size each show in the next frame; the emission rate and the frame
            interval set in the page reach the run (its log and summary), and the
            emission shows in the run's image of step 42; single step and resume.
  mpi       2 ranks: only rank 0 serves, and the page's frame is the composited image of
            both ranks (equal to the 1-rank baseline and to the run's PNG of that step).

Environment (CMake sets it): CVPLUME, CVRENDER, MPIEXEC, CURVILINEAR_WEB_PYTHON (the
trame virtual environment, which has playwright), CHROMIUM, CURVILINEAR_SOURCE.
Exit 125 (skipped, with the reason) without a display, Chromium or playwright.
"""
import base64
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CURVILINEAR_SOURCE", ""), "Testing", "ParaView"))
import cvparaview as cv  # noqa: E402  (image helpers shared with the ParaView tests)

SCENE = os.path.join(HERE, "..", "Scripts", "plume_view.json")
SIZE = 256
TIMEOUT_S = 150
#: Every run started, ended at exit whatever happened (a failed check leaves it held).
RUNS = []


def import_playwright():
    """playwright from the trame virtual environment (scripts/setup.sh)."""
    python = os.environ.get("CURVILINEAR_WEB_PYTHON", "")
    if not os.path.isfile(python):
        cv.skip(f"no trame virtual environment at {python!r} (run scripts/setup.sh)")
    done = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True)
    sys.path.append(done.stdout.strip())
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        cv.skip("playwright is not installed in the trame virtual environment")
    return sync_playwright


class Run:
    """cvplume --web in the background; its output collected line by line."""

    def __init__(self, folder, ranks=1, steps=300, every=100, extra=(), steering="",
                 size=SIZE):
        executable = os.environ.get("CVPLUME", "")
        if not os.path.isfile(executable):
            cv.skip("cvplume not built")
        self.folder = folder
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            self.port = probe.getsockname()[1]
        steering_file = os.path.join(folder, "steering.txt")
        with open(steering_file, "w") as f:
            f.write("paused = 1   # until the page resumes the run\npause_timeout = 100\n"
                    + steering)
        self.summary = os.path.join(folder, "summary.json")
        prefix = []
        if ranks > 1:
            prefix = [os.environ.get("MPIEXEC", ""), "--allow-run-as-root", "--oversubscribe",
                      "-np", str(ranks)]
            if not os.path.isfile(prefix[0]):
                cv.skip("no mpiexec")
        command = prefix + [executable, "--steps", str(steps), "--every", str(every), "--size",
                            str(size), str(size), "--output", folder, "--steering", steering_file,
                            "--summary", self.summary, "--web", f"127.0.0.1:{self.port}",
                            *extra]
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, text=True)
        RUNS.append(self.process)
        self.lines = []
        self.reader = threading.Thread(target=self.read, daemon=True)
        self.reader.start()
        self.url = re.search(r"http://\S+", self.wait_for("web: page at")).group(0)

    def read(self):
        for line in self.process.stdout:
            self.lines.append(line)

    def log(self):
        return "".join(self.lines)

    def wait_for(self, text, timeout=60, after=0):
        """The first line from line `after` on that holds the text."""
        start = time.time()
        while time.time() - start < timeout:
            for line in self.lines[after:]:
                if text in line:
                    return line
            if self.process.poll() is not None and not self.reader.is_alive():
                break
            time.sleep(0.1)
        print(self.log()[-4000:], flush=True)
        cv.check(False, f"the run never printed {text!r}")

    def finish(self):
        try:
            self.process.wait(timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            cv.check(False, "the run did not finish")
        self.reader.join(timeout=10)
        print(self.log()[-3000:], flush=True)
        cv.check(self.process.returncode == 0, f"cvplume failed ({self.process.returncode})")
        with open(self.summary) as f:
            return json.load(f)


def chromium():
    path = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    if not os.path.isfile(path):
        cv.skip(f"no Chromium at {path!r} (Debian's chromium package, scripts/setup.sh)")
    return path


def launch(playwright):
    return playwright.chromium.launch(executable_path=chromium(), args=["--no-sandbox"])


def open_page(browser, url):
    page = browser.new_context(viewport={"width": 1100, "height": 700}).new_page()
    page.goto(url)
    page.wait_for_selector("#status", timeout=30000)
    return page


def state(page, name):
    return page.evaluate(f"window.trame.state.get({name!r})")


def wait_state(page, condition, timeout=60):
    """Waits until the JavaScript condition on the page's trame state holds."""
    page.wait_for_function(f"(() => {{ const s = window.trame.state.state; return {condition}; }})()",
                           timeout=timeout * 1000)


def frame(page, folder, name):
    """The page's current frame, as RGB in [0, 1] (cv.read_png)."""
    source = page.get_attribute("#frame", "src")
    cv.check(source and source.startswith("data:image/png;base64,"), "the page shows no frame")
    path = os.path.join(folder, name)
    with open(path, "wb") as f:
        f.write(base64.b64decode(source.split(",", 1)[1]))
    return cv.read_png(path)


def status(url):
    try:
        with urllib.request.urlopen(url, timeout=10) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def background():
    with open(SCENE) as f:
        return json.load(f)["image"]["background"]


def case_viewers(folder, sync_playwright):
    run = Run(folder, steering="web_pause_at_step = 100\n")
    base = run.url.split("?")[0]
    cv.check(status(base) == 403, "the page was served without the token")
    cv.check(status(base + "?secret=wrong") == 403, "the page was served with a wrong token")
    cv.check(status(base + "ws") == 403, "the socket was opened without the token")
    run.wait_for("missing token")
    run.wait_for("wrong token")
    with sync_playwright() as p:
        first = open_page(launch(p), run.url)
        cv.check(first.title() != "" and status(run.url) == 200, "the page did not load")
        wait_state(first, "s.paused")
        first.click("#resume")
        wait_state(first, "s.step >= 10 && s.frame")
        source = first.get_attribute("#frame", "src")
        image_a = frame(first, folder, "a.png")
        first.wait_for_function("old => document.querySelector('#frame').src !== old",
                                arg=source, timeout=60000)
        image_b = frame(first, folder, "b.png")
        largest, _ = cv.difference(image_a, image_b, "two frames in turn")
        cv.check(largest > 5, "the frame did not change as the steps advanced")
        # A viewer that connects late gets the newest frame at once.
        second = open_page(launch(p), run.url)
        wait_state(second, "s.frame", timeout=5)
        run.wait_for("web: 2 viewer(s)")
        # Held at step 100 (steering): both show the same frame, the run's PNG of it.
        wait_state(first, "s.step == 100 && s.paused")
        wait_state(second, "s.step == 100 && s.paused", timeout=5)
        shared = frame(second, folder, "second.png")
        largest, _ = cv.difference(frame(first, folder, "first.png"), shared, "two browsers")
        cv.check(largest == 0, "two browsers show different frames of the same step")
        largest, _ = cv.difference(shared, cv.read_png(os.path.join(folder, "plume_000100.png")),
                                   "the page against the run's PNG of step 100")
        cv.check(largest <= 2, "the page's frame differs from the run's image of the same step")
        second.click("#resume")
        run.wait_for("web: resumed after step 100")
        # The progress indicator while a frame renders.
        first.wait_for_selector("#progress", state="visible", timeout=60000)
        # Pause in one browser, resume in the other: the run holds, both pages say so.
        seen = len(run.lines)
        first.click("#pause")
        held = int(re.search(r"after step (\d+)", run.wait_for("web: paused", after=seen)).group(1))
        wait_state(second, f"s.paused && s.step == {held}")
        second.click("#resume")
        run.wait_for(f"web: resumed after step {held}", after=seen)
        # A third browser, killed without closing anything.
        killed = subprocess.Popen([chromium(), "--headless", "--no-sandbox", "--disable-gpu",
                                   f"--user-data-dir={folder}/profile", run.url],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                  start_new_session=True)
        run.wait_for("web: 3 viewer(s)")
        seen = len(run.lines)
        # Stalled first (all its processes stopped, its socket unread): the run goes on.
        os.killpg(killed.pid, signal.SIGSTOP)
        step = state(first, "step")
        wait_state(first, f"s.step >= {step + 20}")
        # Then killed, all its processes at once (the network service holds the socket).
        os.killpg(killed.pid, signal.SIGKILL)
        killed.wait()
        run.wait_for("web: 2 viewer(s)", after=seen)
        summary = run.finish()
    for s in (100, 200, 300):
        cv.check(os.path.isfile(os.path.join(folder, f"plume_{s:06d}.png")),
                 f"image of step {s} missing")
    cv.check(summary["failures"] == 0 and summary["steps"] == 300, "the run did not end well")


def case_controls(folder, sync_playwright):
    dump = os.path.join(folder, "step40.vts")
    # Held after step 1 (until the page resumes) and again after step 40, which has a
    # frame; the run's grid of step 40 dumped.
    run = Run(folder, steps=42, every=42, extra=["--dump", "40", dump],
              steering="web_every = 40\nweb_pause_at_step = 40\n")
    with sync_playwright() as p:
        page = open_page(launch(p), run.url)
        wait_state(page, "s.paused")
        page.click("#resume")
        run.wait_for("web: paused after step 40")
        # Held after step 40: each change now renders step 40 again.
        wait_state(page, "s.frame && s.step == 40 && s.paused")
        time.sleep(1.0)
        shown = state(page, "frames_shown")
        original = frame(page, folder, "original.png")
        # Out of range, not a number, unknown name, garbage on the socket: nothing changes.
        page.evaluate("window.trame.state.set('opacity_scale', 1e9)")
        page.wait_for_selector("#message", timeout=10000)
        cv.check("outside" in page.inner_text("#message"), "no message for an out-of-range value")
        page.evaluate("window.trame.trigger('orbit', ['x', null])")
        page.evaluate("window.trame.trigger('parameter', ['rm -rf', 1])")
        page.evaluate("window.trame.trigger('no_such_control', [])")
        page.evaluate("""(() => { const ws = new WebSocket(location.origin.replace('http', 'ws')
                         + '/ws'); ws.onopen = () => { ws.send('garbage'); ws.send(new
                         Uint8Array([1, 2, 3, 255])); ws.close(); }; })()""")
        time.sleep(3.0)
        cv.check(state(page, "frames_shown") == shown, "a refused value re-rendered the step")
        cv.check(state(page, "opacity_scale") == 1, "the out-of-range value was kept")
        log = run.log()
        cv.check(re.search(r"refused a control: opacity scale: 1e\+?0?9|1000000000", log),
                 "the out-of-range value was not logged")
        cv.check("steering: after step 40 web_opacity_scale" not in log,
                 "a refused value reached the steering channel")
        # A drag: the step again, seen from elsewhere.
        box = page.locator("#frame").bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 60, y + 20, steps=5)
        page.mouse.up()
        wait_state(page, f"s.frames_shown > {shown}")
        run.wait_for("steering: after step 40 web_camera_position")
        dragged = frame(page, folder, "dragged.png")
        camera = state(page, "camera")
        shown = state(page, "frames_shown")
        print("camera after the drag:", camera, flush=True)
        largest, _ = cv.difference(original, dragged, "before and after the drag")
        cv.check(largest > 20, "the drag did not change the image")
        # Reset camera: the original view again; then the same drag as before.
        page.click("#reset")
        wait_state(page, f"s.frames_shown > {shown}")
        shown = state(page, "frames_shown")
        largest, _ = cv.difference(original, frame(page, folder, "reset.png"), "after a reset")
        cv.check(largest == 0, "Reset camera does not give the original view back")
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 60, y + 20, steps=5)
        page.mouse.up()
        wait_state(page, f"s.frames_shown > {shown}")
        shown = state(page, "frames_shown")
        largest, _ = cv.difference(dragged, frame(page, folder, "again.png"), "the same drag")
        cv.check(largest == 0, "the same drag from the reset view gives another image")
        # A colour range whose low end is not below its high end: refused.
        page.evaluate("window.trame.state.set('color_low', 2)")
        page.wait_for_function("document.querySelector('#message') && document.querySelector"
                               "('#message').innerText.includes('is not below')", timeout=10000)
        time.sleep(2.0)
        cv.check(state(page, "frames_shown") == shown, "a refused range re-rendered the step")
        # The transfer function: three times the opacity.
        page.evaluate("window.trame.state.set('opacity_scale', 3)")
        wait_state(page, f"s.frames_shown > {shown}")
        shown = state(page, "frames_shown")
        brighter = frame(page, folder, "opacity.png")
        run.wait_for("steering: after step 40 web_opacity_scale = 3")
        cv.check(cv.covered(brighter, background()) > cv.covered(dragged, background()),
                 "three times the opacity does not show in the next frame")
        # The other view controls: each shows in the next frame.
        for name, value, what in (("color_high", 0.5, "the colour range"),
                                  ("preset", "Inferno (matplotlib)", "the colour preset"),
                                  ("field", "height", "the field shown"),
                                  ("shade", True, "shading"),
                                  ("image_size", 384, "the image size")):
            before = frame(page, folder, "before.png")
            page.evaluate(f"window.trame.state.set({name!r}, {json.dumps(value)})")
            wait_state(page, f"s.frames_shown > {shown}")
            shown = state(page, "frames_shown")
            after = frame(page, folder, "after.png")
            changed = after.shape != before.shape or cv.difference(before, after, what)[0] > 20
            cv.check(changed, f"{what} does not show in the next frame")
        cv.check(frame(page, folder, "size.png").shape[:2] == (384, 384), "not 384 x 384")
        # Images every N steps: through the steering channel too (log and summary).
        page.evaluate("window.trame.state.set('web_every', 5)")
        run.wait_for("steering: after step 40 web_every = 5")
        # The simulation's own parameter, then one step, then resume.
        page.fill("#parameter_emission_rate", "5")
        page.press("#parameter_emission_rate", "Enter")
        run.wait_for("steering: after step 40 emission_rate = 5")
        page.click("#single")
        run.wait_for("web: paused after step 41")
        wait_state(page, "s.step == 41 && s.paused")
        page.click("#resume")
        summary = run.finish()
    log = run.log()
    cv.check("steering: after step 40 emission_rate 1 -> 5" in log,
             "the simulation did not take the emission rate from the page")
    cv.check([40, "emission_rate", 5] in summary["steering_changes"],
             "the summary does not record the page's emission rate")
    cv.check([40, "web_opacity_scale", 3] in summary["steering_changes"],
             "the summary does not record the page's opacity")
    cv.check([40, "web_every", 5] in summary["steering_changes"],
             "the summary does not record the page's frame interval")
    # The emission rate shows in the run's own image of step 42 (the page's view controls
    # steer the page's view only): brighter than an unsteered run's near the source.
    unsteered = os.path.join(folder, "unsteered")
    os.mkdir(unsteered)
    done = cv.run_with_display([os.environ["CVPLUME"], "--steps", "42", "--every", "42",
                                "--size", str(SIZE), str(SIZE), "--output", unsteered],
                               dict(os.environ), TIMEOUT_S, "cvplume")
    cv.check(done.returncode == 0, f"the unsteered run failed: {done.stdout[-2000:]}")
    steered = cv.read_png(os.path.join(folder, "plume_000042.png"))
    plain = cv.read_png(os.path.join(unsteered, "plume_000042.png"))
    brighter = int(((steered - plain).sum(axis=2) > 10 / 255).sum())
    print(f"step 42: {brighter} pixels brighter than unsteered by more than 10/255", flush=True)
    cv.check(brighter > 50, "the page's emission rate does not show in the next images")
    with open(SCENE) as f:
        scene = json.load(f)
    scene["data"]["file"] = dump
    scene["camera"] = camera
    reference = cv.cvrender(scene, (SIZE, SIZE))
    largest, rmse = cv.difference(dragged, reference, "the dragged frame against cvrender")
    cv.check(largest <= 2.0 and rmse <= 0.6, "the frame after the drag differs from cvrender's")


def case_mpi(folder, sync_playwright):
    # By step 120 the plume reaches well into the second rank's block.
    run = Run(folder, ranks=2, steps=120, every=120, size=320,
              steering="web_every = 40\nweb_pause_at_step = 120\n")
    cv.check(len(re.findall("web: page at", run.log())) == 1, "more than one rank serves")
    with sync_playwright() as p:
        page = open_page(launch(p), run.url)
        wait_state(page, "s.paused")
        page.click("#resume")
        wait_state(page, "s.step == 120 && s.paused")
        image = frame(page, folder, "page.png")
        page.click("#resume")
        summary = run.finish()
    cv.check(summary["ranks"] == 2, "not run on 2 ranks")
    cv.check(len(re.findall("web: page at", run.log())) == 1, "more than one rank served")
    # The page against the run's own PNG (2 ranks) and the 1-rank baseline of that step
    # (test_insitu.py's): a rank's part missing from the composite would differ everywhere
    # it covers. The web view's own render differs from the PNG extractor's by a few
    # levels on a few pixels at the plume's edge with 2 ranks (not with 1).
    for name, other in (("the run's PNG", os.path.join(folder, "plume_000120.png")),
                        ("the 1-rank baseline", os.path.join(HERE, "Baseline",
                                                             "plume_000120.png"))):
        other = cv.read_png(other)
        _, rmse = cv.difference(image, other, f"2-rank page against {name}")
        off = int((abs(image - other).max(axis=2) > 2 / 255).sum())
        print(f"{off} pixels differ by more than 2/255", flush=True)
        cv.check(rmse <= 0.5 and off <= 0.002 * image.shape[0] * image.shape[1],
                 f"the page's frame is not the composited image of both ranks ({name})")
    cv.check(cv.covered(image, background()) > 1500, "the page's frame shows no plume")


def main():
    case = sys.argv[1]
    if not os.environ.get("DISPLAY"):
        cv.skip("no display (run under xvfb-run)")
    chromium()
    sync_playwright = import_playwright()
    try:
        with tempfile.TemporaryDirectory(prefix=f"web-{case}-") as folder:
            globals()["case_" + case](folder, sync_playwright)
    finally:
        for process in RUNS:
            if process.poll() is None:
                # SIGTERM first: mpiexec passes it on to its ranks.
                process.terminate()
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
    print("PASS", flush=True)


if __name__ == "__main__":
    main()
