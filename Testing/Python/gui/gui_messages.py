# SPDX-License-Identifier: BSD-3-Clause
# Runs inside the real paraview GUI (paraview --script=...), with the plugin
# auto-loaded from PV_PLUGIN_PATH, and records every message that reaches
# ParaView's output window (the Output Messages panel) at error or warning
# level, tagged with the step that caused it:
#
# - "create X": every proxy of the plugin (filters, readers, writers) created
#   on a valid input, as the GUI creates it, with no Apply;
# - "apply ...": README's paths with their defaults: the bunny through
#   Crystalline Mesher; the liver through Labels To Signed Distance and
#   Crystalline Mesher, at the defaults and at Voxel Size 2; the deformation
#   simulation, 3 frames, on the default bunny mesh;
# - "expected warning: ...": an open cup (written here, opened as File > Open
#   does) through Surface To Signed Distance and Crystalline Mesher, which
#   mesh it and warn what they found.
#
# It also records every numeric property's range domain against its value,
# on these real inputs (ArrayRangeDomain sliders take their range from the
# data), and the Quality Summary table. Writes gui_messages.json and two
# screenshots (the summary spreadsheet, the figure-11 chart);
# run_gui_messages.py judges them.
import glob
import os
import xml.etree.ElementTree as ET

from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkOutputWindow

import cmgui

DATA = os.environ["CRYSTALMESH_DATA"]
step = ["start"]


def capture(result):
    """Observe the output window ParaView installed (its Output Messages
    panel): errors and warnings, with the step they came in."""
    window = vtkOutputWindow.GetInstance()
    result["output_window"] = window.GetClassName()

    def observer(level):
        @calldata_type(VTK_STRING)
        def record(caller, event, text):
            result["messages"].append({"step": step[0], "level": level, "text": str(text)})
        return record

    window.AddObserver("ErrorEvent", observer("error"))
    window.AddObserver("WarningEvent", observer("warning"))


def plugin_proxies():
    """(group, name) of every proxy in the plugin's XML."""
    return [(group.get("name"), proxy.get("name"))
            for path in sorted(glob.glob(os.path.join(os.environ["CRYSTALMESH_XML"], "*.xml")))
            for group in ET.parse(path).getroot() for proxy in group]


def ranges(proxy, label, result):
    """Each numeric property with a range domain: its value and range."""
    for name in proxy.ListProperties():
        prop = proxy.GetProperty(name)
        smprop = prop.SMProperty
        if not smprop.IsA("vtkSMIntVectorProperty") and not smprop.IsA("vtkSMDoubleVectorProperty"):
            continue
        if smprop.GetNumberOfElements() != 1 or smprop.GetInformationOnly():
            continue
        domain = smprop.FindDomain("vtkSMDoubleRangeDomain") or smprop.FindDomain("vtkSMIntRangeDomain")
        if domain is None or not (domain.GetMinimumExists(0) and domain.GetMaximumExists(0)):
            continue
        result["sliders"].append({"proxy": label, "property": name, "domain": domain.GetClassName(),
                                  "value": float(proxy.GetPropertyValue(name)),
                                  "min": domain.GetMinimum(0), "max": domain.GetMaximum(0)})


def create(label, factory, result, **inputs):
    """Create a proxy as the GUI does (no Apply) and note its sliders."""
    step[0] = "create " + label
    proxy = factory(**inputs)
    result["created"].append(label)
    ranges(proxy, label, result)
    step[0] = "idle"
    return proxy


def apply(label, proxy, view, port=0):
    """What Apply does for one output: update and show it."""
    step[0] = "apply " + label
    display = pv.Show(pv.OutputPort(proxy, port), view)
    pv.Render(view)
    step[0] = "idle"
    return display


def on_own_tab(kind, name):
    """A view in a new layout tab, as the GUI shows one (a view outside a
    layout has no window to render in)."""
    view = pv.CreateView(kind)
    pv.AssignViewToLayout(view=view, layout=pv.CreateLayout(name), hint=0)
    return view


def screenshot(path, view, size):
    step[0] = "screenshot " + path
    pv.GetLayout(view).PreviewMode = size
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=size)
    step[0] = "idle"


