# SPDX-License-Identifier: BSD-3-Clause
"""GUI test of a label image (issue "several materials"): start the real
paraview client with the plugin on PV_PLUGIN_PATH and run gui_materials.py
in it (File > Open Data/liver.mha, Crystalline Mesher with its defaults,
shown as Apply shows it), then judge:

- File > Open read the label image with the MetaImage reader, and the
  mesher's output reached the GUI: a vtkUnstructuredGrid of 40,000 to
  64,000 tets (51,945 at this commit);
- it holds the liver's three labels that survive smoothing (85, 127, 255;
  84 is thinner than the smoothing) as materials, each with tets, and
  MaterialTets adds up to the tet count;
- it shows as Surface With Edges coloured by the cell array Material, the
  colour map spanning the labels, made categorical by the plugin
  (pqMaterialColoring): one annotation per label, a colour each;
- the screenshot (600 x 420, fixed view) matches
  Testing/Data/Baseline/gui_materials.png: vtkImageDifference's thresholded
  error at most 0.05. CRYSTALMESH_NEW_BASELINE=1 makes this run's
  screenshot the baseline.

usage: pvpython run_gui_materials.py PARAVIEW GUI_SCRIPT
"""
import sys

import cmgui
import cmtest
from cmtest import check

THRESHOLD = 0.05
paraview, script = sys.argv[1:3]
p, r = cmgui.run_paraview_script(paraview, script, "gui_materials.json", timeout=840)
check(r is not None, "the GUI ran the script: " + p.stderr[-2000:])
if r is not None:
    check(not r["errors"], "no error in the GUI script: " + "".join(r["errors"]))
    check(r.get("reader") == "MetaImageReader", f"File > Open picked the MetaImage reader ({r.get('reader')})")
    cells = r.get("cells", 0)
    print(f"mesher in the GUI: {cells} tets, {r.get('data_type')}, materials {r.get('material_labels')} "
          f"with {r.get('material_tets')} tets")
    check(r.get("data_type") == "vtkUnstructuredGrid", f"the output is a tet mesh ({r.get('data_type')})")
    check(40000 <= cells <= 64000, f"the default liver mesh has about 52,000 tets ({cells})")
    check(r.get("material_labels") == [85, 127, 255], f"the materials are 85, 127, 255 ({r.get('material_labels')})")
    tets = r.get("material_tets") or []
    check(len(tets) == 3 and min(tets) > 0 and sum(tets) == cells,
          f"every material has tets, and they add up to the mesh ({tets})")
    check(r.get("representation") == "Surface With Edges", f"shows as {r.get('representation')}")
    check(r.get("color_array") == ["CELLS", "Material"], f"coloured by {r.get('color_array')}")
    material = r.get("material_range") or [0, 0]
    lut = r.get("lut_range") or [0, 0]
    check(material == [85, 255] and abs(lut[0] - 85) < 1e-6 and abs(lut[1] - 255) < 1e-6,
          f"the colour map spans the labels ({lut}, Material {material})")
    check(r.get("lut_categorical") == 1, "the Material map is categorical (Interpret Values As Categories)")
    check(r.get("lut_annotations") == ["85", "85", "127", "127", "255", "255"],
          f"one annotation per label ({r.get('lut_annotations')})")
    check((r.get("lut_colors") or 0) >= 3, f"a colour per label ({r.get('lut_colors')} indexed colours)")
    cmgui.check_screenshot(r, "gui_materials.png", (600, 420), THRESHOLD)
cmtest.finish()
