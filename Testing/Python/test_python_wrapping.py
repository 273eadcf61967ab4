# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""The VTK modules are usable from Python: the example source, the ray caster and the
volume mapper are wrapped (package curvilinear_volume). The caster driven from Python
gives the image the command-line renderer gives for the same scene, and the mapper in a
render window shows it."""
import json
import os
import sys

import numpy as np

from cvtest import BUILD, SKIP, check, render

if not os.environ.get("DISPLAY"):
    print("no display (run the tests under xvfb-run, as scripts/run-tests.sh does): skipped")
    sys.exit(SKIP)

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL implementations)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (vtkRayCastImageDisplayHelper)
from vtkmodules.util.numpy_support import vtk_to_numpy

from curvilinear_volume.vtkCurvilinearVolumeExampleData import vtkTerrainPlumeSource
from curvilinear_volume.vtkCurvilinearVolumeRayCast import vtkCurvilinearRayCaster
from curvilinear_volume.vtkCurvilinearVolumeRendering import vtkCurvilinearVolumeMapper

SIZE = 96
scene_path = os.path.join(BUILD, "Data", "terrain_plume.json")
with open(scene_path) as f:
    scene = json.load(f)
scene["image"]["size"] = [SIZE, SIZE]
scene["data"]["file"] = os.path.join(BUILD, "Data", "terrain_plume.vts")
expected, _, _ = render(scene)

source = vtkTerrainPlumeSource()
source.Update()
camera = vtkCamera()
camera.SetPosition(*scene["camera"]["position"])
camera.SetFocalPoint(*scene["camera"]["focal_point"])
camera.SetViewUp(*scene["camera"]["view_up"])
camera.SetViewAngle(scene["camera"]["view_angle"])
color = vtkColorTransferFunction()
for s, r, g, b in scene["transfer_function"]["color"]:
    color.AddRGBPoint(s, r, g, b)
opacity = vtkPiecewiseFunction()
for s, a in scene["transfer_function"]["opacity"]:
    opacity.AddPoint(s, a)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(scene["transfer_function"]["unit_distance"])

caster = vtkCurvilinearRayCaster()
caster.SetInputData(source.GetOutput())
caster.SetArrayName("conc")
caster.SetVolumeProperty(prop)
caster.SetCamera(camera)
caster.SetImageSize(SIZE, SIZE)
check(caster.Render(), "caster renders from Python: " + caster.GetErrorMessage())
image = vtk_to_numpy(caster.GetImage()).reshape(SIZE, SIZE, 4)[::-1]
difference = np.abs(image - expected).max()
print("Python caster against cvrender: largest difference", difference)
check(difference < 1e-6, "the Python caster renders the command line's image")

mapper = vtkCurvilinearVolumeMapper()
mapper.SetInputConnection(source.GetOutputPort())
mapper.SelectScalarArray("conc")
mapper.SetScalarModeToUsePointFieldData()
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
renderer.SetActiveCamera(camera)
renderer.ResetCameraClippingRange()
window = vtkRenderWindow()
window.SetSize(SIZE, SIZE)
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.SetInputBufferTypeToRGB()
grab.Update()
shown = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
shown = shown.reshape(SIZE, SIZE, 3)[::-1] / 255.0
difference = np.abs(shown - image[..., :3]).max()
print("mapper window against the caster's colour (black background): largest difference",
      difference)
check(difference <= 2.0 / 255, "the mapper shows the caster's image")
