# SPDX-License-Identifier: BSD-3-Clause
# Runs inside the real paraview GUI (paraview --script=...), with
# the plugin auto-loaded from PV_PLUGIN_PATH. Writes what it found to
# gui_smoke.json in the working directory; run_gui_smoke.py judges it.
# Every proxy of every ProxyGroup of the plugin's XML is looked up, so
# filters, readers and writers are all covered as they are added.
import glob
import os
import xml.etree.ElementTree as ET

from paraview import servermanager as sm
from paraview import simple as pv

import cmgui


def run(result):
    # CRYSTALMESH_XML: the plugin's folder of XML files, one per stage.
    groups = [group for path in sorted(glob.glob(os.path.join(os.environ["CRYSTALMESH_XML"], "*.xml")))
              for group in ET.parse(path).getroot()]
    pxm = sm.ProxyManager().SMProxyManager
    for group in groups:
        for proxy in group:
            name = proxy.get("name")
            proto = pxm.GetPrototypeProxy(group.get("name"), name)
            entry = {"defined": proto is not None, "group": group.get("name"),
                     "label": proto.GetXMLLabel() if proto is not None else None}
            hints = proto.GetHints() if proto is not None else None
            if hints is not None:
                for key, tag, attribute in (("category", "ShowInMenu", "category"),
                                            ("reader_extensions", "ReaderFactory", "extensions"),
                                            ("writer_extensions", "WriterFactory", "extensions")):
                    element = hints.FindNestedElementByName(tag)
                    entry[key] = element.GetAttribute(attribute) if element else None
            result["proxies"][name] = entry
    # What File > Open offers (the readers' extensions are judged against it).
    session = sm.ActiveConnection.Session
    result["open_file_types"] = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory() \
        .GetSupportedFileTypes(session)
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
    # What File > Save Data offers for a tet mesh (the writers' extensions are judged against it).
    result["save_file_types"] = sm.vtkSMProxyManager.GetProxyManager().GetWriterFactory() \
        .GetSupportedFileTypes(lattice.SMProxy, 0)
    pv.SaveScreenshot("gui_smoke.png", view, ImageResolution=[400, 300])
    # File > Save Data of the lattice (tets) as Gmsh, through the GUI's writer factory.
    pv.SaveData("gui_smoke.msh", proxy=lattice)
    result["saved_msh_head"] = open("gui_smoke.msh").read(64) if os.path.exists("gui_smoke.msh") else ""


cmgui.report_and_exit("gui_smoke.json", run, {"proxies": {}})
