#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes every input the project parses with libFuzzer (Testing/Fuzz/README.md): installs
# clang if missing, builds the fuzz targets with CURVILINEAR_SANITIZER=fuzzer (libFuzzer +
# ASan + UBSan) in $BUILD_DIR, then runs each target for SECONDS (default 60), niced, on a
# working corpus seeded from Testing/Fuzz/corpus/<target>. Prints each target's executions
# and outcome; exits 1 if any target found a crash, a hang (-timeout), an oversized
# allocation or a failed check. Findings are in $WORK_DIR/artifacts/<target>/.
#
#   scripts/run-fuzz.sh [SECONDS] [TARGET...]
#
#   BUILD_DIR   build folder (default build-fuzz/ in the checkout)
#   WORK_DIR    working corpora and artifacts (default $BUILD_DIR/fuzz-work)
#   KEEP_GOING  1: libFuzzer's fork mode, which goes on after a finding (for long runs)
#   SEED        libFuzzer's -seed (default 0: a new random seed each run); CI fixes it so
#               that a run explores the same inputs first every time
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$top/build-fuzz}
work=${WORK_DIR:-$build/fuzz-work}
seconds=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_scene fuzz_grid_vts fuzz_grid_legacy fuzz_grid_plot3d fuzz_structured_grid
    fuzz_transfer_function)
fi

"$top/scripts/setup.sh"
missing=()
for package in clang-14 libclang-rt-14-dev llvm-14; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
export PATH="/usr/lib/llvm-14/bin:$PATH" # llvm-symbolizer for readable stacks

if [ ! -f "$build/build.ninja" ]; then
  cmake -G Ninja -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DCURVILINEAR_SANITIZER=fuzzer
fi
nice -n 10 cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"

# UBSan must stop at the first report so that libFuzzer records it as a finding.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export LSAN_OPTIONS="suppressions=$top/Testing/Fuzz/lsan.supp"
fork=()
if [ "${KEEP_GOING:-0}" = 1 ]; then
  fork=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
fi
status=0
summary=()
for target in "${targets[@]}"; do
  corpus="$work/corpus/$target"
  artifacts="$work/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$top/Testing/Fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
  dict=()
  if [ -f "$top/Testing/Fuzz/dict/$target.dict" ]; then
    dict=(-dict="$top/Testing/Fuzz/dict/$target.dict")
  fi
  log="$work/$target.log"
  echo "run-fuzz: $target for ${seconds}s (log: $log)"
  start=$(date +%s)
  result=0
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb/-malloc_limit_mb: a small input
  # that needs more than 2 GiB is a finding (the machine's limits must give an error first).
  nice -n 19 "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -seed="${SEED:-0}" -print_final_stats=1 -artifact_prefix="$artifacts/" "${dict[@]}" "${fork[@]}" \
    "$corpus" >"$log" 2>&1 || result=$?
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  if [ -z "$runs" ]; then
    runs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#' || true)
  fi
  found=$(find "$artifacts" -type f | wc -l)
  outcome="clean"
  if [ "$result" -ne 0 ] || [ "$found" -gt 0 ]; then
    outcome="FOUND $found (exit $result)"
    status=1
  fi
  summary+=("$(printf '%-24s %6ss %12s executions  corpus %5s  %s' "$target" \
    "$(($(date +%s) - start))" "${runs:-?}" "$(find "$corpus" -type f | wc -l)" "$outcome")")
done
printf '%s\n' "run-fuzz: summary" "${summary[@]}"
exit $status
