#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Sanitizer runs of the ray-casting core, the command-line renderer and their tests
# (Testing/Fuzz/README.md): sets the machine up, configures one build per sanitizer with
# CURVILINEAR_SANITIZER, builds only what the tests need, and runs them with
# halt_on_error, so that any report fails its test. Prints the time of each phase; exits 1
# if any test failed.
#
#   scripts/run-sanitizers.sh [address] [thread]      (default: both)
#
#   address  ASan + LSan + UBSan: core unit tests, CLI, reference and hard-grid tests,
#            fuzz corpora and regressions, concurrency (the memory-bound test measures the
#            resident set, which ASan distorts: it runs in ordinary builds)
#   thread   TSan: the concurrency test and the core unit tests (threaded backend)
#
#   BUILD_DIR  parent of the build folders (default build-sanitizers/ in the checkout)
#   TESTS      ctest regular expression replacing the default test selection
#
# Fuzz.<target>.<input> tests replay inputs that found bugs (Testing/Fuzz/regressions); they
# fail if a bug comes back. Times on a shared 2-core machine: Testing/Fuzz/README.md.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
parent=${BUILD_DIR:-$top/build-sanitizers}
sanitizers=("$@")
if [ ${#sanitizers[@]} -eq 0 ]; then
  sanitizers=(address thread)
fi

"$top/scripts/setup.sh"
started=$(date +%s)
phase() {
  echo "run-sanitizers: $1 ($(($(date +%s) - started)) s so far)"
}

status=0
for sanitizer in "${sanitizers[@]}"; do
  build="$parent/$sanitizer"
  case "$sanitizer" in
    address)
      targets=(cvrender cvexample cvreference example-data vtkCurvilinearVolumeRayCastCxxTests
        TestConcurrentCasters fuzz_scene fuzz_grid_vts fuzz_grid_legacy fuzz_grid_plot3d
        fuzz_structured_grid fuzz_transfer_function)
      tests=${TESTS:-'RayCastCxx|^CLI\.|^Reference\.Analytic|^HardGrids\.|^Fuzz\.|^Concurrency\.'}
      # The tests' scripts and the renderers they start inherit these.
      export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:max_allocation_size_mb=2048"
      export LSAN_OPTIONS="suppressions=$top/Testing/Fuzz/lsan.supp"
      export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
      ;;
    thread)
      targets=(TestConcurrentCasters vtkCurvilinearVolumeRayCastCxxTests)
      tests=${TESTS:-'^Concurrency\.|RayCastCxx'}
      export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$top/Testing/Concurrency/tsan.supp"
      # The core tests pick the threaded backend themselves only in some cases: ask for it.
      export VTK_SMP_BACKEND_IN_USE=STDThread VTK_SMP_MAX_THREADS=2
      ;;
    *)
      echo "run-sanitizers: unknown sanitizer '$sanitizer' (address or thread)" >&2
      exit 2
      ;;
  esac
  if [ ! -f "$build/build.ninja" ]; then
    cmake -G Ninja -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DPython3_EXECUTABLE=/usr/bin/python3 -DCURVILINEAR_SANITIZER="$sanitizer"
  fi
  phase "building with $sanitizer"
  nice -n 10 cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
  phase "running tests under $sanitizer"
  (cd "$build" && ctest --output-on-failure -j "$(nproc)" -R "$tests") || status=1
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS TSAN_OPTIONS VTK_SMP_BACKEND_IN_USE VTK_SMP_MAX_THREADS
done
phase "done (exit $status)"
exit $status
