# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The example's picture: the plume of a scene file (Data/terrain_plume.json) rendered by
vtkCurvilinearVolumeMapper over the terrain it flows across and inside the grid's
outline, in one VTK render window. The terrain is the grid's bottom surface (k = 0),
opaque and lit, coloured by height; the mapper ends its rays at it through the depth
buffer, so the plume passes behind the hills where they are in front of it. Camera,
transfer functions, shading and background are the scene's.

    python3 example_picture.py SCENE.json OUT.png [--geometry-only]

--geometry-only leaves the volume out (the terrain and the outline alone, for the test
that checks the plume hides behind the hills).

Run with /usr/bin/python3 (or pvpython) and the build's python folder on PYTHONPATH,
under a display (xvfb-run); scripts/run-example.sh does this.
"""
import sys

from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersGeometry import vtkStructuredGridGeometryFilter
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction,
                                         vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL implementations)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (vtkRayCastImageDisplayHelper)

from curvilinear_volume.vtkCurvilinearVolumeIO import vtkCurvilinearScene
from curvilinear_volume.vtkCurvilinearVolumeRendering import vtkCurvilinearVolumeMapper

# Ground colours from the valleys to the hill tops.
TERRAIN_COLOURS = ((0.0, (0.30, 0.42, 0.22)), (0.5, (0.52, 0.50, 0.30)),
                   (1.0, (0.72, 0.66, 0.52)))


def load(path):
    scene = vtkCurvilinearScene()
    if not scene.ReadFile(path) or not scene.LoadGrid():
        sys.exit("example_picture: " + scene.GetErrorMessage())
    return scene


def terrain_actor(grid):
    """The grid's k = 0 layer as an opaque surface coloured by height."""
    dimensions = [0, 0, 0]
    grid.GetDimensions(dimensions)
    ground = vtkStructuredGridGeometryFilter()
    ground.SetInputData(grid)
    ground.SetExtent(0, dimensions[0] - 1, 0, dimensions[1] - 1, 0, 0)
    ground.Update()
    low, high = ground.GetOutput().GetBounds()[4:6]
    height = vtkElevationFilter()
    height.SetInputConnection(ground.GetOutputPort())
    height.SetLowPoint(0.0, 0.0, low)
    height.SetHighPoint(0.0, 0.0, high)
    colours = vtkColorTransferFunction()
    for value, rgb in TERRAIN_COLOURS:
        colours.AddRGBPoint(value, *rgb)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(height.GetOutputPort())
    mapper.SetLookupTable(colours)
    mapper.SetScalarRange(0.0, 1.0)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetAmbient(0.25)
    actor.GetProperty().SetDiffuse(0.8)
    return actor


def outline_actor(grid):
    outline = vtkOutlineFilter()
    outline.SetInputData(grid)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(outline.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.85, 0.85, 0.85)
    actor.GetProperty().SetLineWidth(1.5)
    actor.GetProperty().LightingOff()
    return actor


def plume_volume(scene):
    mapper = vtkCurvilinearVolumeMapper()
    mapper.SetInputData(scene.GetGrid())
    if scene.GetArrayAssociation() == 1:  # vtkDataObject.FIELD_ASSOCIATION_CELLS
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(scene.GetArrayName())
    mapper.SetSampleDistance(scene.GetSampleDistance())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(scene.GetVolumeProperty())
    return volume


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[3:] not in ([], ["--geometry-only"]):
        sys.exit(__doc__)
    scene = load(sys.argv[1])
    renderer = vtkRenderer()
    renderer.SetBackground(*scene.GetBackground())
    renderer.AddActor(terrain_actor(scene.GetGrid()))
    renderer.AddActor(outline_actor(scene.GetGrid()))
    if "--geometry-only" not in sys.argv:
        renderer.AddVolume(plume_volume(scene))
    renderer.SetActiveCamera(scene.GetCamera())
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*scene.GetImageSize())
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(sys.argv[2])
    writer.Write()
    print("example_picture: wrote", sys.argv[2])


if __name__ == "__main__":
    main()
