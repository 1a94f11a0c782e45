#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Render README's pictures from real meshes, headless (run under xvfb-run):

    xvfb-run -a pvpython scripts/render_pictures.py [bunny] [teapot] [histogram] [materials]

(no name: all of them)

Documentation/bunny_candidate.png: the bunny at --cells 12 --levels 2 after
selection, cut open by a plane so the coarse interior and the fine boundary
show (after the paper's figure 3), tets coloured by RefinementLevel.
Documentation/bunny_compressed.png: the same mesh after compression, cut open
the same way, tets coloured by AspectRatio (blue 1.4 to red 4).
Documentation/teapot_open_shells.png: the Newell teapot as people download
it (Data/teapot.obj: lid, body and spout are separate open shells) meshed at
--cells 32 --levels 0, cut open through its spout and handle, tets coloured
by AspectRatio.
Documentation/bunny_quality_histogram.png: histograms of the tets' aspect
ratio and of their smallest and largest dihedral angles in the default bunny
mesh (`crystalmesh Data/bunny.ply`), drawn with matplotlib (headless Agg).
Documentation/liver_materials.png: Data/liver.mha with every label a
material (`--labels all --cells 32 --levels 0`), cut open, tets coloured by
Material (255 the liver, 127 and 85 inside it).

The examples' pictures (Documentation/examples/) come from the examples
themselves: `xvfb-run -a pvpython Examples/NAME.py OUTDIR --pictures`.
"""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkLookupTable, vtkVariant
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
import cmrender  # noqa: E402  (the renderer the image tests use)


def quality_histogram(mesh_file, out):
    """Histograms of AspectRatio, MinDihedralAngle and MaxDihedralAngle (the
    tets' own arrays), log counts so the worst few tets show."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_file)
    reader.Update()
    mesh = reader.GetOutput()
    cells = mesh.GetCellData()
    aspect = vtk_to_numpy(cells.GetArray("AspectRatio"))
    low = vtk_to_numpy(cells.GetArray("MinDihedralAngle"))
    high = vtk_to_numpy(cells.GetArray("MaxDihedralAngle"))
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6), dpi=100)
    left.hist(aspect, bins=60, color="#d08060")
    left.axvline(2 ** 0.5, color="#3060a0", linestyle="--", label="BCC tet, $\\sqrt{2}$")
    left.set_xlabel("aspect ratio (longest edge / shortest altitude)")
    left.set_title(f"aspect ratio: max {aspect.max():.2f}, mean {aspect.mean():.2f}", fontsize=11)
    right.hist(low, bins=60, range=(0, 180), color="#6090c0", alpha=0.8, label="smallest per tet")
    right.hist(high, bins=60, range=(0, 180), color="#c06060", alpha=0.8, label="largest per tet")
    for angle in (60, 90):
        right.axvline(angle, color="#404040", linestyle="--", linewidth=0.8)
    right.set_xlabel("dihedral angle (degrees; BCC tet: 60 and 90)")
    right.set_title(f"dihedral angles: {low.min():.1f}\u00b0 to {high.max():.1f}\u00b0", fontsize=11)
    for ax in (left, right):
        ax.set_yscale("log")
        ax.set_ylabel("tets")
        ax.legend(fontsize=9)
    fig.suptitle(f"Default bunny mesh (crystalmesh Data/bunny.ply): {mesh.GetNumberOfCells()} tets",
                 fontsize=12)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def cutaway(mesh_file, normal=(0.3, 0.0, 1.0)):
    """Whole tets on one side of a plane through the middle: a cutaway."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_file)
    reader.Update()
    bounds = reader.GetOutput().GetBounds()
    plane = vtkPlane()
    plane.SetOrigin(0.5 * (bounds[0] + bounds[1]), 0, 0.5 * (bounds[4] + bounds[5]))
    plane.SetNormal(*normal)
    cut = vtkExtractGeometry()
    cut.SetInputConnection(reader.GetOutputPort())
    cut.SetImplicitFunction(plane)
    cut.ExtractInsideOn()
    cut.ExtractBoundaryCellsOn()
    return cut


def level_lut():
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(3)
    for i, c in enumerate([(0.35, 0.55, 0.85), (0.95, 0.75, 0.35), (0.85, 0.35, 0.30)]):
        lut.SetTableValue(i, *c, 1.0)
    lut.SetTableRange(0, 2)
    return lut


def material_lut(labels):
    """One colour per label (an indexed lookup table)."""
    colours = [(0.80, 0.45, 0.40), (0.35, 0.55, 0.85), (0.95, 0.80, 0.35), (0.45, 0.75, 0.45)]
    lut = vtkLookupTable()
    lut.IndexedLookupOn()
    lut.SetNumberOfTableValues(len(labels))
    for i, label in enumerate(labels):
        lut.SetTableValue(i, *colours[i % len(colours)], 1.0)
        lut.SetAnnotation(vtkVariant(label), str(label))
    return lut


WANT = set(sys.argv[1:]) or {"bunny", "teapot", "histogram", "materials"}
BIN = os.path.join(ROOT, "build", "bin", "crystalmesh")
with tempfile.TemporaryDirectory() as tmp:
    for stage, name, array, lut in (
            ("select", "bunny_candidate.png", "RefinementLevel", level_lut()),
            ("compress", "bunny_compressed.png", "AspectRatio", cmrender.quality_lut(1.4, 4.0))):
        if "bunny" not in WANT:
            break
        mesh = os.path.join(tmp, stage + ".vtu")
        subprocess.run([BIN, os.path.join(ROOT, "Data", "bunny.ply"), "-o", mesh, "--cells", "12",
                        "--levels", "2", "--stop-after", stage, "--quiet"], check=True)
        out = os.path.join(ROOT, "Documentation", name)
        cut = cutaway(mesh)  # keep the filter alive while its port renders
        cmrender.render(cut.GetOutputPort(), out, size=(640, 560), cell_array=array,
                        lut=lut, azimuth=10, elevation=30, zoom=1.3)
        print("wrote", out)
    if "teapot" in WANT:
        mesh = os.path.join(tmp, "teapot.vtu")
        subprocess.run([BIN, os.path.join(ROOT, "Data", "teapot.obj"),
                        "-o", mesh, "--cells", "32", "--levels", "0", "--quiet"], check=True)
        out = os.path.join(ROOT, "Documentation", "teapot_open_shells.png")
        cut = cutaway(mesh, normal=(0.0, 0.0, 1.0))  # the plane of the spout and handle (y is up)
        cmrender.render(cut.GetOutputPort(), out, size=(640, 420), cell_array="AspectRatio",
                        lut=cmrender.quality_lut(1.4, 4.0), azimuth=-20, elevation=15, zoom=1.3)
        print("wrote", out)
    if "histogram" in WANT:
        mesh = os.path.join(tmp, "default.vtu")
        subprocess.run([BIN, os.path.join(ROOT, "Data", "bunny.ply"), "-o", mesh, "--quiet"], check=True)
        out = os.path.join(ROOT, "Documentation", "bunny_quality_histogram.png")
        quality_histogram(mesh, out)
        print("wrote", out)
    if "materials" in WANT:
        mesh = os.path.join(tmp, "liver.vtu")
        subprocess.run([BIN, os.path.join(ROOT, "Data", "liver.mha"), "--labels", "all", "--cells", "32",
                        "--levels", "0", "-o", mesh, "--quiet"], check=True)
        out = os.path.join(ROOT, "Documentation", "liver_materials.png")
        cut = cutaway(mesh, normal=(0.0, 0.0, 1.0))
        cmrender.render(cut.GetOutputPort(), out, size=(640, 480), cell_array="Material",
                        lut=material_lut([85, 127, 255]), azimuth=20, elevation=35, zoom=1.3)
        print("wrote", out)
