# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The web view's cost and responsiveness (issue 14), in one repeatable command:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" .venv-web/bin/python \\
        Benchmarks/web_benchmark.py --build build

Runs cvplume (67 x 47 x 37, 512 x 512 images) without the web view, then with it and 0, 1
and 4 viewers (pages in headless Chromium), and prints:

  - the in-situ cost per step and per web frame (cv_insitu_execute, from the run's
    summary; the first step, where Catalyst imports its scripts and the run waits for
    its viewers, is left out), and the ratio to the run with the web view and no viewer;
  - the frames per second each viewer received, and the most the run gives (a frame
    every step);
  - the CPU seconds the page's server and the browsers used meanwhile (on the same 2
    cores as the run here; on a cluster the browsers are on the user's laptop);
  - the latency from a control change in a page (opacity) to the first frame made with
    it, against the goal: one frame interval plus one render.

Needs the trame virtual environment (scripts/setup.sh) and Debian's chromium.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time

from playwright.sync_api import sync_playwright

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 512
TICKS = os.sysconf("SC_CLK_TCK")


def cpu_seconds(word):
    """CPU seconds (user + system) used so far by the processes whose command line holds
    `word`: where the time goes besides the run (the page's server, the browsers)."""
    total = 0
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if word.encode() not in f.read():
                    continue
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            total += int(fields[11]) + int(fields[12])
        except OSError:
            continue
    return total / TICKS


class Run:
    """cvplume held after step 1 (steering: paused = 1) until released."""

    def __init__(self, build, folder, steps, web_every, web=True):
        self.folder = folder
        self.steering = os.path.join(folder, "steering.txt")
        with open(self.steering, "w") as f:
            f.write(f"paused = {int(web)}\npause_timeout = 120\nweb_every = {web_every}\n")
        self.summary = os.path.join(folder, "summary.json")
        command = [os.path.join(build, "bin", "cvplume"), "--steps", str(steps), "--every",
                   "50", "--size", str(SIZE), str(SIZE), "--output", folder, "--steering",
                   self.steering, "--summary", self.summary]
        if web:
            command += ["--web", "127.0.0.1:0"]
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, text=True)
        self.lines = []
        threading.Thread(target=self.read, daemon=True).start()
        self.url = re.search(r"http://\S+", self.wait_for("web: page at")).group(0) \
            if web else None

    def read(self):
        for line in self.process.stdout:
            self.lines.append(line)

    def wait_for(self, text, timeout=120):
        start = time.time()
        while time.time() - start < timeout:
            for line in list(self.lines):
                if text in line:
                    return line
            if self.process.poll() is not None:
                time.sleep(0.5)
                break
            time.sleep(0.05)
        sys.exit(f"web_benchmark: the run never printed {text!r}:\n" + "".join(self.lines[-30:]))

    def release(self):
        """Resumes the held run through its steering file (no page needed)."""
        with open(self.steering, "a") as f:
            f.write("paused = 0\n")

    def finish(self):
        self.process.wait(timeout=600)
        if self.process.returncode != 0:
            sys.exit("web_benchmark: cvplume failed:\n" + "".join(self.lines[-30:]))
        with open(self.summary) as f:
            return json.load(f)


def costs(summary, web_every):
    """In-situ seconds per step and the median per web frame, step 1 left out."""
    steps = dict((int(s), c) for s, c in summary["catalyst_step_s"])
    first = steps.pop(1, 0.0)
    per_step = (summary["insitu_s"] - first) / (summary["steps"] - 1)
    frames = [c for s, c in steps.items() if s % web_every == 0 and s % 50 != 0]
    return per_step, statistics.median(frames) if frames else float("nan")


#: Installed in each page: the times at which the frame changed, recorded by the page
#: itself, so that measuring costs the run nothing while it goes on.
COUNT_FRAMES = """(() => { window.frameTimes = [];
  new MutationObserver(() => window.frameTimes.push(performance.now()))
    .observe(document.querySelector('#frame'), {attributes: true,
                                               attributeFilter: ['src']}); })()"""


def open_pages(browser, url, count):
    pages = []
    for _ in range(count):
        page = browser.new_context().new_page()
        page.goto(url)
        page.wait_for_selector("#frame", timeout=60000)
        page.evaluate(COUNT_FRAMES)
        pages.append(page)
    return pages


