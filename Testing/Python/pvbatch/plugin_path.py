# SPDX-License-Identifier: BSD-3-Clause
"""Run by pvbatch with PV_PLUGIN_PATH naming the plugin's folder: the plugin
loads without LoadPlugin and its filters run."""
import os
import sys

from paraview import simple as pv

missing = [p for p in ("SurfaceToSignedDistance", "BCCLattice", "LabelsToSignedDistance")
           if not hasattr(pv, p)]
if missing:
    print("FAILED: not loaded from PV_PLUGIN_PATH:", missing)
    sys.exit(1)
bunny = pv.PLYReader(FileNames=[os.path.join(os.environ["CRYSTALMESH_DATA"], "bunny.ply")])
lattice = pv.BCCLattice(Input=pv.SurfaceToSignedDistance(Input=bunny, Dimension=40), NumberOfCells=6)
lattice.UpdatePipeline()
n = lattice.GetDataInformation().GetNumberOfCells()
print("pvbatch lattice:", n, "tets")
sys.exit(0 if n > 100 else 1)
