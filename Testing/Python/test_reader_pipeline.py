# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkCurvilinearGridFileReader in VTK pipelines, as any VTK reader:

- reader (.vts) -> vtkCurvilinearVolumeMapper in a render window: the window shows
  exactly what the same mapper shows with the scene's grid given by SetInputData;
- reader (PLOT3D bluntfin) -> vtkStructuredGridGeometryFilter and vtkStructuredGridOutline
  Filter: the surface and outline span the grid's bounds, and the grid has the
  dimensions and density range of Data/Real/README.md;
- a new file name re-executes the pipeline; a missing or foreign file gives an empty grid
  downstream and one error naming the file, through the reader's ErrorEvent (or the
  output window); Read() (the scene's and the tools' way) fails without printing.
"""
import os
import sys
import tempfile

import numpy as np

from cvtest import BUILD, SKIP, check
import plot3d_data

if not os.environ.get("DISPLAY"):
    print("no display (run the tests under xvfb-run, as scripts/run-tests.sh does): skipped")
    sys.exit(SKIP)

from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkFiltersGeometry import vtkStructuredGridGeometryFilter
from vtkmodules.vtkFiltersCore import vtkStructuredGridOutlineFilter
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL implementations)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (vtkRayCastImageDisplayHelper)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING

from curvilinear_volume.vtkCurvilinearVolumeIO import (vtkCurvilinearGridFileReader,
                                                       vtkCurvilinearScene)
from curvilinear_volume.vtkCurvilinearVolumeRendering import vtkCurvilinearVolumeMapper

SIZE = 120


def window_image(connect):
    """The example scene through the mapper, its input given by connect(mapper)."""
    scene = vtkCurvilinearScene()
    check(scene.ReadFile(os.path.join(BUILD, "Data", "terrain_plume.json")),
          scene.GetErrorMessage())
    check(scene.LoadGrid(), scene.GetErrorMessage())
    mapper = vtkCurvilinearVolumeMapper()
    connect(mapper, scene)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(scene.GetArrayName())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(scene.GetVolumeProperty())
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetActiveCamera(scene.GetCamera())
    renderer.SetBackground(*scene.GetBackground())
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(SIZE, SIZE)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    image = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float)
    return image.reshape(SIZE, SIZE, -1)


def dimensions_of(grid):
    dimensions = [0, 0, 0]
    grid.GetDimensions(dimensions)
    return tuple(dimensions)


def by_reader(mapper, scene):
    reader = vtkCurvilinearGridFileReader()
    reader.SetFileName(os.path.join(BUILD, "Data", "terrain_plume.vts"))
    mapper.SetInputConnection(reader.GetOutputPort())


def by_data(mapper, scene):
    mapper.SetInputData(scene.GetGrid())


# reader -> mapper
through_pipeline = window_image(by_reader)
given_data = window_image(by_data)
difference = np.abs(through_pipeline - given_data).max()
covered = int((np.abs(given_data - given_data[0, 0]).max(axis=2) > 10).sum())
print(f"reader -> mapper against SetInputData: largest difference {difference}; "
      f"{covered} of {SIZE * SIZE} pixels show the plume")
check(covered > SIZE * SIZE // 20, "the plume is in the window")
check(difference == 0, "the reader in a pipeline gives the mapper the same grid")

# reader -> VTK filters, on the real PLOT3D data
reader = vtkCurvilinearGridFileReader()
xyz, q = plot3d_data.files("bluntfin")
reader.SetPlot3DFiles(xyz, q, 100)
surface = vtkStructuredGridGeometryFilter()
surface.SetInputConnection(reader.GetOutputPort())
outline = vtkStructuredGridOutlineFilter()
outline.SetInputConnection(reader.GetOutputPort())
surface.Update()
outline.Update()
grid = reader.GetOutput()
dimensions = dimensions_of(grid)
low, high = grid.GetPointData().GetArray("Density").GetRange()
print(f"bluntfin: dimensions {dimensions}, density {low:.4f} to {high:.4f}, "
      f"surface {surface.GetOutput().GetNumberOfCells()} cells, "
      f"outline {outline.GetOutput().GetNumberOfCells()} lines")
check(dimensions == (40, 32, 32), "bluntfin is 40 x 32 x 32 points")
check(abs(low - 0.193) < 5e-4 and abs(high - 4.98) < 5e-3, "bluntfin's density range")
check(np.allclose(surface.GetOutput().GetBounds(), grid.GetBounds()),
      "the geometry filter's surface spans the grid")
check(np.allclose(outline.GetOutput().GetBounds(), grid.GetBounds()),
      "the outline spans the grid")
check(outline.GetOutput().GetNumberOfCells() > 0, "the outline has lines")

# a new file re-executes the pipeline
reader.SetPlot3DFiles(*plot3d_data.files("combustor"), 100)
outline.Update()
check(dimensions_of(reader.GetOutput()) == (57, 33, 25),
      "after SetPlot3DFiles the pipeline reads combustor (57 x 33 x 25)")

# bad files: an empty grid downstream, one error naming the file
errors = []


@calldata_type(VTK_STRING)
def on_error(caller, event, message):
    errors.append(message)


reader.AddObserver(vtkCommand.ErrorEvent, on_error)
with tempfile.TemporaryDirectory() as folder:
    missing = os.path.join(folder, "missing.vts")
    foreign = os.path.join(folder, "foreign.vtk")
    with open(foreign, "w") as f:
        f.write("not a VTK file\n")
    for path, expected in ((missing, "cannot open grid file"), (foreign, "is not a legacy")):
        errors.clear()
        reader.SetFileName(path)
        outline.Update()
        print(f"{os.path.basename(path)}: {errors}; outline "
              f"{outline.GetOutput().GetNumberOfCells()} lines, grid "
              f"{reader.GetOutput().GetNumberOfPoints()} points")
        check(len(errors) == 1 and path in errors[0] and expected in errors[0],
              f"one error naming {path} ({expected!r})")
        check(reader.GetErrorMessage() in errors[0], "GetErrorMessage() is the error reported")
        check(reader.GetOutput().GetNumberOfPoints() == 0, "the reader's output is empty")
        check(outline.GetOutput().GetNumberOfCells() == 0, "nothing reaches the filter")

    # Without observers the error goes to the output window; Read() prints nothing.
    reader.RemoveAllObservers()
    printed = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(printed)
    reader.Modified()
    check(not reader.Read() and reader.GetErrorMessage(), "Read() fails, with a message")
    check(printed.GetOutput() == "", f"Read() printed nothing (got {printed.GetOutput()!r})")
    reader.Modified()
    reader.Update()
    print("printed by Update():", printed.GetOutput().strip().splitlines()[-1])
    check(foreign in printed.GetOutput(), "Update() reports the error in the output window")
print("PASS")
