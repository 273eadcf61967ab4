# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""cvrender (--sample-distance 5) against the converged reference (cvreference --step 1)
on the example scene at 128 x 128, unshaded and shaded: RMSE and largest difference in
units of 1/255, PSNR, and the fraction of pixels whose alpha differs by more than 1/255.
Bounds: RMSE <= 0.5/255 and that fraction <= 0.1%."""
import time

from reftest import check, compare, example_scene, reference, render

RENDERER_STEP = "5"
REFERENCE_STEP = "1"

for name in ("terrain_plume.json", "terrain_plume_shaded.json"):
    scene = example_scene(name, (128, 128))
    start = time.monotonic()
    image, _, _ = render(scene, "--sample-distance", RENDERER_STEP)
    render_seconds = time.monotonic() - start
    start = time.monotonic()
    converged = reference(scene, "--step", REFERENCE_STEP)
    reference_seconds = time.monotonic() - start

    covered = float((converged[..., 3] > 1.0 / 255).mean())
    check(0.05 < covered < 0.9, f"{name}: the reference plume covers {covered:.1%} of the image")
    errors = compare(converged, image)
    off = 100.0 * errors["alpha_fraction"]
    print(f"{name}: RMSE {errors['rmse_255']:.3f}/255, max {errors['max_255']:.3f}/255, "
          f"PSNR {errors['psnr_db']:.1f} dB, alpha off by > 1/255 on {off:.3f}% of pixels; "
          f"cvrender {render_seconds:.2f} s, cvreference {reference_seconds:.1f} s")
    check(errors["rmse_255"] <= 0.5, f"{name}: RMSE {errors['rmse_255']:.3f}/255 > 0.5/255")
    check(errors["alpha_fraction"] <= 0.001,
          f"{name}: alpha off by more than 1/255 on {off:.3f}% of pixels (> 0.1%)")
