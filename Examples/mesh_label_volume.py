# SPDX-License-Identifier: BSD-3-Clause
"""Example 2: mesh one organ of a segmented image.

Data/liver.mha is a CT segmentation: one uint8 label per voxel. The script
looks at the labels first (how many voxels each holds), takes the largest
structure that is not background (label 0), turns its voxels into a smooth
signed distance image with vtkLabelsToSignedDistance, and meshes that with
vtkCrystallineMesher. The level set's zero isosurface goes to the mesher's
second port, so compression fits the boundary to it (as it does for a
surface input). Asserts: the label found is 255 (the liver, Data/README.md),
meshcheck finds a good mesh, and the mesh's volume is the label's voxel
volume within 1%.

    pvpython Examples/mesh_label_volume.py OUTDIR [--pictures [DIR]]
"""

import numpy as np

import examplelib as ex  # first: it finds the build's crystalmesh package and the test helpers
from crystalmesh import vtkCrystallineMesher, vtkLabelsToSignedDistance
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
from vtkmodules.vtkIOImage import vtkMetaImageReader

args = ex.parse_args(__doc__)

# ---- Look at the data: which labels, how many voxels each.
reader = vtkMetaImageReader()
reader.SetFileName(ex.data("liver.mha"))
reader.Update()
image = reader.GetOutput()
spacing = image.GetSpacing()
labels, counts = np.unique(vtk_to_numpy(image.GetPointData().GetScalars()), return_counts=True)
voxel = spacing[0] * spacing[1] * spacing[2]
print(f"{image.GetDimensions()} voxels of {spacing} mm")
for label, count in zip(labels, counts):
    print(f"  label {label:3d}: {count:9d} voxels, {count * voxel / 1000:9.1f} cm^3")
foreground = labels != 0
organ = int(labels[foreground][np.argmax(counts[foreground])])
organ_volume = counts[labels == organ][0] * voxel
ex.require(organ == 255, f"the largest structure is label {organ} (the liver is 255)")

# ---- Label -> signed distance -> mesh.
level_set = vtkLabelsToSignedDistance()
level_set.SetInputConnection(reader.GetOutputPort())
level_set.SetMode(vtkLabelsToSignedDistance.LABEL)
level_set.SetLabelValue(organ)
level_set.SetSmoothingSigma(1.0)       # voxels; smooths the staircase of the mask
level_set.SetVoxelSize(2.0)            # mm; the input's 0.62 mm is finer than a 16-cube mesh needs
surface = vtkFlyingEdges3D()           # the level set's zero: the shape compression fits to
surface.SetInputConnection(level_set.GetOutputPort())
surface.SetValue(0, 0.0)
surface.ComputeNormalsOff()
surface.ComputeScalarsOff()
mesher = vtkCrystallineMesher()
mesher.SetInputConnection(level_set.GetOutputPort())
mesher.SetSurfaceConnection(surface.GetOutputPort())
mesher.SetNumberOfCells(16)
mesher.SetLevels(1)
mesher.Update()
mesh = mesher.GetOutput()
print(f"{mesh.GetNumberOfCells()} tets, {mesh.GetNumberOfPoints()} points")

vtu = ex.write_vtu(args, mesh, "liver")

report = ex.meshcheck(vtu)
ex.require(report["tets"] > 20000, f"a mesh of {report['tets']} tets")
ex.require_good_mesh(report, max_aspect=4.5)
ex.require(report["boundary_components"] == 1, "one piece")
ratio = report["volume"] / organ_volume
ex.require(abs(ratio - 1) < 0.01,
           f"the mesh's volume {report['volume'] / 1000:.1f} cm^3 is the label's "
           f"{organ_volume / 1000:.1f} cm^3 within 1% ({ratio:.4f})")
ex.require(ex.field(mesh, "BoundaryFits") == 1, "the boundary lies on the level set's zero")

ex.picture(args, "mesh_label_volume", mesher.GetOutputPort(), size=(560, 420),
           cell_array="AspectRatio", lut=ex.quality_lut(1.4, 4.0), azimuth=10, elevation=-70, zoom=1.3)
