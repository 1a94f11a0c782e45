#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Compression benchmark: quality beside the paper's Table 1, and speed.

    pvpython scripts/benchmark_compress.py [--markdown] [--quality-only | --speed-only] [SHAPE ...]

Quality: every shipped surface (and each closed SHAPE file given) at
--cells 32 --levels 0 (uniform), --cells 8 --levels 3 (adaptive) and the
defaults (--cells 16 --levels 1), surface in, compressed mesh out with
`build/bin/crystalmesh ... --stats`, each checked by the independent meshcheck
(Testing/Python/lib/meshcheck.py) against the true surface. "fit" is
meshcheck's boundary_to_surface_max in units of the finest edge (the
candidate mesh's shortest edge).

Speed: the bunny, uniform, at --cells 18, 38 and 70 (about 16,000, 140,000
and 850,000 tets), each stage's seconds and tets per second, the total, the wall
time of the whole command (surface file in, mesh file out) and the peak
memory, in fresh processes on all cores; each the run of median wall time
out of three. Measures; asserts nothing.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
from cmtest import meshcheck  # noqa: E402  (runs the independent checker, returns its report)
from benchmark import show  # noqa: E402  (scripts/benchmark.py: one table printer)

BIN = os.path.join(ROOT, "build", "bin", "crystalmesh")
SHAPES = ["bunny.ply", "dragon.ply", "elephant.off", "fandisk.off", "eight.off"]
SETTINGS = [("uniform", 32, 0), ("adaptive", 8, 3), ("default", 16, 1)]
SPEED_CELLS = [18, 38, 70]


def path(shape):
    """A shipped shape's name, or a file's path."""
    return shape if os.path.isfile(shape) else os.path.join(ROOT, "Data", shape)


def run(shape, cells, levels, tmp, extra=()):
    out, stats = os.path.join(tmp, "out.vtu"), os.path.join(tmp, "stats.json")
    start = time.time()
    subprocess.run([BIN, path(shape), "-o", out, "--cells", str(cells),
                    "--levels", str(levels), "--stats", stats, "--quiet", *extra], check=True)
    wall = time.time() - start
    with open(stats) as f:
        return out, json.load(f), wall


def check(out, shape):
    return meshcheck(out, path(shape))


def quality(markdown, shapes):
    header = ["shape", "setting", "tets", "min dihedral", "max dihedral", "max aspect",
              "mean aspect", "max/min edge", "volume ratio", "fit (finest edges)", "inverted",
              "manifold", "4-bnd tets", "bad int. edges", "seconds"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape in shapes:
            for name, cells, levels in SETTINGS:
                out, s, wall = run(shape, cells, levels, tmp)
                c = {x["name"]: x for x in s["stages"]}["compress"]
                r = check(out, shape)
                fit = r["boundary_to_surface_max"] * r["surface_bbox_diagonal"] / c["FinestEdge"]
                rows.append([os.path.basename(shape), f"{name} {cells}/{levels}", r["tets"],
                             f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
                             f"{r['max_aspect']:.2f}", f"{r['mean_aspect']:.2f}",
                             f"{r['max_over_min_edge']:.1f}", f"{r['volume_ratio']:.3f}",
                             f"{fit:.3f}", r["inverted"], r["manifold"],
                             r["tets_with_4_boundary_nodes"],
                             r["interior_edges_joining_boundary_nodes"], f"{wall:.1f}"])
                print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    rows.append(["paper Table 1 (cranium, dragon, buddha)", "optimization, adaptive", "", "16-18",
                 "145-150", "4.5-5.9", "2.3", "94-100", "", "", "", "", "", "", ""])
    show(header, rows, markdown)


def speed(markdown):
    header = ["cells", "tets", "level set s", "lattice s", "select s", "compress s",
              "compress tets/s", "total s", "total tets/s", "wall s", "peak MiB", "threads"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for cells in SPEED_CELLS:
            runs = sorted((run("bunny.ply", cells, 0, tmp)[1:] for _ in range(3)),
                          key=lambda r: r[1])
            s, wall = runs[1]
            st = {x["name"]: x for x in s["stages"]}
            total = sum(x["seconds"] for x in s["stages"])
            tets = int(st["compress"]["tets"])
            rows.append([cells, tets, f"{st['level_set']['seconds']:.2f}",
                         f"{st['lattice']['seconds']:.2f}", f"{st['select']['seconds']:.2f}",
                         f"{st['compress']['seconds']:.2f}",
                         f"{st['compress']['tets_per_second']:.3g}", f"{total:.2f}",
                         f"{tets / total:.3g}", f"{wall:.2f}", f"{s['peak_memory_mib']:.0f}",
                         s["threads"]])
            print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    show(header, rows, markdown)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--quality-only", action="store_true")
    ap.add_argument("--speed-only", action="store_true")
    ap.add_argument("shapes", nargs="*", help="more closed surfaces for the quality table")
    args = ap.parse_args()
    if not args.speed_only:
        quality(args.markdown, SHAPES + [os.path.abspath(s) for s in args.shapes])
        print()
    if not args.quality_only:
        speed(args.markdown)


if __name__ == "__main__":
    main()
