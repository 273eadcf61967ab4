#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Sets up and builds if needed, then runs every test. OpenGL tests need a display: the
# whole ctest run goes under Xvfb (retried once, as xvfb-run sometimes fails to start).
# -noreset: by default Xvfb resets whenever its last client disconnects, and a client that
# connects during the reset fails ("bad X server connection", on which VTK aborts); with
# tests running in parallel that happened to about 1% of connections.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$top/build}

"$top/scripts/build.sh"
cd "$build"
run_ctest() {
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j "$(nproc)" "$@"
}
if ! run_ctest "$@"; then
  echo "run-tests: retrying the failed tests once"
  run_ctest --rerun-failed "$@"
fi
