#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Random multi-material phantoms (issue 16), to check the partition and the
compression on shapes nobody chose: for each seed, phantoms.random_split (a
random ball or box cut into the Voronoi cells of 2-5 random points) as a
level-set image, meshed by vtkCrystallineMesher at --cells N --levels 0 and
judged by meshcheck_materials against that level set, as the phantom tests
are. One line per seed: materials, tets, dihedral range, max aspect,
interface fit (max / mean, finest edges), and the checks that fail (the
rules per patch and at junctions, manifold materials, conformity,
inversions); then a summary.

    pvpython scripts/random_phantoms.py [--first 0] [--count 10] [--cells 16]
"""
import argparse
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
import cmtest  # noqa: E402
import meshcheck_materials as mcm  # noqa: E402
import phantoms  # noqa: E402

CHECKS = (("inverted", 0), ("conforming", 1), ("materials_manifold", 1), ("body_manifold", 1),
          ("overlapping_faces", 0), ("cavities", 0), ("tets_with_4_nodes_on_one_patch", 0),
          ("interior_edges_on_one_patch", 0), ("tets_on_one_junction", 0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--count", type=int, default=10)
    ap.add_argument("--cells", type=int, default=16)
    args = ap.parse_args()
    from crystalmesh import vtkCrystallineMesher
    faulty, worst_angle, worst_aspect, start = 0, (180.0, 0.0), 0.0, time.time()
    for seed in range(args.first, args.first + args.count):
        name = f"random_{seed}"
        phantoms.PHANTOMS[name] = phantoms.random_split(seed)
        img = phantoms.image(name)
        m = cmtest.configured(vtkCrystallineMesher(), img, NumberOfCells=args.cells, Levels=0)
        m.Update()
        g = m.GetOutput()
        rep = mcm.check(g, levelset=(img.GetOrigin(), img.GetSpacing(), phantoms.phis_of(img)))
        failed = [key for key, want in CHECKS if rep.get(key) != want]
        faulty += 1 if failed else 0
        worst_angle = (min(worst_angle[0], rep["min_dihedral"]), max(worst_angle[1], rep["max_dihedral"]))
        worst_aspect = max(worst_aspect, rep["max_aspect"])
        finest = g.GetFieldData().GetArray("FinestEdge").GetValue(0)
        print(f"seed {seed}: {len(phantoms.labels(name))} materials, {rep['tets']} tets, dihedral "
              f"{rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}, aspect {rep['max_aspect']:.2f}, fit "
              f"{rep['interface_max_distance'] / finest:.2f} / {rep['interface_mean_distance'] / finest:.3f}"
              f"{', fails ' + ' '.join(failed) if failed else ''}", flush=True)
    print(f"{args.count} random phantoms at --cells {args.cells} in {time.time() - start:.0f} s: "
          f"{faulty} with a failed check; worst {worst_angle[0]:.1f}-{worst_angle[1]:.1f} degrees, "
          f"aspect {worst_aspect:.2f}")


main()
