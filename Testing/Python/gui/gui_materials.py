# SPDX-License-Identifier: BSD-3-Clause
# Runs inside the real paraview GUI (paraview --script=...), with the plugin
# auto-loaded from PV_PLUGIN_PATH: File > Open Data/liver.mha (a label
# image), Filters > CrystalMesh > Crystalline Mesher with its defaults,
# shown the way Apply shows it, then a crinkle Clip through the middle and
# a screenshot of the render view at a fixed size and camera. Writes gui_materials.json and gui_materials.png in
# the working directory; run_gui_materials.py judges them.
import os

from paraview import simple as pv

import cmgui

SIZE = [600, 420]


def run(result):
    liver = pv.OpenDataFile(os.path.join(os.environ["CRYSTALMESH_DATA"], "liver.mha"))
    result["reader"] = liver.GetXMLName()
    view = pv.GetActiveViewOrCreate("RenderView")
    pv.Show(liver, view)
    mesher = pv.CrystallineMesher(Input=liver)
    display = pv.Show(mesher, view)
    pv.Hide(liver, view)
    result["representation"] = str(display.GetPropertyValue("Representation")).strip("'")
    result["color_array"] = list(display.ColorArrayName)
    info = mesher.GetDataInformation()
    result["cells"] = info.GetNumberOfCells()
    result["data_type"] = info.GetDataSetTypeAsString()
    result["material_range"] = list(mesher.CellData["Material"].GetRange())
    result["field"] = {mesher.FieldData[i].Name: [mesher.FieldData[i].GetRange(c)
                                                  for c in range(mesher.FieldData[i].GetNumberOfComponents())]
                       for i in range(len(mesher.FieldData))}
    fetched = pv.servermanager.Fetch(mesher)
    labels = fetched.GetFieldData().GetArray("MaterialLabels")
    tets = fetched.GetFieldData().GetArray("MaterialTets")
    result["material_labels"] = [labels.GetValue(i) for i in range(labels.GetNumberOfTuples())]
    result["material_tets"] = [tets.GetValue(i) for i in range(tets.GetNumberOfTuples())]
    lut = pv.GetColorTransferFunction("Material")
    points = lut.RGBPoints
    result["lut_range"] = [points[0], points[-4]]
    # To see inside, as a user would: a crinkle clip (whole tets) through
    # the middle, shown as Surface so the materials' colours read.
    bounds = info.GetBounds()
    centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    clip = pv.Clip(Input=mesher, ClipType="Plane", Crinkleclip=1)
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = [0.0, -1.0, 0.0]
    cut = pv.Show(clip, view)
    pv.Hide3DWidgets(proxy=clip.ClipType)  # the plane's widget is not the mesh
    pv.Hide(mesher, view)
    pv.ColorBy(cut, ("CELLS", "Material"))
    cut.SetRepresentationType("Surface")
    result["clip_cells"] = clip.GetDataInformation().GetNumberOfCells()
    # The camera from the mesh's bounds, looking at the cut face.
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    cmgui.fixed_picture(pv, view, cut, SIZE, focal=centre,
                        position=(centre[0] + 0.6 * size, centre[1] - 1.9 * size, centre[2] + 0.9 * size),
                        up=(0.0, 0.0, 1.0))
    result["view_size"] = list(view.ViewSize)
    pv.SaveScreenshot("gui_materials.png", view, ImageResolution=SIZE, TransparentBackground=0)
    # The plugin's pqMaterialColoring made the map categorical when the
    # mesh's data reached the view: one annotation per label.
    result["lut_categorical"] = int(lut.InterpretValuesAsCategories)
    result["lut_annotations"] = list(lut.Annotations)
    result["lut_colors"] = len(lut.IndexedColors) // 3


cmgui.report_and_exit("gui_materials.json", run)
