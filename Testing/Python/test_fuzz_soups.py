# SPDX-License-Identifier: BSD-3-Clause
"""Fuzzing the surface input: random soups, each a random union of spheres
and boxes with random holes cut, parts flipped, triangles duplicated and
points jittered, meshed in-process by vtkCrystallineMesher (--levels 0).
Every run must end in a valid mesh or in a clear error (a message, and no
output); nothing may crash or hang (a watchdog ends a case after 300 s). A
valid mesh has, by the independent meshcheck, no inverted tet, a manifold
conforming boundary, no tet with four boundary nodes and no interior edge
joining two boundary nodes. With --limits it must also meet what issue 15
asks of every made input at --cells 32: dihedral angles within 20-135
degrees, max aspect at most 4, and a volume within 3% of the winding-number
volume of the soup as meant (numpy's, soups.winding_volume_beside; the
repeated and misoriented triangles left out). Quality is printed either
way, the volume with --limits. The seed of every failure is printed and written to
fuzz_failures.json, so `test_fuzz_soups.py --seeds S` reruns it.

usage: pvpython test_fuzz_soups.py [--cells 32] [--limits] FIRST COUNT | --seeds S [S ...]
(scripts/fuzz_soups.py runs thousands and summarizes them)"""
import argparse
import json
import os
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import cmtest
import soups
from cmtest import require
from crystalmesh.CrystalMeshFilters import vtkCrystallineMesher

LIMITS = {"min_dihedral": 20.0, "max_dihedral": 135.0, "max_aspect": 4.0, "volume": 0.03}


def run_seed(seed, cells, limits):
    part, meant = soups.random_soup(seed)
    mesher = vtkCrystallineMesher()
    mesher.SetInputData(soups.polydata(part))
    mesher.SetNumberOfCells(cells)
    mesher.SetLevels(0)
    errors = []
    mesher.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    mesher.Update()
    grid = mesher.GetOutput()
    if grid.GetNumberOfCells() == 0:
        require(errors, "no mesh and no error")
        return "error (clear: no mesh)"
    out = f"fuzz_{seed}.vtu"
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(out)
    w.SetInputData(grid)
    w.Write()
    r = cmtest.meshcheck(out)
    os.remove(out)
    for path in (out + ".meshcheck.json",):
        if os.path.exists(path):
            os.remove(path)
    for key, want in (("inverted", 0), ("manifold", 1), ("conforming", 1),
                      ("tets_with_4_boundary_nodes", 0), ("interior_edges_joining_boundary_nodes", 0)):
        require(r[key] == want, f"{key} is {r[key]}, want {want}")
    quality = (f"{r['tets']} tets, dihedral {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, "
               f"aspect {r['max_aspect']:.2f}")
    if limits:
        winding, error = soups.winding_volume_beside(meant, grid, n=16, seed=seed)
        volume = r["volume"] / winding - 1
        quality += f", volume {100 * volume:+.2f}% (+-{100 * error / winding:.2f}%)"
        require(r["min_dihedral"] >= LIMITS["min_dihedral"] and r["max_dihedral"] <= LIMITS["max_dihedral"]
                and r["max_aspect"] <= LIMITS["max_aspect"], f"quality outside the limits: {quality}")
        require(abs(volume) <= LIMITS["volume"], f"volume outside 3% of the winding number's: {quality}")
    return quality


def main(argv):
    ap = argparse.ArgumentParser(usage=__doc__.split("usage: ")[1].splitlines()[0])
    ap.add_argument("--cells", type=int, default=32)
    ap.add_argument("--limits", action="store_true", help="require issue 15's quality and volume")
    options, rest = ap.parse_known_args(argv)
    seeds = cmtest.seeds(rest)
    for seed in seeds:
        cmtest.run_case(f"seed {seed}", lambda: run_seed(seed, options.cells, options.limits), watchdog_s=300)
    failed = [int(name.split()[1]) for name in cmtest._failures]
    with open("fuzz_failures.json", "w") as f:
        json.dump({"seeds": seeds[:1] + seeds[-1:], "failed": failed}, f)
    if failed:
        print("failed seeds (rerun with --seeds):", " ".join(map(str, failed)))
    cmtest.finish()


main(sys.argv[1:])
