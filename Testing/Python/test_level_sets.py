#!/usr/bin/env pvpython
"""Level sets from surfaces and label images, checked independently.

Run as:  pvpython --force-offscreen-rendering test_level_sets.py
Needs CRYSTALMESH_DATA (the repository's Data/ folder) and the crystalmesh
python package on PYTHONPATH (both set by ctest).

Every figure is measured against VTK's own geometry (vtkSelectEnclosedPoints,
vtkImplicitPolyDataDistance, vtkPolyDataConnectivityFilter, vtkFeatureEdges)
or against the label voxels themselves, never against our image alone.

  1. bunny, Dimension 96: the sign of phi agrees with a point-in-mesh test on
     random points farther than one voxel from the surface (100% required).
  2. bunny: the zero contour lies within one voxel of the surface, and the
     surface's vertices have |phi| < one voxel.
  3. dragon (closed, with self-intersecting faces), Dimension 96: the zero
     contour is one connected, closed component.
  4. liver.mha, label 255: phi has a zero crossing, its zero contour is one
     closed component, and the volume where phi < 0 is within 10% of the
     labelled volume.
"""
import os
import sys
import time
import traceback

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import (
    vtkCleanPolyData,
    vtkFeatureEdges,
    vtkFlyingEdges3D,
    vtkImplicitPolyDataDistance,
    vtkPolyDataConnectivityFilter,
    vtkTriangleFilter,
)
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.vtkIOPLY import vtkPLYReader

from crystalmesh import (
    vtkLabelsToSignedDistance,
    vtkLevelSetSampler,
    vtkSurfaceToSignedDistance,
)

DATA = os.environ.get("CRYSTALMESH_DATA")
if not DATA or not os.path.isdir(DATA):
    sys.exit("test_level_sets: set CRYSTALMESH_DATA to the repository's Data/ folder "
             f"(got {DATA!r})")

ARRAY = "SignedDistance"
failures = []


class CheckFailed(Exception):
    pass


def require(condition, message):
    if not condition:
        raise CheckFailed(message)


def run(name, check):
    start = time.time()
    try:
        figures = check()
        print(f"PASS {name}: {figures} ({time.time() - start:.1f} s)", flush=True)
    except CheckFailed as e:
        failures.append(name)
        print(f"FAIL {name}: {e} ({time.time() - start:.1f} s)", flush=True)
    except Exception:  # a crash in a check is a failure too, with its trace
        failures.append(name)
        print(f"FAIL {name}: exception", flush=True)
        traceback.print_exc()
        sys.stdout.flush()


# --------------------------------------------------------------------------- helpers
def read_ply(name):
    path = os.path.join(DATA, name)
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    surface = reader.GetOutput()
    require(surface.GetNumberOfPolys() > 0, f"{path} holds no polygons")
    return surface


def reference_surface(surface):
    """Triangulated, merged copy of the input used by the independent tests."""
    tri = vtkTriangleFilter()
    tri.SetInputData(surface)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(tri.GetOutputPort())
    clean.Update()
    out = vtkPolyData()
    out.DeepCopy(clean.GetOutput())
    return out


def surface_to_sdf(surface, dimension):
    f = vtkSurfaceToSignedDistance()
    f.SetInputData(surface)
    f.SetDimension(dimension)
    f.Update()
    image = vtkImageDataCopy(f.GetOutput())
    require(image.GetNumberOfPoints() > 0, "vtkSurfaceToSignedDistance produced an empty image")
    require(image.GetPointData().GetArray(ARRAY) is not None,
            f"the output has no point array '{ARRAY}'")
    return image


def vtkImageDataCopy(image):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    out = vtkImageData()
    out.ShallowCopy(image)
    return out


def phi_numpy(image):
    """phi as a (z, y, x) array."""
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetArray(ARRAY)).reshape(nz, ny, nx)


def image_box(image):
    origin = np.array(image.GetOrigin()) + np.array(image.GetExtent()[::2]) * np.array(
        image.GetSpacing())
    top = origin + (np.array(image.GetDimensions()) - 1) * np.array(image.GetSpacing())
    return origin, top


def voxel_size(image):
    return min(image.GetSpacing())


def sampler_for(image):
    sampler = vtkLevelSetSampler()
    ok = sampler.SetLevelSet(image, image.GetPointData().GetArray(ARRAY))
    require(ok, f"vtkLevelSetSampler refused the image: {sampler.GetLastError()}")
    return sampler


def sample(sampler, points):
    evaluate = sampler.EvaluatePhi
    return np.fromiter((evaluate(tuple(p)) for p in points), dtype=float, count=len(points))


def unsigned_distance(surface, points):
    """Exact distance from each point to the triangles of `surface`."""
    implicit = vtkImplicitPolyDataDistance()
    implicit.SetInput(surface)
    out = numpy_to_vtk(np.zeros(len(points)), deep=1)
    implicit.FunctionValue(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=1), out)
    return np.abs(vtk_to_numpy(out))


