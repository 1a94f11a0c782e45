# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView plugin loads in pvpython and its proxies run the pipeline on
Data/bunny.ply; the Python package imports; the XML enumerations match the
C++ enums; the writer proxies run the writer factory. (The XML defaults are
pinned to the classes' by test_settings.py.)"""
import cmtest
from cmtest import check

# The Python package of the VTK module.
import crystalmesh
for name in ("vtkSurfaceToSignedDistance", "vtkLabelsToSignedDistance", "vtkVDBLevelSetReader",
             "vtkBCCLatticeSource", "vtkRedGreenRefiner", "vtkEnvelopedNodeSelector",
             "vtkLevelSetSampler", "vtkTetQuality", "vtkMeshStageAlgorithm",
             "vtkOFFSurfaceReader", "vtkBoundaryCompressor", "vtkCrystallineMesher",
             "vtkDeformationSimulation", "vtkTetMeshWriterFactory"):
    check(hasattr(crystalmesh, name), f"crystalmesh.{name} importable")

# The solver-format writers.
WRITER_CLASSES = ("vtkTetMeshWriter", "vtkGmshMeshWriter", "vtkMeditMeshWriter",
                  "vtkTetGenMeshWriter", "vtkAbaqusMeshWriter", "vtkTetMeshFileWriter")
for name in WRITER_CLASSES:
    check(hasattr(crystalmesh, name), f"crystalmesh.{name} importable")

from paraview import simple as pv  # noqa: E402

pv.LoadPlugin(cmtest.PLUGIN, remote=False)
# paraview.simple names each proxy after its label.
for proxy in ("SurfaceToSignedDistance", "LabelsToSignedDistance", "BCCLattice", "RedGreenRefiner",
              "EnvelopedNodeSelector", "BoundaryCompressor", "CrystallineMesher",
              "OpenVDBLevelSetReader", "OFFSurfaceReader", "DeformationSimulation"):
    check(hasattr(pv, proxy), f"paraview.simple.{proxy} after LoadPlugin")

bunny = pv.PLYReader(FileNames=[cmtest.data("bunny.ply")])
sdf = pv.SurfaceToSignedDistance(Input=bunny, Dimension=64)
lat = pv.BCCLattice(Input=sdf, NumberOfCells=12)
lat.UpdatePipeline()
info = lat.GetDataInformation()
print(f"plugin pipeline: {info.GetNumberOfCells()} tets, {info.GetNumberOfPoints()} points")
check(info.GetNumberOfCells() > 1000, "BCC lattice has tets")
arrays = [lat.CellData[i].Name for i in range(len(lat.CellData))]
for a in ("AspectRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume", "RefinementLevel", "RedGreen"):
    check(a in arrays, f"cell array {a} in ParaView")
check(lat.CellData["AspectRatio"].GetRange() == lat.CellData["AspectRatio"].GetRange()
      and abs(lat.CellData["AspectRatio"].GetRange()[1] - 2 ** 0.5) < 1e-9, "aspect sqrt 2 via proxy")
check("LatticeCoordinates" in [lat.PointData[i].Name for i in range(len(lat.PointData))],
      "LatticeCoordinates point array")
refined = pv.RedGreenRefiner(Input=lat, LevelSet=sdf, MaxLevel=1)
refined.UpdatePipeline()
n_refined = refined.GetDataInformation().GetNumberOfCells()
print(f"plugin refiner: {n_refined} tets at 1 level")
check(n_refined > info.GetNumberOfCells(), "Red Green Refiner adds tets")
check(refined.CellData["RefinementLevel"].GetRange()[1] == 1, "refined to level 1")
selected = pv.EnvelopedNodeSelector(Input=refined, LevelSet=sdf)
selected.UpdatePipeline()
n_selected = selected.GetDataInformation().GetNumberOfCells()
print(f"plugin selector: {n_selected} tets kept")
check(0 < n_selected < n_refined, "Enveloped Node Selector keeps part of the mesh")
check("BoundaryNode" in [selected.PointData[i].Name for i in range(len(selected.PointData))],
      "BoundaryNode point array")
compressed = pv.BoundaryCompressor(Input=selected, LevelSet=sdf, Surface=bunny)
compressed.UpdatePipeline()
n_compressed = compressed.GetDataInformation().GetNumberOfCells()
print(f"plugin compressor: {n_compressed} tets")
# Only the mend's few collapses, flips and edge removals change tets.
check(abs(n_compressed - n_selected) <= 0.01 * n_selected,
      f"Boundary Compressor keeps the tets but for the mend's ({n_selected} -> {n_compressed})")
check(compressed.CellData["Volume"].GetRange()[0] > 0, "no compressed tet is inverted")
# The one-step mesher with its defaults, straight on the loaded surface.
mesher = pv.CrystallineMesher(Input=bunny)
mesher.UpdatePipeline()
n_mesher = mesher.GetDataInformation().GetNumberOfCells()
print(f"plugin mesher (defaults): {n_mesher} tets, aspect ratio up to "
      f"{mesher.CellData['AspectRatio'].GetRange()[1]:.2f}")
check(n_mesher > 10000, "Crystalline Mesher with its defaults meshes the bunny")
check(mesher.CellData["Volume"].GetRange()[0] > 0, "no mesher tet is inverted")
check(mesher.CellData["AspectRatio"].GetRange()[1] < 5, "the default mesh is well shaped")
# Two surfaces grouped (Group Datasets: a multiblock) are two materials, the
# later winning where they overlap: a ball inside a ball.
outer = pv.Sphere(Radius=0.8, ThetaResolution=64, PhiResolution=64)
inner = pv.Sphere(Radius=0.4, ThetaResolution=64, PhiResolution=64)
group = pv.GroupDatasets(Input=[outer, inner])
layered = pv.CrystallineMesher(Input=group, NumberOfCells=12, Levels=0)
layered.UpdatePipeline()
layers = pv.servermanager.Fetch(layered)
check(layers is not None and layers.GetNumberOfCells() > 1000,
      f"Crystalline Mesher on Group Datasets meshes ({layers.GetNumberOfCells() if layers else 0} tets)")
material = layers.GetCellData().GetArray("Material") if layers else None
check(material is not None and material.GetRange() == (1.0, 2.0),
      f"Group Datasets: materials {material.GetRange() if material else None}, want 1 and 2")
# The selector's, compressor's and mesher's outputs show as Surface With
# Edges coloured by AspectRatio (their active cell scalars; no active point
# scalars), with the mesh-wide figures as single-value field arrays.
view = pv.CreateRenderView()
for name, proxy in (("Enveloped Node Selector", selected), ("Boundary Compressor", compressed),
                    ("Crystalline Mesher", mesher)):
    shown = pv.Show(proxy, view)
    check(str(shown.Representation).strip("'") == "Surface With Edges",
          f"{name} shows as {shown.Representation}")
    check(list(shown.ColorArrayName) == ["CELLS", "AspectRatio"],
          f"{name} is coloured by {list(shown.ColorArrayName)}")
    field = {proxy.FieldData[i].Name: proxy.FieldData[i] for i in range(len(proxy.FieldData))}
    tets = proxy.GetDataInformation().GetNumberOfCells()
    for figure, want in (("MeshTets", tets), ("MeshInvertedTets", 0),
                         ("MeshMaxAspectRatio", proxy.CellData["AspectRatio"].GetRange()[1]),
                         ("MeshMinDihedralAngle", proxy.CellData["MinDihedralAngle"].GetRange()[0]),
                         ("MeshMaxDihedralAngle", proxy.CellData["MaxDihedralAngle"].GetRange()[1])):
        got = field[figure].GetRange() if figure in field else None
        check(got is not None and abs(got[0] - want) < 1e-9 and got[0] == got[1],
              f"{name}: field data {figure} = {got}, expected {want}")
sdf_range = sdf.PointData["SignedDistance"].GetRange()
check(sdf_range[0] < 0 < sdf_range[1], f"SignedDistance range {sdf_range}")

# Shipped OFF shapes open through the plugin's reader.
off = pv.OFFSurfaceReader(FileName=cmtest.data("eight.off"))
off.UpdatePipeline()
check(off.GetDataInformation().GetNumberOfCells() == 634, "eight.off has 634 faces")

# Enumerations in the XML match the C++ enum values.
xml = cmtest.plugin_xml()
mode = xml.find(".//SourceProxy[@name='LabelsToSignedDistance']/IntVectorProperty[@name='Mode']")
entries = {e.get("text"): int(e.get("value")) for e in mode.iter("Entry")}
check(entries == {"Label": crystalmesh.vtkLabelsToSignedDistance.LABEL,
                  "Threshold": crystalmesh.vtkLabelsToSignedDistance.THRESHOLD,
                  "Materials": crystalmesh.vtkLabelsToSignedDistance.MATERIALS},
      f"Mode enumeration {entries}")
def enum(proxy, prop):
    node = xml.find(f".//SourceProxy[@name='{proxy}']/IntVectorProperty[@name='{prop}']")
    return {e.get("text"): int(e.get("value")) for e in node.iter("Entry")}


BC, CM = crystalmesh.vtkBoundaryCompressor, crystalmesh.vtkCrystallineMesher
METHODS = {"Optimization": BC.OPTIMIZATION, "None": BC.NONE, "MassSpring": BC.MASS_SPRING,
           "FiniteElement": BC.FINITE_ELEMENT}
for proxy, prop, want in (
        ("BoundaryCompressor", "Method", METHODS),
        ("CrystallineMesher", "CompressionMethod", METHODS),
        ("CrystallineMesher", "RefinementCriterion", {"Interface": CM.INTERFACE,
                                                      "Curvature": CM.CURVATURE}),
        ("CrystallineMesher", "LastStage", {"Lattice": CM.LATTICE, "Refine": CM.REFINE,
                                            "Select": CM.SELECT, "Compress": CM.COMPRESS}),
        ("DeformationSimulation", "Scenario",
         {"Contraction": crystalmesh.vtkDeformationSimulation.CONTRACTION,
          "Compression": crystalmesh.vtkDeformationSimulation.COMPRESSION,
          "Twist": crystalmesh.vtkDeformationSimulation.TWIST})):
    got = enum(proxy, prop)
    check(got == want, f"{proxy}.{prop} enumeration {got}")
# Every XML proxy names a class the module exports, and every property's command exists.
for proxy in xml.iter("SourceProxy"):
    cls = getattr(crystalmesh, proxy.get("class"), None)
    check(cls is not None, f"proxy {proxy.get('name')} class {proxy.get('class')}")
    for prop in proxy:
        cmd = prop.get("command")
        if cmd and cls is not None:
            check(hasattr(cls, cmd), f"{proxy.get('class')}.{cmd} exists")
# Every writer proxy names a writer class of the module with its commands,
# and is registered for File > Save Data under its extension, which the
# writer factory maps to the format of the same name.
from paraview import servermanager as sm  # noqa: E402
pxm = sm.ProxyManager().SMProxyManager
writer_proxies = list(xml.iter("WriterProxy"))
check(len(writer_proxies) == 4, f"{len(writer_proxies)} writer proxies in the XML, want 4")
for proxy in writer_proxies:
    cls = getattr(crystalmesh, proxy.get("class"), None)
    check(cls is not None and proxy.get("class") in WRITER_CLASSES,
          f"writer proxy {proxy.get('name')} class {proxy.get('class')}")
    for prop in proxy:
        cmd = prop.get("command")
        if cmd and cls is not None:
            check(hasattr(cls, cmd), f"{proxy.get('class')}.{cmd} exists")
    check(pxm.GetPrototypeProxy("writers", proxy.get("name")) is not None,
          f"writer proxy {proxy.get('name')} is defined after LoadPlugin")
    ext = proxy.find("Hints/WriterFactory").get("extensions")
    check(crystalmesh.vtkTetMeshWriterFactory.GetFormat("plugin_check." + ext) == ext,
          f"the writer factory has the format .{ext}")
    writer = pv.CreateWriter("plugin_check." + ext, mesher)
    check(writer is not None and writer.GetXMLName() == proxy.get("name"),
          f"Save Data of .{ext} picks {writer.GetXMLName() if writer else None}, "
          f"want {proxy.get('name')}")
    del writer
cmtest.finish()
