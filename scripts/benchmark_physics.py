#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Physics-based compression benchmark (paper section 7), beside optimization.

    pvpython scripts/benchmark_physics.py [--markdown] [--shapes a.ply,b.off] [--methods fem,...]
                                          [--pure-physics]

Every shipped surface at --cells 8 --levels 3, compressed by mass-springs,
finite elements and optimization from the same candidate mesh (the stages
before compression are deterministic), surface in, mesh out with
`build/bin/crystalmesh ... --compression METHOD --stats`, each checked by the
independent meshcheck (Testing/Python/lib/meshcheck.py) against the true
surface. Reports time per step, steps to fit, total time and the quality
beside the paper's physics-based figures (max aspect 6.5-8.1, dihedral
angles 13-156 degrees). The physics methods end with the optimization's
final polish and mend (the default), or without it with --pure-physics. The
"meets" column says whether a mesh has inverted 0, manifold 1, the topology
rules, a fit below 0.1 finest edge and issue 12's physics figures, max
aspect <= 6.0 and dihedral angles within 18-150 degrees ("paper" when it
meets only the paper's, 8.1 and 13-156). Measures; asserts nothing.
"""
import argparse
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from benchmark import show  # noqa: E402
from benchmark_compress import SHAPES, check, run  # noqa: E402

METHODS = ["mass-spring", "fem", "optimization"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--shapes", default=",".join(SHAPES))
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--cells", type=int, default=8)
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--pure-physics", action="store_true",
                    help="the physics methods without the final polish")
    args = ap.parse_args()
    header = ["shape", "method", "tets", "steps", "force steps", "stop", "ms/step", "CG its/step",
              "compress s", "min dihedral", "max dihedral", "max aspect", "mean aspect",
              "fit (finest edges)", "inverted", "manifold", "4-bnd tets", "bad int. edges", "meets"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape in args.shapes.split(","):
            for method in args.methods.split(","):
                physical = method != "optimization"
                extra = ("--compression", method) + (("--pure-physics",) if physical and args.pure_physics else ())
                out, s, wall = run(shape, args.cells, args.levels, tmp, extra)
                c = {x["name"]: x for x in s["stages"]}["compress"]
                r = check(out, shape)
                fit = r["boundary_to_surface_max"] * r["surface_bbox_diagonal"] / c["FinestEdge"]
                steps = int(c["CompressionSweeps"])
                valid = (r["inverted"] == 0 and r["manifold"] == 1 and r["tets_with_4_boundary_nodes"] == 0
                         and r["interior_edges_joining_boundary_nodes"] == 0 and fit < 0.1)

                def within(aspect, low, high):
                    return (valid and r["max_aspect"] <= aspect and r["min_dihedral"] >= low
                            and r["max_dihedral"] <= high)
                meets = "yes" if within(6.0, 18, 150) else "paper" if within(8.1, 13, 156) else "NO"
                rows.append([shape, method, r["tets"], f"{steps}" + ("" if physical else " sweeps"),
                             int(c["ForceSteps"]) if physical else "",
                             ("fit" if c["BoundaryFits"] else "step limit") if physical else "",
                             f"{1000 * c['seconds'] / max(steps, 1):.0f}" if physical else "",
                             f"{c['MeanCGIterations']:.1f}" if physical else "",
                             f"{c['seconds']:.1f}", f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
                             f"{r['max_aspect']:.2f}", f"{r['mean_aspect']:.2f}", f"{fit:.3f}",
                             r["inverted"], r["manifold"], r["tets_with_4_boundary_nodes"],
                             r["interior_edges_joining_boundary_nodes"], meets])
                print("  ".join(map(str, rows[-1])), file=sys.stderr, flush=True)
    rows.append(["paper (cranium / dragon / buddha)", "mass-spring or FEM, adaptive", "", "", "", "", "",
                 "", "", "17 / 13 / 13", "147 / 154 / 156", "6.5 / 7.6 / 8.1", "", "", "", "", "", "", ""])
    show(header, rows, args.markdown)


if __name__ == "__main__":
    main()