def zero_contour(image):
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetInputArrayToProcess(0, 0, 0, 0, ARRAY)  # points
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    contour.ComputeScalarsOff()
    contour.Update()
    out = vtkPolyData()
    out.DeepCopy(contour.GetOutput())
    return out


def topology(polydata):
    """(connected regions, boundary edges + non-manifold edges) of a surface."""
    clean = vtkCleanPolyData()  # flying edges already merges points; be safe anyway
    clean.SetInputData(polydata)
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputConnection(clean.GetOutputPort())
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    regions = conn.GetNumberOfExtractedRegions()
    sizes = [conn.GetRegionSizes().GetValue(r) for r in range(regions)]
    edges = vtkFeatureEdges()
    edges.SetInputConnection(clean.GetOutputPort())
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return regions, sorted(sizes, reverse=True), edges.GetOutput().GetNumberOfCells()


# --------------------------------------------------------------------------- bunny
bunny = read_ply("bunny.ply")
bunny_ref = reference_surface(bunny)
t0 = time.time()
bunny_sdf = surface_to_sdf(bunny, 96)
bunny_time = time.time() - t0
bunny_h = voxel_size(bunny_sdf)
print(f"bunny: {bunny.GetNumberOfPoints()} points, {bunny.GetNumberOfPolys()} polygons -> "
      f"image {bunny_sdf.GetDimensions()}, voxel {bunny_h:.5f} ({bunny_time:.1f} s)", flush=True)


def check_bunny_sign():
    h = bunny_h
    lo, hi = image_box(bunny_sdf)
    rng = np.random.default_rng(20240611)
    points = rng.uniform(lo, hi, size=(24000, 3))
    dist = unsigned_distance(bunny_ref, points)
    points = points[dist > h]
    dist = dist[dist > h]
    require(len(points) >= 10000, f"only {len(points)} random points lie farther than one voxel "
            "from the surface; need at least 10000")

    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=1))
    cloud = vtkPolyData()
    cloud.SetPoints(vtk_points)
    enclosed = vtkSelectEnclosedPoints()
    enclosed.SetInputData(cloud)
    enclosed.SetSurfaceData(bunny_ref)
    enclosed.CheckSurfaceOn()  # refuses (all outside) a surface that is not closed
    enclosed.Update()
    inside = vtk_to_numpy(enclosed.GetOutput().GetPointData().GetArray("SelectedPoints")) == 1
    require(inside.any(), "vtkSelectEnclosedPoints found no point inside the bunny "
            "(is bunny.ply closed?)")

    phi = sample(sampler_for(bunny_sdf), points)
    wrong = inside != (phi < 0)
    figures = (f"{len(points) - wrong.sum()}/{len(points)} points agree "
               f"({inside.sum()} inside, {(~inside).sum()} outside, "
               f"distance {dist.min() / h:.2f}..{dist.max() / h:.1f} voxels)")
    if wrong.any():
        bad = np.flatnonzero(wrong)
        worst = bad[np.argmax(dist[bad])]
        raise CheckFailed(
            f"{wrong.sum()} of {len(points)} points have the wrong sign "
            f"({(wrong & inside).sum()} inside with phi >= 0, {(wrong & ~inside).sum()} outside "
            f"with phi < 0); farthest from the surface: {tuple(points[worst])} at "
            f"{dist[worst] / h:.2f} voxels, phi {phi[worst] / h:.2f} voxels; {figures}")
    return figures


def check_bunny_contour():
    h = bunny_h
    contour = zero_contour(bunny_sdf)
    n = contour.GetNumberOfPoints()
    require(n > 0, "the zero contour of the bunny's image is empty")
    vertices = vtk_to_numpy(contour.GetPoints().GetData()).astype(float)
    d = unsigned_distance(bunny_ref, vertices) / h
    far = int((d >= 1.0).sum())
    require(far == 0, f"{far} of {n} zero-contour vertices lie one voxel or more from the "
            f"surface (max {d.max():.3f} voxels, at {tuple(vertices[np.argmax(d)])})")

    surface_points = vtk_to_numpy(bunny_ref.GetPoints().GetData()).astype(float)
    phi = np.abs(sample(sampler_for(bunny_sdf), surface_points)) / h
    far_phi = int((phi >= 1.0).sum())
    require(far_phi == 0, f"{far_phi} of {len(phi)} surface vertices have |phi| >= one voxel "
            f"(max {phi.max():.3f} voxels, at {tuple(surface_points[np.argmax(phi)])})")
    return (f"{n} contour vertices, distance to surface max {d.max():.3f} / mean {d.mean():.3f} "
            f"voxels; {len(phi)} surface vertices, |phi| max {phi.max():.3f} / mean "
            f"{phi.mean():.3f} voxels")


