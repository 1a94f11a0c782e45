#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Several materials (issue "multi-material"): Data/liver.mha with every
label as a material against label 255 alone, at the default setting and at
--cells 32 --levels 0.

    pvpython scripts/benchmark_materials.py [--markdown] [--keep DIR]

For each setting it runs `build/bin/crystalmesh Data/liver.mha --labels all`
and `--label 255`, each a child waited for with os.wait4 (wall time, peak
resident memory), saves the level set of all labels in a third, untimed run
(writing half a gigabyte of images is no part of meshing), then checks the
multi-material
mesh with Testing/Python/lib/meshcheck_materials.py against the saved level
set: tets, dihedral range, max aspect, inverted, topology and the rules,
each material's volume against its voxels (count x voxel volume), and the
interface fit (world units and finest edges). The time ratio all / 255 is
the issue's speed bar (at most 2.5)."""
import argparse
import os
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
import meshcheck as mc  # noqa: E402
import meshcheck_materials as mcm  # noqa: E402

BIN = os.environ.get("CRYSTALMESH_BIN", os.path.join(ROOT, "build", "bin", "crystalmesh"))
LIVER = os.path.join(ROOT, "Data", "liver.mha")
SETTINGS = {"default": [], "cells 32, levels 0": ["--cells", "32", "--levels", "0"]}


def run(args):
    start = time.time()
    pid = os.fork()
    if pid == 0:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        os.execv(BIN, [BIN] + args)
    _, status, usage = os.wait4(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"crystalmesh {' '.join(args)} failed")
    return time.time() - start, usage.ru_maxrss / 1024.0


def print_table(head, rows, markdown):
    """The rows under `head`: a markdown table, or one line per row."""
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join(str(v) for v in r) + " |")
    else:
        for r in rows:
            print("; ".join(f"{h}: {v}" for h, v in zip(head, r)))


def voxel_volumes(image=LIVER):
    """Each label's voxel count x voxel volume, background 0 left out."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkMetaImageReader
    r = vtkMetaImageReader()
    r.SetFileName(image)
    r.Update()
    img = r.GetOutput()
    voxel = float(np.prod(img.GetSpacing()))
    labels, counts = np.unique(vtk_to_numpy(img.GetPointData().GetScalars()), return_counts=True)
    return {int(l): c * voxel for l, c in zip(labels, counts) if l != 0}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--keep", help="keep the meshes in DIR")
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="cm_materials_")
    os.makedirs(work, exist_ok=True)
    voxels = voxel_volumes()
    body = sum(voxels.values())
    rows = []
    for name, extra in SETTINGS.items():
        tag = name.replace(" ", "_").replace(",", "")
        mesh, ls = os.path.join(work, f"all_{tag}.vtu"), os.path.join(work, f"all_{tag}.vti")
        t_all, m_all = run([LIVER, "--labels", "all", "-o", mesh, "--quiet"] + extra)
        run([LIVER, "--labels", "all", "--stop-after", "lattice", "-o", os.path.join(work, "lattice.vtu"),
             "--save-level-set", ls, "--quiet"] + extra)
        t_one, m_one = run([LIVER, "--label", "255", "-o", os.path.join(work, f"255_{tag}.vtu"), "--quiet"] + extra)
        g = mc.read_grid(mesh)
        rep = mcm.check(g, levelset=mcm.read_levelset(ls))
        finest = g.GetFieldData().GetArray("FinestEdge").GetValue(0)
        labels = sorted(int(k[1:-len("_volume")]) for k in rep if k.startswith("m") and k.endswith("_volume"))
        volumes = ", ".join(f"{l}: {100 * (rep[f'm{l}_volume'] / voxels[l] - 1):+.1f}%"
                            + ("" if voxels[l] >= 0.01 * body else " (<1%)") for l in labels)
        rules = (rep["materials_manifold"] == 1 and rep["conforming"] == 1 and rep["cavities"] == 0
                 and rep["tets_with_4_nodes_on_one_patch"] == 0 and rep["interior_edges_on_one_patch"] == 0
                 and rep.get("tets_on_one_junction", 0) == 0)
        rows.append((name, rep["tets"], f"{rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}",
                     f"{rep['max_aspect']:.2f}", rep["inverted"], "yes" if rules else "NO", volumes,
                     f"{rep['interface_max_distance']:.2f} / {rep['interface_mean_distance']:.3f} "
                     f"({rep['interface_max_distance'] / finest:.1f} / {rep['interface_mean_distance'] / finest:.3f})",
                     f"{t_all:.1f} s, {m_all:.0f} MiB", f"{t_one:.1f} s, {m_one:.0f} MiB", f"{t_all / t_one:.2f}"))
    head = ("setting", "tets", "dihedral (deg)", "max aspect", "inverted", "rules hold",
            "volume vs voxels", "interface fit max / mean (finest edges)", "all labels", "label 255",
            "time ratio")
    print_table(head, rows, args.markdown)
    print(f"(meshes in {work})")


if __name__ == "__main__":
    main()