def run(result):
    capture(result)
    view = pv.GetActiveViewOrCreate("RenderView")
    # paraview.simple names readers by their labels.
    readers = {"OFFSurfaceReader": pv.OFFSurfaceReader, "VDBLevelSetReader": pv.OpenVDBLevelSetReader}

    # The readers, on files they read (File > Open creates them with a file).
    create("OFFSurfaceReader", readers["OFFSurfaceReader"], result,
           FileName=os.path.join(DATA, "elephant.off"))
    create("VDBLevelSetReader", readers["VDBLevelSetReader"], result,
           FileName=os.environ["CRYSTALMESH_VDB"])

    # The bunny, then each stage created on the one before it, applied with
    # a small lattice so the chain is quick.
    bunny = pv.OpenDataFile(os.path.join(DATA, "bunny.ply"))
    apply("bunny reader", bunny, view)
    sdf = create("SurfaceToSignedDistance", pv.SurfaceToSignedDistance, result, Input=bunny)
    sdf.Dimension = 48
    apply("SurfaceToSignedDistance", sdf, view)
    lattice = create("BCCLattice", pv.BCCLattice, result, Input=sdf)
    lattice.NumberOfCells = 8
    apply("BCCLattice", lattice, view)
    refiner = create("RedGreenRefiner", pv.RedGreenRefiner, result, Input=lattice, LevelSet=sdf)
    refiner.MaxLevel = 1
    apply("RedGreenRefiner", refiner, view)
    selector = create("EnvelopedNodeSelector", pv.EnvelopedNodeSelector, result,
                      Input=refiner, LevelSet=sdf)
    apply("EnvelopedNodeSelector", selector, view)
    compressor = create("BoundaryCompressor", pv.BoundaryCompressor, result,
                        Input=selector, LevelSet=sdf, Surface=bunny)
    apply("BoundaryCompressor", compressor, view)

    # Path 1: the bunny with Crystalline Mesher and its defaults.
    mesher = create("CrystallineMesher", pv.CrystallineMesher, result, Input=bunny)
    apply("CrystallineMesher on the bunny", mesher, view)
    summary_view = on_own_tab("SpreadSheetView", "Quality Summary")
    apply("CrystallineMesher's Quality Summary", mesher, summary_view, port=1)
    table = sm.Fetch(mesher, idx=1) if hasattr(sm, "Fetch") else None
    if table is not None:
        figures, values = table.GetColumnByName("Figure"), table.GetColumnByName("Value")
        result["summary"] = {figures.GetValue(r): values.GetValue(r) for r in range(table.GetNumberOfRows())}
    result["mesh_tets"] = mesher.GetDataInformation().GetNumberOfCells()
    result["mesh_points"] = mesher.GetDataInformation().GetNumberOfPoints()
    screenshot("gui_summary.png", summary_view, [560, 300])

    # The writers File > Save Data creates for a tet mesh (not written).
    for extension in ("msh", "mesh", "node", "inp"):
        writer = create("writer ." + extension, pv.CreateWriter, result,
                        filename=os.path.abspath("gui_messages." + extension), proxy=mesher)
        result["writers"].append(writer.GetXMLName())

    # Path 2: the liver through the label path, at the defaults and at Voxel Size 2.
    liver = pv.OpenDataFile(os.path.join(DATA, "liver.mha"))
    apply("liver reader", liver, view)
    labels = create("LabelsToSignedDistance", pv.LabelsToSignedDistance, result, Input=liver)
    result["label_value"] = labels.LabelValue
    apply("LabelsToSignedDistance on the liver", labels, view)
    liver_mesher = create("CrystallineMesher on a level set", pv.CrystallineMesher, result, Input=labels)
    apply("CrystallineMesher on the liver", liver_mesher, view)
    result["liver_tets"] = liver_mesher.GetDataInformation().GetNumberOfCells()
    labels.VoxelSize = 2
    apply("LabelsToSignedDistance on the liver, Voxel Size 2", labels, view)
    apply("CrystallineMesher on the liver, Voxel Size 2", liver_mesher, view)
    result["liver_tets_voxel2"] = liver_mesher.GetDataInformation().GetNumberOfCells()

    # Path 3: the deformation simulation, 3 frames, on the default bunny mesh.
    simulation = create("DeformationSimulation", pv.DeformationSimulation, result, Input=mesher)
    result["fibre_array"] = simulation.FibreArrayName
    result["fibre_choices"] = list(simulation.GetProperty("FibreArrayName").Available) \
        if hasattr(simulation.GetProperty("FibreArrayName"), "Available") else None
    simulation.NumberOfFrames = 3
    apply("DeformationSimulation", simulation, view)
    chart = on_own_tab("XYChartView", "Figure 11")
    line = apply("DeformationSimulation's chart", simulation, chart, port=2)
    visible = list(line.SeriesVisibility)
    result["chart_series"] = [visible[i] for i in range(0, len(visible), 2)
                              if visible[i + 1] == "1"] if visible and len(visible) % 2 == 0 \
        and all(v in ("0", "1") for v in visible[1::2]) else visible
    result["chart_x"] = line.XArrayName
    result["chart_use_index"] = line.UseIndexForXAxis
    screenshot("gui_chart.png", chart, [640, 420])

    # Path 4: an open surface, a cup: meshed, with a warning (not an error)
    # that says what was found.
    import soups
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.abspath("gui_open_cup.vtp"))
    writer.SetInputData(soups.polydata(soups.cylinder_cup()))
    writer.Write()
    cup = pv.OpenDataFile(os.path.abspath("gui_open_cup.vtp"))
    apply("open cup reader", cup, view)
    open_sdf = create("SurfaceToSignedDistance on an open cup", pv.SurfaceToSignedDistance, result, Input=cup)
    open_sdf.Dimension = 48
    step[0] = "expected warning: SurfaceToSignedDistance on an open cup"
    pv.UpdatePipeline(proxy=open_sdf)
    open_mesher = create("CrystallineMesher on an open cup", pv.CrystallineMesher, result, Input=cup)
    open_mesher.NumberOfCells = 12
    step[0] = "expected warning: CrystallineMesher on an open cup"
    pv.UpdatePipeline(proxy=open_mesher)
    step[0] = "idle"
    result["open_tets"] = open_mesher.GetDataInformation().GetNumberOfCells()
    fd = sm.Fetch(open_mesher).GetFieldData()
    result["open_field"] = {name: fd.GetArray(name).GetTuple1(0) for name in ("SurfaceWindingNumber", "SurfaceHoles")
                            if fd.GetArray(name) is not None}

    # Crystalline Mesher on a raw label image: its labels are the materials;
    # the liver's label 84 (two voxels) is left out with a warning, expected.
    raw = create("CrystallineMesher on a label image", pv.CrystallineMesher, result, Input=liver)
    step[0] = "expected label warning: CrystallineMesher on a raw label image"
    pv.UpdatePipeline(proxy=raw)
    step[0] = "idle"
    fd = sm.Fetch(raw).GetFieldData()
    labels = fd.GetArray("MaterialLabels")
    result["raw_materials"] = [labels.GetValue(i) for i in range(labels.GetNumberOfTuples())] if labels else []
    result["proxies"] = plugin_proxies()


cmgui.report_and_exit("gui_messages.json", run,
                      {"messages": [], "created": [], "sliders": [], "writers": []})
