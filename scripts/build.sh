#!/usr/bin/env bash
# Configure and build CrystalMesh into ./build (Release: see CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
# /usr/bin/python3 is the Python ParaView's modules are built for; a python3
# earlier on PATH (pyenv, venv) must not be picked up for the wrapping.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build build -j "$(nproc)"
