# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Shared pieces of the ParaView tests of the Curvilinear Volume plugin (pvpython, pvbatch
and the paraview GUI import this): the plugin, the scenes (the example terrain plume and
the PLOT3D datasets, as scene-format dictionaries), ParaView sources that hand each MPI
rank its own blocks, a render view set up from a scene, and image comparisons. Test code
only. Environment (set by CMake): CURVILINEAR_PLUGIN, CURVILINEAR_SOURCE,
CVRENDER, PYTHONPATH with the build's python folder.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import plot3d_data  # noqa: E402  (the real datasets and their view, shared with the benchmark)

SKIP = 125
PLUGIN = os.environ.get("CURVILINEAR_PLUGIN", "")
SOURCE = os.environ.get("CURVILINEAR_SOURCE", "")
CVRENDER = os.environ.get("CVRENDER", "")
BASELINES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "Data", "Baseline")
TYPE = "Curvilinear Volume"


def run_with_display(command, env, timeout, name):
    """Runs a ParaView process and returns its CompletedProcess; runs it again (up to three
    times in all) when a process could not connect to the X server. An X server started
    without -noreset (a plain `xvfb-run`) resets whenever its last client leaves, and a
    connection made during the reset fails; scripts/run-tests.sh passes -noreset, this
    covers other servers. Fails the test when it does not finish in time."""
    for attempt in range(3):
        if attempt:
            time.sleep(2.0)
        try:
            done = subprocess.run(command, capture_output=True, text=True, env=env,
                                  timeout=timeout)
        except subprocess.TimeoutExpired:
            check(False, f"{name}: not finished after {timeout} s")
        if done.returncode == 0 or "bad X server connection" not in done.stdout + done.stderr:
            return done
        print(f"{name}: a process could not connect to the X server; once more", flush=True)
    return done


def check(condition, message):
    """Fails the test with a message (tests must be able to fail)."""
    if not condition:
        print("FAIL:", message, flush=True)
        sys.exit(1)


def skip(message):
    print("SKIP:", message, flush=True)
    sys.exit(SKIP)


def load_plugin():
    """Loads the plugin where it is needed: on the server (in pvbatch: every MPI rank; in
    pvpython without a server the one process), and also on the client when connected to a
    separate server (loading it twice into one process is an error)."""
    from paraview import servermanager, simple
    if not os.path.isfile(PLUGIN):
        skip(f"plugin {PLUGIN!r} not built")
    if servermanager.ActiveConnection.IsRemote():
        simple.LoadPlugin(PLUGIN, remote=False, ns={})
    simple.LoadPlugin(PLUGIN, remote=True, ns={})


# --- scenes ---------------------------------------------------------------------------

def terrain_scene():
    """The example scene (Data/terrain_plume.json) without its data file."""
    with open(os.path.join(SOURCE, "Data", "terrain_plume.json")) as f:
        return json.load(f)


def plot3d_files(name):
    """(xyz, q) of a PLOT3D dataset of the repository (Data/Real)."""
    xyz, q = plot3d_data.files(name)
    check(os.path.isfile(xyz) and os.path.isfile(q), f"{name}: no {xyz} or {q}")
    return xyz, q


def read_plot3d(name):
    """The dataset's single grid, with the density array named "Density"."""
    return plot3d_data.read_density(*plot3d_files(name))


def plot3d_scene(name):
    """A scene of a PLOT3D dataset in the view the other tests and the benchmark take of
    it (Testing/Python/plot3d_data.py)."""
    xyz, q = plot3d_files(name)
    centre, radius = plot3d_data.bounding_sphere(read_plot3d(name))
    return {
        "version": 1,
        "data": {"plot3d": {"xyz": xyz, "q": q, "function": 100}, "array": "Density"},
        "image": {"size": [300, 300], "background": [0.08, 0.08, 0.12]},
        "camera": plot3d_data.camera(centre, radius, *plot3d_data.OBLIQUE),
        "transfer_function": plot3d_data.field_transfer(name, radius),
    }


# --- sources that partition the data over MPI ranks -----------------------------------

# Code run inside a ProgrammableSource on every rank: it builds the whole grid as `whole`.
_TERRAIN_CODE = r"""
from curvilinear_volume.vtkCurvilinearVolumeExampleData import vtkTerrainPlumeSource
source = vtkTerrainPlumeSource()
source.Update()
whole = source.GetOutput()
"""
# Each rank reads by itself (the reader would otherwise read collectively with the global
# MPI controller).
_PLOT3D_CODE = r"""
from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
from vtkmodules.vtkParallelCore import vtkDummyController
reader = vtkMultiBlockPLOT3DReader()
reader.SetController(vtkDummyController())
reader.SetXYZFileName({xyz!r})
reader.SetQFileName({q!r})
reader.SetByteOrderToBigEndian()
reader.SetScalarFunctionNumber(100)
reader.Update()
whole = reader.GetOutput().GetBlock(0)
"""

