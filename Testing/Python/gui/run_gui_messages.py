# SPDX-License-Identifier: BSD-3-Clause
"""GUI messages test: start the real paraview client with the plugin and run
gui_messages.py in it, which records every message reaching ParaView's
output window (Output Messages) at error or warning level. Judged here:

- creating each proxy of the plugin (every filter, reader and writer in
  Plugin/*.xml) on a valid input, with no Apply, reports nothing;
- README's paths with their defaults report nothing: the bunny through
  Crystalline Mesher; the liver through Labels To Signed Distance and
  Crystalline Mesher, at the defaults and at Voxel Size 2; the deformation
  simulation with 3 frames on the default bunny mesh; nor does the
  terminal (ParaView's log) show an ERR or WARN line outside the expected
  step;
- an open cup, through Surface To Signed Distance and Crystalline Mesher, is
  meshed, with warnings (no error) that name its hole, and the mesh's field
  data say the winding number signed it;
- Crystalline Mesher on a raw label image meshes its labels as materials
  (85, 127, 255), with warnings only (label 84, two voxels, left out);
- every slider (a range domain with a minimum and a maximum, the data-driven
  ArrayRangeDomain ones included) has its value on these inputs inside its
  range, 5% away from both ends. LabelValue is the one exception, on purpose:
  its default is the image's largest label, the top of its range;
- the mesher's Quality Summary (port 1) shows the tets, points, inverted
  tets, min/max dihedral angles and max aspect ratio as plain numbers that
  agree with the mesh;
- the Fibre Array Name list holds the mesh's 3-component arrays and None,
  None by default; the deformation chart shows figure 11's series against
  Time (aspect change in percent, min and max dihedral angles) and no other.

usage: pvpython run_gui_messages.py PARAVIEW GUI_SCRIPT PLUGIN_DIR VDB_FILE
"""
import sys

import cmgui
import cmtest
from cmtest import check

SLIDER_MARGIN = 0.05
# A label pick, not a magnitude: the largest label is the default by design.
AT_AN_END = {("LabelsToSignedDistance", "LabelValue")}

# What the expected steps warn of: the open cup's hole (the winding number
# signs it); the liver label image's label 84, too thin to mesh, and its
# junctions' fit.
EXPECTED_WARNINGS = ("winding number", "is left out", "finest edges from the shape")


paraview, script, plugin_dir, vdb = sys.argv[1:5]
p, r = cmgui.run_paraview_script(paraview, script, "gui_messages.json",
                                 {"CRYSTALMESH_XML": plugin_dir, "CRYSTALMESH_VDB": vdb}, timeout=900)
