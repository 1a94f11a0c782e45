#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""How much the winding number costs: the level set (vtkSurfaceToSignedDistance,
Dimension 128, both cores) of a closed sphere of about N triangles against
the same sphere with holes cut and as an unwelded, jittered soup, for N of
100 thousand and 1 million. Prints a Markdown table: seconds (median of
--runs) and the ratio to the closed input of the same size. With
--baseline BUILD (another checkout's build directory, say one made before
the winding number came in), the closed input is also timed there, in a
child process, so the cost of the surface analysis on closed inputs shows.

usage: pvpython scripts/benchmark_soups.py [--runs 3] [--sizes 100000 1000000]
                                           [--baseline OLD/build]
"""
import argparse
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
BUILD = os.environ.get("CRYSTALMESH_BENCH_BUILD", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(BUILD, "lib", "python3", "dist-packages"))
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
        array = sdf.GetOutput().GetFieldData().GetArray("SurfaceWindingNumber")
        winding = array.GetTuple1(0) if array else 0  # a build before the winding number has none
    return statistics.median(times), winding


def sphere_parts(n):
    """The closed sphere of about n triangles, it with 20 holes, and it unwelded."""
    nv = int(round((n / 4) ** 0.5))
    closed = soups.sphere(radius=1.0, nu=2 * nv, nv=nv)
    rng = np.random.default_rng(1)
    holed = soups.cut_holes(closed, closed[0][rng.choice(len(closed[0]), 20)], 0.15)
    return closed, holed, soups.unweld(closed, 1e-5, rng)


def baseline_seconds(build, n, runs):
    """The closed input's median seconds with another build, in a child process."""
    import subprocess
    env = dict(os.environ, CRYSTALMESH_BENCH_BUILD=os.path.abspath(build))
    # under pvpython sys.executable names vtkpython, which is not installed
    out = subprocess.run(["pvpython", os.path.abspath(__file__), "--closed-only", "--runs", str(runs),
                          "--sizes", str(n)], env=env, capture_output=True, text=True, check=True)
    return float(out.stdout.split()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", type=int, nargs="+", default=[100000, 1000000])
    ap.add_argument("--baseline", help="another build directory to time the closed input with")
    ap.add_argument("--closed-only", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.closed_only:
        print(seconds(sphere_parts(args.sizes[0])[0], args.runs)[0])
        return
    print("| triangles | input | seconds | x closed | sign |")
    print("|---|---|---|---|---|")
    for n in args.sizes:
        closed, holed, soup = sphere_parts(n)
        base, _ = seconds(closed, args.runs)
        if args.baseline:
            old = baseline_seconds(args.baseline, n, args.runs)
            print(f"| {len(closed[1]):,} | closed, --baseline build | {old:.2f} | {old / base:.2f} | OpenVDB |",
                  flush=True)
        for name, part in (("closed", closed), ("20 holes", holed), ("unwelded soup", soup)):
            t, winding = (base, 0) if name == "closed" else seconds(part, args.runs)
            print(f"| {len(part[1]):,} | {name} | {t:.2f} | {t / base:.2f} | "
                  f"{'winding number' if winding else 'OpenVDB'} |", flush=True)


main()
