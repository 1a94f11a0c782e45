#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""How far the scale-free frame moves a closed surface's level set (issue 15:
"if the level set moves at all, show by how much and why"). The mesher and
the CLI mesh a surface in its frame (crystalmesh::SurfaceFrame), whose
rounding to 2^-24 of the size moves each point by at most 3e-8 of it. For
each surface this makes the level set vtkSurfaceToSignedDistance gives
(the mesher's voxels for --cells and --levels) of the surface as it is and
of the surface in its frame, scaled back, and prints how far the points
moved, whether the grids are the same, and how far phi moved in voxels:
anywhere, and within three voxels of the surface.

    pvpython scripts/frame_level_set.py [--cells 16] [--levels 1] [SURFACE ...]

With no SURFACE it takes the five shipped closed shapes in Data/."""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CRYSTALMESH_BUILD", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
sys.path.insert(0, os.path.join(BUILD, "lib", "python3", "dist-packages"))

import cmtest  # noqa: E402
import numpy as np  # noqa: E402
from crystalmesh.CrystalMeshFilters import vtkCrystallineMesher, vtkSurfaceToSignedDistance  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402


def level_set(surface, voxels):
    f = vtkSurfaceToSignedDistance()
    f.SetInputData(surface)
    f.SetDimension(voxels)
    f.Update()
    image = f.GetOutput()
    return vtk_to_numpy(image.GetPointData().GetArray("SignedDistance")).astype(float), image


def main():
    ap = argparse.ArgumentParser(usage=__doc__.split("\n\n")[1])
    ap.add_argument("--cells", type=int, default=16)
    ap.add_argument("--levels", type=int, default=1)
    ap.add_argument("surfaces", nargs="*")
    a = ap.parse_args()
    paths = a.surfaces or [os.path.join(ROOT, "Data", s)
                           for s in ("bunny.ply", "dragon.ply", "elephant.off", "fandisk.off", "eight.off")]
    voxels = vtkCrystallineMesher.AutomaticVoxels(a.cells, a.levels)
    print("| shape | points moved (of the size) | same grid | phi moved, anywhere (voxel) "
          "| within 3 voxels | signs changed |")
    print("|---|---|---|---|---|---|")
    for path in paths:
        reader = cmtest.surface_reader(os.path.abspath(path))
        reader.Update()
        surface = reader.GetOutput()
        framed, centre, size = cmtest.in_frame(surface)
        original = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
        back = centre + size * vtk_to_numpy(framed.GetPoints().GetData())
        moved = np.abs(back - original).max() / size
        phi, image = level_set(surface, voxels)
        framed_phi, framed_image = level_set(framed, voxels)
        h = image.GetSpacing()[0]
        same = (image.GetDimensions() == framed_image.GetDimensions() and
                np.abs(np.array(image.GetOrigin()) - (centre + size * np.array(framed_image.GetOrigin()))).max() < 1e-9 * h)
        row = f"| {os.path.basename(path)} | {moved:.2g} | {'yes' if same else 'no'} |"
        if same:
            d = np.abs(phi - framed_phi * size) / h
            near = np.abs(phi / h) < 3
            row += f" {d.max():.2g} | {d[near].max():.2g} | {int((np.sign(phi) != np.sign(framed_phi)).sum())} |"
        else:
            row += " | | |"
        print(row, flush=True)


main()
