# SPDX-License-Identifier: BSD-3-Clause
"""Example 4: refine an existing mesh again where a cell array asks.

The paper's "refinement during simulation": a mesh saved earlier (here the
bunny's red-green refined lattice, as `crystalmesh --stop-after refine`
writes it) is read back, a cell array marks the tets to refine (here every
tet whose centre lies above a plane through the bunny's head: a stand-in
for an error estimate computed by a solver), and vtkRedGreenRefiner refines
the marked tets one level (IndicatorArrayName) while keeping the mesh graded
and conforming. The hierarchy travels in the mesh's own arrays, so nothing
but the .vtu is needed. Then topology selection and compression finish the
mesh as usual. The refiner works on meshes before compression (their
points at their LatticeCoordinates); refine, then compress again.

Asserts: above the plane (beyond one coarse cube H) every tet is refined,
there are at least six times as many tets there and level 2 is reached;
below it (beyond 2 H: grading and green closure reach into the next cube)
nothing changed; the refined mesh is conforming and the finished one good by
meshcheck, with most tets above the plane at level 2 and none far below, and
its tets above the plane less than half the size of those below.

    pvpython Examples/refine_from_cell_array.py OUTDIR [--pictures [DIR]]
"""

import numpy as np

import examplelib as ex  # first: it finds the build's crystalmesh package and the test helpers
from crystalmesh import (vtkBoundaryCompressor, vtkCrystallineMesher, vtkEnvelopedNodeSelector,
                         vtkRedGreenRefiner, vtkSurfaceToSignedDistance)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCellCenters
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

args = ex.parse_args(__doc__)
CELLS = 10
PLANE_Y = 0.15  # the bunny spans y -0.49..0.49; above 0.15: the head and ears


def centres_y(mesh):
    centres = vtkCellCenters()
    centres.SetInputData(mesh)
    centres.Update()
    return vtk_to_numpy(centres.GetOutput().GetPoints().GetData())[:, 1]


def level(mesh):
    return vtk_to_numpy(mesh.GetCellData().GetArray("RefinementLevel"))


reader = vtkPLYReader()
reader.SetFileName(ex.data("bunny.ply"))
sdf = vtkSurfaceToSignedDistance()  # the level set every stage below samples
sdf.SetInputConnection(reader.GetOutputPort())
sdf.SetDimension(vtkCrystallineMesher.AutomaticVoxels(CELLS, 2))  # fine enough for level 2

# ---- An existing mesh on disk: the lattice refined one level at the surface.
earlier = vtkCrystallineMesher()
earlier.SetInputConnection(reader.GetOutputPort())
earlier.SetNumberOfCells(CELLS)
earlier.SetLevels(1)
earlier.SetLastStage(vtkCrystallineMesher.REFINE)
earlier.Update()
saved = ex.write_vtu(args, earlier.GetOutput(), "existing")
back = vtkXMLUnstructuredGridReader()
back.SetFileName(saved)
back.Update()
existing = back.GetOutput()
H = ex.field(existing, "CoarseCellSize")

# ---- Mark the tets to refine: a cell array, 1 above the plane.
y0 = centres_y(existing)
mark = numpy_to_vtk((y0 > PLANE_Y).astype(np.float64), deep=1)
mark.SetName("RefineHere")
existing.GetCellData().AddArray(mark)
print(f"existing mesh: {existing.GetNumberOfCells()} tets, levels 0-{level(existing).max()}, "
      f"{int((y0 > PLANE_Y).sum())} marked")

# ---- Refine the marked tets one level, then select and compress.
refiner = vtkRedGreenRefiner()
refiner.SetInputData(0, existing)
refiner.SetLevelSetConnection(sdf.GetOutputPort())
refiner.SetRefineInterface(False)       # only what the array asks
refiner.SetIndicatorArrayName("RefineHere")
refiner.SetIndicatorThreshold(0.5)      # cells whose value exceeds this are refined
refiner.SetMaxLevel(2)                  # the marked level-1 tets may go to level 2
refiner.Update()
refined = refiner.GetOutput()
y1, l0, l1 = centres_y(refined), level(existing), level(refined)
above0, above1 = y0 > PLANE_Y + H, y1 > PLANE_Y + H
below0, below1 = y0 < PLANE_Y - 2 * H, y1 < PLANE_Y - 2 * H  # grading and closure reach one cube
print(f"refined: {refined.GetNumberOfCells()} tets")
ex.require(above1.sum() >= 6 * above0.sum(),
           f"above the plane {above1.sum()} tets from {above0.sum()} (at least 6 times as many)")
ex.require(l1[above1].min() >= 1 and l1[above1].max() == 2,
           f"above the plane every tet is level >= 1 (was >= {l0[above0].min()}), level 2 reached")
ex.require(below1.sum() == below0.sum() and np.array_equal(np.sort(l1[below1]), np.sort(l0[below0])),
           f"below the plane nothing changed ({below1.sum()} tets, same levels)")
refined_check = ex.meshcheck(ex.write_vtu(args, refined, "refined"))
ex.require(refined_check["conforming"] == 1, "the refined mesh is conforming (meshcheck)")

selector = vtkEnvelopedNodeSelector()
selector.SetInputConnection(0, refiner.GetOutputPort())
selector.SetInputConnection(1, sdf.GetOutputPort())
compressor = vtkBoundaryCompressor()
compressor.SetInputConnection(0, selector.GetOutputPort())
compressor.SetLevelSetConnection(sdf.GetOutputPort())
compressor.SetSurfaceConnection(reader.GetOutputPort())
compressor.Update()
final = compressor.GetOutput()
report = ex.meshcheck(ex.write_vtu(args, final, "final"), surface=ex.data("bunny.ply"))
ex.require_good_mesh(report, min_dihedral=15.0, max_aspect=5.0)  # graded across a plane: 20.2 here
ex.require(ex.field(final, "BoundaryFits") == 1, "the boundary is on the surface")
y2, l2 = centres_y(final), level(final)
volume = vtk_to_numpy(final.GetCellData().GetArray("Volume"))
fine_above = (l2[y2 > PLANE_Y + H] == 2).mean()
fine_below = (l2[y2 < PLANE_Y - 2 * H] == 2).mean()
ex.require(fine_above > 0.5 and fine_below == 0,
           f"finished: {100 * fine_above:.0f}% of the tets above the plane are level 2, "
           f"none below it (beyond 2 H)")
above2, below2 = y2 > PLANE_Y + H, y2 < PLANE_Y - 2 * H
ex.require(volume[above2].mean() < 0.5 * volume[below2].mean(),
           f"tets above the plane are smaller: mean volume {volume[above2].mean():.2e} "
           f"against {volume[below2].mean():.2e} below")

# The picture: the finished mesh cut open by the plane z = 0, coloured by
# refinement level (blue 0, yellow 1, red 2): finer above y = 0.15.
cut = ex.cutaway(compressor.GetOutputPort(), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
ex.picture(args, "refine_from_cell_array", cut.GetOutputPort(), size=(560, 480),
           cell_array="RefinementLevel", lut=ex.level_lut(2), azimuth=10, elevation=20, zoom=1.2)
