#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Level sets from surfaces and label images, checked independently.

Run as:  pvpython --force-offscreen-rendering test_level_sets.py
Needs CRYSTALMESH_DATA (the repository's Data/ folder) and the crystalmesh
python package on PYTHONPATH (both set by ctest).

Every figure is measured against an independent reference (a ray-parity
point-in-mesh test written here, vtkImplicitPolyDataDistance,
vtkPolyDataConnectivityFilter, vtkFeatureEdges) or against the label voxels
themselves, never against our image alone.

  1. bunny, Dimension 96: the sign of phi agrees with the ray-parity test on
     random points farther than one voxel from the surface (100% required).
  2. bunny: the zero contour lies within one voxel of the surface (and is one
     closed region), and the surface's vertices have |phi| < one voxel.
  3. dragon (closed, with self-intersecting faces), Dimension 96: the zero
     contour is one connected, closed component.
  4. liver.mha, label 255: phi has a zero crossing, its zero contour is one
     closed component, and the volume where phi < 0 is within 10% of the
     labelled volume.
"""
import os
import sys
import time

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData, vtkStaticPointLocator
from vtkmodules.vtkFiltersCore import (
    vtkCleanPolyData,
    vtkFeatureEdges,
    vtkFlyingEdges3D,
    vtkImplicitPolyDataDistance,
    vtkPolyDataConnectivityFilter,
    vtkTriangleFilter,
)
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
import cmtest  # noqa: E402
from cmtest import CheckFailed, require  # noqa: E402,F401


def run(name, check):
    cmtest.run_case(name, check)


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
    image = vtkImageData()
    image.ShallowCopy(f.GetOutput())
    require(image.GetNumberOfPoints() > 0, "vtkSurfaceToSignedDistance produced an empty image")
    require(image.GetPointData().GetArray(ARRAY) is not None,
            f"the output has no point array '{ARRAY}'")
    return image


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


def surface_distance(surface, points):
    """Exact distance from each point to the triangles of `surface`, signed by
    vtkImplicitPolyDataDistance's normals (only the magnitude is relied on)."""
    implicit = vtkImplicitPolyDataDistance()
    implicit.SetInput(surface)
    out = numpy_to_vtk(np.zeros(len(points)), deep=1)
    implicit.FunctionValue(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=1), out)
    return vtk_to_numpy(out).copy()


def nearest_vertex_distance(surface, points):
    locator = vtkStaticPointLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    find = locator.FindClosestPoint
    ids = np.fromiter((find(tuple(p)) for p in points), dtype=np.int64, count=len(points))
    return np.linalg.norm(xyz[ids] - points, axis=1)


def triangles_of(surface):
    """(M, 3, 3) array of the corners of a triangle-only surface."""
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    polys = surface.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    require(np.all(np.diff(offsets) == 3), "the reference surface is not all triangles")
    return xyz[vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)]


