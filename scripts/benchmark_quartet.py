#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""CrystalMesh beside Quartet (Bridson and Doran's isosurface stuffing with the
A15 tile) at matched tet counts, both meshes checked by the same checker.

    QUARTET=/path/to/quartet_release pvpython scripts/benchmark_quartet.py [--markdown] [SHAPE ...]

QUARTET must name a built Quartet binary (github.com/crawforddoran/quartet,
`make depend && make release`); nothing of Quartet is in this repository.
SHAPE are extra surface files (.ply, .obj, .off, .stl, .vtp) given as paths;
the closed shapes of Data/ (bunny, dragon, elephant, fandisk, eight) always
run first.

For each shape:
1. `build/bin/crystalmesh SHAPE -o OUT.vtu --cells 32 --levels 0 --quiet
   --stats S.json` (uniform, no refinement), timed by wall clock;
2. the shape, read as the checker reads it (VTK's readers, OFF by hand,
   triangulated, coincident points merged), is written as a plain .obj and
   meshed by `quartet SHAPE.obj DX OUT.tet -o` (with its optimization, no
   feature matching). DX starts at (0.85 volume / tets)^(1/3) (Quartet's A15
   lattice makes about 0.85 tets per DX^3 of volume) and takes secant steps on
   log(tets) against log(DX) (bisection once bracketed, if a step leaves the
   bracket) until Quartet's tet count is within 15% of CrystalMesh's, at most
   8 runs; only the last run is reported;
3. Quartet's .tet (a "tet NV NT" line, NV lines "x y z", NT lines of four
   0-based node ids) becomes a .vtu of VTK_TETRA; a tet of negative signed
   volume has two nodes swapped so it is positive, and nodes no tet uses are
   dropped;
4. both .vtu go through the independent meshcheck
   (Testing/Python/lib/meshcheck.py) against the original shape file.

