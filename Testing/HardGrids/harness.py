# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Renders the views of one hard-grid case and runs the checks every case shares.

For each view, cvrender renders the scene with a small step and no early termination,
once with 1 thread and once with 2, and the checks are: it finishes within 120 s with
status 0; the image has no NaN or Inf; the two images are bitwise identical; and, against
the exact image (exact.py) when the case has one, against cvreference when it is built
(env CVREFERENCE) and the case picks the view, and against the image of an equivalent
view when the case names one (View.same_as): the number of pixels covered (alpha > 1/255)
in exactly one of the two images, the RMSE and the largest error over the premultiplied
RGBA, each within a stated bound. Pixels a view marks ambiguous (rays lying in a boundary
face, where "inside" is a matter of convention) are left out and counted; pixels where
both alphas are within the bounds' tie band of the threshold are ties, not mismatches.

All numbers are printed, every failure is listed, and the exit status is 1 on any
failure, 125 (skip) when the reference renderer is missing, 0 otherwise. The scenes,
grids and images stay in the case's folder under the build tree, to reproduce a failure.
"""
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass

import numpy as np

import exact

sys.path.insert(0, os.path.join(os.environ["CURVILINEAR_SOURCE"], "Testing", "Python"))
from cvtest import BUILD, CVRENDER, SKIP  # noqa: E402

CVREFERENCE = os.environ.get("CVREFERENCE", "")
TIMEOUT_S = 120  # for cvrender; cvreference is slow on purpose and gets longer
REFERENCE_TIMEOUT_S = 450
THRESHOLD = 1.0 / 255.0


@dataclass(frozen=True)
class Bounds:
    """Largest acceptable differences of one image against another. A pixel is a coverage
    tie, not a mismatch, when both alphas are within tie_band of the 1/255 threshold (an
    alpha of 0 is within 1/255 of it: a ray the reference gave no sample)."""
    coverage_pixels: int
    rmse: float
    max_error: float
    tie_band: float


# cvrender with a step of at most 1/20 of a cell against the exact integral: the midpoint
# rule's error is O(step^2), about 1e-6 here; one sample lost or doubled (a crack at a
# face) changes a pixel by sigma * step, about 7e-3, so these bounds catch it.
EXACT_BOUNDS = Bounds(coverage_pixels=0, rmse=1e-4, max_error=2e-3, tie_band=0.1 * THRESHOLD)
# cvreference samples the grid's bounding box at fixed midpoints (step = diagonal / 2000),
# so where the grid does not fill its bounding box each boundary crossing is placed only
# to within one of its steps: up to sigma_max * step (about 1e-2 for these transfer
# functions) at a pixel, a few 1e-4 RMSE. For the same reason a ray with less than a step
# inside the grid may get no sample at all, hence the wider tie band (both alphas below
# 2/255: both images show at most a barely visible pixel).
REFERENCE_BOUNDS = Bounds(coverage_pixels=0, rmse=1e-3, max_error=2e-2, tie_band=THRESHOLD)


@dataclass
class View:
    """One scene of a case with what its images are compared against."""
    name: str
    scene: dict
    sample_distance: float
    exact: np.ndarray = None  # H x W x 4 premultiplied RGBA, or None
    ambiguous: np.ndarray = None  # H x W bool, or None
    exact_bounds: Bounds = EXACT_BOUNDS
    reference_bounds: Bounds = REFERENCE_BOUNDS
    same_as: str = None  # an earlier view whose cvrender image this one must reproduce
    same_bounds: Bounds = None
    # Rendered at the renderer's default settings (the scene's own render section, the
    # default tolerance and early termination) instead of a small step without early
    # termination; the frame's error estimate is then checked against the exact image too.
    defaults: bool = False


COLORS = [[0.0, 0.1, 0.3, 1.0], [0.5, 0.2, 1.0, 0.3], [1.0, 1.0, 0.4, 0.1]]


def holes_transfer(unit_distance):
    """Constant opacity: every ray that crosses the grid must come out covered."""
    return {"color": COLORS, "opacity": [[0.0, 0.5], [1.0, 0.5]], "unit_distance": unit_distance}


def field_transfer(unit_distance):
    """Opacity ramp, transparent below 0.25 (so that empty-space skipping takes part)."""
    return {"color": COLORS, "opacity": [[0.0, 0.0], [0.25, 0.0], [1.0, 0.8]],
            "unit_distance": unit_distance}


def transfer_for(view_name, unit_distance):
    """holes_transfer for views named "*_holes", field_transfer for the others."""
    if view_name.endswith("_holes"):
        return holes_transfer(unit_distance)
    return field_transfer(unit_distance)


def linear_field(points, gradient):
    """A field linear in position, scaled to [0, 1] over the points: its values at the
    points and the function itself (see exact.py for why a linear field is exact)."""
    gradient = np.asarray(gradient, float)
    values = points @ gradient
    low, span = values.min(), np.ptp(values)
    return (values - low) / span, lambda p: (p @ gradient - low) / span


def case_folder(name):
    """A fresh folder for the case's files under the build tree."""
    folder = os.path.join(BUILD, "Testing", "HardGrids", name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def scene(grid_file, array, camera, size, transfer, association="point"):
    """A scene dict (scene-format.md) for a grid file in the same folder."""
    return {
        "version": 1,
        "data": {"file": os.path.basename(grid_file), "array": array, "association": association},
        "image": {"size": list(size), "background": [0.0, 0.0, 0.0]},
        "camera": {"view_angle": 30.0, "parallel_projection": False, "parallel_scale": 1.0,
                   **camera},
        "transfer_function": transfer,
    }


def exact_view(name, scene, points, field, sample_distance, samples=256, planes=None,
               pieces=False, **options):
    """A view compared with its exact image (exact.expected_image)."""
    expected, ambiguous = exact.expected_image(scene, points, field, samples, planes=planes,
                                               pieces=pieces)
    return View(name, scene, sample_distance, exact=expected, ambiguous=ambiguous, **options)


def plot3d_scene(xyz, q, camera, size, transfer):
    """A scene dict for the density (function 100) of a PLOT3D pair."""
    result = scene("", "Density", camera, size, transfer)
    result["data"] = {"plot3d": {"xyz": xyz, "q": q, "function": 100}, "array": "Density",
                      "association": "point"}
    return result


class Checker:
    """Collects the measured numbers and the failures of one case."""

    def __init__(self, case, folder, reference_views):
        self.case, self.folder, self.failures = case, folder, []
        self.reference_views = reference_views
        self.images = {}  # cvrender image of each view, for View.same_as

    def expect(self, condition, message):
        if not condition:
            self.failures.append(message)
            print("  FAIL:", message)
        return condition

    def run(self, tool, scene_path, raw, *options, timeout=TIMEOUT_S):
        """Runs a renderer; returns (image or None, seconds)."""
        command = [tool, scene_path, "--raw", raw, *options]
        start = time.monotonic()
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            self.expect(False, f"did not finish in {timeout} s: {' '.join(command)}")
            return None, timeout
        seconds = time.monotonic() - start
        if not self.expect(done.returncode == 0,
                           f"exit status {done.returncode}: {' '.join(command)}\n{done.stderr}"):
            return None, seconds
        return np.load(raw), seconds

    def compare(self, label, image, other, bounds, ambiguous):
        """Coverage, RMSE and largest error of image against other, outside `ambiguous`."""
        counted = ~ambiguous if ambiguous is not None else np.ones(image.shape[:2], bool)
        a, b = image[..., 3], other[..., 3]
        band = bounds.tie_band
        ties = (np.abs(a - THRESHOLD) <= band) & (np.abs(b - THRESHOLD) <= band)
        differs = (a > THRESHOLD) != (b > THRESHOLD)
        mismatch = differs & counted & ~ties
        error = np.abs(image.astype(float) - other)[counted]
        rmse = float(np.sqrt(np.mean(error ** 2))) if error.size else 0.0
        largest = float(error.max()) if error.size else 0.0
        pixels = int(mismatch.sum())
        print(f"  {label}: coverage mismatch {pixels} px = {pixels / mismatch.size:.3%} "
              f"(bound {bounds.coverage_pixels}; left out: {int((~counted).sum())} ambiguous px "
              f"of which {int((differs & ~counted).sum())} differ, "
              f"{int((differs & ties & counted).sum())} ties), "
              f"rmse {rmse:.2e} (bound {bounds.rmse:.0e}), "
              f"max {largest:.2e} (bound {bounds.max_error:.0e})")
        if pixels:
            rows, columns = np.nonzero(mismatch)
            print(f"    first mismatched pixels (row, column): "
                  f"{list(zip(rows[:8].tolist(), columns[:8].tolist()))}")
        self.expect(pixels <= bounds.coverage_pixels, f"{label}: coverage differs in {pixels} px")
        self.expect(rmse <= bounds.rmse, f"{label}: rmse {rmse:.2e} > {bounds.rmse:.0e}")
        self.expect(largest <= bounds.max_error,
                    f"{label}: max {largest:.2e} > {bounds.max_error:.0e}")

    def check_estimate(self, image, exact_image, ambiguous, stats):
        """The frame's estimated error against its true error (RMSE and largest, in 1/255):
        it must bound it, up to 0.01/255 (errors that small are the exact image's own and
        float rounding), and exceed it at most three times, up to a quarter of the
        tolerance (a pessimism the user cannot tell from well inside the tolerance).
        Measured over the pixels that are not ambiguous."""
        counted = ~ambiguous if ambiguous is not None else np.ones(image.shape[:2], bool)
        error = np.abs(image.astype(float) - exact_image)[counted] * 255.0
        rmse = float(np.sqrt(np.mean(error ** 2))) if error.size else 0.0
        largest = float(error.max()) if error.size else 0.0
        estimate, tolerance = stats["estimated_error"], stats["tolerance"]
        print(f"  estimate: RMSE {estimate['rmse']:.3g}/255 against {rmse:.3g}/255 true, "
              f"max {estimate['max']:.3g}/255 against {largest:.3g}/255 "
              f"(tolerance {tolerance:g}/255)")
        for name, estimated, true in (("rmse", estimate["rmse"], rmse),
                                      ("max", estimate["max"], largest)):
            self.expect(estimated >= true - 0.01,
                        f"estimate: {name} {estimated:.3g}/255 does not bound {true:.3g}/255")
            self.expect(estimated <= 3.0 * true + 0.25 * tolerance,
                        f"estimate: {name} {estimated:.3g}/255 exceeds {true:.3g}/255 more "
                        "than three times by more than a quarter of the tolerance")

    def view(self, view):
        """All checks of one view."""
        path = os.path.join(self.folder, f"{self.case}_{view.name}.json")
        with open(path, "w") as f:
            json.dump(view.scene, f, indent=1)
        print(f"view {view.name} ({path})")
        step = [] if view.defaults else ["--sample-distance", repr(view.sample_distance),
                                         "--early-termination", "1"]
        base = os.path.join(self.folder, f"{self.case}_{view.name}")
        one, t1 = self.run(CVRENDER, path, base + "_threads1.npy", "--threads", "1", *step)
        two, t2 = self.run(CVRENDER, path, base + "_cvrender.npy", "--threads", "2", *step,
                           "--png", base + "_cvrender.png", "--stats", base + "_stats.json")
        if one is None or two is None:
            return
        with open(base + "_stats.json") as f:
            stats = json.load(f)
        threads = stats["threads"]
        self.expect(threads == 2, f"the 2-thread render ran on {threads} thread(s)")
        # Every position inside a piece must be found on the ray: where one is not, the
        # scalar is taken linear there, an error the estimate does not see.
        unlocated = stats["counts"]["unlocated_positions"]
        self.expect(unlocated == 0, f"{unlocated} positions inside pieces not found on the ray")
        alpha = two[..., 3]
        print(f"  cvrender {t1:.2f} s (1 thread), {t2:.2f} s (2 threads), step "
              f"{view.sample_distance:g}, coverage {(alpha > THRESHOLD).mean():.1%}, "
              f"alpha max {alpha.max():.3f}")
        self.expect(np.isfinite(one).all() and np.isfinite(two).all(), "NaN or Inf in the image")
        self.expect(one.tobytes() == two.tobytes(), "images with 1 and 2 threads differ")
        self.images[view.name] = two
        if view.exact is not None:
            np.save(base + "_exact.npy", view.exact)
            self.compare("exact", two, view.exact, view.exact_bounds, view.ambiguous)
            if view.defaults:
                self.check_estimate(two, view.exact, view.ambiguous, stats)
        if view.same_as in self.images:
            self.compare(f"same as {view.same_as}", two, self.images[view.same_as],
                         view.same_bounds, view.ambiguous)
        if CVREFERENCE and view.name in self.reference_views:
            reference, seconds = self.run(CVREFERENCE, path, base + "_reference.npy",
                                          "--threads", "2", timeout=REFERENCE_TIMEOUT_S)
            if reference is not None:
                print(f"  cvreference {seconds:.2f} s")
                self.compare("reference", two, reference, view.reference_bounds, view.ambiguous)

    def finish(self):
        """Prints the verdict and exits with the status ctest expects."""
        if self.failures:
            print(f"{self.case}: {len(self.failures)} failure(s); files in {self.folder}")
            sys.exit(1)
        if not CVREFERENCE:
            print(f"{self.case}: cvreference is not built (CVREFERENCE unset): the reference "
                  "comparisons did not run, so the case is skipped")
            sys.exit(SKIP)
        print(f"{self.case}: all checks passed")


def run_case(case, folder, views, reference_views):
    """Checks every view of a case and exits (see Checker.finish). cvreference renders
    only the views named in reference_views: it is slow, so each case picks the views
    where it adds most."""
    checker = Checker(case, folder, reference_views)
    for view in views:
        checker.view(view)
    checker.finish()
