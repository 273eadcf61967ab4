# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Error of an image against the reference, both premultiplied RGBA (H x W x 4, row 0 on
top, values in [0, 1]): RMSE and largest difference over all channels (reported in 1/255),
PSNR (peak 1), and the fraction of pixels whose alpha differs by more than 1/255, which
shows holes, cracks and missing or extra coverage."""
import math

import numpy as np

ALPHA_THRESHOLD = 1.0 / 255.0


def compare(image, reference):
    """A dict of rmse_255, max_255, psnr_db and alpha_mismatch (a fraction)."""
    if image.shape != reference.shape:
        raise ValueError("image %s and reference %s differ in shape"
                         % (image.shape, reference.shape))
    difference = image.astype(np.float64) - reference.astype(np.float64)
    rmse = float(np.sqrt(np.mean(difference ** 2)))
    return {
        "rmse_255": 255.0 * rmse,
        "max_255": 255.0 * float(np.abs(difference).max()),
        "psnr_db": 20.0 * math.log10(1.0 / rmse) if rmse > 0 else float("inf"),
        "alpha_mismatch": float(np.mean(np.abs(difference[..., 3]) > ALPHA_THRESHOLD)),
    }


def over_background(image, background):
    """The premultiplied image composited over a background colour, as 8-bit RGB."""
    rgb = image[..., :3] + (1.0 - image[..., 3:4]) * np.asarray(background, np.float64)
    return (np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