def measure(build, viewers, steps, web_every, browser):
    """Runs cvplume with that many viewers (None: without the web view); returns its
    summary and the frames per second each viewer received."""
    with tempfile.TemporaryDirectory(prefix="web-bench-") as folder:
        run = Run(build, folder, steps, web_every, web=viewers is not None)
        pages = open_pages(browser, run.url, viewers or 0)
        chrome_before = cpu_seconds("chrom")
        if run.url:
            run.wait_for("web: paused after step 1")
        run.release()
        server = browsers = 0.0
        while run.process.poll() is None:
            # Sampled while they run: the server's process ends with the run.
            server = max(server, cpu_seconds("web_server.py"))
            browsers = max(browsers, cpu_seconds("chrom") - chrome_before)
            time.sleep(0.5)
        fps = []
        for page in pages:
            times = page.evaluate("window.frameTimes")
            if len(times) > 2:
                fps.append((len(times) - 1) / ((times[-1] - times[0]) / 1000.0))
            page.context.close()
        summary = run.finish()
    return summary, fps, server, browsers


def latency(build, browser, web_every, repeats=3):
    """Seconds from an opacity change in the page to the first frame made with it."""
    with tempfile.TemporaryDirectory(prefix="web-bench-") as folder:
        run = Run(build, folder, 2000, web_every)
        page = open_pages(browser, run.url, 1)[0]
        run.wait_for("web: paused after step 1")
        run.release()
        page.wait_for_function("window.trame.state.get('frames_shown') > 2", timeout=120000)
        results, intervals, renders = [], [], []
        for n in range(repeats):
            value = 2.0 + n
            start = time.time()
            page.evaluate(f"window.trame.state.set('opacity_scale', {value})")
            page.wait_for_function(
                f"(window.trame.state.get('settings') || {{}}).opacity_scale == {value}",
                timeout=120000, polling=10)
            results.append(time.time() - start)
            renders.append(page.evaluate("window.trame.state.get('frame_seconds')"))
            # The interval between two frames, seen from the page.
            shown = page.evaluate("window.trame.state.get('frames_shown')")
            t0 = time.time()
            page.wait_for_function(f"window.trame.state.get('frames_shown') > {shown}",
                                   timeout=120000, polling=10)
            intervals.append(time.time() - t0)
        run.process.kill()
        run.process.wait()
    return results, intervals, renders


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(HERE, "..", "build"))
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--web-every", type=int, default=10)
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--browser-nice", type=int, default=19,
                        help="niceness of the browsers (default 19: they stand in for the "
                             "user's laptop and take only CPU the run leaves; 0: compete)")
    args = parser.parse_args()
    print(f"cvplume 67 x 47 x 37, {args.steps} steps, web frame every {args.web_every} steps"
          f" and a PNG every 50, {SIZE} x {SIZE}", flush=True)
    with sync_playwright() as p:
        with tempfile.TemporaryDirectory(prefix="web-bench-browser-") as folder:
            wrapper = os.path.join(folder, "chromium")
            with open(wrapper, "w") as f:
                f.write(f"#!/bin/sh\nexec nice -n {args.browser_nice} {args.chromium} \"$@\"\n")
            os.chmod(wrapper, 0o755)
            browser = p.chromium.launch(executable_path=wrapper, args=["--no-sandbox"])
            run_all(args, browser)
            browser.close()


def run_all(args, browser):
    """The measurements, printed as they come."""
    rows = []
    for viewers in (None, 0, 1, 4):
        summary, fps, server, browsers = measure(args.build, viewers, args.steps,
                                                 args.web_every, browser)
        per_step, per_frame = costs(summary, args.web_every)
        rows.append((viewers, per_step, per_frame, fps))
        label = "no web view" if viewers is None else f"{viewers} viewer(s)"
        print(f"  {label:12s} in situ {1000 * per_step:7.1f} ms per step, web frame "
              f"{1000 * per_frame:7.1f} ms; fps received "
              f"{', '.join(f'{f:.2f}' for f in fps) or '-'}; CPU s: page server "
              f"{server:.1f}, browsers {browsers:.1f}", flush=True)
    base = rows[1][1]
    for viewers, per_step, _, _ in rows[2:]:
        print(f"  cost with {viewers} viewer(s) / with none: {per_step / base:.3f} "
              f"(goal <= 1.10)", flush=True)
    summary, fps, _, _ = measure(args.build, 1, 60, 1, browser)
    print(f"  a frame every step: {', '.join(f'{f:.2f}' for f in fps)} frames per second "
          f"received at {SIZE} x {SIZE}", flush=True)
    results, intervals, renders = latency(args.build, browser, args.web_every)
    goal = statistics.median(intervals) + statistics.median(renders)
    print(f"  latency control -> image: {', '.join(f'{r:.2f}' for r in results)} s "
          f"(median {statistics.median(results):.2f} s); goal: frame interval "
          f"{statistics.median(intervals):.2f} s + render "
          f"{statistics.median(renders):.2f} s = {goal:.2f} s", flush=True)


if __name__ == "__main__":
    main()
