# SPDX-License-Identifier: BSD-3-Clause
"""Surfaces as users bring them, made procedurally for the tests: open,
holed, overlapping, flipped, nested, soups, many pieces. Each maker returns
(points, triangles) as numpy arrays; `polydata` turns them into a
vtkPolyData. `winding_volume_beside` measures the volume where the
generalized winding number's magnitude is above 1/2 with an independent
numpy sum of solid angles, for comparing a mesh's volume with."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def sphere(centre=(0, 0, 0), radius=1.0, nu=48, nv=24):
    """A closed UV sphere, outward."""
    theta = np.linspace(0, np.pi, nv + 1)[1:-1]
    phi = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    pts = np.vstack([[0, 0, 1], ring, [0, 0, -1]]) * radius + np.asarray(centre, float)
    tris = []
    rows = nv - 1
    idx = lambda j, i: 1 + j * nu + (i % nu)  # noqa: E731
    for i in range(nu):
        tris.append([0, idx(0, i), idx(0, i + 1)])
        tris.append([len(pts) - 1, idx(rows - 1, i + 1), idx(rows - 1, i)])
    for j in range(rows - 1):
        for i in range(nu):
            a, b, c, d = idx(j, i), idx(j, i + 1), idx(j + 1, i), idx(j + 1, i + 1)
            tris += [[a, c, d], [a, d, b]]
    return pts, np.array(tris, np.int64)


def box(lo, hi):
    """A closed axis-aligned box, outward."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], float)
    pts = lo + corners * (hi - lo)
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    tris = [[q[0], q[1], q[2]] for q in quads] + [[q[0], q[2], q[3]] for q in quads]
    return pts, np.array(tris, np.int64)


def cylinder_cup(radius=0.5, height=1.0, n=64, rows=16):
    """A cup: a cylinder's side and bottom, its top open (outward)."""
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    z = np.linspace(0, height, rows + 1)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], -1)
    pts = [np.column_stack([ring, np.full(n, zz)]) for zz in z]
    pts = np.vstack(pts + [[0, 0, 0]])
    centre = len(pts) - 1
    tris = []
    for j in range(rows):
        for i in range(n):
            p, q = j * n + i, j * n + (i + 1) % n
            tris += [[p, q, q + n], [p, q + n, p + n]]
    for i in range(n):
        tris.append([centre, (i + 1) % n, i])
    return pts, np.array(tris, np.int64)


def revolve(radius, z, n=64, closed_bottom=False):
    """A surface of revolution about z through the profile (radius[i], z[i]),
    open at both ends unless closed_bottom puts a fan at the first ring."""
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    pts = np.vstack([np.column_stack([r * np.cos(a), r * np.sin(a), np.full(n, zz)])
                     for r, zz in zip(radius, z)])
    tris = []
    for j in range(len(z) - 1):
        for i in range(n):
            p, q = j * n + i, j * n + (i + 1) % n
            tris += [[p, q, q + n], [p, q + n, p + n]]
    if closed_bottom:
        pts = np.vstack([pts, [[0, 0, z[0]]]])
        tris += [[len(pts) - 1, (i + 1) % n, i] for i in range(n)]
    return pts, np.array(tris, np.int64)


def tube(path, radius, n=24):
    """An open tube (no end caps) of `radius` along a polyline `path`."""
    path = np.asarray(path, float)
    rings = []
    for k in range(len(path)):
        d = path[min(k + 1, len(path) - 1)] - path[max(k - 1, 0)]
        d /= np.linalg.norm(d)
        u = np.cross(d, [0, 1, 0] if abs(d[1]) < 0.9 else [1, 0, 0])
        u /= np.linalg.norm(u)
        v = np.cross(d, u)
        a = np.linspace(0, 2 * np.pi, n, endpoint=False)[:, None]
        rings.append(path[k] + radius * (np.cos(a) * u + np.sin(a) * v))
    pts = np.vstack(rings)
    tris = []
    for j in range(len(path) - 1):
        for i in range(n):
            p, q = j * n + i, j * n + (i + 1) % n
            tris += [[p, q + n, q], [p, p + n, q + n]]
    return pts, np.array(tris, np.int64)


def teapot_like():
    """A teapot made as modellers make one, of separate open shells: a body
    open at the top, a lid (a dome open underneath) resting over the opening,
    a spout and a handle (open tubes) pushed into the body."""
    z = np.linspace(0, 1, 17)
    body = revolve(0.5 + 0.22 * np.sin(np.pi * z) - 0.1 * z, z, closed_bottom=True)
    t = np.linspace(0, np.radians(70), 9)  # its rim on the body's opening, radius 0.4
    lid = revolve(0.43 * np.sin(t)[::-1], (0.853 + 0.43 * np.cos(t))[::-1])
    s = np.linspace(0, 1, 9)[:, None]
    spout = tube((1 - s) * np.array([0.45, 0, 0.35]) + s * np.array([1.05, 0, 0.9]), 0.12)
    a = np.linspace(np.radians(60), np.radians(300), 13)
    handle = tube(np.column_stack([-0.55 + 0.32 * np.cos(a), np.zeros_like(a), 0.5 + 0.32 * np.sin(a)]), 0.1)
    return join(body, lid, spout, handle)


def join(*parts):
    """Several surfaces as one, points not shared."""
    pts, tris, offset = [], [], 0
    for p, t in parts:
        pts.append(p)
        tris.append(t + offset)
        offset += len(p)
    return np.vstack(pts), np.vstack(tris)


def flip(part):
    p, t = part
    return p, t[:, [0, 2, 1]]