run("bunny sign vs vtkSelectEnclosedPoints", check_bunny_sign)
run("bunny zero contour within one voxel", check_bunny_contour)


# --------------------------------------------------------------------------- dragon
def check_dragon():
    dragon = read_ply("dragon.ply")
    sdf = surface_to_sdf(dragon, 96)
    contour = zero_contour(sdf)
    require(contour.GetNumberOfPolys() > 0, "the zero contour of the dragon's image is empty")
    regions, sizes, open_edges = topology(contour)
    figures = (f"image {sdf.GetDimensions()}, contour {contour.GetNumberOfPolys()} triangles, "
               f"{regions} region(s) {sizes[:5]}, {open_edges} boundary/non-manifold edges")
    require(regions == 1, f"the zero contour has {regions} connected regions, expected 1; "
            + figures)
    require(open_edges == 0, f"the zero contour is not closed; {figures}")
    return figures


run("dragon zero contour connected and closed", check_dragon)


# --------------------------------------------------------------------------- liver
def check_liver():
    reader = vtkMetaImageReader()
    reader.SetFileName(os.path.join(DATA, "liver.mha"))
    reader.Update()
    labels_image = reader.GetOutput()
    labels = vtk_to_numpy(labels_image.GetPointData().GetScalars())
    values, counts = np.unique(labels, return_counts=True)
    present = dict(zip(values.tolist(), counts.tolist()))
    # liver.mha holds {0, 84, 85, 127, 255}. 255 is the liver: by far the
    # largest non-zero label (about 3.2 million voxels, 1.6 litres, one
    # connected region without cavities); 127 (0.3 M voxels) and 85 touch it
    # from outside, 84 is two stray voxels.
    nonzero = {v: c for v, c in present.items() if v != 0}
    require(nonzero, f"liver.mha holds no non-zero label: {present}")
    liver = 255
    require(liver in nonzero and nonzero[liver] == max(nonzero.values()),
            f"label 255 is not the largest non-zero label of liver.mha: {present}")
    spacing = np.array(labels_image.GetSpacing())
    labelled_volume = nonzero[liver] * float(np.prod(spacing))

    f = vtkLabelsToSignedDistance()
    f.SetInputConnection(reader.GetOutputPort())
    f.SetMode(0)
    f.SetLabelValue(liver)
    f.SetVoxelSize(2.0)
    f.Update()
    sdf = vtkImageDataCopy(f.GetOutput())
    require(sdf.GetNumberOfPoints() > 0, "vtkLabelsToSignedDistance produced an empty image")
    h = voxel_size(sdf)
    require(abs(h - 2.0) < 1e-9, f"asked for 2.0 mm voxels, got spacing {sdf.GetSpacing()}")
    phi = phi_numpy(sdf)
    require(phi.min() < 0 < phi.max(), f"phi has no zero crossing (range {phi.min()} .. "
            f"{phi.max()})")
    sampler_for(sdf)  # the sampler accepts it as a level set

    # The labelled region must be covered by the image, and the border must be outside.
    lo, hi = image_box(sdf)
    label_box_lo = np.array(labels_image.GetOrigin()) + np.argwhere(
        labels.reshape(labels_image.GetDimensions()[::-1]) == liver).min(0)[::-1] * spacing
    require(np.all(lo < label_box_lo), f"the image box {lo} .. {hi} does not cover the labels "
            f"starting at {label_box_lo}")
    border = np.concatenate([phi[[0, -1]].ravel(), phi[:, [0, -1]].ravel(),
                             phi[:, :, [0, -1]].ravel()])
    require(border.min() > 0, f"phi is not positive on the image border (min {border.min()})")

    contour = zero_contour(sdf)
    regions, sizes, open_edges = topology(contour)
    inside_volume = int((phi < 0).sum()) * h ** 3
    ratio = inside_volume / labelled_volume
    figures = (f"image {sdf.GetDimensions()}, phi {phi.min():.1f}..{phi.max():.1f} mm; contour "
               f"{contour.GetNumberOfPolys()} triangles, {regions} region(s) {sizes[:5]}, "
               f"{open_edges} open edges; volume phi<0 {inside_volume / 1e3:.1f} ml vs labelled "
               f"{labelled_volume / 1e3:.1f} ml (ratio {ratio:.4f})")
    require(regions == 1, f"the zero contour has {regions} connected regions, expected 1; "
            + figures)
    require(open_edges == 0, f"the zero contour is not closed; {figures}")
    require(abs(ratio - 1) <= 0.10, f"the enclosed volume is off by more than 10%; {figures}")
    return figures


run("liver label 255 signed distance", check_liver)

if failures:
    print(f"test_level_sets: {len(failures)} check(s) failed: {', '.join(failures)}")
    sys.exit(1)
print("test_level_sets: all checks passed")
