# SPDX-License-Identifier: BSD-3-Clause
"""Example 3: build the pipeline stage by stage.

The same stages vtkCrystallineMesher runs, as separate filters so each one's
output can be inspected, saved or replaced: vtkSurfaceToSignedDistance (the
level set) -> vtkBCCLatticeSource (coarse BCC tets) -> vtkRedGreenRefiner
(two red-green levels at the surface) -> vtkEnvelopedNodeSelector (the
topology) -> vtkBoundaryCompressor (the boundary onto the surface). Each
stage's result is asserted on: the lattice is all congruent BCC tets, the
refinement reaches level 2 with red tets still BCC-shaped and green ones no
worse than aspect sqrt(10), the selection has the topology compression needs
(checked by meshcheck), and compression keeps the tets (but for the mend's
few changes) and ends with a good mesh on the surface. Every stage's mesh
is written to OUTDIR.

    pvpython Examples/stage_by_stage.py OUTDIR [--pictures [DIR]]
"""
import math

import numpy as np

import examplelib as ex  # first: it finds the build's crystalmesh package and the test helpers
from crystalmesh import (vtkBCCLatticeSource, vtkBoundaryCompressor, vtkCrystallineMesher,
                         vtkEnvelopedNodeSelector, vtkRedGreenRefiner, vtkSurfaceToSignedDistance)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOPLY import vtkPLYReader

args = ex.parse_args(__doc__)
CELLS, LEVELS = 12, 2


def cells(algorithm, name):
    return vtk_to_numpy(algorithm.GetOutput().GetCellData().GetArray(name))


reader = vtkPLYReader()
reader.SetFileName(ex.data("bunny.ply"))

# ---- 0. The level set: exact signed distance, negative inside.
sdf = vtkSurfaceToSignedDistance()
sdf.SetInputConnection(reader.GetOutputPort())
sdf.SetDimension(vtkCrystallineMesher.AutomaticVoxels(CELLS, LEVELS))  # what the mesher would use
sdf.Update()
low, high = sdf.GetOutput().GetPointData().GetArray("SignedDistance").GetRange()
ex.require(low < 0 < high, f"signed distance from {low:.3f} (inside) to {high:.3f} (outside)")

# ---- 1. The coarse lattice: every tet the BCC tet.
lattice = vtkBCCLatticeSource()
lattice.SetInputConnection(sdf.GetOutputPort())
lattice.SetNumberOfCells(CELLS)
lattice.Update()
aspect = cells(lattice, "AspectRatio")
ex.require(np.allclose(aspect, math.sqrt(2)), f"lattice: {len(aspect)} tets, every one of aspect sqrt 2")
ex.require(abs(ex.field(lattice.GetOutput(), "MeshMinDihedralAngle") - 60) < 1e-9
           and abs(ex.field(lattice.GetOutput(), "MeshMaxDihedralAngle") - 90) < 1e-9,
           "lattice: dihedral angles 60 and 90 degrees")
ex.write_vtu(args, lattice, "1_lattice")

# ---- 2. Red-green refinement at the surface.
refiner = vtkRedGreenRefiner()
refiner.SetInputConnection(0, lattice.GetOutputPort())
refiner.SetLevelSetConnection(sdf.GetOutputPort())
refiner.SetMaxLevel(LEVELS)
refiner.Update()
level, green, aspect = cells(refiner, "RefinementLevel"), cells(refiner, "RedGreen"), cells(refiner, "AspectRatio")
ex.require(refiner.GetOutput().GetNumberOfCells() > 3 * lattice.GetOutput().GetNumberOfCells(),
           f"refined: {len(level)} tets from {lattice.GetOutput().GetNumberOfCells()}")
ex.require(level.max() == LEVELS, f"refined down to level {level.max()}")
ex.require(np.allclose(aspect[green == 0], math.sqrt(2)), "every red tet is still a BCC tet")
ex.require(aspect[green == 1].max() <= math.sqrt(10) + 1e-9,
           f"the worst green tet has aspect {aspect[green == 1].max():.4f} <= sqrt 10")
refined = ex.meshcheck(ex.write_vtu(args, refiner, "2_refined"))
ex.require(refined["hanging_nodes"] == 0 and refined["conforming"] == 1,
           "refined: conforming, no hanging node (meshcheck)")

# ---- 3. Topology: the tets around enveloped nodes.
selector = vtkEnvelopedNodeSelector()
selector.SetInputConnection(0, refiner.GetOutputPort())
selector.SetInputConnection(1, sdf.GetOutputPort())
selector.Update()
selected = ex.meshcheck(ex.write_vtu(args, selector, "3_selected"))
ex.require(selected["tets"] < refined["tets"], f"selected {selected['tets']} of {refined['tets']} tets")
ex.require(selected["manifold"] == 1 and selected["tets_with_4_boundary_nodes"] == 0
           and selected["interior_edges_joining_boundary_nodes"] == 0,
           "selected: manifold boundary, no tet of four boundary nodes, no bad interior edge (meshcheck)")
for flag in ("Manifold", "NoTetWithFourBoundaryNodes", "NoInteriorEdgeJoiningBoundaryNodes"):
    ex.require(ex.field(selector.GetOutput(), flag) == 1, f"the selector reports {flag}")

# ---- 4. Compression onto the surface.
compressor = vtkBoundaryCompressor()
compressor.SetInputConnection(0, selector.GetOutputPort())
compressor.SetLevelSetConnection(sdf.GetOutputPort())
compressor.SetSurfaceConnection(reader.GetOutputPort())  # optional: fit the true surface
compressor.Update()
final = ex.meshcheck(ex.write_vtu(args, compressor, "4_compressed"), surface=ex.data("bunny.ply"))
# Compression moves nodes; only the mend's few edge collapses, flips, edge
# removals and edge splits change tets: each collapse removes one node, each
# split adds one.
collapses = ex.field(compressor.GetOutput(), "MendCollapses")
splits = ex.field(compressor.GetOutput(), "MendSplits")
ex.require(final["points"] == selected["points"] - collapses + splits,
           f"{selected['points']} nodes, {final['points']} after {collapses:.0f} collapses "
           f"and {splits:.0f} splits")
ex.require(abs(final["tets"] - selected["tets"]) <= 0.01 * selected["tets"],
           f"compression keeps the tets but for the mend's changes ({selected['tets']} -> {final['tets']})")
ex.require_good_mesh(final, max_aspect=4.5)
ex.require(ex.field(compressor.GetOutput(), "BoundaryFits") == 1
           and abs(final["volume_ratio"] - 1) < 0.02,
           f"the boundary is on the surface (volume ratio {final['volume_ratio']:.4f})")

# The picture: each stage cut open by the same plane (whole tets behind it),
# coloured by refinement level: blue level 0, yellow 1, red 2.
bounds = reader.GetOutput().GetBounds()
centre = (0.5 * (bounds[0] + bounds[1]), 0.0, 0.5 * (bounds[4] + bounds[5]))
cuts = [ex.cutaway(stage.GetOutputPort(), centre, (0.3, 0.0, 1.0))
        for stage in (lattice, refiner, selector, compressor)]
ex.picture_panels(args, "stage_by_stage", [
    (cut.GetOutputPort(), title, "RefinementLevel", ex.level_lut(LEVELS))
    for cut, title in zip(cuts, ("1 lattice", "2 red-green refined", "3 selected", "4 compressed"))],
    size=(1400, 400), azimuth=10, elevation=30, zoom=1.2)
