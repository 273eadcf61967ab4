# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark worker: renders one scene with one method and one setting, alone in its process,
so that its memory is its own. Run by run_benchmarks.py, under a display (Xvfb).

    worker.py SCENE.json METHOD --out RESULT.json [--raw IMAGE.npy] [options]

METHOD is one of
  mapper                our vtkCurvilinearVolumeMapper in a render window
  caster                our bare vtkCurvilinearRayCaster (no window, no display cost)
  bunyk                 the grid tetrahedralized (vtkDataSetTriangleFilter), rendered with
  projected_tetrahedra    vtkUnstructuredGridVolumeRayCastMapper, vtkProjectedTetrahedraMapper
  zsweep                  or vtkUnstructuredGridVolumeZSweepMapper
  fixed_point, smart    a resampled image (--image, written by `resample`) rendered with
                          vtkFixedPointVolumeRayCastMapper or vtkSmartVolumeMapper
  resample              only resamples the grid to an image (vtkResampleToImage, --resolution
                          R cubed) and saves it to --image, timing it and measuring memory
  tetrahedralize        only tetrahedralizes the grid, timing it and measuring memory

Every method renders the scene's camera, transfer functions and shading (the scene file's
vtkVolumeProperty, read with vtkCurvilinearScene as cvrender reads it) in a window of the
scene's size, lit by the renderer's automatic headlight. Timed: the first frame
(preprocessing such as tetrahedralization included; a resampled image's resampling time is
passed in with --preprocess-seconds), then later frames of a camera orbit (45 degrees of
azimuth each) until --frames are done or --orbit-budget seconds are spent (at least one).
Each frame is window.Render() followed by WaitForCompletion(), so deferred OpenGL work
counts. The first frame is also captured over a black and over a white background (not
timed): black gives the premultiplied colour, the difference gives alpha, so every
method's image is compared in premultiplied RGBA like cvrender's raw image. Memory: VmRSS
after the data is loaded and the window is up (the baseline), then the peak (VmHWM, reset
to the baseline through /proc/self/clear_refs) until the end. The result is written after
the first frame and after every later one, so a run stopped by a time limit still reports
what it finished.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

