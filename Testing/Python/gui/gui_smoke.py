# Runs inside the real paraview GUI (paraview --script=...), with
# the plugin auto-loaded from PV_PLUGIN_PATH. Writes what it found to
# gui_smoke.json in the working directory; run_gui_smoke.py judges it.
import json
import os
import xml.etree.ElementTree as ET

from paraview import servermanager as sm
from paraview import simple as pv

result = {"proxies": {}, "errors": []}
try:
    xml = ET.parse(os.environ["CRYSTALMESH_XML"])
    pxm = sm.ProxyManager().SMProxyManager
    for group in xml.getroot():
        for proxy in group:
            name = proxy.get("name")
            proto = pxm.GetPrototypeProxy(group.get("name"), name)
            entry = {"defined": proto is not None, "group": group.get("name")}
            if proto is not None and proto.GetHints() is not None:
                menu = proto.GetHints().FindNestedElementByName("ShowInMenu")
                entry["category"] = menu.GetAttribute("category") if menu else None
                reader = proto.GetHints().FindNestedElementByName("ReaderFactory")
                entry["reader_extensions"] = reader.GetAttribute("extensions") if reader else None
                writer = proto.GetHints().FindNestedElementByName("WriterFactory")
                entry["writer_extensions"] = writer.GetAttribute("extensions") if writer else None
            result["proxies"][name] = entry
    # Use the plugin in the GUI session: bunny -> level set -> lattice, shown.
    bunny = pv.PLYReader(FileNames=[os.path.join(os.environ["CRYSTALMESH_DATA"], "bunny.ply")])
    sdf = pv.SurfaceToSignedDistance(Input=bunny, Dimension=48)
    lattice = pv.BCCLattice(Input=sdf, NumberOfCells=8)
    view = pv.GetActiveViewOrCreate("RenderView")
    display = pv.Show(lattice, view)
    result["representation"] = str(display.GetPropertyValue("Representation")).strip("'")
    pv.ResetCamera(view)
    pv.Render(view)
    result["lattice_cells"] = lattice.GetDataInformation().GetNumberOfCells()
    pv.SaveScreenshot("gui_smoke.png", view, ImageResolution=[400, 300])
    # File > Save Data of the lattice (tets) as Gmsh, through the GUI's writer factory.
    pv.SaveData("gui_smoke.msh", proxy=lattice)
    result["saved_msh_head"] = open("gui_smoke.msh").read(64) if os.path.exists("gui_smoke.msh") else ""
except Exception:  # reported, judged by the runner
    import traceback
    result["errors"].append(traceback.format_exc())
finally:
    with open("gui_smoke.json", "w") as f:
        json.dump(result, f, indent=1, default=str)
    # The GUI has no quit call for a --script; leave once the results are on disk.
    os._exit(0)
