#!/usr/bin/env bash
# One command that makes a fresh Debian 12 machine ready: installs every Debian
# package crater uses, then configures and builds a Release tree in build/.
#   ./setup.sh            install + configure + build
#   SKIP_APT=1 ./setup.sh configure + build only (packages already there)
# Warnings are errors when CI=true (as in CI) or CRATER_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # fits (least squares), small linear algebra
  libbox2d-dev             # rigid-body cross-check of projectile settling
  libosmesa6-dev           # offscreen OpenGL
  libpng-dev               # PNG frames and charts
  libimgui-dev libglfw3-dev  # interactive workbench
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev         # tests/bench
  libtomlplusplus-dev      # recipes
  libcli11-dev             # command line
  libfmt-dev               # formatting
  libhwy-dev               # Highway: the pair sweep on the best vector unit, chosen at run time
  ffmpeg                   # movies
  libfreetype-dev fonts-dejavu-core  # captions and labels in montages
  gnuplot-nox              # charts (a saved script per chart)
  xvfb                     # screenshots of the interactive workbench
  lammps                   # the reference engine for the contact law (lmp), run by the cross-check tests
  # ParaView (pvpython) opens a run's VTK series as a user's ParaView does, and
  # its Python's VTK reads back every .vtp/.pvd crater writes (tests; it
  # replaces python3-vtk9, with which it conflicts)
  python3-paraview python3-numpy
  pybind11-dev python3-dev  # the Python module crater (python/, docs/python.md), numpy arrays in and out
  python3-pytest python3-matplotlib  # its tests (tests/python) and the plotting example
  clang-14 libfuzzer-14-dev libclang-rt-14-dev  # the fuzz targets of tests/fuzz (libFuzzer, ASan, UBSan)
)

if [ "${SKIP_APT:-0}" != 1 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
fi

WERROR="${CRATER_WERROR:-OFF}"
[ "${CI:-}" = true ] && WERROR=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRATER_WERROR="$WERROR"
cmake --build build -j"$(nproc)"