# The OpenGL overrides first: imported after other VTK modules, vtkProjectedTetrahedraMapper
# crashes in its first frame (a null OpenGL function pointer in ProjectTetrahedra).
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (OpenGL implementations)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (volume mappers' OpenGL parts)
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData, vtkStructuredGrid
from vtkmodules.vtkFiltersCore import vtkResampleToImage
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import (vtkFixedPointVolumeRayCastMapper,
                                           vtkProjectedTetrahedraMapper,
                                           vtkUnstructuredGridVolumeRayCastMapper,
                                           vtkUnstructuredGridVolumeZSweepMapper)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from curvilinear_volume.vtkCurvilinearVolumeIO import vtkCurvilinearScene
from curvilinear_volume.vtkCurvilinearVolumeRayCast import vtkCurvilinearRayCaster
from curvilinear_volume.vtkCurvilinearVolumeSystem import vtkCurvilinearSystem
from curvilinear_volume.vtkCurvilinearVolumeRendering import vtkCurvilinearVolumeMapper

LOCATORS = {"walk": 0, "heuristic": 1, "fixed-step": 2, "exhaustive": 3}
IMAGE_METHODS = ("fixed_point", "smart")
TETRAHEDRA_METHODS = ("bunyk", "projected_tetrahedra", "zsweep")


def memory():
    """VmRSS and VmHWM of this process, in bytes."""
    values = {}
    with open("/proc/self/status") as f:
        for line in f:
            key, _, rest = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                values[key] = int(rest.split()[0]) * 1024
    return values


def reset_peak():
    """Resets VmHWM to the current RSS (Linux 4.0 and later); False where it cannot."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


class Result:
    """The measurements of this run, written to disk after every change."""

    def __init__(self, path, **fields):
        self.path, self.data = path, {"frame_s": [], "complete": False, **fields}
        self.data["load_average_start"] = os.getloadavg()[0]

    def set(self, **fields):
        self.data.update(fields)
        self.data["peak_rss_bytes"] = memory()["VmHWM"]
        baseline = self.data.get("baseline_rss_bytes", 0)
        self.data["extra_bytes"] = self.data["peak_rss_bytes"] - baseline
        self.data["load_average_end"] = os.getloadavg()[0]
        times = self.data["frame_s"]
        self.data["median_frame_s"] = float(np.median(times)) if times else None
        partial = self.path + ".partial"
        with open(partial, "w") as f:
            json.dump(self.data, f, indent=1)
        os.replace(partial, self.path)


def rendered_array_only(grid, name, association):
    """A shallow copy of the grid with only the rendered array (and blanking), so that the
    built-ins resample or tetrahedralize no more than they need."""
    copy = vtkStructuredGrid()
    dimensions = [0, 0, 0]
    grid.GetDimensions(dimensions)
    copy.SetDimensions(dimensions)
    copy.SetPoints(grid.GetPoints())
    source, target = ((grid.GetPointData(), copy.GetPointData())
                      if association == vtkDataObject.FIELD_ASSOCIATION_POINTS
                      else (grid.GetCellData(), copy.GetCellData()))
    target.SetScalars(source.GetArray(name))
    for data, out in ((grid.GetPointData(), copy.GetPointData()),
                      (grid.GetCellData(), copy.GetCellData())):
        ghosts = data.GetArray("vtkGhostType")
        if ghosts is not None:
            out.AddArray(ghosts)
    return copy


def save_image(image_data, path):
    """Writes a resampled vtkImageData as .npz (geometry and point arrays)."""
    arrays = {}
    data = image_data.GetPointData()
    for index in range(data.GetNumberOfArrays()):
        arrays["array:" + data.GetArrayName(index)] = vtk_to_numpy(data.GetArray(index))
    dimensions = [0, 0, 0]
    image_data.GetDimensions(dimensions)
    np.savez(path, dimensions=dimensions, origin=image_data.GetOrigin(),
             spacing=image_data.GetSpacing(), scalars=data.GetScalars().GetName(), **arrays)


def load_image(path):
    """Reads what save_image wrote."""
    stored = np.load(path)
    image = vtkImageData()
    image.SetDimensions(*stored["dimensions"].tolist())
    image.SetOrigin(*stored["origin"].tolist())
    image.SetSpacing(*stored["spacing"].tolist())
    for key in stored.files:
        if key.startswith("array:"):
            array = numpy_to_vtk(stored[key], deep=True)
            array.SetName(key[len("array:"):])
            image.GetPointData().AddArray(array)
    image.GetPointData().SetActiveScalars(str(stored["scalars"]))
    return image


class Window:
    """A render window of the scene's size with the scene's camera."""

    def __init__(self, scene, size, background):

        self.background = background
        self.window = vtkRenderWindow()
        self.window.SetSize(size[0], size[1])
        self.window.SetMultiSamples(0)
        self.window.SetOffScreenRendering(1)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*background)
        self.window.AddRenderer(self.renderer)
        self.renderer.SetActiveCamera(scene.GetCamera())
        self.window.Render()  # the OpenGL context is part of the baseline
        self.grabber = vtkWindowToImageFilter()
        self.grabber.SetInput(self.window)
        self.grabber.SetInputBufferTypeToRGB()
        self.grabber.ReadFrontBufferOff()
        self.grabber.ShouldRerenderOff()
        self.size = size

    def render(self):
        """One timed frame."""
        start = time.perf_counter()
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        self.window.WaitForCompletion()
        return time.perf_counter() - start

    def grab(self, background):
        """Renders over a background and returns the window's RGB in [0, 1], row 0 on top."""
        self.renderer.SetBackground(*background)
        self.window.Render()
        self.grabber.Modified()
        self.grabber.Update()
        width, height = self.size
        rgb = vtk_to_numpy(self.grabber.GetOutput().GetPointData().GetScalars())
        self.renderer.SetBackground(*self.background)
        return rgb.reshape(height, width, 3)[::-1].astype(np.float32) / 255.0

    def premultiplied_rgba(self):
        """The current view as premultiplied RGBA: colour over black, alpha from white."""
        black, white = self.grab((0.0, 0.0, 0.0)), self.grab((1.0, 1.0, 1.0))
        alpha = 1.0 - (white - black)
        return np.dstack([black, np.clip(alpha.mean(axis=2), 0.0, 1.0)]), float(
            np.abs(alpha - alpha.mean(axis=2, keepdims=True)).max())


def make_mapper(args, scene, data):
    """The volume mapper of the method, configured from the options."""
    method = args.method
    if method == "mapper":
        mapper = vtkCurvilinearVolumeMapper()
        mapper.SetLocatorStrategy(LOCATORS[args.locator])
        mapper.SetSampleDistance(args.sample_distance)
        mapper.SetEarlyTerminationThreshold(args.early_termination)
        mapper.SetAutoAdjustSampleDistances(0)
    elif method == "bunyk":
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetImageSampleDistance(1.0)
    elif method == "projected_tetrahedra":
        mapper = vtkProjectedTetrahedraMapper()
    elif method == "zsweep":
        mapper = vtkUnstructuredGridVolumeZSweepMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetImageSampleDistance(1.0)
    elif method == "fixed_point":
        mapper = vtkFixedPointVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetImageSampleDistance(1.0)
        if args.sample_distance > 0:
            mapper.SetSampleDistance(args.sample_distance)
        else:  # as vtkSmartVolumeMapper (ParaView's "Ray Cast Only") sets it up
            mapper.LockSampleDistanceToInputSpacingOn()
    elif method == "smart":
        mapper = vtkSmartVolumeMapper()
        if args.sample_distance > 0:
            mapper.SetInteractiveAdjustSampleDistances(0)
            mapper.SetAutoAdjustSampleDistances(0)
            mapper.SetSampleDistance(args.sample_distance)
    else:
        raise SystemExit("worker: unknown method " + method)
    mapper.SetInputData(data)
    if method in ("mapper",) + IMAGE_METHODS:
        mapper.SelectScalarArray(scene.GetArrayName())
        if scene.GetArrayAssociation() == vtkDataObject.FIELD_ASSOCIATION_CELLS:
            mapper.SetScalarModeToUseCellFieldData()
        else:
            mapper.SetScalarModeToUsePointFieldData()
    return mapper


def configure_caster(scene, caster):
    """The scene's grid, array, property, camera, image size, step and tolerance on the
    caster (as cvrender does, Apps/CurvilinearSceneCaster.h)."""
    caster.SetInputData(scene.GetGrid())
    caster.SetArrayName(scene.GetArrayName())
    caster.SetArrayAssociation(scene.GetArrayAssociation())
    caster.SetArrayComponent(0)
    caster.SetVolumeProperty(scene.GetVolumeProperty())
    caster.SetCamera(scene.GetCamera())
    size = scene.GetImageSize()
    caster.SetImageSize(size[0], size[1])
    caster.SetSampleDistance(scene.GetSampleDistance())
    if scene.GetTolerance() > 0:
        caster.SetTolerance(scene.GetTolerance())


def run_caster(args, scene, size, result):
    """Our bare caster: the same frames without a window, threaded as cvrender is (the
    mapper selects the threaded backend itself)."""
    result.set(smp_backend=vtkCurvilinearSystem.UseThreadedBackend())
    caster = vtkCurvilinearRayCaster()
    configure_caster(scene, caster)
    caster.SetLocatorStrategy(LOCATORS[args.locator])
    caster.SetSampleDistance(args.sample_distance)
    caster.SetEarlyTerminationThreshold(args.early_termination)
    result.set(baseline_rss_bytes=memory()["VmRSS"], peak_reset=reset_peak())

    def frame():
        start = time.perf_counter()
        if not caster.Render():
            raise SystemExit("worker: " + caster.GetErrorMessage())
        return time.perf_counter() - start

    first = frame()
    image = vtk_to_numpy(caster.GetImage()).reshape(size[1], size[0], 4)[::-1]
    if args.raw:
        np.save(args.raw, image.astype(np.float32))
    result.set(first_frame_s=first, first_render_s=first, preprocess_s=0.0,
               sample_distance=caster.GetEffectiveSampleDistance())
    orbit(args, scene, result, frame)


def orbit(args, scene, result, frame):
    """Later frames of the orbit, within the frame count and the time budget."""
    camera, spent = scene.GetCamera(), 0.0
    for _ in range(args.frames):
        if result.data["frame_s"] and spent >= args.orbit_budget:
            break
        camera.Azimuth(45.0)
        seconds = frame()
        spent += seconds
        result.data["frame_s"].append(seconds)
        result.set()
    result.set(complete=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("method")
    parser.add_argument("--out", required=True)
    parser.add_argument("--raw", help="premultiplied RGBA of the first frame (.npy)")
    parser.add_argument("--locator", default="walk", choices=sorted(LOCATORS))
    parser.add_argument("--sample-distance", type=float, default=0.0,
                        help="world units; 0: the method's default")
    parser.add_argument("--early-termination", type=float, default=0.995)
    parser.add_argument("--image", help="resampled image (.npz) to write or render")
    parser.add_argument("--resolution", type=int, default=128)
    parser.add_argument("--preprocess-seconds", type=float, default=0.0,
                        help="time spent before this process (resampling)")
    parser.add_argument("--frames", type=int, default=8)
    parser.add_argument("--orbit-budget", type=float, default=30.0)
    args = parser.parse_args()

    scene = vtkCurvilinearScene()
    if not scene.ReadFile(args.scene):
        raise SystemExit("worker: " + scene.GetErrorMessage())
    with open(args.scene) as f:
        description = json.load(f)
    size = description["image"]["size"]
    start = time.perf_counter()
    if args.method not in IMAGE_METHODS and not scene.LoadGrid():
        raise SystemExit("worker: " + scene.GetErrorMessage())
    result = Result(args.out, method=args.method, load_s=time.perf_counter() - start)
    if args.method != "caster" and args.method not in IMAGE_METHODS:
        grid = scene.GetGrid()
        result.set(grid_bytes=grid.GetActualMemorySize() * 1024,
                   grid_points=grid.GetNumberOfPoints())
    if args.method == "caster":
        run_caster(args, scene, size, result)
        return
    if args.method in ("resample", "tetrahedralize"):
        result.set(baseline_rss_bytes=memory()["VmRSS"], peak_reset=reset_peak())
        grid = rendered_array_only(scene.GetGrid(), scene.GetArrayName(),
                                   scene.GetArrayAssociation())
        start = time.perf_counter()
        if args.method == "resample":
            resample = vtkResampleToImage()
            resample.SetInputDataObject(grid)
            resample.SetSamplingDimensions(args.resolution, args.resolution, args.resolution)
            resample.Update()
            output = resample.GetOutput()
            seconds = time.perf_counter() - start
            save_image(output, args.image)
        else:
            tetrahedralize = vtkDataSetTriangleFilter()
            tetrahedralize.SetInputData(grid)
            tetrahedralize.Update()
            output = tetrahedralize.GetOutput()
            seconds = time.perf_counter() - start
        result.set(preprocess_s=seconds, output_bytes=output.GetActualMemorySize() * 1024,
                   output_cells=output.GetNumberOfCells(), complete=True)
        return

    window = Window(scene, size, description["image"].get("background", [0.0, 0.0, 0.0]))
    if args.method in IMAGE_METHODS:
        result.set(baseline_rss_bytes=memory()["VmRSS"], peak_reset=reset_peak())
        start = time.perf_counter()
        data = load_image(args.image)
        load_seconds = time.perf_counter() - start  # reading the cache is not a cost of the method
        result.set(image_bytes=data.GetActualMemorySize() * 1024)
    else:
        result.set(baseline_rss_bytes=memory()["VmRSS"], peak_reset=reset_peak())
        load_seconds = 0.0
    start = time.perf_counter()
    preprocess = args.preprocess_seconds
    if args.method in TETRAHEDRA_METHODS:
        tetrahedralize = vtkDataSetTriangleFilter()
        tetrahedralize.SetInputData(rendered_array_only(
            scene.GetGrid(), scene.GetArrayName(), scene.GetArrayAssociation()))
        tetrahedralize.Update()
        data = tetrahedralize.GetOutput()
        preprocess += time.perf_counter() - start
        result.set(tetrahedra=data.GetNumberOfCells())
    elif args.method == "mapper":
        data = scene.GetGrid()
    mapper = make_mapper(args, scene, data)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(scene.GetVolumeProperty())
    window.renderer.AddVolume(volume)
    setup = time.perf_counter() - start
    first_render = window.render()
    first = setup + first_render + args.preprocess_seconds
    result.set(first_frame_s=first, first_render_s=first_render, preprocess_s=preprocess,
               image_load_s=load_seconds)
    rgba, alpha_spread = window.premultiplied_rgba()
    if args.raw:
        np.save(args.raw, rgba.astype(np.float32))
    details = {"alpha_channel_spread": alpha_spread}
    if args.method == "mapper":
        details["sample_distance"] = mapper.GetRayCaster().GetEffectiveSampleDistance()
    elif args.method == "smart":
        details["render_mode"] = {0: "default", 1: "ray cast (fixed point)", 2: "GPU",
                                  3: "OSPRay", 4: "undefined", 5: "invalid"}.get(
            mapper.GetLastUsedRenderMode(), str(mapper.GetLastUsedRenderMode()))
    elif args.method == "fixed_point":
        details["sample_distance"] = mapper.GetSampleDistance()
    result.set(**details)
    orbit(args, scene, result, window.render)


if __name__ == "__main__":
    sys.exit(main())
