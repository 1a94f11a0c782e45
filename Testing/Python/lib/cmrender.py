# SPDX-License-Identifier: BSD-3-Clause
"""Headless rendering shared by the image tests and scripts/render_pictures.py:
one mesh surface, edges shown, a fixed camera, and the baseline comparison
VTK's own regression tests use (vtkImageDifference)."""
import os

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401


def quality_lut(low, high):
    """Blue (good) to red (bad) for a quality array between low and high."""
    lut = vtkLookupTable()
    lut.SetHueRange(0.66, 0.0)
    lut.SetTableRange(low, high)
    lut.Build()
    return lut


def surface_actor(port, cell_array=None, lut=None, color=(0.85, 0.55, 0.45)):
    """The outer surface of the dataset at `port` as an actor with its edges
    shown, coloured by a cell array through `lut` (or plain `color`); returns
    (surface filter, mapper, actor), which the caller keeps alive."""
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(port)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    if cell_array:
        mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectColorArray(cell_array)
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(lut.GetTableRange())
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*color)
    prop.EdgeVisibilityOn()
    prop.SetEdgeColor(0.15, 0.15, 0.3)
    return surface, mapper, actor


def offscreen_window(size):
    """An off-screen render window without multisampling (stable pixels)."""
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(*size)
    return win


def place_camera(ren, azimuth, elevation, zoom):
    """The fixed view: from +z, y up, fitted to the renderer's props, then
    turned by azimuth and elevation and zoomed."""
    cam = ren.GetActiveCamera()
    cam.SetPosition(0, 0, 1)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 1, 0)
    ren.ResetCamera()
    cam.Azimuth(azimuth)
    cam.Elevation(elevation)
    cam.Zoom(zoom)
    return cam


def write_png(win, png):
    """Render `win` and write it to `png`; returns the vtkWindowToImageFilter."""
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return grab


def render(port, png, size=(400, 400), cell_array=None, lut=None, azimuth=30, elevation=20,
           color=(0.85, 0.55, 0.45), zoom=1.0):
    """Render the outer surface of the dataset at `port` to `png`; returns the
    vtkWindowToImageFilter (its output is the image)."""
    surface, mapper, actor = surface_actor(port, cell_array, lut, color)
    ren = vtkRenderer()
    ren.AddActor(actor)
    ren.SetBackground(1, 1, 1)
    win = offscreen_window(size)
    win.AddRenderer(ren)
    place_camera(ren, azimuth, elevation, zoom)
    ren.ResetCameraClippingRange()
    return write_png(win, png)


def compare_with_baseline(grab, png, baseline_dir, threshold=0.15):
    """Compare the image with baseline_dir/png (or, with CRYSTALMESH_NEW_BASELINE
    set, make it the baseline). Returns (ok, message). `grab` is any algorithm
    whose output is the image (a vtkWindowToImageFilter, a vtkPNGReader).

    The threshold bounds vtkImageDifference's thresholded error; 0.15 is what
    VTK 9.2's own vtkRegressionTestImage allows. (Its error is not in pixels:
    on the 600 x 420 GUI screenshot of the bunny mesh a mesh of 15 cubes
    instead of 16 scores 0.12, the same mesh uncoloured 5.8, the same image 0.)"""
    baseline = os.path.join(baseline_dir, os.path.basename(png))
    if os.environ.get("CRYSTALMESH_NEW_BASELINE"):
        os.replace(png, baseline)
        return True, f"wrote {baseline}"
    if not os.path.exists(baseline):
        return False, f"baseline {baseline} is missing"
    base = vtkPNGReader()
    base.SetFileName(baseline)
    diff = vtkImageDifference()
    diff.SetInputConnection(grab.GetOutputPort())
    diff.SetImageConnection(base.GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError()
    return error <= threshold, (f"image difference from {baseline}: {error:.3f} (threshold "
                                f"{threshold}); the new image is {os.path.abspath(png)}")
