#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Selection benchmark and topology table over the shipped surfaces.

    pvpython scripts/benchmark_select.py [--cells 8 16 32] [--levels 0 3] [--markdown]

For each shape, cells and levels it runs `build/bin/crystalmesh ... --stop-after
select --stats` in a fresh process, then the independent checker
(Testing/Python/lib/meshcheck.py, with the true surface) on the result, and
prints selection time, repair passes, edges bisected, nodes added, tets, and
meshcheck's manifold, conforming, tets with four boundary nodes, interior edges
joining boundary nodes, inverted, boundary components, Euler characteristic
and volume ratio. Measures; asserts nothing.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
from cmtest import meshcheck  # noqa: E402  (runs the independent checker, returns its report)

SHAPES = ["bunny.ply", "dragon.ply", "elephant.off", "fandisk.off", "eight.off"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shapes", nargs="+", default=SHAPES)
    ap.add_argument("--cells", nargs="+", type=int, default=[8, 16, 32])
    ap.add_argument("--levels", nargs="+", type=int, default=[0, 3])
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    header = ["shape", "cells", "levels", "select s", "passes", "bisected", "added", "tets",
              "manifold", "conforming", "4-bnd tets", "bad int. edges", "inverted", "components",
              "euler", "volume ratio"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape in args.shapes:
            for cells in args.cells:
                for levels in args.levels:
                    out, stats = os.path.join(tmp, "out.vtu"), os.path.join(tmp, "stats.json")
                    p = subprocess.run([os.path.join(ROOT, "build", "bin", "crystalmesh"),
                                        os.path.join(ROOT, "Data", shape), "-o", out, "--cells",
                                        str(cells), "--levels", str(levels), "--stop-after",
                                        "select", "--stats", stats, "--quiet"],
                                       capture_output=True, text=True)
                    if p.returncode != 0 or not os.path.exists(stats):
                        rows.append([shape, cells, levels, "error: " + p.stderr.strip()[-120:]])
                        print(rows[-1], file=sys.stderr, flush=True)
                        continue
                    with open(stats) as f:
                        sel = {x["name"]: x for x in json.load(f)["stages"]}["select"]
                    r = meshcheck(out, os.path.join(ROOT, "Data", shape))
                    rows.append([shape, cells, levels, f"{sel['seconds']:.2f}",
                                 int(sel["SelectionPasses"]), int(sel["EdgesBisected"]),
                                 int(sel["NodesAdded"]), r["tets"], r["manifold"], r["conforming"],
                                 r["tets_with_4_boundary_nodes"],
                                 r["interior_edges_joining_boundary_nodes"], r["inverted"],
                                 r["boundary_components"], r["boundary_euler_characteristic"],
                                 f"{r['volume_ratio']:.3f}"])
                    print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    if args.markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(map(str, r)) + " |")
    else:
        for r in [header] + rows:
            print("  ".join(map(str, r)))


if __name__ == "__main__":
    main()