def cut_holes(part, centres, radius):
    """Drop the triangles whose centroid lies within `radius` of a centre."""
    p, t = part
    centroid = p[t].mean(axis=1)
    keep = np.ones(len(t), bool)
    for c in np.atleast_2d(centres):
        keep &= np.linalg.norm(centroid - c, axis=1) > radius
    return p, t[keep]


def unweld(part, jitter=0.0, rng=None):
    """A soup: every triangle its own three points, moved by up to `jitter`."""
    p, t = part
    pts = p[t].reshape(-1, 3).copy()
    if jitter:
        pts += (rng or np.random.default_rng(0)).uniform(-jitter, jitter, pts.shape)
    return pts, np.arange(len(pts)).reshape(-1, 3)


def polydata(part):
    p, t = part
    pd = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(p, float), deep=1))
    pd.SetPoints(points)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(t) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(t.reshape(-1), np.int64), deep=1))
    pd.SetPolys(cells)
    return pd


def winding_number(part, q):
    """The generalized winding number at points q (n x 3), summed exactly
    over every triangle (Van Oosterom and Strackee), in blocks."""
    p, t = part
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    w = np.zeros(len(q))
    for s in range(0, len(q), 256):
        x = q[s:s + 256, None, :]
        u, v, z = a[None] - x, b[None] - x, c[None] - x
        lu, lv, lz = (np.linalg.norm(e, axis=2) for e in (u, v, z))
        det = np.einsum("ijk,ijk->ij", u, np.cross(v, z))
        den = lu * lv * lz + np.einsum("ijk,ijk->ij", u, v) * lz + \
            np.einsum("ijk,ijk->ij", u, z) * lv + np.einsum("ijk,ijk->ij", v, z) * lu
        w[s:s + 256] = 2 * np.arctan2(det, den).sum(axis=1) / (4 * np.pi)
    return w


def winding_volume_beside(part, grid, n=20, seed=0):
    """The winding-number volume measured against a tet mesh `grid` of the
    same shape: (estimate, its standard error). One jittered sample per cell
    of an n^3 grid over the bounds; the estimate is the mesh's exact volume
    plus the sampled volume where |w| > 1/2 and the mesh disagree, so its
    error comes only from where they differ (a control variate): near zero
    when the mesh is right, and unbiased when it is not (a plain grid sum
    errs by a few percent on boxes aligned with the grid)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkProbeFilter
    p, _ = part
    mesh_points = vtk_to_numpy(grid.GetPoints().GetData())
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    a, b, c, d = (mesh_points[tets[:, k]] for k in range(4))
    mesh_volume = np.abs(np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))).sum() / 6
    lo = np.minimum(p.min(axis=0), mesh_points.min(axis=0))
    hi = np.maximum(p.max(axis=0), mesh_points.max(axis=0))
    pad = 0.02 * (hi - lo).max()
    lo, hi = lo - pad, hi + pad
    axes = [np.arange(n) for _ in range(3)]
    cell = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    q = lo + (cell + np.random.default_rng(seed).random(cell.shape)) * (hi - lo) / n
    in_winding = np.abs(winding_number(part, q)) > 0.5
    probe = vtkProbeFilter()
    probe.SetInputData(polydata((q, np.zeros((0, 3), np.int64))))
    probe.SetSourceData(grid)
    probe.Update()
    in_mesh = vtk_to_numpy(probe.GetOutput().GetPointData().GetArray("vtkValidPointMask")) > 0
    cell_volume = np.prod(hi - lo) / len(q)
    differ = in_winding.astype(float) - in_mesh
    return mesh_volume + differ.sum() * cell_volume, np.sqrt(np.count_nonzero(differ)) * cell_volume


def random_soup(seed):
    """A random union of 1 to 4 primitives with holes, flips, duplicates and
    noise; and the same soup as meant, without the repeated and misoriented
    triangles (its winding number is the volume to compare with: they are
    defects the mesher repairs, not shape)."""
    rng = np.random.default_rng(seed)
    parts = []
    for _ in range(rng.integers(1, 5)):
        centre = rng.uniform(-0.5, 0.5, 3)
        if rng.random() < 0.6:
            part = sphere(centre, rng.uniform(0.2, 0.6), nu=int(rng.integers(12, 40)),
                          nv=int(rng.integers(8, 20)))
        else:
            half = rng.uniform(0.15, 0.5, 3)
            part = box(centre - half, centre + half)
        if rng.random() < 0.4:  # holes
            p = part[0]
            centres = p[rng.choice(len(p), int(rng.integers(1, 4)))]
            cut = cut_holes(part, centres, rng.uniform(0.02, 0.25))
            part = cut if len(cut[1]) else part
        if rng.random() < 0.25:
            part = flip(part)
        parts.append(part)
    pts, tris = join(*parts)
    meant = len(tris)
    if rng.random() < 0.3:  # duplicated triangles
        tris = np.vstack([tris, tris[rng.choice(len(tris), max(1, len(tris) // 20))]])
    misoriented = np.zeros(len(tris), bool)
    if rng.random() < 0.3:  # some triangles misoriented
        misoriented = rng.random(len(tris)) < 0.1
        tris[misoriented] = tris[misoriented][:, [0, 2, 1]]
    if rng.random() < 0.3:  # an unwelded soup, jittered (triangle i keeps row i)
        pts, tris = unweld((pts, tris), rng.uniform(0, 1e-3), rng)
    elif rng.random() < 0.5:  # noise on shared points
        pts = pts + rng.normal(0, rng.uniform(0, 3e-3), pts.shape)
    as_meant = np.where(misoriented[:, None], tris[:, [0, 2, 1]], tris)[:meant]
    return (pts, tris), (pts, as_meant)
