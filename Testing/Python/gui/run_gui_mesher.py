# SPDX-License-Identifier: BSD-3-Clause
"""GUI screenshot test: start the real paraview client with the plugin on
PV_PLUGIN_PATH and run gui_mesher.py in it (File > Open Data/bunny.ply,
Crystalline Mesher with its defaults, shown as Apply shows it), then judge:

- the mesher's output reached the GUI: a vtkUnstructuredGrid of 45,000 to
  56,000 tets (50,626 at this commit) covering the bunny's bounds;
- it shows as Surface With Edges coloured by the cell array AspectRatio, the
  colour map spanning AspectRatio's range;
- the Information panel's field data hold the mesh-wide figures as single
  values that agree with the cell arrays and are good: MeshTets = the tet
  count, no inverted tet, dihedral angles within 20-140 degrees, max aspect
  ratio under 4;
- the screenshot (600 x 420, fixed camera) matches
  Testing/Data/Baseline/gui_mesher.png: vtkImageDifference's thresholded
  error at most 0.05 (two runs here differ by 0.0; the same view of a mesh
  of 15 instead of 16 cells differs by 0.12, without colouring by 5.8).
  CRYSTALMESH_NEW_BASELINE=1 makes this run's screenshot the baseline.

usage: pvpython run_gui_mesher.py PARAVIEW GUI_SCRIPT
"""
import sys

import cmgui
import cmtest
from cmtest import check

THRESHOLD = 0.05
paraview, script = sys.argv[1:3]
p, r = cmgui.run_paraview_script(paraview, script, "gui_mesher.json", timeout=540)
check(r is not None, "the GUI ran the script: " + p.stderr[-2000:])
if r is not None:
    check(not r["errors"], "no error in the GUI script: " + "".join(r["errors"]))
    check(r.get("reader") == "PLYReader", f"File > Open picked the PLY reader ({r.get('reader')})")
    cells = r.get("cells", 0)
    print(f"mesher in the GUI: {cells} tets, {r.get('points')} points, {r.get('data_type')}, "
          f"AspectRatio {r.get('aspect_range')}")
    check(r.get("data_type") == "vtkUnstructuredGrid", f"the output is a tet mesh ({r.get('data_type')})")
    check(45000 <= cells <= 56000, f"the default bunny mesh has about 50,600 tets ({cells})")
    bounds = r.get("bounds") or [0] * 6
    check(all(abs(b - e) < 0.02 for b, e in zip(bounds, (-0.499, 0.499, -0.493, 0.494, -0.386, 0.386))),
          f"the mesh covers the bunny's bounds ({bounds})")
    check(r.get("representation") == "Surface With Edges", f"shows as {r.get('representation')}")
    check(r.get("color_array") == ["CELLS", "AspectRatio"], f"coloured by {r.get('color_array')}")
    aspect = r.get("aspect_range") or [0, 0]
    lut = r.get("lut_range") or [0, 0]
    check(abs(lut[0] - aspect[0]) < 1e-6 and abs(lut[1] - aspect[1]) < 1e-6,
          f"the colour map spans AspectRatio's range ({lut} against {aspect})")
    field = r.get("field", {})
    for name in ("MeshTets", "MeshPoints", "MeshInvertedTets", "MeshMinDihedralAngle",
                 "MeshMaxDihedralAngle", "MeshMaxAspectRatio", "MeshMeanAspectRatio"):
        value = field.get(name)
        if check(value is not None and value[0] == value[1],
                 f"the Information panel shows {name} as one value ({value})"):
            print(f"  {name} = {value[0]:g}")
    value = lambda name: (field.get(name) or [float("nan")])[0]  # noqa: E731
    check(value("MeshTets") == cells, "MeshTets is the tet count")
    check(value("MeshPoints") == r.get("points"), "MeshPoints is the point count")
    check(value("MeshInvertedTets") == 0, "no tet is inverted")
    check(abs(value("MeshMaxAspectRatio") - aspect[1]) < 1e-9, "MeshMaxAspectRatio is AspectRatio's max")
    check(value("MeshMinDihedralAngle") > 20 and value("MeshMaxDihedralAngle") < 140,
          "dihedral angles within 20-140 degrees")
    check(value("MeshMaxAspectRatio") < 4, "max aspect ratio under 4")
    print("stage seconds in the GUI:", field.get("StageSeconds"))
    cmgui.check_screenshot(r, "gui_mesher.png", (600, 420), THRESHOLD)
cmtest.finish()
