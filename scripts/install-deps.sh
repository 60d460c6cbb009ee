#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian packages cfddem's build, tests, examples and benchmarks need, if missing.
# Usage: bash scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
# libliggghts-dev, libopenmpi-dev, openmpi-bin: dem::Liggghts (cfddem::liggghts) and its tests, one under mpirun
packages=(cmake g++ make libeigen3-dev catch2 libbenchmark-dev python3 nlohmann-json3-dev libcli11-dev gnuplot-nox
          libliggghts-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present (${packages[*]})"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