# Cuts the whole grid into `blocks` slabs along index `axis` (sharing their faces) and
# keeps, in a multi-block dataset of `blocks` blocks, the slabs this rank owns: slab b
# belongs to rank b * ranks // blocks ("contiguous") or to rank b % ranks ("interleaved",
# so that every rank's slabs alternate with the others' along the axis and their bounds
# overlap).
_BLOCKS_SCRIPT = r"""
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
from vtkmodules.vtkFiltersExtraction import vtkExtractGrid
info = self.GetOutputInformation(0)
rank, ranks = info.Get(sddp.UPDATE_PIECE_NUMBER()), info.Get(sddp.UPDATE_NUMBER_OF_PIECES())
dims = [0, 0, 0]
whole.GetDimensions(dims)
blocks, axis, mode = {blocks}, {axis}, "{mode}"
cuts = [int(b * (dims[axis] - 1) / blocks + 0.5) for b in range(blocks + 1)]
output = self.GetOutput()
output.SetNumberOfBlocks(blocks)
for b in range(blocks):
    owner = b % ranks if mode == "interleaved" else b * ranks // blocks
    if owner != rank:
        continue
    voi = [0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1]
    voi[2 * axis], voi[2 * axis + 1] = cuts[b], cuts[b + 1]
    extract = vtkExtractGrid()
    extract.SetInputData(whole)
    extract.SetVOI(*voi)
    extract.Update()
    block = vtkStructuredGrid()
    block.ShallowCopy(extract.GetOutput())
    output.SetBlock(b, block)
"""

# The same grid as one vtkStructuredGrid that ParaView's pipeline splits into extents, one
# per rank (the way a parallel structured reader is split).
_EXTENT_INFORMATION = r"""
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
dims = {dims}
info.Set(sddp.WHOLE_EXTENT(), 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
info.Set(vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT(), 1)
"""
_EXTENT_SCRIPT = r"""
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.vtkFiltersExtraction import vtkExtractGrid
extract = vtkExtractGrid()
extract.SetInputData(whole)
extract.SetVOI(*self.GetOutputInformation(0).Get(sddp.UPDATE_EXTENT()))
extract.Update()
self.GetOutput().ShallowCopy(extract.GetOutput())
"""


def grid_code(dataset):
    """Python code, run on each rank, that builds the dataset's whole grid as `whole`."""
    if dataset == "terrain":
        return _TERRAIN_CODE
    xyz, q = plot3d_files(dataset)
    return _PLOT3D_CODE.format(xyz=xyz, q=q)


def blocks_source(dataset, blocks, axis=0, mode="contiguous"):
    """A multi-block ParaView source: the grid in slabs, each rank holding its own."""
    from paraview import simple
    source = simple.ProgrammableSource(registrationName=f"{dataset}-{mode}-{blocks}")
    source.OutputDataSetType = "vtkMultiblockDataSet"
    source.Script = grid_code(dataset) + _BLOCKS_SCRIPT.format(
        blocks=blocks, axis=axis, mode=mode)
    return source


def extent_source(dataset):
    """A structured-grid ParaView source split into extents by ParaView's pipeline."""
    from paraview import simple
    dims = [0, 0, 0]
    if dataset == "terrain":
        from curvilinear_volume.vtkCurvilinearVolumeExampleData import vtkTerrainPlumeSource
        dims = list(vtkTerrainPlumeSource().GetDimensions())
    else:
        read_plot3d(dataset).GetDimensions(dims)
    source = simple.ProgrammableSource(registrationName=f"{dataset}-extents")
    source.OutputDataSetType = "vtkStructuredGrid"
    source.ScriptRequestInformation = _EXTENT_INFORMATION.format(dims=dims)
    source.Script = grid_code(dataset) + _EXTENT_SCRIPT
    return source


# --- views ------------------------------------------------------------------------------

