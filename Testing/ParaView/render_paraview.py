# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Renders one scene with the "Curvilinear Volume" representation in pvpython or pvbatch
(any number of MPI ranks) and writes the image, for test_paraview.py to compare.

usage: render_paraview.py DATASET LAYOUT OUT.png [--surfaces] [--shade] [--size W H]
                          [--fxaa] [--sample-distance D] [--connect HOST:PORT]
  DATASET  terrain | bluntfin | combustor
  LAYOUT   reader (PLOT3D: ParaView's PLOT3D reader, which puts the grid on rank 0)
           | extents (one structured grid that ParaView splits into extents, one per rank)
           | contiguous:N | interleaved:N (a multi-block dataset of N slabs along i, each
           rank holding consecutive slabs, or every other slab, so that the ranks' bounds
           overlap and their slabs alternate along the rays)
  --surfaces  also shows geometry in the same view: the outline of the data, an opaque
              slice through the volume and a translucent sphere
  --shade     shaded volume (headlight, coefficients of Data/terrain_plume_shaded.json)
  --fxaa      leaves ParaView's FXAA anti-aliasing on (off by default: in parallel runs
              ParaView applies it to the composited image, in serial runs not to volumes)
  --sample-distance D   the representation's SampleDistance (default 0: automatic)
  --connect HOST:PORT   renders on a pvserver (pvpython as its client)

Writes OUT.png and OUT.json: {"ranks", "image_size", "progress", "parallel",
"sample_distance"} (what the representation and mapper on rank 0 did in the last frame;
"parallel": it composited the fragments of all ranks). A client of a pvserver, whose mapper
does not render, writes {"remote": true, "client_points": the number of grid points delivered
to the client}.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cvparaview as cv  # noqa: E402


def main():
    """Renders and writes OUT.png and OUT.json. (A function: ParaView's programmable
    sources run their scripts in the __main__ namespace of pvpython.)"""
    parser = argparse.ArgumentParser()
    parser.add_argument("dataset", choices=["terrain", "bluntfin", "combustor"])
    parser.add_argument("layout")
    parser.add_argument("out")
    parser.add_argument("--surfaces", action="store_true")
    parser.add_argument("--shade", action="store_true")
    parser.add_argument("--fxaa", action="store_true")
    parser.add_argument("--size", type=int, nargs=2, default=[300, 300])
    parser.add_argument("--sample-distance", type=float, default=0.0)
    parser.add_argument("--connect")
    args = parser.parse_args()

    from paraview import simple

    simple._DisableFirstRenderCameraReset()
    if args.connect:
        host, port = args.connect.rsplit(":", 1)
        simple.Connect(host, int(port))
    cv.load_plugin()
    # The wrapped mapper class, so that the mapper below is seen as what it is.
    import curvilinear_volume.vtkCurvilinearVolumeRayCast  # noqa: F401
    import curvilinear_volume.vtkCurvilinearVolumeRendering  # noqa: F401

    scene = cv.terrain_scene() if args.dataset == "terrain" else cv.plot3d_scene(args.dataset)
    if args.shade:
        scene["shading"] = {"enabled": True}
    if args.layout == "reader":
        xyz, q = cv.plot3d_files(args.dataset)
        source = simple.PLOT3DReader(FileName=xyz, QFileName=[q])
        source.AutoDetectFormat = 0
        source.BinaryFile = 1
        source.ByteOrder = "BigEndian"
        source.MultiGrid = 0
        source.HasByteCount = 0
        source.IBlanking = 0
        source.TwoDimensionalGeometry = 0
    elif args.layout == "extents":
        source = cv.extent_source(args.dataset)
    else:
        mode, blocks = args.layout.split(":")
        source = cv.blocks_source(args.dataset, int(blocks), axis=0, mode=mode)

    view = cv.make_view(scene, args.size)
    view.UseFXAA = 1 if args.fxaa else 0
    display = cv.show_volume(source, view, scene)
    display.SampleDistance = args.sample_distance
    if args.shade:
        # No light kit: without lights the volume is lit by a headlight, as the scene format
        # defines shading; the coefficients of Data/terrain_plume_shaded.json.
        view.UseLight = 0
        display.Ambient, display.Diffuse, display.Specular = 0.2, 0.7, 0.1
        display.SpecularPower = 10.0
    if args.surfaces:
        bounds = source.GetDataInformation().GetBounds()
        centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
        outline = simple.Show(simple.Outline(Input=source), view)
        outline.AmbientColor = outline.DiffuseColor = [1.0, 1.0, 1.0]
        outline.LineWidth = 2.0
        cut = simple.Slice(Input=source)
        cut.SliceType.Origin = centre
        cut.SliceType.Normal = [0.0, 1.0, 0.0]
        wall = simple.Show(cut, view)
        simple.ColorBy(wall, None)
        wall.AmbientColor = wall.DiffuseColor = [0.85, 0.85, 0.8]
        # (Not max(): the programmable sources' scripts, run in __main__, shadow it.)
        width, depth = bounds[1] - bounds[0], bounds[3] - bounds[2]
        radius = 0.12 * (width if width > depth else depth)
        ball = simple.Sphere(Center=[centre[0], bounds[3], bounds[5]], Radius=radius,
                             ThetaResolution=32, PhiResolution=32)
        sphere = simple.Show(ball, view)
        sphere.AmbientColor = sphere.DiffuseColor = [0.9, 0.3, 0.3]
        sphere.Opacity = 0.5

    # The representation's progress during the final frame (ParaView's progress bar).
    representation = display.GetClientSideObject().GetActiveRepresentation()
    progress = []
    representation.AddObserver("ProgressEvent",
                               lambda caller, event: progress.append(caller.GetProgress()))
    cv.save(view, args.out)
    mapper = representation.GetActor().GetMapper()
    # What the client's mapper was handed: nothing, if the volume stayed on the server.
    delivered = mapper.GetInput()
    report = {"remote": True,
              "client_points": delivered.GetNumberOfPoints() if delivered else 0}
    if not args.connect:
        report = {"ranks": cv.mpi_ranks(), "image_size": list(mapper.GetLastImageSize()),
                  "progress": progress,
                  "parallel": mapper.GetController() is not None,
                  "sample_distance": mapper.GetRayCaster().GetEffectiveSampleDistance()}
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump(report, f)


if __name__ == "__main__":
    main()
