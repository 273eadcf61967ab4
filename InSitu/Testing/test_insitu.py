# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Image tests of the in-situ example (cvplume and cvplume_fortran through Catalyst).
Each case checks numbers, not just exit codes:

  serial    cvplume on 1 rank, 120 steps, an image every 40: the images against the
            baselines, and the last one against cvrender (the project's renderer outside
            ParaView and Catalyst) on the grid and field the simulation dumped that step.
  mpi       the same on 2 MPI ranks (with separate x, y, z arrays instead of one xyz
            array): every image equal to the 1-rank run's within 1/255, and the baselines.
  fortran   cvplume_fortran on 2 ranks: runs, writes its images, the puff is visible.
  steering  a 1-rank run paused after step 40 by the steering file; the test then raises
            the emission rate and the opacity; step 40's image must equal the unsteered
            baseline and the later images must show the change.
  live      a run with Catalyst Live connecting to live_listener.py (pvpython doing what the
            GUI's Catalyst > Connect does): the listener must receive the channel "input",
            and the run must write the same images.

Environment (CMake sets it): CVPLUME, CVPLUME_FORTRAN, CVRENDER, MPIEXEC, PVPYTHON, CURVILINEAR_PLUGIN,
CURVILINEAR_SOURCE, PYTHONPATH. Exit 125 (skipped) without a display or a prerequisite.
CURVILINEAR_BASELINE_OUT=DIR writes the images there for new baselines.
"""
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CURVILINEAR_SOURCE", ""), "Testing", "ParaView"))
import cvparaview as cv  # noqa: E402  (image helpers shared with the ParaView tests)

SCENE = os.path.join(HERE, "..", "Scripts", "plume_view.json")
BASELINES = os.path.join(HERE, "Baseline")
SIZE = (320, 320)
STEPS, EVERY = 120, 40
FRAMES = [f"plume_{s:06d}.png" for s in range(EVERY, STEPS + 1, EVERY)]
TIMEOUT_S = 150


def mpi_prefix(ranks):
    if ranks == 1:
        return []
    mpiexec = os.environ.get("MPIEXEC", "")
    if not os.path.isfile(mpiexec):
        cv.skip("no mpiexec")
    return [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]


def run_plume(folder, ranks=1, extra=(), program="CVPLUME", env=None):
    """Runs the example (or the Fortran driver); returns its standard output and error."""
    executable = os.environ.get(program, "")
    if not os.path.isfile(executable):
        cv.skip(f"{program} {executable!r} not built")
    if program == "CVPLUME":
        command = [executable, "--steps", str(STEPS), "--every", str(EVERY), "--size",
                   *map(str, SIZE), "--output", folder, *extra]
    else:
        command = [executable, os.path.join(HERE, "..", "Scripts", "plume_volume.py"), "40"]
    env = dict(os.environ, CV_INSITU_OUTPUT=folder, CV_INSITU_EVERY="20",
               CV_INSITU_SIZE="%d %d" % SIZE, CV_INSITU_SCENE=SCENE, **(env or {}))
    done = cv.run_with_display(mpi_prefix(ranks) + command, env, TIMEOUT_S,
                               os.path.basename(executable))
    print(done.stdout[-3000:], flush=True)
    if done.returncode != 0:
        # Every rank's errors, which the tail of the output below may not reach (the rank
        # that failed first is not always the one that printed last).
        errors = [line for line in (done.stdout + done.stderr).splitlines()
                  if "ERR|" in line or "FATL|" in line or "exited on signal" in line]
        print("\n".join(errors[:40]), flush=True)
    cv.check(done.returncode == 0, f"{os.path.basename(executable)} failed "
                                   f"({done.returncode}): {done.stderr[-3000:]}")
    return done.stdout + done.stderr


def images(folder, names=FRAMES):
    for name in names:
        cv.check(os.path.isfile(os.path.join(folder, name)), f"no image {name} in {folder}")
    return [cv.read_png(os.path.join(folder, name)) for name in names]


def baseline(image, name):
    """Against Baseline/<name>: at most 2/255 anywhere, RMSE at most 0.5/255."""
    cv.compare_baseline(image, os.path.splitext(name)[0], 2.0, 0.5, BASELINES)


def background():
    with open(SCENE) as f:
        return json.load(f)["image"]["background"]


def visible(image, minimum=1500):
    count = cv.covered(image, background())
    cv.check(count >= minimum, f"the plume covers only {count} pixels")
    return count


def case_serial(folder):
    dump = os.path.join(folder, "plume_120.vts")
    output = run_plume(folder, extra=["--dump", str(STEPS), dump])
    cv.check("Catalyst ran on 4 step(s)" in output and "in-situ failures 0" in output,
             "no run summary, or Catalyst did not run on steps 1 (import), 40, 80 and 120")
    frames = images(folder)
    sizes = [visible(image) for image in frames]
    cv.check(sizes[0] < sizes[1] < sizes[2], f"the plume does not grow: {sizes} pixels")
    for image, name in zip(frames, FRAMES):
        baseline(image, name)
    # An independent rendering of the same data: cvrender on the grid and field the
    # simulation handed to Catalyst at step 120.
    with open(SCENE) as f:
        scene = json.load(f)
    scene["data"]["file"] = dump
    reference = cv.cvrender(scene, SIZE)
    largest, rmse = cv.difference(frames[-1], reference, "Catalyst against cvrender")
    cv.check(largest <= 2.0 and rmse <= 0.6, "the in-situ image differs from cvrender's")


def case_mpi(folder):
    one, two = os.path.join(folder, "one"), os.path.join(folder, "two")
    run_plume(one)
    # The 2-rank run hands over separate x, y, z arrays, the 1-rank run one xyz array:
    # the images must not depend on either.
    output = run_plume(two, ranks=2, extra=["--coordinates", "separate"])
    cv.check("2 rank(s)" in output, "not run on 2 ranks")
    for a, b, name in zip(images(one), images(two), FRAMES):
        largest, _ = cv.difference(b, a, f"{name}: 2 ranks against 1")
        cv.check(largest <= 1.0 + 1e-9, f"{name}: 2 ranks differ from 1 by more than 1/255")
        baseline(b, name)


def case_fortran(folder):
    names = ["plume_000020.png", "plume_000040.png"]
    output = run_plume(folder, ranks=2, program="CVPLUME_FORTRAN")
    cv.check("cvplume_fortran summary: steps 40" in output, "no Fortran summary")
    first, last = images(folder, names)
    visible(first, 500)
    visible(last, 500)
    largest, _ = cv.difference(first, last, "step 20 against step 40")
    cv.check(largest > 20, "the puff did not move between steps 20 and 40")
    for image, name in zip((first, last), names):
        baseline(image, "fortran_" + name)


def run_steered(command, steering):
    """Runs cvplume with a steering file that pauses it after step 40, and changes the
    file while it waits; returns its exit code and output."""
    with open(steering, "w") as f:
        f.write("# paused after step 40 until this file changes\npause_at_step = 40\n"
                "pause_timeout = 60\n")
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True)
    lines, start = [], time.time()
    for line in process.stdout:
        lines.append(line)
        if "steering: paused after step 40" in line:
            # Changed while the simulation waits: raise the emission, double the opacity.
            with open(steering, "w") as f:
                f.write("emission_rate = 3\nopacity_scale = 2\n")
        if time.time() - start > TIMEOUT_S:
            process.kill()
            break
    process.wait(timeout=30)
    return process.returncode, "".join(lines)


def case_steering(folder):
    executable = os.environ.get("CVPLUME", "")
    if not os.path.isfile(executable):
        cv.skip("cvplume not built")
    steering = os.path.join(folder, "steering.txt")
    command = [executable, "--steps", str(STEPS), "--every", str(EVERY), "--size",
               *map(str, SIZE), "--output", folder, "--steering", steering]
    # As cv.run_with_display: an X server that resets between clients can refuse a
    # connection, on which VTK aborts the process ("bad X server connection"); up to three
    # runs in all.
    for attempt in range(3):
        if attempt:
            print("cvplume could not connect to the X server; once more", flush=True)
            time.sleep(2.0)
        returncode, output = run_steered(command, steering)
        if returncode == 0 or "bad X server connection" not in output:
            break
    print(output[-3000:], flush=True)
    cv.check(returncode == 0, f"cvplume failed ({returncode})")
    cv.check("steering: paused after step 40" in output, "the run did not pause")
    cv.check("steering: after step 40 emission_rate 1 -> 3" in output,
             "the simulation did not take the new emission rate after step 40")
    cv.check("transfer function opacity_scale 2" in output,
             "the Catalyst script did not apply the new opacity")
    frames = images(folder)
    reference = [cv.read_png(os.path.join(BASELINES, name)) for name in FRAMES]
    largest, _ = cv.difference(frames[0], reference[0], "step 40 against the unsteered run")
    cv.check(largest <= 2.0, "step 40 (before the change) differs from the unsteered run")
    for image, unsteered, name in zip(frames[1:], reference[1:], FRAMES[1:]):
        # Three times the emission, twice the opacity: the plume is brighter where it was
        # and reaches further.
        changed = (abs(image - unsteered).max(axis=2) > 10 / 255.0)
        brighter = 255 * (image - unsteered).sum(axis=2)[changed].mean() if changed.any() else 0
        print(f"{name}: {int(changed.sum())} pixels changed by more than 10/255, "
              f"brighter there by {brighter:.1f}/255 (sum of RGB)", flush=True)
        cv.check(changed.sum() > 1000 and brighter > 10, f"{name}: the steering change does not show")
        cv.check(visible(image) > visible(unsteered), f"{name}: the steered plume is not larger")
        baseline(image, "steered_" + name)


def case_live(folder):
    # live_listener.py (pvpython) listens as the GUI's Catalyst > Connect does; the run
    # must connect, publish its channel "input" there, and write the same images.
    pvpython = os.environ.get("PVPYTHON", "")
    if not os.path.isfile(pvpython):
        cv.skip("no pvpython")
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    listener = subprocess.Popen([pvpython, os.path.join(HERE, "live_listener.py"), str(port),
                                 "90"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
    heard = []
    try:
        for line in listener.stdout:
            heard.append(line)
            if "live: listening on" in line or "live: done" in line:
                break
        cv.check(any("live: listening on" in line for line in heard),
                 "the live listener did not start: " + "".join(heard)[-2000:])
        output = run_plume(folder, extra=["--live", f"localhost:{port}"],
                           env={"PARAVIEW_LOG_CATALYST_VERBOSITY": "INFO"})
    finally:
        time.sleep(1)
        listener.kill()
        heard += listener.stdout.readlines()
    heard = "".join(heard)
    print(heard[-2000:], flush=True)
    cv.check("live: creating vtkLiveInsituLink" in output, "Catalyst Live was not enabled")
    cv.check("live: channels ['input']" in heard,
             "the simulation's channel did not reach the live listener")
    cv.check("in-situ failures 0" in output, "Catalyst Live made the in-situ steps fail")
    for image, name in zip(images(folder), FRAMES):
        baseline(image, name)


def main():
    case = sys.argv[1]
    if not os.environ.get("DISPLAY"):
        cv.skip("no display (run under xvfb-run)")
    with tempfile.TemporaryDirectory(prefix=f"insitu-{case}-") as folder:
        globals()["case_" + case](folder)
    print("PASS", flush=True)


if __name__ == "__main__":
    main()
