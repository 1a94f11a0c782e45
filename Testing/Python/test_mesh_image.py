# SPDX-License-Identifier: BSD-3-Clause
"""Image regression of the finished mesh: vtkCrystallineMesher on
Data/bunny.ply (--cells 12 --levels 1, optimization compression), its surface
with edges coloured by AspectRatio (blue 1.4 to red 4), compared with
Testing/Data/Baseline/bunny_mesh.png. CRYSTALMESH_NEW_BASELINE=1 rewrites it."""
import cmrender
import cmtest
from cmtest import check

mesher = cmtest.shape_mesher("bunny.ply", 12, 1)
mesher.Update()
mesh = mesher.GetOutput()
check(mesh.GetNumberOfCells() > 5000, f"the mesh has tets ({mesh.GetNumberOfCells()})")
method = mesh.GetFieldData().GetAbstractArray("CompressionMethod")
check(method is not None and method.GetValue(0) == "Optimization", "the mesh was compressed")
grab = cmrender.render(mesher.GetOutputPort(), "bunny_mesh.png", cell_array="AspectRatio",
                       lut=cmrender.quality_lut(1.4, 4.0))
ok, message = cmrender.compare_with_baseline(grab, "bunny_mesh.png", cmtest.BASELINE)
print(message)
check(ok, message)
cmtest.finish()
