#!/usr/bin/env bash
# Installs the Debian 12 packages pendular needs, only those missing (run as root).
# Usage: install-deps.sh [--tests]   (--tests adds what the test suite needs beyond the build)
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libyaml-cpp-dev libhdf5-dev libosmesa6-dev libfmt-dev catch2 libcli11-dev
          libpng-dev libstb-dev pkg-config gnuplot-nox hdf5-tools)
# The tests also fuzz the YAML loaders with libFuzzer (clang), run cases over MPI ranks (OpenMPI),
# load the report in a real browser (chromium, headless) and check the house style (clang-format-14).
if [ "${1:-}" = "--tests" ]; then
  packages+=(clang libclang-rt-14-dev libomp-14-dev libopenmpi-dev openmpi-bin chromium clang-format-14)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