Columns:
  shape         file name of the surface
  mesher        CrystalMesh or Quartet
  tets          tetrahedra in the mesh (meshcheck's count)
  min dihedral  smallest dihedral angle over all tets, degrees (higher is better)
  max dihedral  largest dihedral angle, degrees (lower is better)
  max aspect    largest longest-edge / shortest-altitude (regular BCC tet:
                sqrt(2); lower is better)
  inverted      meshcheck's count: tets of the minority orientation plus tets
                of zero volume (0 for a valid mesh)
  4-bnd tets, bad int. edges, manifold
                meshcheck's topology for large deformation: tets with four
                boundary nodes, interior edges joining two boundary nodes
                (both 0 in every CrystalMesh mesh by construction), and
                whether the boundary is a manifold (1)
  flipped       Quartet tets written with negative volume, which the
                conversion turned positive (blank for CrystalMesh)
  dx            Quartet's grid spacing of the reported run, and in brackets
                how many Quartet runs the dx search took
  threads       threads the mesher ran on (CrystalMesh's --stats; Quartet is
                serial)
  seconds       wall clock of the mesher's command, surface file in, mesh file
                out (for Quartet: the reported run only)
  verdict       on the CrystalMesh row: whether CrystalMesh is at least as
                good as Quartet on min dihedral (>=), max dihedral (<=) and
                max aspect (<=), compared on unrounded values

Measures, asserts nothing: exits 0 unless a mesher or a check fails to run
(that shape's row then reads FAILED and the others still run). Should the dx
search never get within 15%, the closest run is reported and its verdict says
so.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import meshcheck as mc  # noqa: E402  (the independent checker: its surface reader)
from cmtest import meshcheck  # noqa: E402  (runs the independent checker, returns its report)
from benchmark import show  # noqa: E402  (scripts/benchmark.py: one table printer)
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy  # noqa: E402
import vtkmodules.all as vtk  # noqa: E402

BIN = os.path.join(ROOT, "build", "bin", "crystalmesh")
SHAPES = [os.path.join(ROOT, "Data", s)
          for s in ["bunny.ply", "dragon.ply", "elephant.off", "fandisk.off", "eight.off"]]
TOLERANCE = 0.15   # Quartet's tet count within this fraction of CrystalMesh's
MAX_RUNS = 8       # Quartet runs per shape in the dx search
SLOPE = -3.0       # d log(tets) / d log(dx) before two runs measure it
TETS_PER_DX3 = 0.85  # Quartet's tets per dx^3 of volume, measured on bunny and eight
QUARTET_TIMEOUT = 3600


def quartet_binary():
    q = os.environ.get("QUARTET")
    if not q:
        sys.exit("benchmark_quartet: set QUARTET to the Quartet binary, e.g. "
                 "QUARTET=/work/quartet/quartet_release")
    if not (os.path.isfile(q) and os.access(q, os.X_OK)):
        sys.exit(f"benchmark_quartet: QUARTET={q} is not an executable file")
    return q


def crystalmesh(shape, tmp):
    out, stats = os.path.join(tmp, "crystalmesh.vtu"), os.path.join(tmp, "crystalmesh.json")
    start = time.time()
    subprocess.run([BIN, shape, "-o", out, "--cells", "32", "--levels", "0", "--quiet",
                    "--stats", stats], check=True)
    wall = time.time() - start
    with open(stats) as f:
        return out, json.load(f), wall


def write_obj(shape, path):
    """The shape as meshcheck reads it, written as `v x y z` / `f i j k` lines."""
    pd = mc.read_surface(shape)
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    tris = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3) + 1
    with open(path, "w") as f:
        f.writelines(f"v {x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in pts)
        f.writelines(f"f {i} {j} {k}\n" for i, j, k in tris)
    return len(pts), len(tris)


def quartet(binary, obj, dx, tmp):
    """One Quartet run with optimization; returns (.tet path, tets, wall seconds)."""
    out = os.path.join(tmp, "quartet.tet")
    if os.path.exists(out):
        os.remove(out)
    start = time.time()
    p = subprocess.run([binary, obj, f"{dx:.9g}", out, "-o"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=QUARTET_TIMEOUT)
    wall = time.time() - start
    if p.returncode != 0 or not os.path.exists(out):
        raise RuntimeError(f"quartet {obj} {dx:.9g} failed (exit {p.returncode}): "
                           f"{p.stdout.strip()[-400:]}")
    with open(out) as f:
        head = f.readline().split()
    if len(head) != 3 or head[0] != "tet":
        raise RuntimeError(f"quartet wrote an unexpected header: {' '.join(head)}")
    return out, int(head[2]), wall


def next_dx(runs, target):
    """The next dx to try from the (dx, tets) runs so far: a secant step on
    log(tets) vs log(dx), kept inside the bracket once there is one."""
    lx = [math.log(dx) for dx, _ in runs]
    ly = [math.log(max(t, 1)) for _, t in runs]
    goal = math.log(target)
    slope = SLOPE
    if len(runs) >= 2 and lx[-1] != lx[-2]:
        s = (ly[-1] - ly[-2]) / (lx[-1] - lx[-2])
        if -6.0 < s < -1.0:  # tets fall with dx roughly as dx^-3; reject a wild measurement
            slope = s
    guess = lx[-1] + (goal - ly[-1]) / slope
    above = [x for x, y in zip(lx, ly) if y > goal]  # too many tets: dx too small
    below = [x for x, y in zip(lx, ly) if y < goal]
    lo, hi = (max(above) if above else -math.inf), (min(below) if below else math.inf)
    if above and below and not lo < guess < hi:
        guess = 0.5 * (lo + hi)
    return math.exp(guess)


def match_quartet(binary, obj, target, volume, tmp):
    """Quartet runs until its tet count is within TOLERANCE of target; returns
    (.tet path, tets, seconds, dx, runs, matched)."""
    dx = (TETS_PER_DX3 * volume / target) ** (1.0 / 3.0)
    runs, best = [], None
    for _ in range(MAX_RUNS):
        out, tets, wall = quartet(binary, obj, dx, tmp)
        runs.append((dx, tets))
        print(f"    quartet dx {dx:.6g}: {tets} tets, {wall:.1f} s", file=sys.stderr, flush=True)
        if best is None or abs(math.log(tets / target)) < abs(math.log(best[1] / target)):
            best = (dx, tets)
        if abs(tets / target - 1.0) <= TOLERANCE:
            return out, tets, wall, dx, len(runs), True
        dx = next_dx(runs, target)
    # never within tolerance: rerun the closest so that its output is the one reported
    dx = best[0]
    out, tets, wall = quartet(binary, obj, dx, tmp)
    return out, tets, wall, dx, len(runs) + 1, False


def tet_to_vtu(tet, vtu):
    """Quartet's .tet as a .vtu of positively oriented VTK_TETRA; returns
    (tets flipped, unused nodes dropped)."""
    with open(tet) as f:
        _, nv, nt = f.readline().split()
        nv, nt = int(nv), int(nt)
        toks = f.read().split()
    if len(toks) != 3 * nv + 4 * nt:
        raise RuntimeError(f"{tet}: expected {3 * nv + 4 * nt} numbers, found {len(toks)}")
    pts = np.array(toks[:3 * nv], dtype=float).reshape(nv, 3)
    tets = np.array(toks[3 * nv:], dtype=np.int64).reshape(nt, 4)
    if nt and (tets.min() < 0 or tets.max() >= nv):
        raise RuntimeError(f"{tet}: a node id is out of range")
    P = pts[tets]
    vol6 = np.einsum("ij,ij->i", np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), P[:, 3] - P[:, 0])
    neg = vol6 < 0
    tets[neg] = tets[neg][:, [0, 1, 3, 2]]
    used = np.unique(tets)
    remap = np.full(nv, -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    pts, tets = pts[used], remap[tets]

    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(pts, deep=True))
    cells = vtk.vtkCellArray()
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(tets.reshape(-1).astype(np.int64), deep=True))
    grid = vtk.vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.SetCells(vtk.VTK_TETRA, cells)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(vtu)
    w.SetInputData(grid)
    if not w.Write():
        raise RuntimeError(f"cannot write {vtu}")
    return int(neg.sum()), int(nv - len(used))


def row(name, mesher, r, flipped, dx, threads, wall):
    return [name, mesher, r["tets"], f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
            f"{r['max_aspect']:.2f}", r["inverted"], r["tets_with_4_boundary_nodes"],
            r["interior_edges_joining_boundary_nodes"], r["manifold"], flipped, dx, threads,
            f"{wall:.1f}"]


def verdict(cm, q):
    yes = lambda ok: "yes" if ok else "no"  # noqa: E731
    return (f"min dih {yes(cm['min_dihedral'] >= q['min_dihedral'])}, "
            f"max dih {yes(cm['max_dihedral'] <= q['max_dihedral'])}, "
            f"aspect {yes(cm['max_aspect'] <= q['max_aspect'])}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    ap.add_argument("shapes", nargs="*", metavar="SHAPE", help="extra surface files (paths)")
    args = ap.parse_args()
    binary = quartet_binary()
    shapes = SHAPES + [os.path.abspath(s) for s in args.shapes]
    for s in shapes:
        if not os.path.isfile(s):
            sys.exit(f"benchmark_quartet: no such shape {s}")
    header = ["shape", "mesher", "tets", "min dihedral", "max dihedral", "max aspect", "inverted",
              "4-bnd tets", "bad int. edges", "manifold", "flipped", "dx (runs)", "threads",
              "seconds", "verdict"]
    rows, failed = [], []
    for shape in shapes:
        name = os.path.basename(shape)
        print(f"{name}:", file=sys.stderr, flush=True)
        with tempfile.TemporaryDirectory() as tmp:
            try:
                out, stats, wall = crystalmesh(shape, tmp)
                cm = meshcheck(out, shape)
                cm_row = row(name, "CrystalMesh", cm, "", "", stats.get("threads", ""), wall)
                print("  " + "  ".join(map(str, cm_row)), file=sys.stderr, flush=True)
                obj = os.path.join(tmp, "shape.obj")
                write_obj(shape, obj)
                tet, _, qwall, dx, nruns, matched = match_quartet(
                    binary, obj, cm["tets"], cm["volume"], tmp)
                vtu = os.path.join(tmp, "quartet.vtu")
                flipped, unused = tet_to_vtu(tet, vtu)
                if unused:
                    print(f"    quartet: {unused} unused nodes dropped", file=sys.stderr)
                q = meshcheck(vtu, shape)
            except (subprocess.SubprocessError, RuntimeError, OSError, ValueError, KeyError) as e:
                print(f"  FAILED: {e}", file=sys.stderr, flush=True)
                failed.append(name)
                rows.append([name, "FAILED", str(e)[:60]] + [""] * (len(header) - 3))
                continue
            note = "" if matched else f"; tets not within {TOLERANCE:.0%}"
            q_row = row(name, "Quartet", q, flipped, f"{dx:.4g} ({nruns})", 1, qwall)
            print("  " + "  ".join(map(str, q_row)), file=sys.stderr, flush=True)
            rows.append(cm_row + [verdict(cm, q) + note])
            rows.append(q_row + [""])
    show(header, rows, args.markdown)
    if failed:
        print(f"failed to run: {', '.join(failed)}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
