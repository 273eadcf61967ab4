#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages that the build, the tests and headless rendering need.
# Idempotent and quick when everything is present (one dpkg query per package).
set -euo pipefail

packages=(
  paraview paraview-dev python3-paraview   # ParaView 5.11 and its bundled VTK 9.2
  cmake ninja-build g++ python3-dev        # build
  libopenmpi-dev libglew-dev libfreetype-dev  # required by ParaView's CMake config
  python3-numpy                            # test and benchmark scripts
  gfortran                                 # Fortran binding of the in-situ API
  xvfb xauth                               # headless OpenGL for image tests
  clang-format-14 flake8                   # scripts/check-format.sh (C++ format, Python lint)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
