#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages that the build, the tests and headless rendering need,
# and the web view's Python packages (trame, and playwright for its browser tests) in the
# virtual environment .venv-web of the checkout, which sees the system's packages
# (ParaView's, numpy) and whose Python runs the web view's server (InSitu/Web).
# Idempotent and quick when everything is present (one dpkg query per package, one import).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  paraview paraview-dev python3-paraview   # ParaView 5.11 and its bundled VTK 9.2
  cmake ninja-build g++ python3-dev        # build
  libopenmpi-dev libglew-dev libfreetype-dev  # required by ParaView's CMake config
  python3-numpy                            # test and benchmark scripts
  gfortran                                 # Fortran binding of the in-situ API
  xvfb xauth                               # headless OpenGL for image tests
  clang-format-14 flake8                   # scripts/check-format.sh (C++ format, Python lint)
  python3-venv chromium                    # the web view: its virtual environment, browser tests
)

# The versions the web view was tested with.
web_packages=(trame==4.0.0 trame-vuetify==3.3.0 wslink==2.7.0 playwright==1.66.1)
venv="$top/.venv-web"
setup_web() {
  if "$venv/bin/python" -c "import trame, trame_vuetify, wslink, playwright" 2>/dev/null; then
    return
  fi
  echo "setup: installing ${web_packages[*]} into $venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  "$venv/bin/python" -m pip install -q "${web_packages[@]}"
}

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  setup_web
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
setup_web
