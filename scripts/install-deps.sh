#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs every Debian 12 package CrystalMesh needs to build, test and run.
# README and .ci/run both call this script; keep the list here only.
# paraview-dev alone is not enough: find_package(ParaView) also looks for the
# Qt5, HDF5/MPI, GDAL, codec and GL development packages listed below.
# openmpi-bin: mpirun, for crystalmesh-mpi and pvbatch/pvserver under MPI
# (Debian's ParaView is built with Open MPI).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  cmake ninja-build g++ git
  paraview paraview-dev python3-paraview
  libopenvdb-dev libboost-iostreams-dev libeigen3-dev libtbb-dev
  xvfb xauth
  libqt5svg5-dev qttools5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  libhdf5-openmpi-dev libutfcpp-dev libtheora-dev libavformat-dev libswscale-dev
  libgl2ps-dev libgdal-dev libglew-dev libfreetype-dev libdouble-conversion-dev
  python3-venv
  openmpi-bin libopenmpi-dev
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