def make_view(scene, size=None):
    """A render view with the scene's camera, size and background, nothing else drawn."""
    from paraview import simple
    width, height = size or scene["image"]["size"]
    view = simple.CreateView("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0
    view.Background = scene["image"].get("background", [0.0, 0.0, 0.0])
    set_camera(view, scene["camera"])
    return view


def set_camera(view, camera):
    """The view's camera from a scene's (perspective) camera."""
    view.CameraPosition = camera["position"]
    view.CameraFocalPoint = camera["focal_point"]
    view.CameraViewUp = camera["view_up"]
    view.CameraViewAngle = camera.get("view_angle", 30.0)
    view.CameraParallelProjection = 0


def show_volume(source, view, scene):
    """Shows the source as "Curvilinear Volume" with the scene's transfer functions."""
    from paraview import simple
    display = simple.Show(source, view)
    display.SetRepresentationType(TYPE)
    array = scene["data"]["array"]
    simple.ColorBy(display, ("POINTS", array))
    transfer = scene["transfer_function"]
    lut = simple.GetColorTransferFunction(array)
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [v for row in transfer["color"] for v in row]
    opacity = simple.GetOpacityTransferFunction(array)
    opacity.Points = [v for s, a in transfer["opacity"] for v in (s, a, 0.5, 0.0)]
    display.ScalarOpacityUnitDistance = transfer.get("unit_distance", 1.0)
    shading = scene.get("shading", {})
    display.Shade = 1 if shading.get("enabled") else 0
    if "sample_distance" in scene.get("render", {}):
        display.SampleDistance = scene["render"]["sample_distance"]
    return display


def save(view, path):
    """Renders the view (still) and saves it as PNG at the view's size."""
    from paraview import simple
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(view.ViewSize))
    return read_png(path)


def read_png(path):
    """RGB in [0, 1], row 0 at the top."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    return values[::-1, :, :3].astype(np.float64) / 255.0


def difference(a, b, label):
    """Largest and RMS difference of two RGB images, in 8-bit levels, printed."""
    check(a.shape == b.shape, f"{label}: image sizes differ: {a.shape} and {b.shape}")
    error = np.abs(a - b)
    # Rounded so that one 8-bit level is 1.0, not 1.0000000000000002.
    largest = round(255.0 * error.max(), 6)
    rmse = 255.0 * np.sqrt(np.mean(error ** 2))
    print(f"{label}: max {largest:.2f}/255, RMSE {rmse:.3f}/255", flush=True)
    return largest, rmse


def covered(image, background, levels=10):
    """Number of pixels that differ from the background by more than `levels`/255."""
    return int((np.abs(image - np.asarray(background)).max(axis=2) > levels / 255.0).sum())


def cvrender(scene, size):
    """The command-line renderer's image of the scene over its background (RGB, row 0 at
    the top), an independent rendering of the same view."""
    if not os.path.isfile(CVRENDER):
        skip(f"cvrender {CVRENDER!r} not built")
    scene = json.loads(json.dumps(scene))
    scene["image"]["size"] = list(size)
    with tempfile.TemporaryDirectory() as folder:
        if "file" in scene["data"] and not os.path.isabs(scene["data"]["file"]):
            scene["data"]["file"] = os.path.join(
                os.environ["CURVILINEAR_BUILD"], "Data", scene["data"]["file"])
        path, raw = os.path.join(folder, "scene.json"), os.path.join(folder, "out.npy")
        with open(path, "w") as f:
            json.dump(scene, f)
        done = subprocess.run([CVRENDER, path, "--raw", raw], capture_output=True, text=True)
        check(done.returncode == 0, f"cvrender failed: {done.stderr}")
        rgba = np.load(raw).astype(np.float64)
    background = np.asarray(scene["image"].get("background", [0.0, 0.0, 0.0]))
    return rgba[:, :, :3] + (1.0 - rgba[:, :, 3:4]) * background


def compare_baseline(image, name, max_levels, rmse_levels, folder=BASELINES):
    """The baseline check of every Python image test (ParaView, in situ): the image must be
    within `max_levels`/255 everywhere and an RMSE of `rmse_levels`/255 of <folder>/<name>.png
    or of one of its alternates <name>_1.png, <name>_2.png, ... (as VTK names them). With
    CURVILINEAR_BASELINE_OUT set, also writes the image there as <name>.png, for a new
    baseline, and passes when there is none yet."""
    out = os.environ.get("CURVILINEAR_BASELINE_OUT")
    if out:
        write_png(image, os.path.join(out, name + ".png"))
    candidates = []
    path = os.path.join(folder, name + ".png")
    while os.path.isfile(path):
        candidates.append(path)
        path = os.path.join(folder, f"{name}_{len(candidates)}.png")
    if out and not candidates:
        print(f"{name}: no baseline yet, written to {out}", flush=True)
        return
    check(candidates, f"no baseline {name}.png in {folder}")
    results = [difference(image, read_png(c), f"{name} against {os.path.basename(c)}")
               for c in candidates]
    check(any(m <= max_levels and r <= rmse_levels for m, r in results),
          f"{name}: no baseline within max {max_levels}/255 and RMSE {rmse_levels}/255")


def write_png(rgb, path):
    """Writes RGB in [0, 1] (row 0 at the top) as an 8-bit PNG."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    height, width, _ = rgb.shape
    data = np.ascontiguousarray((np.clip(rgb[::-1], 0, 1) * 255 + 0.5).astype(np.uint8))
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(data.reshape(-1, 3)))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def mpi_ranks():
    """Number of ranks of this pvbatch run (1 for pvpython)."""
    from paraview import servermanager
    return servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