def inside_by_ray_parity(points, triangles, cells=128):
    """Point-in-mesh test by ray parity along +x, +y and +z; majority of the three.

    The triangles are binned on a cells x cells grid of the plane across each
    ray, so every point only meets the triangles over its own grid cell.
    A ray that grazes an edge or a vertex (an edge function exactly 0) drops
    its vote. Returns (inside per point, number of dropped votes, number of
    points whose counted votes disagree).
    """
    votes = np.zeros(len(points), dtype=int)
    counted = np.zeros(len(points), dtype=int)
    dropped = 0
    for axis in range(3):
        plane = [a for a in range(3) if a != axis]
        p2 = points[:, plane]
        t2 = triangles[:, :, plane]
        lo = np.minimum(p2.min(0), t2.min((0, 1)))
        size = (np.maximum(p2.max(0), t2.max((0, 1))) - lo) / cells * (1 + 1e-9)
        point_cell = np.minimum(((p2 - lo) / size).astype(int), cells - 1)
        point_cell = point_cell[:, 0] * cells + point_cell[:, 1]
        by_cell = np.argsort(point_cell, kind="stable")
        per_cell = np.bincount(point_cell, minlength=cells * cells)
        first_in_cell = np.cumsum(per_cell) - per_cell
        tri_lo = np.minimum(((t2.min(1) - lo) / size).astype(int), cells - 1)
        tri_span = np.minimum(((t2.max(1) - lo) / size).astype(int), cells - 1) - tri_lo + 1
        tri_ids, cell_ids = [], []
        for du in range(tri_span[:, 0].max()):
            for dv in range(tri_span[:, 1].max()):
                m = np.flatnonzero((tri_span[:, 0] > du) & (tri_span[:, 1] > dv))
                tri_ids.append(m)
                cell_ids.append((tri_lo[m, 0] + du) * cells + tri_lo[m, 1] + dv)
        tri_ids = np.concatenate(tri_ids)
        cell_ids = np.concatenate(cell_ids)
        n = per_cell[cell_ids]
        tri = np.repeat(tri_ids, n)  # one (triangle, point) pair per row
        pt = by_cell[np.repeat(first_in_cell[cell_ids], n) +
                     np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)]
        q = p2[pt]
        a, b, c = t2[tri, 0], t2[tri, 1], t2[tri, 2]

        def edge(p0, p1):
            return ((p1[:, 0] - p0[:, 0]) * (q[:, 1] - p0[:, 1]) -
                    (p1[:, 1] - p0[:, 1]) * (q[:, 0] - p0[:, 0]))

        wa, wb, wc = edge(b, c), edge(c, a), edge(a, b)
        hit = ((wa > 0) & (wb > 0) & (wc > 0)) | ((wa < 0) & (wb < 0) & (wc < 0))
        graze = ~hit & (((wa >= 0) & (wb >= 0) & (wc >= 0)) | ((wa <= 0) & (wb <= 0) & (wc <= 0)))
        with np.errstate(divide="ignore", invalid="ignore"):
            height = (wa * triangles[tri, 0, axis] + wb * triangles[tri, 1, axis] +
                      wc * triangles[tri, 2, axis]) / (wa + wb + wc)
        crossings = np.bincount(pt[hit & (height > points[pt, axis])], minlength=len(points))
        grazed = np.zeros(len(points), dtype=bool)
        grazed[pt[graze]] = True
        dropped += int(grazed.sum())
        votes += np.where(grazed, 0, crossings % 2)
        counted += ~grazed
    inside = 2 * votes > counted
    split = int(((votes > 0) & (votes < counted)).sum())
    return inside, dropped, split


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
t0 = time.time()
try:
    bunny = read_ply("bunny.ply")
    bunny_ref = reference_surface(bunny)
    bunny_sdf = surface_to_sdf(bunny, 96)
except CheckFailed as e:
    sys.exit(f"test_level_sets: FAIL bunny signed distance: {e}")
bunny_time = time.time() - t0
bunny_h = voxel_size(bunny_sdf)
print(f"bunny: {bunny.GetNumberOfPoints()} points, {bunny.GetNumberOfPolys()} polygons -> "
      f"image {bunny_sdf.GetDimensions()}, voxel {bunny_h:.5f} ({bunny_time:.1f} s)", flush=True)


def check_bunny_sign():
    h = bunny_h
    lo, hi = image_box(bunny_sdf)
    rng = np.random.default_rng(20240611)
    points = rng.uniform(lo, hi, size=(24000, 3))
    # Exact point-to-triangle distances are slow far from the surface, and only
    # "more than one voxel" matters there: no point of a triangle is farther
    # than its longest edge from a vertex, so distance to the nearest vertex
    # minus the longest edge is a lower bound on the distance to the surface.
    # Points that bound clears skip the exact query.
    tris = triangles_of(bunny_ref)
    longest_edge = max(np.linalg.norm(tris[:, a] - tris[:, (a + 1) % 3], axis=1).max()
                       for a in range(3))
    bound = nearest_vertex_distance(bunny_ref, points) - longest_edge
    near = np.flatnonzero(bound <= h)
    dist = bound.copy()
    signed = surface_distance(bunny_ref, points[near])
    dist[near] = np.abs(signed)
    keep = dist > h
    points, dist = points[keep], dist[keep]
    near_kept = np.flatnonzero(keep[near])  # rows of `signed` that stay
    near_sign_negative = signed[near_kept] < 0
    near_index = np.cumsum(keep)[near[near_kept]] - 1  # their rows in `points`
    require(len(points) >= 10000, f"only {len(points)} random points lie farther than one voxel "
            "from the surface; need at least 10000")

    # vtkSelectEnclosedPoints is not used as the reference: with VTK 9.2's SMP
    # backend its first run in a process misclassified up to about 100 of these
    # points (some 15 voxels deep) in 4 of 18 runs, even after BuildCells().
    inside, grazing, split = inside_by_ray_parity(points, tris)
    require(inside.any() and not inside.all(), f"the ray-parity test puts {inside.sum()} of "
            f"{len(points)} points inside the bunny; the reference is broken")
    require(split == 0, f"the ray-parity test's three rays disagree on {split} points (is "
            "bunny.ply closed and free of self-intersections?)")

    phi = sample(sampler_for(bunny_sdf), points)
    wrong = inside != (phi < 0)
    implicit_agree = int((near_sign_negative == (phi[near_index] < 0)).sum())
    figures = (f"{len(points) - wrong.sum()}/{len(points)} points agree with ray parity "
               f"({inside.sum()} inside, {(~inside).sum()} outside, {grazing} grazing rays "
               f"dropped, nearest {dist.min() / h:.2f} voxels from the surface); "
               f"vtkImplicitPolyDataDistance's sign agrees on {implicit_agree}/{len(near_index)} "
               f"points within {(h + longest_edge) / h:.1f} voxels")
    if wrong.any():
        bad = np.flatnonzero(wrong)
        worst = bad[np.argmax(dist[bad])]
        raise CheckFailed(
            f"{wrong.sum()} of {len(points)} points have the wrong sign "
            f"({(wrong & inside).sum()} inside with phi >= 0, {(wrong & ~inside).sum()} outside "
            f"with phi < 0); farthest from the surface: {tuple(points[worst])} at "
            f"{dist[worst] / h:.2f} voxels (or more), phi {phi[worst] / h:.2f} voxels; {figures}")
    return figures


