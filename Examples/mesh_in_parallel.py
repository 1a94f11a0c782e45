# SPDX-License-Identifier: BSD-3-Clause
"""Example 6: mesh a surface under MPI with pvbatch, one piece per process.

ParaView's own parallel engine runs the pipeline: pvbatch starts this script
on rank 0, the proxies run the reader and the Crystalline Mesher on every
process, each process is asked for its piece of the mesh, and Save Data
writes OUTDIR/bunny.pvtu with one .vtu per process in OUTDIR/bunny/. The pieces' points and
cells carry GlobalIds: their ids in the mesh one process makes, which the
pieces together are, bit for bit (Documentation/parallel.md; every process
still computes the whole mesh).

    OMPI_MCA_btl_vader_single_copy_mechanism=none \\
      mpirun -np 2 pvbatch Examples/mesh_in_parallel.py OUTDIR [--cells 12 --levels 1]

(the variable turns off Open MPI's shared-memory single copy, which hangs in
containers; add --allow-run-as-root as root and --oversubscribe for more
processes than cores). The plugin is the build's, or CRYSTALMESH_PLUGIN.
"""
import argparse
import os

from paraview import simple as pv
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("outdir", help="folder for bunny.pvtu and its pieces")
ap.add_argument("--cells", type=int, default=12, help="BCC cubes along the longest side")
ap.add_argument("--levels", type=int, default=1, help="red-green levels at the surface")
ap.add_argument("--input", default=os.path.join(os.environ.get("CRYSTALMESH_DATA") or
                                                os.path.join(ROOT, "Data"), "bunny.ply"))
args = ap.parse_args()
os.makedirs(args.outdir, exist_ok=True)

plugin = os.environ.get("CRYSTALMESH_PLUGIN") or os.path.join(
    ROOT, "build", "lib", "paraview-plugins", "CrystalMesh", "CrystalMesh.so")
pv.LoadPlugin(plugin, remote=False)  # (pvbatch: the "client" is every process)

surface = pv.OpenDataFile(args.input)
mesher = pv.CrystallineMesher(Input=surface, NumberOfCells=args.cells, Levels=args.levels)
out = os.path.join(args.outdir, os.path.splitext(os.path.basename(args.input))[0] + ".pvtu")
pv.SaveData(out, proxy=mesher)

# Read back on rank 0: the pieces, less the ghost tets ParaView's writer
# asked for (each belongs to another piece), are the mesh.
if not os.path.exists(out):
    raise RuntimeError(f"no mesh written to {out}")  # (sys.exit would leave the other processes behind)
reader = vtkXMLPUnstructuredGridReader()
reader.SetFileName(out)
reader.Update()
ghosts = vtk_to_numpy(reader.GetOutput().GetCellData().GetArray("vtkGhostType"))
processes = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print(f"{int((ghosts == 0).sum())} tets in {processes} pieces written to {out}")
