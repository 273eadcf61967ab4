#!/usr/bin/env bash
# The main job: set up and build if needed, render the built-in example scene (a terrain
# following 67 x 47 x 37 grid with a pollutant plume) to PNG and print the timing.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$top/build}

"$top/scripts/build.sh"
"$build/bin/cvrender" "$build/Data/terrain_plume.json" \
  --png "$build/terrain_plume.png" --raw "$build/terrain_plume.npy" \
  --stats "$build/terrain_plume_stats.json"
echo "wrote $build/terrain_plume.png"
cat "$build/terrain_plume_stats.json"
