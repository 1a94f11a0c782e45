#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Build if needed, then run every test (C++ units, pvpython, image, GUI) with
# ctest under a virtual X display: rendering needs one. -noreset: by default
# Xvfb resets when its last client leaves and drops any client connecting
# during the reset, so with two tests in parallel one of them could fail at
# random with "bad X server connection" (xorg/xserver#1102).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/build.ninja ] || bash scripts/build.sh
cmake --build build -j "$(nproc)"
bash scripts/setup-venv.sh || echo "test: warning: no meshio venv; Python.writers will fail" >&2
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
