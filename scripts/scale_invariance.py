#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Does the same shape at another scale give the same mesh, scaled (issue
15)? Meshes each surface at scale 1 and at every scale given, with
vtkCrystallineMesher in this process (defaults otherwise), and compares the
meshes scaled back: the same tets on the same nodes, and how far apart the
nodes are, in units of the shape's size. Random soups (--soups N: seeds 0 to
N-1 of the fuzz test's generator, which exercise the winding-number path
and the relax) are meshed the same way; --seeds S ... takes those soups
(to rerun the ones that differ).

    pvpython scripts/scale_invariance.py [--cells 16] [--levels 1]
        [--scales 1e-6,0.1,3,7.7,1e6] [--soups N] [--seeds S ...] [SURFACE ...]

With no SURFACE and no --soups it takes Data/bunny.ply. Exit status 1 if any
mesh differs."""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CRYSTALMESH_BUILD", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
sys.path.insert(0, os.path.join(BUILD, "lib", "python3", "dist-packages"))

import cmtest  # noqa: E402
import numpy as np  # noqa: E402
import soups  # noqa: E402
from crystalmesh.CrystalMeshFilters import vtkCrystallineMesher  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402


def read(path):
    reader = cmtest.surface_reader(os.path.abspath(path))
    reader.Update()
    return reader.GetOutput()


def scaled(surface, points, scale):
    """`surface` with double points `points * scale`."""
    out = vtkPolyData()
    out.DeepCopy(surface)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(points * scale, deep=1))
    out.SetPoints(pts)
    return out


def mesh(surface, cells, levels):
    m = cmtest.configured(vtkCrystallineMesher(), surface, NumberOfCells=cells, Levels=levels)
    m.Update()
    g = m.GetOutput()
    if g.GetNumberOfCells() == 0:
        return None, None
    return (vtk_to_numpy(g.GetCells().GetConnectivityArray()).copy(),
            vtk_to_numpy(g.GetPoints().GetData()).astype(float))


def compare(name, surface, scales, cells, levels):
    """One line per scale; True when every scale gives the mesh of scale 1."""
    points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    size = np.ptp(points, axis=0).max()
    c1, p1 = mesh(scaled(surface, points, 1.0), cells, levels)
    if c1 is None:
        print(f"{name}: no mesh at scale 1")
        return False
    ok = True
    parts = []
    for s in scales:
        c, p = mesh(scaled(surface, points, s), cells, levels)
        if c is None or p.shape != p1.shape or not np.array_equal(c, c1):
            ok = False
            parts.append(f"{s:g}: DIFFERENT ({0 if c is None else len(c) // 4} tets)")
        else:
            parts.append(f"{s:g}: same, nodes within {np.abs(p / s - p1).max() / size:.1e}")
    print(f"{name}: {len(c1) // 4} tets at 1; " + "; ".join(parts), flush=True)
    return ok


def main():
    ap = argparse.ArgumentParser(usage=__doc__.split("\n\n")[1])
    ap.add_argument("--cells", type=int, default=16)
    ap.add_argument("--levels", type=int, default=1)
    ap.add_argument("--scales", default="1e-6,0.1,3,7.7,1e6")
    ap.add_argument("--soups", type=int, default=0)
    ap.add_argument("--seeds", type=int, nargs="+", default=[])
    ap.add_argument("surfaces", nargs="*")
    a = ap.parse_args()
    scales = [float(s) for s in a.scales.split(",")]
    seeds = list(range(a.soups)) + a.seeds
    if not a.surfaces and not seeds:
        a.surfaces = [os.path.join(ROOT, "Data", "bunny.ply")]
    ok = True
    for path in a.surfaces:
        ok &= compare(os.path.basename(path), read(path), scales, a.cells, a.levels)
    for seed in seeds:
        part, _ = soups.random_soup(seed)
        ok &= compare(f"soup {seed}", soups.polydata(part), scales, a.cells, a.levels)
    sys.exit(0 if ok else 1)


main()
