# SPDX-License-Identifier: BSD-3-Clause
"""Example 5: export a mesh for a solver.

Meshes Data/bunny.ply with vtkCrystallineMesher's defaults and writes, for a
finite element or simulation code:

- OUTDIR/bunny.vtu (VTK XML) and OUTDIR/bunny.vtk (legacy VTK, binary): the
  tets with every array, `BoundaryNode` (1 on the boundary) among them;
- OUTDIR/bunny_boundary.vtp: the boundary triangles, each point carrying its
  id in the tet mesh (`vtkOriginalPointIds`), the set to put boundary
  conditions on;
- OUTDIR/bunny.msh (Gmsh 4.1), bunny.mesh (Medit), bunny.node/.ele/.face
  (TetGen) and bunny.inp (Abaqus) with CrystalMesh's solver writers, each
  carrying the boundary faces and their nodes as a tagged surface or a set.

The .vtu and every solver file go through vtkTetMeshFileWriter, which picks
the writer by the file's extension (vtkTetMeshWriterFactory), as the command
line and ParaView's Save Data do.

Every file is read back and asserted on: the same points (bit for bit), the
same tets, the arrays there, and as many boundary faces and nodes as
meshcheck finds in the mesh. The solver files are read back by meshio, an
independent reader, when a Python with it is at hand (the project's
build/venv, made by scripts/setup-venv.sh, or CRYSTALMESH_MESHIO_PYTHON).

    pvpython Examples/export_for_solver.py OUTDIR [--pictures [DIR]]
"""
import json
import os
import subprocess

import numpy as np

import examplelib as ex  # first: it finds the build's crystalmesh package and the test helpers
from crystalmesh import vtkCrystallineMesher, vtkTetMeshFileWriter
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader, vtkUnstructuredGridWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader

args = ex.parse_args(__doc__)

# VTK's own formats: (extension, writer, reader); the .vtu by the factory.
VTK_FORMATS = [("vtu", vtkTetMeshFileWriter, vtkXMLUnstructuredGridReader),
               ("vtk", vtkUnstructuredGridWriter, vtkUnstructuredGridReader)]
# Solver formats: (file the writer is given, whether meshio reads the boundary
# triangles back from it: TetGen's are in the .face file beside the .node,
# which meshio does not read; Abaqus's are an element-face surface, not
# triangles).
SOLVER_WRITERS = [("bunny.msh", True), ("bunny.mesh", True), ("bunny.node", False), ("bunny.inp", False)]
MESHIO_PYTHON = os.environ.get("CRYSTALMESH_MESHIO_PYTHON") or os.path.join(ex.ROOT, "build", "venv",
                                                                             "bin", "python")
MESHIO_DUMP = os.path.join(ex.ROOT, "Testing", "Python", "lib", "meshio_dump.py")

reader = vtkPLYReader()
reader.SetFileName(ex.data("bunny.ply"))
mesher = vtkCrystallineMesher()
mesher.SetInputConnection(reader.GetOutputPort())
mesher.Update()
mesh = mesher.GetOutput()
points = vtk_to_numpy(mesh.GetPoints().GetData())
tets = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
boundary_nodes = int(vtk_to_numpy(mesh.GetPointData().GetArray("BoundaryNode")).sum())
print(f"{len(tets)} tets, {len(points)} points, {boundary_nodes} on the boundary")

written = {}
for ext, writer_class, _ in VTK_FORMATS:
    path = os.path.join(args.outdir, "bunny." + ext)
    writer = writer_class()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    if ext == "vtk":
        writer.SetFileTypeToBinary()  # exact doubles, like the .vtu
    ex.require(writer.Write() == 1, f"wrote {path} ({os.path.getsize(path) // 1024} KiB)")
    written[ext] = path

