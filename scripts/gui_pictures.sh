#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# README's GUI pictures from the real paraview client: Documentation/gui_chart.png
# (the deformation chart, by SaveScreenshot) and Documentation/gui_summary.png
# (the whole window: the bunny mesh and its Quality Summary spreadsheet,
# grabbed from Xvfb's framebuffer, since a spreadsheet view cannot be saved
# as a screenshot). Needs a build (scripts/build.sh). Takes about a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'kill $paraview $xvfb 2>/dev/null || true; rm -rf "$out"' EXIT
Xvfb :87 -screen 0 1280x900x24 -fbdir "$out" -noreset & xvfb=$!
sleep 2
DISPLAY=:87 CRYSTALMESH_SOURCE=$PWD CRYSTALMESH_OUT=$out \
  PV_PLUGIN_PATH=$PWD/build/lib/paraview-plugins/CrystalMesh \
  paraview --dr --script=scripts/gui_pictures.py > "$out/log" 2>&1 & paraview=$!
for _ in $(seq 300); do [ -f "$out/ready" ] && break; sleep 1; done
[ -f "$out/ready" ] || { echo "gui_pictures: paraview did not get ready:" >&2; cat "$out/log" >&2; exit 1; }
sleep 8  # let the window paint
cp "$out/Xvfb_screen0" "$out/screen.xwd"
pvpython scripts/xwd_to_png.py "$out/screen.xwd" Documentation/gui_summary.png 0,0,1152,760
echo "wrote Documentation/gui_summary.png and Documentation/gui_chart.png"
