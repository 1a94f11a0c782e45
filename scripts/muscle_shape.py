#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""The shipped muscle-like shape of issue 8 (paper section 10's biceps
stand-in): a spindle belly with a tendon at each end, from implicit
functions, along x.

    pvpython scripts/muscle_shape.py surface     # (re)writes Data/muscle.ply
    pvpython scripts/muscle_shape.py labels      # (re)writes Data/muscle_labels.mha
    pvpython scripts/muscle_shape.py mesh METHOD OUT.vtu [crystalmesh args]

The belly is an ellipsoid (semi-axes BELLY_HALF_LENGTH, BELLY_RADIUS,
BELLY_RADIUS), each tendon a capsule of TENDON_RADIUS out to
+-TENDON_END, joined by a smooth minimum (blend BLEND), contoured at 0 with
flying edges. `mesh` runs crystalmesh on Data/muscle.ply with --compression
METHOD and marks the tendon cells: the cell array `Tendon` is 1 for cells
whose centroid is beyond +-TENDON_FROM along x (where the belly has thinned
to the tendon), which vtkDeformationSimulation reads (never active, stiffer).
`labels` writes the same shape as a label image (0.01 voxels, 8-bit,
compressed): label 1 the belly, label 2 the tendons beyond +-TENDON_FROM,
0 outside. Meshed with `--labels all`, the tendons are a material of
their own, sharing an interface with the belly, and the simulation's
MaterialParameters (crystalmesh-deform --tissues) makes label 2 tendon."""
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkTriangleFilter, vtkCleanPolyData
from vtkmodules.vtkFiltersCore import vtkCellCenters
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SURFACE = os.path.join(ROOT, "Data", "muscle.ply")
LABELS = os.path.join(ROOT, "Data", "muscle_labels.mha")
# The tendon's tissue, as the Tendon marker makes it (10 x stiffer, never active).
TENDON_TISSUE = "2 stiffness=10 activation=0"
BELLY_HALF_LENGTH = 0.5
BELLY_RADIUS = 0.2
TENDON_RADIUS = 0.075
TENDON_END = 0.85
BLEND = 0.06
TENDON_FROM = 0.5


def implicit(x, y, z):
    """Negative inside: the smooth union of the belly and the tendon capsule."""
    r = np.sqrt(y * y + z * z)
    # Ellipsoid: a distance bound scaled by the smallest semi-axis.
    q = np.sqrt((x / BELLY_HALF_LENGTH) ** 2 + (r / BELLY_RADIUS) ** 2)
    belly = (q - 1) * BELLY_RADIUS
    # Capsule along x from -TENDON_END to TENDON_END.
    cx = np.clip(x, -TENDON_END, TENDON_END)
    tendon = np.sqrt((x - cx) ** 2 + r * r) - TENDON_RADIUS
    h = np.clip(0.5 + 0.5 * (tendon - belly) / BLEND, 0, 1)
    return tendon * (1 - h) + belly * h - BLEND * h * (1 - h)


def sampled_image(spacing, values_at, name):
    """A box around the shape sampled every `spacing`: the vtkImageData of
    the point scalars `name` = values_at(x, y, z) (z slowest), and those values."""
    lo = np.array([-TENDON_END - 0.15, -BELLY_RADIUS - 0.1, -BELLY_RADIUS - 0.1])
    dims = np.ceil(-2 * lo / spacing).astype(int) + 1
    xs, ys, zs = (lo[k] + spacing * np.arange(dims[k]) for k in range(3))
    z, y, x = np.meshgrid(zs, ys, xs, indexing="ij")
    values = values_at(x, y, z)
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*lo)
    image.SetSpacing(spacing, spacing, spacing)
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName(name)
    image.GetPointData().SetScalars(array)
    return image, values


def write_surface(path=SURFACE, spacing=0.02):
    image, _ = sampled_image(spacing, lambda x, y, z: implicit(x, y, z).astype(np.float64), "phi")
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    tri = vtkTriangleFilter()
    tri.SetInputConnection(contour.GetOutputPort())
    clean = vtkCleanPolyData()
    clean.SetInputConnection(tri.GetOutputPort())
    clean.Update()
    writer = vtkPLYWriter()
    writer.SetInputData(clean.GetOutput())
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    writer.Write()
    return clean.GetOutput().GetNumberOfCells()


def write_labels(path=LABELS, spacing=0.01):
    from vtkmodules.vtkIOImage import vtkMetaImageWriter

    def labels_at(x, y, z):
        inside = implicit(x, y, z) < 0
        return np.where(inside, np.where(np.abs(x) > TENDON_FROM, 2, 1), 0).astype(np.uint8)

    image, labels = sampled_image(spacing, labels_at, "labels")
    writer = vtkMetaImageWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.SetCompression(True)
    writer.Write()
    return int((labels == 1).sum()), int((labels == 2).sum())


def mark_tendons(vtu_in, vtu_out):
    """Add the cell array Tendon (1 beyond +-TENDON_FROM along x)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu_in)
    reader.Update()
    mesh = reader.GetOutput()
    centers = vtkCellCenters()
    centers.SetInputData(mesh)
    centers.Update()
    cx = vtk_to_numpy(centers.GetOutput().GetPoints().GetData())[:, 0]
    tendon = numpy_to_vtk((np.abs(cx) > TENDON_FROM).astype(np.int8), deep=True)
    tendon.SetName("Tendon")
    mesh.GetCellData().AddArray(tendon)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(vtu_out)
    writer.Write()
    return int((np.abs(cx) > TENDON_FROM).sum()), mesh.GetNumberOfCells()


def mesh(method, out, *extra, binary=None):
    binary = binary or os.environ.get("CRYSTALMESH_BIN", os.path.join(ROOT, "build", "bin", "crystalmesh"))
    raw = out + ".raw.vtu"
    p = subprocess.run([binary, SURFACE, "--compression", method, "-o", raw, "--quiet", *extra],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"crystalmesh failed: {p.stderr.strip()[-400:]}")
    marked = mark_tendons(raw, out)
    os.remove(raw)
    return marked


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "surface":
        print(f"wrote {SURFACE}: {write_surface()} triangles")
    elif len(sys.argv) >= 2 and sys.argv[1] == "labels":
        belly, tendon = write_labels()
        print(f"wrote {LABELS}: {belly} belly voxels (label 1), {tendon} tendon voxels (label 2)")
    elif len(sys.argv) >= 4 and sys.argv[1] == "mesh":
        tendons, cells = mesh(sys.argv[2], sys.argv[3], *sys.argv[4:])
        print(f"wrote {sys.argv[3]}: {cells} tets, {tendons} tendon tets")
    else:
        print(__doc__)
        sys.exit(2)
