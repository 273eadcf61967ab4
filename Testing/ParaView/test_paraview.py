# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Image tests of the "Curvilinear Volume" representation in pvpython, pvbatch (1 and 2
MPI ranks) and a 2-rank pvserver with a client. Each case renders with render_paraview.py and
checks numbers, not just exit codes:

  serial DATASET LAYOUT [--shade]
      pvpython; the image against the command-line renderer's (cvrender, an independent
      renderer of the same scene: the project's core without ParaView) and the baseline.
  mpi DATASET LAYOUT [--surfaces]
      pvbatch on 1 rank and on 2 ranks; the 2-rank image must equal the 1-rank image
      within 1/255 in every channel, the mapper on 2 ranks must have composited the
      fragments of both ranks, and the image must match the baseline. For multi-block
      layouts the test also reports whether the ranks' bounding boxes overlap. Layouts
      split into extents give the 2-rank run the 1-rank run's (automatic) sample distance.
  server DATASET LAYOUT
      pvserver on 2 MPI ranks with pvpython as its client (the volume data stays on the
      server); the image against the command-line renderer's and the baseline.

Environment (CMake sets it): PVPYTHON, PVBATCH, PVSERVER, MPIEXEC, CURVILINEAR_EXPAT_SHIM and those
cvparaview.py reads. Exit 125 (skipped) without a display or without a prerequisite.
"""
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cvparaview as cv  # noqa: E402

RENDER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "render_paraview.py")
TIMEOUT_S = 300


def mpi_command(ranks, program, *arguments):
    """(command, environment) running a ParaView program on `ranks` MPI ranks (1: without
    mpiexec), with the libexpat workaround that ParaView's own data movement between ranks
    needs preloaded."""
    env = dict(os.environ)
    shim = os.environ.get("CURVILINEAR_EXPAT_SHIM", "")
    if shim:
        env["LD_PRELOAD"] = shim
    command = [program, *arguments]
    if ranks > 1:
        exported = [v for v in env if v.startswith(("CURVILINEAR_", "PYTHON", "DISPLAY",
                                                    "XAUTHORITY", "LD_PRELOAD", "CVRENDER"))]
        command = [os.environ["MPIEXEC"], "--allow-run-as-root", "--oversubscribe",
                   "-np", str(ranks)] + [a for v in exported for a in ("-x", v)] + command
    return command, env


def run(ranks, arguments, folder, name):
    """Renders with pvpython (ranks 0), pvbatch (1) or mpiexec -np ranks pvbatch; returns
    (RGB image, the renderer's JSON report)."""
    out = os.path.join(folder, name + ".png")
    if ranks == 0:
        command, env = [os.environ["PVPYTHON"], RENDER, *arguments, out], dict(os.environ)
    else:
        command, env = mpi_command(ranks, os.environ["PVBATCH"], RENDER, *arguments, out)
    print("$", " ".join(command), flush=True)
    return finish(cv.run_with_display(command, env, TIMEOUT_S, name), folder, name)


def finish(done, folder, name):
    """(RGB image, JSON report) of a finished render_paraview.py run named `name`."""
    out = os.path.join(folder, name + ".png")
    if done.returncode == cv.SKIP:
        cv.skip(done.stdout.strip().splitlines()[-1] if done.stdout.strip() else name)
    cv.check(done.returncode == 0 and os.path.isfile(out),
             f"{name} failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    with open(os.path.join(folder, name + ".json")) as f:
        report = json.load(f)
    print(f"{name}: {report}", flush=True)
    return cv.read_png(out), report


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run_on_server(ranks, arguments, folder):
    """Starts pvserver on `ranks` MPI ranks, renders with pvpython connected to it, stops
    the server; returns what run() returns. Starts over (up to three times in all) when
    the server could not connect to the X server (see cvparaview.run_with_display)."""
    for attempt in range(3):
        try:
            return serve_once(ranks, arguments, folder)
        except XServerRefused:
            print("pvserver could not connect to the X server; once more", flush=True)
            time.sleep(2.0)
    cv.check(False, "pvserver could not connect to the X server three times")


class XServerRefused(Exception):
    pass


def serve_once(ranks, arguments, folder):
    port = free_port()
    command, env = mpi_command(ranks, os.environ["PVSERVER"], f"--server-port={port}",
                               "--force-offscreen-rendering")
    print("$", " ".join(command), flush=True)
    log = open(os.path.join(folder, "pvserver.log"), "w")
    server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env)
    try:
        deadline = time.time() + 60
        while "Accepting connection" not in open(log.name).read():
            cv.check(server.poll() is None and time.time() < deadline,
                     f"pvserver did not start:\n{open(log.name).read()[-3000:]}")
            time.sleep(0.5)
        out = os.path.join(folder, "client.png")
        command = [os.environ["PVPYTHON"], RENDER, *arguments, "--connect", f"localhost:{port}",
                   out]
        print("$", " ".join(command), flush=True)
        done = cv.run_with_display(command, dict(os.environ), TIMEOUT_S, "client")
        if done.returncode != 0 and "bad X server connection" in open(log.name).read():
            raise XServerRefused()
        return finish(done, folder, "client")
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


def scene_for(dataset):
    return cv.terrain_scene() if dataset == "terrain" else cv.plot3d_scene(dataset)


def bounds_overlap(dataset, layout):
    """Whether the 2 ranks' bounding boxes of a multi-block layout overlap (information)."""
    if ":" not in layout:
        return None
    from vtkmodules.vtkFiltersExtraction import vtkExtractGrid
    mode, blocks = layout.split(":")
    blocks = int(blocks)
    if dataset == "terrain":
        from curvilinear_volume.vtkCurvilinearVolumeExampleData import vtkTerrainPlumeSource
        source = vtkTerrainPlumeSource()
        source.Update()
        grid = source.GetOutput()
    else:
        grid = cv.read_plot3d(dataset)
    dims = [0, 0, 0]
    grid.GetDimensions(dims)
    cuts = [int(b * (dims[0] - 1) / blocks + 0.5) for b in range(blocks + 1)]
    boxes = [np.array([np.inf, -np.inf] * 3) for _ in range(2)]
    for b in range(blocks):
        rank = b % 2 if mode == "interleaved" else b * 2 // blocks
        extract = vtkExtractGrid()
        extract.SetInputData(grid)
        extract.SetVOI(cuts[b], cuts[b + 1], 0, dims[1] - 1, 0, dims[2] - 1)
        extract.Update()
        box = extract.GetOutput().GetBounds()
        boxes[rank][0::2] = np.minimum(boxes[rank][0::2], box[0::2])
        boxes[rank][1::2] = np.maximum(boxes[rank][1::2], box[1::2])
    overlap = all(min(boxes[0][2 * a + 1], boxes[1][2 * a + 1]) >
                  max(boxes[0][2 * a], boxes[1][2 * a]) for a in range(3))
    print(f"rank bounds {boxes[0].round(3).tolist()} and {boxes[1].round(3).tolist()}: "
          f"{'overlap' if overlap else 'disjoint'}")
    return overlap


def baseline_name(dataset, layout, options):
    name = {"terrain": "TerrainPlume", "bluntfin": "Bluntfin", "combustor": "Combustor"}[dataset]
    if "--surfaces" in options:
        name += "Surfaces"
    if "--shade" in options:
        name += "Shaded"
    return name


def main():
    if not os.environ.get("DISPLAY"):
        cv.skip("no display (run the tests under xvfb-run, as scripts/run-tests.sh does)")
    mode, dataset, layout, *options = sys.argv[1:]
    folder = tempfile.mkdtemp(prefix=f"cv-{mode}-{dataset}-")
    arguments = [dataset, layout, *options]
    scene = scene_for(dataset)
    background = scene["image"]["background"]
    if mode in ("serial", "server"):
        if mode == "serial":
            image, report = run(0, arguments, folder, "pvpython")
            cv.check(not report["parallel"], "pvpython rendered in parallel")
            # The frame's progress, passed on by the representation between its own
            # pipeline progress (0 and 1 around updates).
            during = [p for p in report["progress"] if 0.0 < p < 1.0]
            cv.check(len(during) >= 10 and during == sorted(during),
                     f"the representation reported no rising progress: {report['progress']}")
            cv.check(report["image_size"] == [300, 300],
                     f"still render at {report['image_size']}")
        else:
            image, report = run_on_server(2, arguments, folder)
            cv.check(report["client_points"] == 0, "the volume data was sent to the client")
        cv.check(cv.covered(image, background) > 2000, "the volume is not visible")
        if "--shade" in options:
            with open(os.path.join(cv.SOURCE, "Data", "terrain_plume_shaded.json")) as f:
                scene = json.load(f)
        reference = cv.cvrender(scene, (300, 300))
        largest, rmse = cv.difference(image, reference, "pvpython against cvrender")
        # The same core renders both; what differs is the 8-bit framebuffer (the background
        # and the premultiplied image are each rounded to 8 bits) and, shaded, the
        # headlight's exact position (ParaView's camera light against the scene format's).
        cv.check(rmse <= 0.6 and largest <= (4.0 if "--shade" in options else 2.0),
                 "ParaView's image differs from the command-line renderer's")
        cv.compare_baseline(image, baseline_name(dataset, layout, options), 2.0, 0.5)
    elif mode == "mpi":
        bounds_overlap(dataset, layout)
        one, report1 = run(1, arguments, folder, "pvbatch-1")
        if layout in ("extents", "reader"):
            # Split into extents, the ranks hold other grids than the one rank does, and the
            # automatic sample distance (from each grid's cells) would differ: both use the
            # one rank's.
            arguments += ["--sample-distance", repr(report1["sample_distance"])]
        two, report2 = run(2, arguments, folder, "pvbatch-2")
        cv.check(report2["ranks"] == 2 and report2["parallel"],
                 "on 2 ranks the mapper did not composite the ranks' fragments")
        cv.check(report1["image_size"] == report2["image_size"] == [300, 300],
                 "still renders are not at full resolution")
        cv.check(cv.covered(one, background) > 2000, "the volume is not visible")
        largest, rmse = cv.difference(two, one, "2 ranks against 1 rank")
        cv.check(largest <= 1.0, "the 2-rank image differs from the 1-rank image by more "
                                 "than 1/255")
        cv.compare_baseline(two, baseline_name(dataset, layout, options), 2.0, 0.5)
    else:
        cv.check(False, f"unknown mode {mode!r}")
    print("PASS")


if __name__ == "__main__":
    main()
