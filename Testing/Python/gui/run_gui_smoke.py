"""GUI smoke test: start the real paraview client with the plugin on
PV_PLUGIN_PATH, run gui_smoke.py in it, and check that every proxy of the
plugin's XML is defined, filters sit in the CrystalMesh menu category,
readers and writers are registered by extension, and the lattice shows in a view.

usage: pvpython run_gui_smoke.py PARAVIEW GUI_SCRIPT PLUGIN_XML
"""
import json
import os
import subprocess
import sys

import cmtest
from cmtest import check

paraview, script, xml = sys.argv[1:4]
env = dict(os.environ)
env["PV_PLUGIN_PATH"] = os.path.dirname(cmtest.PLUGIN)
env["CRYSTALMESH_XML"] = xml
for stale in ("gui_smoke.json", "gui_smoke.msh"):
    if os.path.exists(stale):
        os.remove(stale)
cmd = [paraview, "--dr", f"--script={script}"]
if not env.get("DISPLAY"):
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] + cmd
p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=180)
print("paraview exited", p.returncode)
check(os.path.exists("gui_smoke.json"), "the GUI ran the script: " + p.stderr[-2000:])
if os.path.exists("gui_smoke.json"):
    with open("gui_smoke.json") as f:
        r = json.load(f)
    check(not r["errors"], "no error in the GUI script: " + "".join(r["errors"]))
    check(len(r["proxies"]) >= 5, f"the XML lists the proxies: {list(r['proxies'])}")
    writers = sorted(e.get("writer_extensions") or "" for e in r["proxies"].values()
                     if e["group"] == "writers")
    check(writers == ["inp", "mesh", "msh", "node"], f"writers in the GUI session: {writers}")
    for name, e in r["proxies"].items():
        check(e["defined"], f"{name} is defined in the GUI session")
        if e["group"] == "filters":
            check(e.get("category") == "CrystalMesh", f"{name} is in the CrystalMesh menu ({e.get('category')})")
        elif e["group"] == "writers":
            check(bool(e.get("writer_extensions")), f"{name} is registered as a writer (File > Save Data)")
        else:
            check(bool(e.get("reader_extensions")), f"{name} is registered as a reader")
        print(f"  {name}: {e}")
    check(r.get("lattice_cells", 0) > 100, f"lattice in the GUI has {r.get('lattice_cells')} cells")
    check(r.get("representation") == "Surface With Edges", f"lattice shows as {r.get('representation')}")
    check(os.path.exists("gui_smoke.png") and os.path.getsize("gui_smoke.png") > 1000, "screenshot saved")
    check(r.get("saved_msh_head", "").startswith("$MeshFormat\n4.1 0 8"),
          f"Save Data wrote a Gmsh 4.1 file from the GUI: {r.get('saved_msh_head')!r}")
cmtest.finish()
