# SPDX-License-Identifier: BSD-3-Clause
"""Procedural multi-material phantoms (issue 16): level-set images with one
signed-distance array per material, MaterialPhi_<label>, the body's
SignedDistance (their minimum) and the field array MaterialLabels, the format
vtkLabelsToSignedDistance writes in its Materials mode.

Each phantom is a function of the points (n, 3) giving phi (n, materials);
a point belongs to the material whose phi is smallest, and is outside where
every phi is positive. Interfaces are where two phis are equal. The shapes
are placed off the lattice's planes on purpose (a shifted centre, an
irrational-ish split) so that no test passes only because an interface lies
on lattice nodes."""
import numpy as np

BOX = 1.0  # every phantom fits in [-BOX, BOX]^3


def _ball(x, c, r):
    return np.linalg.norm(x - np.asarray(c, float), axis=1) - r


def _box(x, half):
    q = np.abs(x) - np.asarray(half, float)
    outside = np.linalg.norm(np.maximum(q, 0), axis=1)
    return outside + np.minimum(q.max(axis=1), 0)


def _cells(x, seeds):
    """Signed distance-like function of each seed's Voronoi cell: the largest
    signed distance to the bisector planes with the other seeds (exact near
    one plane, negative inside the cell)."""
    s = np.asarray(seeds, float)
    out = np.full((len(x), len(s)), -np.inf)
    for a in range(len(s)):
        for b in range(len(s)):
            if a != b:
                d = s[b] - s[a]
                n = d / np.linalg.norm(d)
                mid = (s[a] + s[b]) / 2
                out[:, a] = np.maximum(out[:, a], (x - mid) @ n)
    return out


def _split(body, x, seeds):
    """The body cut into the seeds' Voronoi cells: phi_m = max(body, cell_m)."""
    return np.maximum(body[:, None], _cells(x, seeds))


def nested(x):
    """Two nested spheres: a core (label 2) inside a shell (label 1)."""
    c = (0.031, -0.017, 0.023)
    inner, outer = _ball(x, c, 0.41), _ball(x, c, 0.83)
    return np.stack([np.maximum(outer, -inner), inner], axis=1)


def halves(x):
    """A box split into two halves by a flat interface."""
    body = _box(x, (0.81, 0.62, 0.57))
    return _split(body, x, [(-0.5, 0.0, 0.0), (0.5 + 0.074, 0.0, 0.0)])


def three(x):
    """Three equal overlapping balls; each point goes to the nearest centre,
    so the three interfaces are half-planes meeting along a junction line."""
    cs = [(0.43 * np.cos(a), 0.43 * np.sin(a), 0.013) for a in (0.1, 0.1 + 2.0944, 0.1 + 4.1888)]
    return np.stack([_ball(x, c, 0.55) for c in cs], axis=1)


def _rotation(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def four(x):
    """A cube split into four domains meeting at one centre point: the
    Voronoi cells of a regular tetrahedron's vertices, turned so that the
    four junction lines from the centre end on the cube's faces, not
    exactly on its corners."""
    body = _box(x, (0.71, 0.71, 0.71))
    t = 0.4 * np.array([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], float)
    t = t @ _rotation((1, 2, 3), 0.45).T
    return _split(body, x, t + np.array([0.021, -0.013, 0.017]))


def skin(x, thickness=0.15):
    """A thin skin (label 1), `thickness` thick, around a body (label 2)."""
    c = (0.013, 0.021, -0.011)
    inner = _ball(x, c, 0.6)
    return np.stack([np.maximum(_ball(x, c, 0.6 + thickness), -inner), inner], axis=1)


PHANTOMS = {"nested": nested, "halves": halves, "three": three, "four": four, "skin": skin}


def random_split(seed):
    """A random phantom: a random ball or box cut into the Voronoi cells of
    2-5 random seeds (junction curves and points wherever they fall), as a
    function like the phantoms above (scripts/random_phantoms.py)."""
    rng = np.random.default_rng(seed)
    seeds = rng.uniform(-0.5, 0.5, (int(rng.integers(2, 6)), 3))
    if rng.random() < 0.5:
        centre, radius = rng.uniform(-0.05, 0.05, 3), rng.uniform(0.6, 0.9)
        return lambda x: _split(_ball(x, centre, radius), x, seeds)
    half = rng.uniform(0.5, 0.85, 3)
    return lambda x: _split(_box(x, half), x, seeds)


def labels(name):
    return list(range(1, PHANTOMS[name](np.zeros((1, 3))).shape[1] + 1))


def image(name, n=96, **kwargs):
    """The phantom `name` as a level-set vtkImageData with n^3 points over
    [-BOX, BOX]^3."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkIntArray
    from vtkmodules.vtkCommonDataModel import vtkImageData

    h = 2 * BOX / (n - 1)
    g = np.linspace(-BOX, BOX, n)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")  # x fastest, as VTK stores points
    pts = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    phi = PHANTOMS[name](pts, **kwargs)
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetOrigin(-BOX, -BOX, -BOX)
    img.SetSpacing(h, h, h)
    body = numpy_to_vtk(np.ascontiguousarray(phi.min(axis=1), np.float32), deep=1)
    body.SetName("SignedDistance")
    img.GetPointData().SetScalars(body)
    lab = vtkIntArray()
    lab.SetName("MaterialLabels")
    for m in range(phi.shape[1]):
        a = numpy_to_vtk(np.ascontiguousarray(phi[:, m], np.float32), deep=1)
        a.SetName(f"MaterialPhi_{m + 1}")
        img.GetPointData().AddArray(a)
        lab.InsertNextValue(m + 1)
    img.GetFieldData().AddArray(lab)
    return img


def phis_of(img):
    """label -> phi as a (z, y, x) grid, from a level-set image's
    MaterialPhi_<label> arrays."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    n, pd, out = img.GetDimensions(), img.GetPointData(), {}
    for i in range(pd.GetNumberOfArrays()):
        name = pd.GetArrayName(i)
        if name.startswith("MaterialPhi_"):
            out[int(name[len("MaterialPhi_"):])] = vtk_to_numpy(pd.GetArray(i)).reshape(n[2], n[1], n[0])
    return out


def write(name, path, n=96, **kwargs):
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    w = vtkXMLImageDataWriter()
    w.SetInputData(image(name, n, **kwargs))
    w.SetFileName(path)
    w.Write()
    return path
