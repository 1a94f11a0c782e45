# SPDX-License-Identifier: BSD-3-Clause
"""GUI smoke test: start the real paraview client with the plugin on
PV_PLUGIN_PATH, run gui_smoke.py in it, and list every proxy of every
ProxyGroup of the plugin's XML (filters, readers, writers) with what the GUI
knows of it. It checks that each is defined in the GUI session, filters sit
in the CrystalMesh menu category, readers' extensions are offered by
File > Open, writers' by File > Save Data for a tet mesh (the four solver
writers: .inp, .mesh, .msh, .node), the lattice shows in a view as Surface
With Edges, and Save Data writes it as Gmsh 4.1 from the GUI.

usage: pvpython run_gui_smoke.py PARAVIEW GUI_SCRIPT PLUGIN_DIR  (its *.xml)
"""
import os
import sys

import cmgui
import cmtest
from cmtest import check

paraview, script, plugin_dir = sys.argv[1:4]
expected = [(group.get("name"), proxy.get("name"))
            for group in cmtest.plugin_xml().getroot() for proxy in group]
if os.path.exists("gui_smoke.msh"):
    os.remove("gui_smoke.msh")  # the GUI script writes it anew
p, r = cmgui.run_paraview_script(paraview, script, "gui_smoke.json", {"CRYSTALMESH_XML": plugin_dir},
                                 timeout=180)
check(r is not None, "the GUI ran the script: " + p.stderr[-2000:])
if r is not None:
    check(not r["errors"], "no error in the GUI script: " + "".join(r["errors"]))
    check(sorted(r["proxies"]) == sorted(name for _, name in expected),
          f"the GUI looked up every proxy of the XML ({len(expected)}): {sorted(r['proxies'])}")
    writers = sorted(e.get("writer_extensions") or "" for e in r["proxies"].values()
                     if e["group"] == "writers")
    check(writers == ["inp", "mesh", "msh", "node"], f"writers in the GUI session: {writers}")
    open_types = r.get("open_file_types") or ""
    save_types = r.get("save_file_types") or ""
    print(f"{'group':<9} {'proxy':<26} {'label':<28} what")
    for group, name in expected:
        e = r["proxies"].get(name, {})
        check(e.get("defined"), f"{name} is defined in the GUI session")
        kinds = []
        if group == "filters":
            kinds.append(f"filter in Filters > {e.get('category')}")
            check(e.get("category") == "CrystalMesh",
                  f"{name} is in the CrystalMesh menu ({e.get('category')})")
        if e.get("reader_extensions"):
            kinds.append(f"reader of .{e['reader_extensions']}")
            for ext in e["reader_extensions"].split():
                check(f"*.{ext}" in open_types, f"File > Open offers *.{ext} ({name})")
        if group == "writers" or e.get("writer_extensions"):
            kinds.append(f"writer of .{e.get('writer_extensions')}")
            check(bool(e.get("writer_extensions")), f"{name} is registered as a writer")
            for ext in (e.get("writer_extensions") or "").split():
                check(f"*.{ext}" in save_types, f"File > Save Data offers *.{ext} for a mesh ({name})")
        if group not in ("filters", "writers") and not e.get("reader_extensions"):
            kinds.append("source")
        print(f"{group:<9} {name:<26} {str(e.get('label')):<28} {', '.join(kinds)}")
    check(r.get("lattice_cells", 0) > 100, f"lattice in the GUI has {r.get('lattice_cells')} cells")
    check(r.get("representation") == "Surface With Edges", f"lattice shows as {r.get('representation')}")
    check(os.path.exists("gui_smoke.png") and os.path.getsize("gui_smoke.png") > 1000, "screenshot saved")
    check(r.get("saved_msh_head", "").startswith("$MeshFormat\n4.1 0 8"),
          f"Save Data wrote a Gmsh 4.1 file from the GUI: {r.get('saved_msh_head')!r}")
cmtest.finish()