# The boundary triangles, with their points' ids in the tet mesh.
surface = vtkDataSetSurfaceFilter()
surface.SetInputData(mesh)
surface.PassThroughPointIdsOn()
surface.Update()
boundary_path = os.path.join(args.outdir, "bunny_boundary.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(surface.GetOutputPort())
writer.SetFileName(boundary_path)
ex.require(writer.Write() == 1, f"wrote {boundary_path}")

# ---- Read everything back.
report = ex.meshcheck(written["vtu"])
for ext, _, reader_class in VTK_FORMATS:
    back = reader_class()
    back.SetFileName(written[ext])
    back.Update()
    grid = back.GetOutput()
    got_points = vtk_to_numpy(grid.GetPoints().GetData())
    got_tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    ex.require(np.array_equal(got_points, points), f".{ext}: the same {len(got_points)} points, bit for bit")
    ex.require(np.array_equal(got_tets, tets) and set(np.unique(vtk_to_numpy(grid.GetCellTypesArray())))
               == {10}, f".{ext}: the same {len(got_tets)} tets (VTK_TETRA)")
    arrays = {grid.GetCellData().GetArrayName(i) for i in range(grid.GetCellData().GetNumberOfArrays())}
    arrays |= {grid.GetPointData().GetArrayName(i) for i in range(grid.GetPointData().GetNumberOfArrays())}
    ex.require({"AspectRatio", "RefinementLevel", "BoundaryNode", "LatticeCoordinates"} <= arrays,
               f".{ext}: the cell and point arrays are there")
    ex.require(int(vtk_to_numpy(grid.GetPointData().GetArray("BoundaryNode")).sum()) == boundary_nodes
               == report["boundary_vertices"],
               f".{ext}: {boundary_nodes} boundary nodes, as meshcheck finds")

back = vtkXMLPolyDataReader()
back.SetFileName(boundary_path)
back.Update()
faces = back.GetOutput()
ids = vtk_to_numpy(faces.GetPointData().GetArray("vtkOriginalPointIds"))
ex.require(faces.GetNumberOfPolys() == report["boundary_faces"],
           f"boundary: {faces.GetNumberOfPolys()} triangles, as meshcheck finds")
flags = vtk_to_numpy(mesh.GetPointData().GetArray("BoundaryNode"))
ex.require(len(np.unique(ids)) == boundary_nodes and flags[ids].all(),
           "boundary: its points are exactly the BoundaryNode points, by their ids in the mesh")

for filename, has_triangles in SOLVER_WRITERS:
    path = os.path.join(args.outdir, filename)
    writer = vtkTetMeshFileWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    ex.require(writer.Write() == 1 and os.path.getsize(path) > 0,
               f"wrote {path} ({os.path.getsize(path) // 1024} KiB)")
    ex.require(writer.GetNumberOfBoundaryFaces() == report["boundary_faces"]
               and writer.GetNumberOfBoundaryNodes() == boundary_nodes,
               f"{filename}: {writer.GetNumberOfBoundaryFaces()} boundary faces and "
               f"{writer.GetNumberOfBoundaryNodes()} boundary nodes, as meshcheck finds")
    if not os.access(MESHIO_PYTHON, os.X_OK):
        print(f"  not read back: no meshio Python at {MESHIO_PYTHON} (scripts/setup-venv.sh makes one)")
        continue
    dump_file = path + ".meshio.json"
    p = subprocess.run([MESHIO_PYTHON, MESHIO_DUMP, path, dump_file], capture_output=True, text=True)
    ex.require(p.returncode == 0,
               f"{filename}: meshio reads it" + ("" if p.returncode == 0 else ": " + p.stderr.strip()[-500:]))
    with open(dump_file) as f:
        dump = json.load(f)
    count = lambda kind: sum(len(b["data"]) for b in dump["blocks"] if b["type"] == kind)  # noqa: E731
    # A writer may number the points its own way: match them by their exact coordinates.
    written_index = {tuple(x): i for i, x in enumerate(points.tolist())}
    read_to_written = np.array([written_index.get(tuple(x), -1) for x in dump["points"]])
    ex.require(len(read_to_written) == len(points) and (read_to_written >= 0).all()
               and len(np.unique(read_to_written)) == len(points),
               f"{filename}: meshio reads the same {len(points)} points, bit for bit")
    read_tets = np.concatenate([np.array(b["data"]) for b in dump["blocks"] if b["type"] == "tetra"])
    ex.require(np.array_equal(np.unique(np.sort(read_to_written[read_tets], axis=1), axis=0),
                              np.unique(np.sort(tets, axis=1), axis=0)),
               f"{filename}: meshio reads the same {count('tetra')} tets")
    if has_triangles:
        ex.require(count("triangle") == report["boundary_faces"],
                   f"{filename}: meshio reads {count('triangle')} boundary triangles")

# The picture: the legacy .vtk read back, cut open, tets coloured by their
# smallest dihedral angle (red 25 degrees to blue 70).
back = vtkUnstructuredGridReader()
back.SetFileName(written["vtk"])
cut = ex.cutaway(back.GetOutputPort(), (0.0, 0.0, 0.0), (0.3, 0.0, 1.0))
ex.picture(args, "export_for_solver", cut.GetOutputPort(), size=(560, 480), cell_array="MinDihedralAngle",
           lut=ex.quality_lut(25.0, 70.0, reverse=True), azimuth=10, elevation=30, zoom=1.3)
