#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark in one command: set up what is missing, build, run every measurement
# (Benchmarks/run_benchmarks.py: our ray caster beside ParaView's built-in volume mappers,
# scaling, Table 4.1) under Xvfb, the tolerance sweep (Benchmarks/tolerance_sweep.py), the
# regular-grid floor (Benchmarks/floor_benchmark.py, a few minutes), domain split against
# ray split and the ocean-model-sized grid (Benchmarks/parallel_scale.py), then regenerate
# Benchmarks/README.md, its tables and charts (Benchmarks/report.py). The full run is
# budgeted to about 70 minutes on the shared 2-core machine (run_benchmarks.py
# --budget-minutes; what it leaves out is listed in the README), plus about 25 minutes for
# parallel_scale.py and a rebuild when the sources changed; --quick takes about 10 minutes,
# leaves out parallel_scale.py and writes its report under the work folder instead, leaving
# Benchmarks/ as it is.
#
#   scripts/run-benchmarks.sh [--quick] [more run_benchmarks.py options]
#
# BUILD_DIR (default /tmp/build-bench) is the build used; BENCH_WORK (default
# /tmp/curvilinear-benchmarks) holds the generated grids, images and logs; the reference
# images are cached in ~/.cache/curvilinear-volume-benchmarks between runs.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-/tmp/build-bench}
work=${BENCH_WORK:-/tmp/curvilinear-benchmarks}
python=/usr/bin/python3

"$top/scripts/setup.sh"
if ! "$python" -c "import matplotlib" 2>/dev/null; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends python3-matplotlib
fi
BUILD_DIR="$build" "$top/scripts/build.sh"

output="$top/Benchmarks/results"
for argument in "$@"; do
  if [ "$argument" = "--quick" ]; then
    output="$work/quick/results"
  fi
done

cd "$top/Benchmarks"
run() {
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    "$python" run_benchmarks.py --build "$build" --work "$work" --output "$output" "$@"
}
# -noreset as in run-tests.sh. xvfb-run now and then fails to start its server: one retry
# when it failed at once.
started=$SECONDS
if ! run "$@"; then
  if [ $((SECONDS - started)) -gt 60 ]; then
    exit 1
  fi
  echo "run-benchmarks: retrying once"
  run "$@"
fi
PYTHONPATH="$build/python" "$python" tolerance_sweep.py --build "$build" \
  --work "$work/tolerance" --output "$output/tolerance_sweep.md"
"$python" floor_benchmark.py --build "$build" --work "$work" --output "$output/floor.md"
if [ "$output" = "$top/Benchmarks/results" ]; then
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" env PYTHONPATH="$build/python" \
    "$python" parallel_scale.py --build "$build" --work "$work/parallel_scale" \
    --output "$output/parallel_scale.md"
fi
"$python" report.py "$output/results.json"
