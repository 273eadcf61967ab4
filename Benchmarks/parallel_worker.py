# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch side of parallel_scale.py: renders one scene with the "Curvilinear Volume"
representation on however many MPI ranks pvbatch runs on, and times its frames.

    pvbatch parallel_worker.py SCENE.json OUT.json [--frames N] [--step DEGREES]

The scene's grid (a legacy .vtk structured grid) is handed to ParaView as the ParaView.MPI
tests hand theirs (Testing/ParaView/cvparaview.py, layout "extents"): one structured grid
that ParaView's pipeline splits into extents, one per rank, each rank reading the file and
keeping its extent. Timed on rank 0: the pipeline update (each rank reads and extracts
its extent), the first frame (delivery, preparation of the grid, rendering and
compositing), then N later frames, the camera turned by --step degrees of azimuth about
the vertical through the focal point before each; each frame is a still render
(simple.Render), wall time, and the mapper's own time (GetTimeToDraw). Then the scene's own
camera again, saved as OUT.png (not timed), for parallel_scale.py to compare.

Environment: CURVILINEAR_PLUGIN (the plugin), PYTHONPATH with the build's python folder.
"""
import argparse
import json
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Testing", "ParaView"))
import cvparaview as cv  # noqa: E402  (the plugin, view and volume as the tests set them up)

# Run by the programmable source on every rank: the whole extent as cvparaview's extent
# source declares it, then the whole grid read from the file and the rank's extent kept.
_SCRIPT = r"""
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.vtkFiltersExtraction import vtkExtractGrid
from vtkmodules.vtkIOLegacy import vtkStructuredGridReader
reader = vtkStructuredGridReader()
reader.SetFileName({path!r})
reader.Update()
extract = vtkExtractGrid()
extract.SetInputConnection(reader.GetOutputPort())
extract.SetVOI(*self.GetOutputInformation(0).Get(sddp.UPDATE_EXTENT()))
extract.Update()
self.GetOutput().ShallowCopy(extract.GetOutput())
"""


def grid_dimensions(path):
    """The DIMENSIONS line of a legacy structured-grid file's header."""
    with open(path, "rb") as f:
        for _ in range(10):
            words = f.readline().split()
            if words and words[0] == b"DIMENSIONS":
                return [int(w) for w in words[1:4]]
    raise SystemExit("parallel_worker: no DIMENSIONS in " + path)


def turned(camera, degrees):
    """The scene camera turned by `degrees` of azimuth about the vertical (its view-up, z)
    through the focal point."""
    position, focal = camera["position"], camera["focal_point"]
    dx, dy = position[0] - focal[0], position[1] - focal[1]
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return dict(camera, position=[focal[0] + c * dx - s * dy, focal[1] + s * dx + c * dy,
                                  position[2]])


def main():
    """(A function: ParaView's programmable sources run their scripts in __main__.)"""
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=4)
    parser.add_argument("--step", type=float, default=1.0)
    args = parser.parse_args()
    with open(args.scene) as f:
        scene = json.load(f)

    from paraview import simple
    simple._DisableFirstRenderCameraReset()
    cv.load_plugin()
    import curvilinear_volume.vtkCurvilinearVolumeRendering  # noqa: F401 (the mapper's class)

    path = scene["data"]["file"]
    source = simple.ProgrammableSource(registrationName="grid-extents")
    source.OutputDataSetType = "vtkStructuredGrid"
    source.ScriptRequestInformation = cv._EXTENT_INFORMATION.format(dims=grid_dimensions(path))
    source.Script = _SCRIPT.format(path=path)
    view = cv.make_view(scene)
    view.UseFXAA = 0  # as in the tests: ParaView applies it in parallel runs only
    started = time.perf_counter()
    display = cv.show_volume(source, view, scene)  # updates the pipeline on every rank
    update_s = time.perf_counter() - started
    mapper = display.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
    frames = []
    for index in range(args.frames + 1):
        cv.set_camera(view, turned(scene["camera"], args.step * index))
        started = time.perf_counter()
        simple.Render(view)
        frames.append({"wall_s": time.perf_counter() - started,
                       "mapper_s": mapper.GetTimeToDraw(),
                       "image_size": list(mapper.GetLastImageSize())})
    cv.set_camera(view, scene["camera"])
    simple.SaveScreenshot(os.path.splitext(args.out)[0] + ".png", view,
                          ImageResolution=list(view.ViewSize))
    from vtkmodules.vtkCommonCore import vtkSMPTools
    piece = mapper.GetInput()
    report = {"ranks": cv.mpi_ranks(), "parallel": mapper.GetController() is not None,
              "threads": vtkSMPTools.GetEstimatedNumberOfThreads(),
              "smp_backend": vtkSMPTools.GetBackend(),
              "rank0_points": piece.GetNumberOfPoints() if piece else 0,
              "rank0_extent": list(piece.GetExtent()) if hasattr(piece, "GetExtent") else None,
              "update_s": update_s, "first": frames[0], "later": frames[1:],
              "step_degrees": args.step, "load_average": os.getloadavg()[0]}
    with open(args.out, "w") as f:
        json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
