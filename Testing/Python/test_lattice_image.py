"""Image regression: the BCC lattice of Data/bunny.ply rendered headless and
compared with Testing/Data/Baseline/bunny_lattice.png by vtkImageDifference
(the comparison VTK's regression tests use). Set CRYSTALMESH_NEW_BASELINE=1 to
write a new baseline instead."""
import os

from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from crystalmesh import vtkBCCLatticeSource, vtkSurfaceToSignedDistance

import cmtest
from cmtest import check

reader = vtkPLYReader()
reader.SetFileName(cmtest.data("bunny.ply"))
sdf = vtkSurfaceToSignedDistance()
sdf.SetInputConnection(reader.GetOutputPort())
sdf.SetDimension(64)
lattice = vtkBCCLatticeSource()
lattice.SetInputConnection(sdf.GetOutputPort())
lattice.SetNumberOfCells(12)
surface = vtkDataSetSurfaceFilter()
surface.SetInputConnection(lattice.GetOutputPort())
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(surface.GetOutputPort())
mapper.ScalarVisibilityOff()
actor = vtkActor()
actor.SetMapper(mapper)
prop = actor.GetProperty()
prop.SetColor(0.85, 0.55, 0.45)
prop.EdgeVisibilityOn()
prop.SetEdgeColor(0.15, 0.15, 0.3)
ren = vtkRenderer()
ren.AddActor(actor)
ren.SetBackground(1, 1, 1)
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.SetMultiSamples(0)
win.SetSize(400, 400)
win.AddRenderer(ren)
cam = ren.GetActiveCamera()
cam.SetPosition(0, 0, 1)
cam.SetFocalPoint(0, 0, 0)
cam.SetViewUp(0, 1, 0)
ren.ResetCamera()
cam.Azimuth(30)
cam.Elevation(20)
ren.ResetCameraClippingRange()
win.Render()

grab = vtkWindowToImageFilter()
grab.SetInput(win)
grab.ReadFrontBufferOff()
grab.Update()
writer = vtkPNGWriter()
writer.SetFileName("bunny_lattice.png")
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
check(lattice.GetOutput().GetNumberOfCells() > 1000, "the lattice has tets")

baseline = os.path.join(cmtest.BASELINE, "bunny_lattice.png")
if os.environ.get("CRYSTALMESH_NEW_BASELINE"):
    os.replace("bunny_lattice.png", baseline)
    print("wrote", baseline)
else:
    check(os.path.exists(baseline), f"baseline {baseline} exists")
    base = vtkPNGReader()
    base.SetFileName(baseline)
    diff = vtkImageDifference()
    diff.SetInputConnection(grab.GetOutputPort())
    diff.SetImageConnection(base.GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError()
    print(f"image difference from the baseline: {error:.3f} (threshold 10)")
    check(error <= 10, f"rendered lattice differs from the baseline by {error}; see bunny_lattice.png")
cmtest.finish()
