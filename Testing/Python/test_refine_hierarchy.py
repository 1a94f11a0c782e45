# SPDX-License-Identifier: BSD-3-Clause
"""The hierarchy lives in the data: refining a 2-level mesh read back from a
.vtu to 3 levels gives the same mesh as one 3-level run. The curvature
criterion refines a torus's inner ring finer than its outer ring (paper
figure 4). Bad input to the refiner gets a clear error."""
import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkUnstructuredGrid
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from crystalmesh import vtkBCCLatticeSource, vtkRedGreenRefiner, vtkSurfaceToSignedDistance

import cmtest
import latticecheck as lc
from cmtest import check


class Errors:
    def __init__(self, alg):
        self.messages = []
        alg.AddObserver("ErrorEvent", self.callback)

    @calldata_type(VTK_STRING)
    def callback(self, obj, event, message):
        self.messages.append(message)


def refine(mesh, sdf, levels, **props):
    r = vtkRedGreenRefiner()
    r.SetInputData(0, mesh)
    r.SetInputData(1, sdf)
    r.SetMaxLevel(levels)
    for k, v in props.items():
        getattr(r, "Set" + k)(v)
    errors = Errors(r)
    r.Update()
    out = vtkUnstructuredGrid()
    out.ShallowCopy(r.GetOutput())
    return out, errors.messages


# ---- Re-refinement from disk ---------------------------------------------------
reader = vtkPLYReader()
reader.SetFileName(cmtest.data("bunny.ply"))
sdf_alg = vtkSurfaceToSignedDistance()
sdf_alg.SetInputConnection(reader.GetOutputPort())
sdf_alg.SetDimension(96)
sdf_alg.Update()
sdf = sdf_alg.GetOutput()
lat_alg = vtkBCCLatticeSource()
lat_alg.SetInputData(sdf)
lat_alg.SetNumberOfCells(8)
lat_alg.Update()
lattice = lat_alg.GetOutput()

two, _ = refine(lattice, sdf, 2)
w = vtkXMLUnstructuredGridWriter()
w.SetFileName("bunny_levels2.vtu")
w.SetInputData(two)
w.Write()
two_read = cmtest.read_vtu("bunny_levels2.vtu")
three_again, msgs = refine(two_read, sdf, 3)
check(not msgs, f"re-refining the 2-level mesh: {msgs}")
three, _ = refine(lattice, sdf, 3)
a, b = lc.arrays(three), lc.arrays(three_again)
same = (len(a["tets"]) == len(b["tets"]) and np.array_equal(a["lc"], b["lc"]) and
        np.array_equal(a["tets"], b["tets"]) and np.array_equal(a["level"], b["level"]) and
        np.array_equal(a["green"], b["green"]) and np.array_equal(a["family"], b["family"]) and
        np.allclose(a["pts"], b["pts"], rtol=0, atol=1e-12))
print(f"re-refine: lattice {lattice.GetNumberOfCells()} tets -> 2 levels {two.GetNumberOfCells()} "
      f"-> 3 levels {len(b['tets'])}; direct 3 levels {len(a['tets'])}; identical: {same}")
check(len(a["tets"]) > two.GetNumberOfCells() > lattice.GetNumberOfCells(), "each level adds tets")
check(same, "2 levels read from .vtu, refined to 3, equals one 3-level run")
again, _ = refine(three, sdf, 3)
check(np.array_equal(lc.arrays(again)["tets"], a["tets"]), "refining to the level it has changes nothing")

# ---- A user's indicator array (a-posteriori refinement) ------------------------
from vtkmodules.vtkCommonCore import vtkFloatArray  # noqa: E402
marked = vtkUnstructuredGrid()
marked.DeepCopy(lattice)
ind = vtkFloatArray()
ind.SetName("ErrorEstimate")
ind.SetNumberOfTuples(marked.GetNumberOfCells())
ind.Fill(0.0)
chosen = list(range(0, marked.GetNumberOfCells(), 97))
for c in chosen:
    ind.SetValue(c, 1.0)
marked.GetCellData().AddArray(ind)
byarray, msgs = refine(marked, sdf, 3, RefineInterface=False, IndicatorArrayName="ErrorEstimate",
                       IndicatorThreshold=0.5)
check(not msgs, f"indicator refinement: {msgs}")
m = lc.arrays(byarray)
red1 = int(((m["level"] == 1) & ~m["green"]).sum())
print(f"indicator: {len(chosen)} of {marked.GetNumberOfCells()} cells above the threshold -> "
      f"{len(m['tets'])} tets, {red1} red level-1 tets, deepest level {m['level'].max()}")
