#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configure and build CrystalMesh into ./build (Release: see CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
# /usr/bin/python3 is the Python ParaView's modules are built for; a python3
# earlier on PATH (pyenv, venv) must not be picked up for the wrapping.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build build -j "$(nproc)"
# The virtual environment with meshio that the writer tests read back with
# (quick when it is already there; without it only Python.writers fails).
bash scripts/setup-venv.sh || echo "build: warning: scripts/setup-venv.sh failed; the writer tests need build/venv" >&2
