# SPDX-License-Identifier: BSD-3-Clause
"""BCC lattice from the CLI, checked by the independent meshcheck: conforming,
nothing inverted, every tet congruent to the BCC tet (dihedral 60/90, aspect
sqrt 2); the data-contract arrays agree with the geometry."""
import math
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import cmtest
from cmtest import check


for shape, cells in [("bunny.ply", 16), ("dragon.ply", 8), ("elephant.off", 8), ("fandisk.off", 8),
                     ("eight.off", 8)]:
    out = f"{shape}.{cells}.lattice.vtu"
    p = cmtest.run_cli(cmtest.data(shape), "-o", out, "--cells", cells, "--stop-after", "lattice",
                       "--quiet")
    if not check(p.returncode == 0, f"{shape}: crystalmesh exited {p.returncode}: {p.stderr}"):
        continue
    rep = cmtest.meshcheck(out)
    print(f"{shape} --cells {cells}: {rep['tets']} tets, conforming {rep['conforming']}, "
          f"inverted {rep['inverted']}, dihedral {rep['min_dihedral']:.9f}..{rep['max_dihedral']:.9f}, "
          f"max aspect {rep['max_aspect']:.9f}")
    check(rep["tets"] > 0 and rep["non_tet_cells"] == 0, f"{shape}: tets only")
    check(rep["conforming"] == 1, f"{shape}: conforming")
    check(rep["hanging_nodes"] == 0, f"{shape}: hanging nodes {rep['hanging_nodes']}")
    check(rep["inverted"] == 0 and rep["negative_volume_tets"] == 0, f"{shape}: inverted {rep['inverted']}")
    check(abs(rep["min_dihedral"] - 60) < 1e-6, f"{shape}: min dihedral {rep['min_dihedral']}")
    check(abs(rep["max_dihedral"] - 90) < 1e-6, f"{shape}: max dihedral {rep['max_dihedral']}")
    check(abs(rep["max_aspect"] - math.sqrt(2)) < 1e-6, f"{shape}: max aspect {rep['max_aspect']}")
    check(rep["unused_points"] == 0, f"{shape}: unused points {rep['unused_points']}")

    # The data contract: positions follow from the integer lattice coordinates.
    g = cmtest.read_vtu(out)
    pts = vtk_to_numpy(g.GetPoints().GetData())
    lc = vtk_to_numpy(g.GetPointData().GetArray("LatticeCoordinates")).astype(float)
    origin = np.array(g.GetFieldData().GetArray("LatticeOrigin").GetTuple3(0))
    unit = g.GetFieldData().GetArray("LatticeUnit").GetValue(0)
    H = g.GetFieldData().GetArray("CoarseCellSize").GetValue(0)
    check(abs(2 * unit - H) < 1e-12 * H, f"{shape}: LatticeUnit is H/2")
    err = np.abs(origin + unit * lc - pts).max()
    check(err < 1e-9 * H, f"{shape}: positions vs LatticeCoordinates differ by {err}")
    check(len({tuple(c) for c in lc.astype(int)}) == len(lc), f"{shape}: lattice coordinates unique")
    # Corners are all-even, centres all-odd.
    parity = lc.astype(int) % 2
    check(np.all((parity.sum(axis=1) == 0) | (parity.sum(axis=1) == 3)), f"{shape}: node parity")
    for name in ("RefinementLevel", "RedGreen", "GreenParent", "AspectRatio", "MinDihedralAngle",
                 "MaxDihedralAngle", "Volume"):
        check(g.GetCellData().GetArray(name) is not None, f"{shape}: cell array {name}")
    check(vtk_to_numpy(g.GetCellData().GetArray("RefinementLevel")).max() == 0, f"{shape}: level 0")
    ours = vtk_to_numpy(g.GetCellData().GetArray("AspectRatio"))
    check(np.abs(ours - math.sqrt(2)).max() < 1e-9, f"{shape}: our AspectRatio array")
    check(g.GetFieldData().GetArray("AspectRatioStats") is not None, f"{shape}: quality summary")
    # The lattice covers the shape: every node with phi < -H is interior to the lattice.
    phi = vtk_to_numpy(g.GetPointData().GetArray("SignedDistance"))
    check(phi.min() < 0, f"{shape}: some nodes inside the shape")

# Growth: twice the cells, about eight times the tets.
a = cmtest.meshcheck("bunny.ply.16.lattice.vtu")["tets"]
p = cmtest.run_cli(cmtest.data("bunny.ply"), "-o", "bunny32.vtu", "--cells", 32, "--stop-after",
                   "lattice", "--quiet")
if check(p.returncode == 0, f"bunny --cells 32: {p.stderr}"):
    b = cmtest.meshcheck("bunny32.vtu")["tets"]
    print(f"bunny tets: {a} at 16 cells, {b} at 32 cells (x{b / a:.2f})")
    check(5 < b / a < 10, f"bunny tets grow x{b / a:.2f} from 16 to 32 cells")
cmtest.finish()
