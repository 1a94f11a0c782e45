# SPDX-License-Identifier: BSD-3-Clause
"""Stress test of the quality limits (issue 12) on shapes nobody tuned for:
random blobby unions, tori, thin plates and rods a few lattice cells thick
(Testing/Python/lib/shapes.py), each at a random --cells and --levels drawn
from its seed, meshed by vtkCrystallineMesher with the default compression
and checked by the independent meshcheck against the shape's surface. Every
mesh must meet the limits the shipped shapes meet: dihedral angles within
25-125 degrees, max aspect ratio <= 3.6, no inverted tet, a manifold
conforming boundary, the selection's topology rules, and every boundary node
within 0.05 finest edge of the surface. The seed of every failure is printed
and written to stress_failures.json, so `test_stress_shapes.py --seeds S`
reruns it.

Issue 17 asks all 100 to meet the limits, and the CMake halves allow no
miss. Until the mend's edge splits one did not (seed 74, rods 2.4 coarse
cells thick: max aspect 3.70; now 3.39). --misses-allowed N lets a run
report more than N misses as a failure while still checking that every mesh
is valid, fitted and topologically sound (for trying other seeds); every
miss is reported with its seed.

usage: pvpython test_stress_shapes.py [--misses-allowed N] FIRST COUNT | --seeds S [S ...]"""
import json
import os
import sys

from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import cmtest
import shapes
from cmtest import require
from crystalmesh.CrystalMeshFilters import vtkCrystallineMesher

MIN_DIHEDRAL, MAX_DIHEDRAL, MAX_ASPECT, FIT = 25.0, 125.0, 3.6, 0.05
MISSES = []  # seeds whose valid mesh is outside the quality limits


def write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    require(writer.Write() == 1, f"could not write {path}")


def run_seed(seed):
    surface, cells, levels, what = shapes.random_shape(seed)
    mesher = vtkCrystallineMesher()
    mesher.SetInputData(surface)
    mesher.SetNumberOfCells(cells)
    mesher.SetLevels(levels)
    mesher.Update()
    grid = mesher.GetOutput()
    require(grid.GetNumberOfCells() > 0, f"{what}: no mesh")
    finest = grid.GetFieldData().GetArray("FinestEdge")
    require(finest is not None, "the output has no FinestEdge field")
    stl, vtu = f"stress_{seed}.ply", f"stress_{seed}.vtu"
    write(vtkPLYWriter(), surface, stl)
    write(vtkXMLUnstructuredGridWriter(), grid, vtu)
    r = cmtest.meshcheck(vtu, stl)
    for key, want in (("inverted", 0), ("manifold", 1), ("conforming", 1),
                      ("tets_with_4_boundary_nodes", 0), ("interior_edges_joining_boundary_nodes", 0)):
        require(r[key] == want, f"{what}: {key} is {r[key]}, want {want}")
    fit = r["boundary_to_surface_max"] * r["surface_bbox_diagonal"] / finest.GetValue(0)
    figures = (f"{what}: {r['tets']} tets, dihedral {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, "
               f"aspect {r['max_aspect']:.2f}, fit {fit:.3f} finest edges")
    require(fit <= FIT * 1.001, figures)
    for path in (stl, vtu, vtu + ".meshcheck.json"):
        if os.path.exists(path):
            os.remove(path)
    if not (r["min_dihedral"] >= MIN_DIHEDRAL and r["max_dihedral"] <= MAX_DIHEDRAL
            and r["max_aspect"] <= MAX_ASPECT):
        MISSES.append(seed)
        return f"MISS (outside {MIN_DIHEDRAL:g}-{MAX_DIHEDRAL:g} degrees, aspect {MAX_ASPECT}): {figures}"
    return figures


def main(argv):
    allowed = 0
    if argv[:1] == ["--misses-allowed"]:
        allowed, argv = int(argv[1]), argv[2:]
    seeds = cmtest.seeds(argv)
    for seed in seeds:
        cmtest.run_case(f"seed {seed}", lambda: run_seed(seed), watchdog_s=120)
    cmtest.run_case(f"at most {allowed} of {len(seeds)} outside the quality limits",
                    lambda: quality_misses(allowed))
    failed = sorted(set(int(name.split()[1]) for name in cmtest._failures if name.startswith("seed"))
                    | set(MISSES))
    with open("stress_failures.json", "w") as f:
        json.dump({"seeds": seeds[:1] + seeds[-1:], "failed": failed, "quality_misses": MISSES}, f)
    if failed:
        print("failed or missed seeds (rerun with --seeds):", " ".join(map(str, failed)))
    cmtest.finish()


def quality_misses(allowed):
    require(len(MISSES) <= allowed, f"{len(MISSES)} meshes outside the limits (seeds "
            f"{' '.join(map(str, MISSES))}), {allowed} allowed")
    return f"{len(MISSES)} (seeds {' '.join(map(str, MISSES)) or 'none'})"


main(sys.argv[1:])
