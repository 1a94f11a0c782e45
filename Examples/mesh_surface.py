# SPDX-License-Identifier: BSD-3-Clause
"""Example 1: mesh a closed surface.

Data/bunny.ply goes straight into vtkCrystallineMesher with its defaults (16
BCC cubes along the longest side, one red-green level at the surface,
optimization compression). The mesh is written to OUTDIR/bunny.vtu and
checked by the independent meshcheck (recomputed from points and tets): no
inverted tet, dihedral angles within 20-140 degrees, aspect ratio under 4, a
conforming mesh with a manifold boundary lying on the surface, and the
mesher's own Mesh* figures agree with meshcheck's.

    pvpython Examples/mesh_surface.py OUTDIR [--pictures [DIR]]
"""

from vtkmodules.vtkIOPLY import vtkPLYReader

import examplelib as ex  # first: it finds the build's crystalmesh package and the test helpers
from crystalmesh import vtkCrystallineMesher

args = ex.parse_args(__doc__)

reader = vtkPLYReader()
reader.SetFileName(ex.data("bunny.ply"))
mesher = vtkCrystallineMesher()            # a closed surface (or a level set image) in
mesher.SetInputConnection(reader.GetOutputPort())
mesher.Update()                            # defaults: 16 cells, 1 level, optimization
mesh = mesher.GetOutput()
print(f"{mesh.GetNumberOfCells()} tets, {mesh.GetNumberOfPoints()} points")
names = mesh.GetFieldData().GetAbstractArray("StageNames")
seconds = mesh.GetFieldData().GetArray("StageSeconds")
for i in range(names.GetNumberOfValues()):
    print(f"  {names.GetValue(i):<10} {seconds.GetValue(i):6.2f} s")

vtu = ex.write_vtu(args, mesh, "bunny")       # vtkTetMeshFileWriter, checked

report = ex.meshcheck(vtu, surface=ex.data("bunny.ply"))
ex.require(40000 < report["tets"] < 60000, f"about 50,000 tets ({report['tets']})")
ex.require_good_mesh(report, max_aspect=4.0)
fit = report["boundary_to_surface_max"] * report["surface_bbox_diagonal"] / ex.field(mesh, "FinestEdge")
ex.require(fit <= 0.051, f"the boundary lies on the surface: within {fit:.3f} finest edges (0.05 allowed)")
ex.require(abs(report["volume_ratio"] - 1) < 0.02,
           f"the mesh holds the bunny's volume ({report['volume_ratio']:.4f} of it)")
for figure, checked in (("MeshTets", report["tets"]), ("MeshMinDihedralAngle", report["min_dihedral"]),
                        ("MeshMaxDihedralAngle", report["max_dihedral"]),
                        ("MeshMaxAspectRatio", report["max_aspect"])):
    ex.require(abs(ex.field(mesh, figure) - checked) <= 1e-6 * max(1.0, abs(checked)),
               f"the mesher's {figure} {ex.field(mesh, figure):.6g} is meshcheck's")

ex.picture(args, "mesh_surface", mesher.GetOutputPort(), size=(560, 480), cell_array="AspectRatio",
           lut=ex.quality_lut(1.4, 4.0), zoom=1.3)
