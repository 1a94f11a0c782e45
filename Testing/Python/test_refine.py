# SPDX-License-Identifier: BSD-3-Clause
"""Red-green refinement on the shipped shapes at --cells 16 --levels 3, checked
independently: meshcheck (conforming, no hanging nodes, nothing inverted),
every red tet congruent to the BCC tet, every green family one of the paper's
three patterns, no face-neighbours more than one level apart, and the worst
green aspect ratio bounded. The shapes to check are the arguments (all four
shipped ones by default); ctest runs one shape per test so they share the cores."""
import sys
import time

import cmtest
import latticecheck as lc
from cmtest import check

GREEN_ASPECT_BOUND = 3.17  # measured sqrt(10) = 3.162; the paper reports about 3.5

for shape in sys.argv[1:] or ("bunny.ply", "dragon.ply", "elephant.off", "eight.off"):
    out = f"{shape}.refined.vtu"
    t0 = time.time()
    p = cmtest.run_cli(cmtest.data(shape), "-o", out, "--cells", 16, "--levels", 3,
                       "--stop-after", "refine", "--quiet")
    if not check(p.returncode == 0, f"{shape}: crystalmesh exited {p.returncode}: {p.stderr}"):
        continue
    seconds = time.time() - t0
    rep = cmtest.meshcheck(out)
    a = lc.arrays(cmtest.read_vtu(out))
    dev_aspect, dev_dihedral, nred = lc.red_quality(a)
    worst_green, ngreen = lc.green_quality(a)
    counts, bad = lc.green_patterns(a)
    jump = lc.level_jumps(a)
    print(f"{shape}: {rep['tets']} tets ({nred} red, {ngreen} green) in {seconds:.1f} s; conforming "
          f"{rep['conforming']}, hanging {rep['hanging_nodes']}, inverted {rep['inverted']}; red "
          f"deviation aspect {dev_aspect:.1e} dihedral {dev_dihedral:.1e} deg; green families {counts}, "
          f"{len(bad)} bad; worst green aspect {worst_green:.4f}; largest level jump {jump}; "
          f"levels {a['level'].min()}..{a['level'].max()}")
    cmtest.check_report(rep, shape, conforming=1, hanging_nodes=0, inverted=0,
                        faces_shared_by_more_than_2=0)
    check(dev_aspect < 1e-6, f"{shape}: a red tet's aspect ratio is off sqrt 2 by {dev_aspect}")
    check(dev_dihedral < 1e-6, f"{shape}: a red tet's dihedral angles are off 60/90 by {dev_dihedral}")
    check(not bad, f"{shape}: green families matching no pattern: {bad[:10]}")
    check(sum(counts.values()) > 0, f"{shape}: there are green families")
    check(jump <= 1, f"{shape}: face-neighbours {jump} levels apart")
    check(a["level"].max() == 3, f"{shape}: refined to level 3 (got {a['level'].max()})")
    check(worst_green <= GREEN_ASPECT_BOUND, f"{shape}: worst green aspect {worst_green}")
cmtest.finish()
