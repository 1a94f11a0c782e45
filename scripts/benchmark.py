#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark the CrystalMesh CLI on the shipped shapes at several resolutions.

    python3 scripts/benchmark.py [--shapes bunny.ply dragon.ply] [--threads N] [--markdown]

Two tables, each run in fresh `build/bin/crystalmesh ... --stats` processes:
1. level set + lattice at three resolutions: voxels and time, lattice time,
   tets, tets per second and the process's peak memory;
2. red-green refinement (--cells 16, interface criterion) at levels 2, 3, 4:
   refinement time, tets out, tets per second and peak memory.
Not a test: it asserts nothing, it measures. Uses only the standard library.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (coarse cells along the longest side, level-set voxels along the longest side)
RESOLUTIONS = [(16, 64), (32, 128), (64, 256)]


LEVELS = [2, 3, 4]


def run(shape, cells, voxels, threads, tmp, levels=0, stop="lattice"):
    stats = os.path.join(tmp, "stats.json")
    cmd = [os.path.join(ROOT, "build", "bin", "crystalmesh"), os.path.join(ROOT, "Data", shape),
           "-o", os.path.join(tmp, "out.vtu"), "--cells", str(cells), "--stats", stats, "--quiet",
           "--levels", str(levels), "--stop-after", stop]
    if voxels:
        cmd += ["--voxels", str(voxels)]
    if threads:
        cmd += ["--threads", str(threads)]
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shapes", nargs="+", default=["bunny.ply", "dragon.ply"])
    ap.add_argument("--threads", type=int, default=0, help="0 = all cores")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = ap.parse_args()
    header = ["shape", "cells", "voxels", "level set s", "lattice s", "tets", "tets/s (lattice)",
              "tets/s (total)", "peak MiB", "threads"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape in args.shapes:
            for cells, voxels in RESOLUTIONS:
                s = run(shape, cells, voxels, args.threads, tmp)
                st = {x["name"]: x for x in s["stages"]}
                ls, lat = st["level_set"], st["lattice"]
                rows.append([shape, cells, int(ls["voxels"]), f"{ls['seconds']:.2f}",
                             f"{lat['seconds']:.3f}", int(lat["tets"]), f"{lat['tets_per_second']:.3g}",
                             f"{lat['tets'] / (ls['seconds'] + lat['seconds']):.3g}",
                             f"{s['peak_memory_mib']:.0f}", s["threads"]])
                print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    show(header, rows, args.markdown)
    print()
    header = ["shape", "levels", "voxels", "level set s", "refine s", "tets in", "tets out",
              "tets/s (refine)", "peak MiB", "threads"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape in args.shapes:
            for levels in LEVELS:
                s = run(shape, 16, 0, args.threads, tmp, levels, "refine")
                st = {x["name"]: x for x in s["stages"]}
                ls, lat, ref = st["level_set"], st["lattice"], st["refine"]
                rows.append([shape, levels, int(ls["voxels"]), f"{ls['seconds']:.2f}",
                             f"{ref['seconds']:.2f}", int(lat["tets"]), int(ref["tets"]),
                             f"{ref['tets_per_second']:.3g}", f"{s['peak_memory_mib']:.0f}",
                             s["threads"]])
                print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    show(header, rows, args.markdown)


def show(header, rows, markdown):
    if markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(map(str, r)) + " |")
    else:
        widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
        for r in [header] + rows:
            print("  ".join(str(x).rjust(w) for x, w in zip(r, widths)))


if __name__ == "__main__":
    main()
