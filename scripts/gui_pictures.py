# SPDX-License-Identifier: BSD-3-Clause
# Runs inside the paraview GUI for scripts/gui_pictures.sh: the bunny through
# Crystalline Mesher with its defaults, its Quality Summary beside it in a
# spreadsheet (as Apply lays them out), and the deformation simulation's
# figure-11 chart (5 frames) saved to Documentation/gui_chart.png. Leaves the
# GUI running and writes OUT/ready, so the caller can grab the whole window
# (a spreadsheet view has no SaveScreenshot here).
import os

from paraview import simple as pv

source = os.environ["CRYSTALMESH_SOURCE"]
bunny = pv.OpenDataFile(os.path.join(source, "Data", "bunny.ply"))
view = pv.GetActiveViewOrCreate("RenderView")
mesher = pv.CrystallineMesher(Input=bunny)
pv.Show(mesher, view)
simulation = pv.DeformationSimulation(Input=mesher, NumberOfFrames=5)
chart_layout = pv.CreateLayout("Figure 11")
chart = pv.CreateView("XYChartView")
pv.AssignViewToLayout(view=chart, layout=chart_layout, hint=0)
pv.Show(pv.OutputPort(simulation, 2), chart)
chart_layout.PreviewMode = [640, 420]
pv.Render(chart)
pv.SaveScreenshot(os.path.join(source, "Documentation", "gui_chart.png"), chart, ImageResolution=[640, 420])
pv.RemoveLayout(chart_layout)
layout = pv.GetLayout(view)
pv.SetActiveView(view)
layout.SplitHorizontal(0, 0.55)
sheet = pv.CreateView("SpreadSheetView")
pv.AssignViewToLayout(view=sheet, layout=layout, hint=2)
pv.Show(pv.OutputPort(mesher, 1), sheet)
pv.SetActiveSource(mesher)
pv.ResetCamera(view)
pv.Render(view)
open(os.path.join(os.environ["CRYSTALMESH_OUT"], "ready"), "w").write("1")
