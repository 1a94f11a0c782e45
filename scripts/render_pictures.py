#!/usr/bin/env pvpython
"""Render README's pictures from real meshes, headless (run under xvfb-run):

    xvfb-run -a pvpython scripts/render_pictures.py

Documentation/bunny_candidate.png: the bunny at --cells 12 --levels 2 after
selection, cut open by a plane so the coarse interior and the fine boundary
show (after the paper's figure 3), tets coloured by RefinementLevel.
"""
import os
import subprocess
import tempfile

from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkCommonCore import vtkLookupTable
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

with tempfile.TemporaryDirectory() as tmp:
    mesh = os.path.join(tmp, "bunny.vtu")
    subprocess.run([os.path.join(ROOT, "build", "bin", "crystalmesh"),
                    os.path.join(ROOT, "Data", "bunny.ply"), "-o", mesh, "--cells", "12",
                    "--levels", "2", "--quiet"], check=True)
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh)
    reader.Update()
    bounds = reader.GetOutput().GetBounds()
    plane = vtkPlane()
    plane.SetOrigin(0.5 * (bounds[0] + bounds[1]), 0, 0.5 * (bounds[4] + bounds[5]))
    plane.SetNormal(0.3, 0.0, 1.0)
    cut = vtkExtractGeometry()  # whole tets on one side of the plane: a cutaway
    cut.SetInputConnection(reader.GetOutputPort())
    cut.SetImplicitFunction(plane)
    cut.ExtractInsideOn()
    cut.ExtractBoundaryCellsOn()
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(cut.GetOutputPort())
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(3)
    for i, c in enumerate([(0.35, 0.55, 0.85), (0.95, 0.75, 0.35), (0.85, 0.35, 0.30)]):
        lut.SetTableValue(i, *c, 1.0)
    lut.SetTableRange(0, 2)
    mapper = vtkDataSetMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("RefinementLevel")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(0, 2)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.15)
    ren = vtkRenderer()
    ren.AddActor(actor)
    ren.SetBackground(1, 1, 1)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(640, 560)
    win.AddRenderer(ren)
    cam = ren.GetActiveCamera()
    cam.SetPosition(0.2, 0.6, 1.0)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 1, 0)
    ren.ResetCamera()
    cam.Zoom(1.3)
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.Update()
    out = os.path.join(ROOT, "Documentation", "bunny_candidate.png")
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote", out)
