#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Groups a fuzz target's findings (libFuzzer artifacts) by where they fail: runs each one
# again and prints one line per distinct failure (sanitizer summary or failed check, and
# the first frame in our code), with how many artifacts share it and one example.
#
#   Testing/Fuzz/triage.sh BUILD_DIR/bin/fuzz_<target> ARTIFACT_DIR
set -uo pipefail
binary=$1
folder=$2
here=$(cd "$(dirname "$0")" && pwd)
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/lsan.supp"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
for artifact in "$folder"/*; do
  [ -f "$artifact" ] || continue
  log=$(timeout 120 "$binary" "$artifact" 2>&1)
  what=$(grep -m1 -oE "FUZZ CHECK FAILED: [a-z ]+|SUMMARY: [A-Za-z]+: [A-Za-z-]+|runtime error: [a-z ]+|Assertion .{0,60}|ERROR: libFuzzer: [a-z-]+" <<<"$log")
  where=$(grep -oE "in (vtkCurvilinear|curvilinear_fuzz|vtk[A-Za-z0-9_]+::)[A-Za-z0-9_:<>~]+" <<<"$log" | head -1)
  echo "${what:-passes now} | ${where:-} | $artifact"
done | sort | awk -F' [|] ' '{ key = $1 " | " $2; count[key]++; example[key] = $3 }
  END { for (k in count) printf "%4d  %s  (e.g. %s)\n", count[k], k, example[k] }' | sort -rn