def check_bunny_contour():
    h = bunny_h
    contour = zero_contour(bunny_sdf)
    n = contour.GetNumberOfPoints()
    require(n > 0, "the zero contour of the bunny's image is empty")
    vertices = vtk_to_numpy(contour.GetPoints().GetData()).astype(float)
    d = np.abs(surface_distance(bunny_ref, vertices)) / h
    far = int((d >= 1.0).sum())
    require(far == 0, f"{far} of {n} zero-contour vertices lie one voxel or more from the "
            f"surface (max {d.max():.3f} voxels, at {tuple(vertices[np.argmax(d)])})")

    surface_points = vtk_to_numpy(bunny_ref.GetPoints().GetData()).astype(float)
    phi = np.abs(sample(sampler_for(bunny_sdf), surface_points)) / h
    far_phi = int((phi >= 1.0).sum())
    require(far_phi == 0, f"{far_phi} of {len(phi)} surface vertices have |phi| >= one voxel "
            f"(max {phi.max():.3f} voxels, at {tuple(surface_points[np.argmax(phi)])})")
    regions, _, open_edges = topology(contour)
    require(regions == 1 and open_edges == 0, f"the bunny's zero contour has {regions} regions "
            f"and {open_edges} boundary/non-manifold edges; expected 1 closed region")
    return (f"{n} contour vertices, distance to surface max {d.max():.3f} / mean {d.mean():.3f} "
            f"voxels; {len(phi)} surface vertices, |phi| max {phi.max():.3f} / mean "
            f"{phi.mean():.3f} voxels; contour is {regions} closed region")


run("bunny sign vs ray parity", check_bunny_sign)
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
    sdf = vtkImageData()
    sdf.ShallowCopy(f.GetOutput())
    require(sdf.GetNumberOfPoints() > 0, "vtkLabelsToSignedDistance produced an empty image")
    h = voxel_size(sdf)
    require(abs(h - 2.0) < 1e-9, f"asked for 2.0 mm voxels, got spacing {sdf.GetSpacing()}")
    phi = phi_numpy(sdf)
    require(phi.min() < 0 < phi.max(), f"phi has no zero crossing (range {phi.min()} .. "
            f"{phi.max()})")
    sampler_for(sdf)  # the sampler accepts it as a level set

    # The labelled region must be covered by the image, and the border must be outside.
    lo, hi = image_box(sdf)
    ijk = np.argwhere(labels.reshape(labels_image.GetDimensions()[::-1]) == liver)[:, ::-1]
    label_lo = np.array(labels_image.GetOrigin()) + ijk.min(0) * spacing
    label_hi = np.array(labels_image.GetOrigin()) + ijk.max(0) * spacing
    require(np.all(lo < label_lo) and np.all(label_hi < hi), f"the image box {lo} .. {hi} does "
            f"not cover the labelled voxels {label_lo} .. {label_hi}")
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

cmtest.finish()
