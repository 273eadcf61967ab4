# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Measures (does not test) how the "Curvilinear Volume" representation behaves while the
user drags the camera in a ParaView view: the example scene at 512 x 512 in pvpython,
interactive renders (what the GUI does during a drag: vtkSMRenderViewProxy's
InteractiveRender, which gives the volume a frame budget below one second) along an orbit,
then still renders. Prints frames per second, the reduced image size the mapper chose and
the still frame time.

    pvpython measure_interaction.py [--frames N] [--size S]

Environment: CURVILINEAR_PLUGIN, CURVILINEAR_SOURCE, PYTHONPATH with the build's python
folder; the ParaView tests set the same (Testing/ParaView/CMakeLists.txt). From the
source folder, with the build in build/:

    plugins=build/lib/paraview-5.11/plugins
    CURVILINEAR_PLUGIN=$plugins/CurvilinearVolumePlugin/CurvilinearVolumePlugin.so \
      CURVILINEAR_SOURCE=. PYTHONPATH=build/python \
      xvfb-run -a pvpython Testing/ParaView/measure_interaction.py
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cvparaview as cv  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()

    from paraview import simple
    simple._DisableFirstRenderCameraReset()
    cv.load_plugin()
    import curvilinear_volume.vtkCurvilinearVolumeRendering  # noqa: F401

    scene = cv.terrain_scene()
    view = cv.make_view(scene, [args.size, args.size])
    display = cv.show_volume(cv.extent_source("terrain"), view, scene)
    mapper = display.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
    simple.Render(view)  # data update, preparation of the grid

    camera = view.GetActiveCamera()
    proxy = view.SMProxy
    seconds, mapper_seconds, sizes = [], [], []
    for _ in range(args.frames):
        camera.Azimuth(360.0 / args.frames)
        started = time.perf_counter()
        proxy.InteractiveRender()
        seconds.append(time.perf_counter() - started)
        mapper_seconds.append(mapper.GetTimeToDraw())
        sizes.append(tuple(mapper.GetLastImageSize()))
    # The first frames find the resolution the frame budget allows.
    settled = seconds[len(seconds) // 4:]
    interactive = statistics.median(settled)
    in_mapper = statistics.median(mapper_seconds[len(seconds) // 4:])

    still, still_mapper = [], []
    for _ in range(5):
        camera.Azimuth(5.0)
        started = time.perf_counter()
        proxy.StillRender()
        still.append(time.perf_counter() - started)
        still_mapper.append(mapper.GetTimeToDraw())
    still_size = tuple(mapper.GetLastImageSize())

    print(f"view {args.size} x {args.size}, example scene, {os.cpu_count()} cores")
    print(f"dragging: median {1000 * interactive:.1f} ms per frame = "
          f"{1.0 / interactive:.1f} frames/s over the last {len(settled)} of {args.frames} "
          f"frames; volume image {sizes[-1][0]} x {sizes[-1][1]} "
          f"(first frame {sizes[0][0]} x {sizes[0][1]}); {1000 * in_mapper:.1f} ms of it "
          f"in the volume mapper")
    print(f"released: median {1000 * statistics.median(still):.1f} ms per still frame, "
          f"volume image {still_size[0]} x {still_size[1]}; "
          f"{1000 * statistics.median(still_mapper):.1f} ms of it in the volume mapper")


if __name__ == "__main__":
    main()
