#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The main job: set up and build if needed, render the built-in example scene (a terrain
# following 67 x 47 x 37 grid with a pollutant plume) with the command-line renderer to
# PNG and print the timing; then the picture that explains it: the same view through the
# VTK mapper over the terrain (the grid's bottom surface) inside the grid's outline
# (scripts/example_picture.py, under Xvfb when there is no display).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$top/build}

"$top/scripts/build.sh"
"$build/bin/cvrender" "$build/Data/terrain_plume.json" \
  --png "$build/terrain_plume.png" --raw "$build/terrain_plume.npy" \
  --stats "$build/terrain_plume_stats.json"
echo "wrote $build/terrain_plume.png"
cat "$build/terrain_plume_stats.json"

picture=(env PYTHONPATH="$build/python" /usr/bin/python3 "$top/scripts/example_picture.py"
  "$build/Data/terrain_plume.json" "$build/terrain_plume_picture.png")
if [ -n "${DISPLAY:-}" ]; then
  "${picture[@]}"
else
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${picture[@]}"
fi