check(red1 >= 8 * len(chosen), "every indicated cell was refined red")
check(m["level"].max() == 1, "indicators ask for one level per run, not down to MaxLevel")
check(lc.level_jumps(m) <= 1 and not lc.green_patterns(m)[1], "indicator refinement stays graded and closed")

# ---- Curvature criterion on a torus --------------------------------------------
R, r = 0.6, 0.25
n = 121
img = vtkImageData()
img.SetDimensions(n, n, 61)
h = 2.0 / (n - 1)
img.SetOrigin(-1, -1, -0.5)
img.SetSpacing(h, h, h)
z, y, x = np.meshgrid(np.linspace(-0.5, 0.5, 61), np.linspace(-1, 1, n), np.linspace(-1, 1, n),
                      indexing="ij")
phi = np.sqrt((np.sqrt(x * x + y * y) - R) ** 2 + z * z) - r
arr = numpy_to_vtk(phi.ravel().astype(np.float32), deep=True)
arr.SetName("SignedDistance")
img.GetPointData().AddArray(arr)
tl = vtkBCCLatticeSource()
tl.SetInputData(img)
tl.SetNumberOfCells(8)
tl.Update()
torus, msgs = refine(tl.GetOutput(), img, 3, RefineInterface=False, RefineCurvature=True,
                     CurvatureFactor=0.6)
check(not msgs, f"torus refinement: {msgs}")
t = lc.arrays(torus)
P = t["pts"][t["tets"]]
centroid = P.mean(axis=1)
rho = np.hypot(centroid[:, 0], centroid[:, 1])
longest = np.max([np.linalg.norm(P[:, i] - P[:, j], axis=1) for i, j in lc.EDGES], axis=0)
H = torus.GetFieldData().GetArray("CoarseCellSize").GetValue(0)
band = np.abs(centroid[:, 2]) < 0.5 * H
inner = band & (np.abs(rho - (R - r)) < 0.25 * H)
outer = band & (np.abs(rho - (R + r)) < 0.25 * H)
ei, eo = longest[inner].mean(), longest[outer].mean()
print(f"torus (curvature factor 0.6): inner-equator tets {inner.sum()} mean longest edge {ei:.4f}, "
      f"outer {outer.sum()} mean {eo:.4f} (H {H:.4f}); levels inner {t['level'][inner].max()}, "
      f"outer {t['level'][outer].max()}")
check(inner.sum() > 10 and outer.sum() > 10, "tets at both equators")
check(ei < 0.8 * eo, f"inner ring finer than the outer ring ({ei:.4f} vs {eo:.4f})")

# ---- Bad input ---------------------------------------------------------------------
bare = vtkUnstructuredGrid()
bare.DeepCopy(lattice)
bare.GetPointData().RemoveArray("LatticeCoordinates")
out, msgs = refine(bare, sdf, 2)
check(msgs and "LatticeCoordinates" in msgs[0] and out.GetNumberOfCells() == 0,
      f"mesh without LatticeCoordinates: {msgs}")
print("no LatticeCoordinates ->", msgs[0].split("): ")[-1].strip() if msgs else None)

far = vtkImageData()
far.DeepCopy(img)
far.SetOrigin(40, 40, 40)
out, msgs = refine(lattice, far, 2)
check(msgs and "does not cover" in msgs[0] and out.GetNumberOfCells() == 0,
      f"level set beside the mesh: {msgs}")
print("level set not covering ->", msgs[0].split("): ")[-1].strip() if msgs else None)

out, msgs = refine(lattice, sdf, -1)
check(msgs and "MaxLevel" in msgs[0] and out.GetNumberOfCells() == 0, f"negative levels: {msgs}")
print("levels -1 ->", msgs[0].split("): ")[-1].strip() if msgs else None)

out, msgs = refine(lattice, sdf, 9, MemoryLimit=1e8)
check(msgs and "would need" in msgs[0] and "levels" in msgs[0] and out.GetNumberOfCells() == 0,
      f"levels beyond memory: {msgs}")
print("levels 9 with 100 MB ->", msgs[0].split("): ")[-1].strip() if msgs else None)

p = cmtest.run_cli(cmtest.data("bunny.ply"), "-o", "x.vtu", "--levels", "-1")
check(p.returncode == 2 and "--levels" in p.stderr, f"CLI --levels -1: {p.stderr}")
p = cmtest.run_cli(cmtest.data("bunny.ply"), "-o", "x.vtu", "--levels", "2", "--refine", "nope")
check(p.returncode == 2 and "--refine" in p.stderr, f"CLI --refine nope: {p.stderr}")
cmtest.finish()
