# SPDX-License-Identifier: BSD-3-Clause
"""What the examples share: where the build and the data are, the command
line (an output folder, --pictures), checks that say what they checked, the
independent meshcheck, writing a mesh, and headless pictures. Not an example itself.

Run an example from the repository's top after the build:

    PYTHONPATH=build/lib/python3/dist-packages pvpython Examples/mesh_surface.py out/ [--pictures]

(the build folder is found by itself when it is ./build; pictures need a
display or `xvfb-run -a`)."""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
# The shared renderer and the meshcheck copy live with the tests.
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
try:
    import crystalmesh  # noqa: F401  (on PYTHONPATH)
except ImportError:  # the default build folder
    sys.path.insert(0, os.path.join(ROOT, "build", "lib", "python3", "dist-packages"))
    import crystalmesh  # noqa: F401

from cmtest import meshcheck  # noqa: E402,F401  (the one runner of the independent checker)

PICTURES = os.path.join(ROOT, "Documentation", "examples")


def parse_args(doc):
    """The examples' command line: OUTDIR [--pictures [DIR]]."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir", help="folder for the meshes this example writes")
    ap.add_argument("--pictures", nargs="?", const=PICTURES, default=None, metavar="DIR",
                    help=f"also render the example's picture into DIR (default {PICTURES})")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    if args.pictures:
        os.makedirs(args.pictures, exist_ok=True)
    return args


def data(name):
    """A shipped input: Data/NAME (or CRYSTALMESH_DATA/NAME)."""
    return os.path.join(os.environ.get("CRYSTALMESH_DATA") or os.path.join(ROOT, "Data"), name)


def require(condition, what):
    """Assert one property of the result, printing it either way."""
    print(("ok:     " if condition else "FAILED: ") + what, flush=True)
    if not condition:
        raise AssertionError(what)


def write_vtu(args, source, name):
    """Write a mesh (a data object, or an algorithm's output) to OUTDIR/NAME.vtu
    with vtkTetMeshFileWriter (the writer factory's .vtu: VTK XML, appended,
    zlib), asserting it was written; returns the path."""
    from crystalmesh import vtkTetMeshFileWriter
    path = os.path.join(args.outdir, name + ".vtu")
    writer = vtkTetMeshFileWriter()
    if hasattr(source, "GetOutputPort"):
        writer.SetInputConnection(source.GetOutputPort())
    else:
        writer.SetInputData(source)
    writer.SetFileName(path)
    require(writer.Write() == 1, f"wrote {path}")
    return path


def field(mesh, name, component=0):
    """One value of a field data array of a mesh (the Mesh*, Stage* figures)."""
    array = mesh.GetFieldData().GetArray(name)
    if array is None:
        raise AssertionError(f"the mesh has no field array {name}")
    return array.GetComponent(0, component)


def require_good_mesh(report, min_dihedral=20.0, max_dihedral=140.0, max_aspect=5.0):
    """What every finished CrystalMesh mesh must be, checked by meshcheck."""
    require(report["inverted"] == 0 and report["non_tet_cells"] == 0,
            f"{report['tets']} tets, none inverted, nothing but tets")
    require(report["min_dihedral"] > min_dihedral and report["max_dihedral"] < max_dihedral,
            f"dihedral angles {report['min_dihedral']:.1f}-{report['max_dihedral']:.1f} degrees, "
            f"within {min_dihedral:g}-{max_dihedral:g}")
    require(report["max_aspect"] < max_aspect,
            f"max aspect ratio {report['max_aspect']:.2f} < {max_aspect:g}")
    require(report["manifold"] == 1 and report["conforming"] == 1,
            "conforming (no hanging node), the boundary a closed manifold")
    require(report["tets_with_4_boundary_nodes"] == 0 and report["interior_edges_joining_boundary_nodes"] == 0,
            "no tet with four boundary nodes, no interior edge joining two boundary nodes")


def quality_lut(low, high, reverse=False):
    """Blue (good) to red (bad); reverse for figures where low is bad (angles)."""
    import cmrender
    lut = cmrender.quality_lut(low, high)
    if reverse:
        lut.SetHueRange(0.0, 0.66)
        lut.Build()
    return lut


def level_lut(levels):
    """One colour per refinement level: blue coarse, yellow, red fine, purple."""
    from vtkmodules.vtkCommonCore import vtkLookupTable
    colours = [(0.35, 0.55, 0.85), (0.95, 0.75, 0.35), (0.85, 0.35, 0.30), (0.55, 0.25, 0.60)]
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(levels + 1)
    for i in range(levels + 1):
        lut.SetTableValue(i, *colours[min(i, len(colours) - 1)], 1.0)
    lut.SetTableRange(0, max(levels, 1))
    return lut


def cutaway(port, origin, normal):
    """The whole tets on one side of a plane: shows the inside of a mesh."""
    from vtkmodules.vtkCommonDataModel import vtkPlane
    from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry
    plane = vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    cut = vtkExtractGeometry()
    cut.SetInputConnection(port)
    cut.SetImplicitFunction(plane)
    cut.ExtractInsideOn()
    cut.ExtractBoundaryCellsOn()
    cut.Update()
    cut.plane = plane  # keep it alive with the filter
    return cut


def picture(args, name, port, **render_options):
    """Render the example's picture NAME.png with the tests' renderer, when
    --pictures was given; returns its path or None."""
    if not args.pictures:
        return None
    import cmrender
    png = os.path.join(args.pictures, name + ".png")
    cmrender.render(port, png, **render_options)
    print("picture:", png)
    return png


def picture_panels(args, name, panels, size=(1200, 330), azimuth=30, elevation=20, zoom=1.0):
    """Render side-by-side panels, one per (port, title, cell array, lut), into
    NAME.png, all from the same camera; when --pictures was given."""
    if not args.pictures:
        return None
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkTextActor
    import vtkmodules.vtkRenderingFreeType  # noqa: F401
    import cmrender
    win = cmrender.offscreen_window(size)
    keep = []
    camera = None
    for i, (port, title, array, lut) in enumerate(panels):
        surface, mapper, actor = cmrender.surface_actor(port, array, lut)
        text = vtkTextActor()
        text.SetInput(title)
        text.GetTextProperty().SetFontSize(18)
        text.GetTextProperty().SetColor(0.1, 0.1, 0.1)
        text.SetPosition(10, 10)
        ren = vtkRenderer()
        ren.SetViewport(i / len(panels), 0, (i + 1) / len(panels), 1)
        ren.SetBackground(1, 1, 1)
        ren.AddActor(actor)
        ren.AddActor2D(text)
        win.AddRenderer(ren)
        if camera is None:
            camera = cmrender.place_camera(ren, azimuth, elevation, zoom)
        else:
            ren.SetActiveCamera(camera)
        keep += [surface, mapper, actor, text, ren]
    for ren in keep[4::5]:
        ren.ResetCameraClippingRange()
    png = os.path.join(args.pictures, name + ".png")
    cmrender.write_png(win, png)
    print("picture:", png)
    return png