check(r is not None, "the GUI ran the script: " + p.stderr[-2000:])
if r is not None:
    check(not r["errors"], "no error in the GUI script: " + "".join(r["errors"]))
    check(r.get("output_window") == "OutputWindow",
          f"the messages were taken from ParaView's own output window ({r.get('output_window')})")
    messages = r.get("messages", [])
    unexpected = [m for m in messages if not m["step"].startswith("expected")]
    for m in unexpected:
        print(f"  [{m['step']}] {m['level']}: {m['text'].strip()[:400]}")
    check(not unexpected, f"no error or warning while creating proxies or on README's paths "
                          f"({len(unexpected)} messages)")
    # Every proxy of the plugin was created (writers through File > Save Data's factory).
    created = set(r.get("created", []))
    for group, name in r.get("proxies", []):
        if group == "writers":
            check(name in r.get("writers", []), f"writer {name} created for a tet mesh")
        else:
            check(name in created, f"{group} {name} created on a valid input")
    # The log on the terminal agrees: no ERR or WARN line but the expected ones.
    log = [line for line in p.stderr.splitlines() if " ERR| " in line or " WARN| " in line]
    raw = [m for m in messages if m["step"].startswith("expected label")]
    # The terminal shows the expected steps' warnings (the open cup's, the raw label image's).
    expected_log = [line for line in log if " WARN| " in line and
                    any(words in line for words in EXPECTED_WARNINGS)]
    check(len(log) == len(expected_log),
          f"the terminal log has only the expected open-cup and label-image warnings ({len(log)} "
          "lines: " + " / ".join(line[-200:] for line in log[:6]) + ")")
    opened = [m for m in messages if m["step"].startswith("expected warning")]
    check(opened and all(m["level"] == "warning" for m in opened) and any("hole" in m["text"] for m in opened),
          "the open cup gives warnings, not errors, that name its hole: "
          + " / ".join(f"{m['level']}: {m['text'].strip()[:200]}" for m in opened))
    check(r.get("open_tets", 0) > 1000, f"the open cup is meshed ({r.get('open_tets')} tets)")
    check(r.get("open_field") == {"SurfaceWindingNumber": 1, "SurfaceHoles": 1},
          f"its field data: signed by the winding number, one hole ({r.get('open_field')})")
    check(r.get("raw_materials") == [85, 127, 255] and all(m["level"] == "warning" for m in raw),
          f"Crystalline Mesher on a raw label image meshes its labels ({r.get('raw_materials')}), "
          "with warnings only: " + " / ".join(f"{m['level']}: {m['text'].strip()[:200]}" for m in raw))
    check(r.get("label_value") == 255, f"LabelValue defaults to the liver's largest label ({r.get('label_value')})")
    # Sliders on real inputs.
    sliders = r.get("sliders", [])
    check(len(sliders) >= 20, f"the sliders were found ({len(sliders)})")
    for s in sliders:
        low, high, value = s["min"], s["max"], s["value"]
        margin = SLIDER_MARGIN * (high - low)
        if (s["proxy"], s["property"]) in AT_AN_END:
            check(low <= value <= high, f"{s['proxy']}.{s['property']} = {value:g} within [{low:g}, {high:g}]")
            continue
        check(low + margin <= value <= high - margin,
              f"{s['proxy']}.{s['property']} = {value:g}: inside its slider [{low:g}, {high:g}], "
              f"away from the ends")
    # The quality summary: readable single numbers, agreeing with the mesh.
    summary = r.get("summary") or {}
    for figure, value in summary.items():
        print(f"  summary: {figure} = {value:g}")
    check(summary.get("Tets") == r.get("mesh_tets"), f"summary Tets = the mesh's cells ({r.get('mesh_tets')})")
    check(summary.get("Points") == r.get("mesh_points"), "summary Points = the mesh's points")
    check(summary.get("Inverted tets") == 0, "summary: no inverted tet")
    check(20 < summary.get("Min dihedral angle (degrees)", 0) < summary.get("Max dihedral angle (degrees)", 0) < 140,
          "summary: dihedral angles within 20-140 degrees")
    check(1 < summary.get("Max aspect ratio", 0) < 4, "summary: max aspect ratio under 4")
    check(r.get("liver_tets", 0) > 10000 and r.get("liver_tets_voxel2", 0) > 10000,
          f"the liver meshed at both voxel sizes ({r.get('liver_tets')}, {r.get('liver_tets_voxel2')} tets)")
    # The deformation panel and chart.
    check(r.get("fibre_array") in ("None", "'None'"), f"Fibre Array Name defaults to None ({r.get('fibre_array')})")
    choices = r.get("fibre_choices") or []
    check("None" in choices and all(c == "None" or c not in ("AspectRatio", "MinDihedralAngle") for c in choices),
          f"Fibre Array Name lists None and 3-component arrays only ({choices})")
    check(sorted(r.get("chart_series") or []) == ["MaxAspectChangePercent", "MaxDihedralAngle", "MinDihedralAngle"],
          f"the chart shows figure 11's series by default ({r.get('chart_series')})")
    check(str(r.get("chart_x")).strip("'") == "Time" and not r.get("chart_use_index"),
          f"against Time ({r.get('chart_x')})")
cmtest.finish()
