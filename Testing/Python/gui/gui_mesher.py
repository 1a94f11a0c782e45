# SPDX-License-Identifier: BSD-3-Clause
# Runs inside the real paraview GUI (paraview --script=...), with the plugin
# auto-loaded from PV_PLUGIN_PATH: File > Open Data/bunny.ply, Filters >
# CrystalMesh > Crystalline Mesher with its defaults, shown the way Apply
# shows it (the same pipeline controller), then a screenshot of the render
# view at a fixed size and camera. Writes gui_mesher.json and gui_mesher.png
# in the working directory; run_gui_mesher.py judges them.
import os

from paraview import simple as pv

import cmgui

SIZE = [600, 420]


def run(result):
    # File > Open: the reader ParaView's reader factory picks for .ply.
    bunny = pv.OpenDataFile(os.path.join(os.environ["CRYSTALMESH_DATA"], "bunny.ply"))
    result["reader"] = bunny.GetXMLName()
    view = pv.GetActiveViewOrCreate("RenderView")
    pv.Show(bunny, view)
    # Apply of Crystalline Mesher with the defaults; Apply hides the input.
    mesher = pv.CrystallineMesher(Input=bunny)
    display = pv.Show(mesher, view)
    pv.Hide(bunny, view)
    result["representation"] = str(display.GetPropertyValue("Representation")).strip("'")
    result["color_array"] = list(display.ColorArrayName)
    info = mesher.GetDataInformation()
    result["cells"] = info.GetNumberOfCells()
    result["points"] = info.GetNumberOfPoints()
    result["data_type"] = info.GetDataSetTypeAsString()
    result["bounds"] = list(info.GetBounds())
    # The Information panel's field data: single-value arrays.
    result["field"] = {mesher.FieldData[i].Name: list(mesher.FieldData[i].GetRange())
                       for i in range(len(mesher.FieldData))}
    result["aspect_range"] = list(mesher.CellData["AspectRatio"].GetRange())
    lut = pv.GetColorTransferFunction("AspectRatio")
    points = lut.RGBPoints
    result["lut_range"] = [points[0], points[-4]]
    cmgui.fixed_picture(pv, view, display, SIZE, focal=(0.0, 0.0, 0.0), position=(1.36, 0.99, 2.36),
                        up=(0.0, 1.0, 0.0))
    result["view_size"] = list(view.ViewSize)
    pv.SaveScreenshot("gui_mesher.png", view, ImageResolution=SIZE, TransparentBackground=0)


cmgui.report_and_exit("gui_mesher.json", run)
