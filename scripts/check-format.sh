#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Checks, without changing anything, that the tracked C++ is formatted with the repository's
# .clang-format (clang-format-14, as VTK 9.2 era code is) and that the tracked Python passes
# flake8 with the repository's .flake8. Prints every offending line and exits 1 if any.
# To fix the C++: clang-format-14 -i FILE...
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"

status=0
mapfile -t cxx_files < <(git ls-files -- '*.c' '*.cxx' '*.h')
if ! clang-format-14 --dry-run --Werror "${cxx_files[@]}"; then
  echo "check-format: C++ not formatted (clang-format-14 -i on the files above)"
  status=1
fi

mapfile -t python_files < <(git ls-files -- '*.py')
if ! /usr/bin/python3 -m flake8 "${python_files[@]}"; then
  echo "check-format: Python lint failed (flake8, configuration in .flake8)"
  status=1
fi

if [ "$status" -eq 0 ]; then
  echo "check-format: ${#cxx_files[@]} C++ and ${#python_files[@]} Python files clean"
fi
exit "$status"
