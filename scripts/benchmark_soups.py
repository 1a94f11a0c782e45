#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""How much the winding number costs: the level set (vtkSurfaceToSignedDistance,
Dimension 128, both cores) of a closed sphere of about N triangles against
the same sphere with holes cut and as an unwelded, jittered soup, for N of
100 thousand and 1 million. Prints a Markdown table: seconds (median of
--runs) and the ratio to the closed input of the same size.

usage: pvpython scripts/benchmark_soups.py [--runs 3] [--sizes 100000 1000000]
"""
import argparse
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
sys.path.insert(0, os.path.join(ROOT, "build", "lib", "python3", "dist-packages"))
os.environ.setdefault("VTK_SMP_MAX_THREADS", "2")

import numpy as np  # noqa: E402
import soups  # noqa: E402
from crystalmesh.CrystalMeshFilters import vtkSurfaceToSignedDistance  # noqa: E402


def seconds(part, runs):
    pd = soups.polydata(part)
    times = []
    for _ in range(runs):
        sdf = vtkSurfaceToSignedDistance()
        sdf.SetInputData(pd)
        sdf.SetDimension(128)
        start = time.perf_counter()
        sdf.Update()
        times.append(time.perf_counter() - start)
        winding = sdf.GetOutput().GetFieldData().GetArray("SurfaceWindingNumber").GetTuple1(0)
    return statistics.median(times), winding


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", type=int, nargs="+", default=[100000, 1000000])
    args = ap.parse_args()
    print("| triangles | input | seconds | x closed | sign |")
    print("|---|---|---|---|---|")
    for n in args.sizes:
        nv = int(round((n / 4) ** 0.5))
        closed = soups.sphere(radius=1.0, nu=2 * nv, nv=nv)
        rng = np.random.default_rng(1)
        holed = soups.cut_holes(closed, closed[0][rng.choice(len(closed[0]), 20)], 0.15)
        soup = soups.unweld(closed, 1e-5, rng)
        base, _ = seconds(closed, args.runs)
        for name, part in (("closed", closed), ("20 holes", holed), ("unwelded soup", soup)):
            t, winding = (base, 0) if name == "closed" else seconds(part, args.runs)
            print(f"| {len(part[1]):,} | {name} | {t:.2f} | {t / base:.2f} | "
                  f"{'winding number' if winding else 'OpenVDB'} |", flush=True)


main()
