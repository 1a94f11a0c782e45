# SPDX-License-Identifier: BSD-3-Clause
"""Random closed shapes for the stress test (issue 12): blobby unions,
tori, thin plates and rods, some a few lattice cells thick, each a signed
distance function sampled on a fine grid and contoured by flying edges into
a closed, consistently oriented triangle surface. `random_shape(seed)` gives
the surface, the lattice setting to mesh it at and what it is, all from the
seed; no shape or constant is tuned to the mesher.

The thin shapes are thick in lattice cells, not in world units: a plate's
thickness and a rod's diameter are drawn between 2 and 5 coarse cells of the
setting drawn with them, so they are as thin as the mesher is asked to
resolve and no thinner."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals

GRID = 128  # samples along each side of the box the shape is contoured in
BOX = 1.5   # that box is [-BOX, BOX]^3; every shape here lies well inside it


def random_rotation(rng):
    q = rng.normal(size=4)
    a, b, c, d = q / np.linalg.norm(q)
    return np.array([[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
                     [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
                     [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]])


def smooth_min(a, b, k):
    """Polynomial smooth minimum of two distances, blending within k."""
    if k <= 0:
        return np.minimum(a, b)
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0, 1)
    return b * (1 - h) + a * h - k * h * (1 - h)


def ellipsoid(p, centre, radii, rotation):
    # The first-order distance estimate |q / r| - 1 scaled by the smallest radius.
    q = (p - centre) @ rotation / radii
    return (np.linalg.norm(q, axis=-1) - 1) * radii.min()


def capsule(p, a, b, radius):
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0, 1)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1) - radius


def torus(p, centre, major, minor, rotation):
    q = (p - centre) @ rotation
    ring = np.hypot(q[..., 0], q[..., 1]) - major
    return np.hypot(ring, q[..., 2]) - minor


def rounded_box(p, centre, half, radius, rotation):
    q = np.abs((p - centre) @ rotation) - (half - radius)
    outside = np.linalg.norm(np.maximum(q, 0), axis=-1)
    return outside + np.minimum(q.max(axis=-1), 0) - radius


MAX_CELLS = [24, 16, 9]  # coarse cells along the longest side, by levels: small cases


def random_sdf(rng):
    """One random shape in about [-1, 1]^3 as (kind, distance function of
    (..., 3) points, thickness): a plate's thickness or a rod's diameter,
    None for the others."""
    kind = str(rng.choice(["blobby", "torus", "plate", "rods"]))
    thickness = None
    if kind == "blobby":
        # One body: each ellipsoid is centred inside an earlier one, so the
        # union is connected (separate parts smaller than a lattice cell
        # are a matter of resolution, not of shape quality).
        parts = [(rng.uniform(-0.2, 0.2, 3), rng.uniform(0.2, 0.5, 3), random_rotation(rng))]
        for _ in range(int(rng.integers(1, 6))):
            centre, radii, rotation = parts[int(rng.integers(len(parts)))]
            direction = rng.normal(size=3)
            inside = centre + rotation @ (radii * 0.8 * direction / np.linalg.norm(direction))
            parts.append((np.clip(inside, -0.6, 0.6), rng.uniform(0.2, 0.5, 3), random_rotation(rng)))
        k = rng.uniform(0, 0.3)

        def sdf(p):
            d = ellipsoid(p, *parts[0])
            for part in parts[1:]:
                d = smooth_min(d, ellipsoid(p, *part), k)
            return d
    elif kind == "torus":
        major = rng.uniform(0.4, 0.7)
        minor = rng.uniform(0.1, 0.9) * major
        centre, rotation = rng.uniform(-0.1, 0.1, 3), random_rotation(rng)

        def sdf(p):
            return torus(p, centre, major, minor, rotation)
    elif kind == "plate":
        thickness = rng.uniform(0.08, 0.3)
        half = np.array([rng.uniform(0.4, 0.8), rng.uniform(0.3, 0.8), thickness / 2])
        radius = rng.uniform(0.3, 1.0) * thickness / 2  # rounded rim: no sharp edge
        rotation = random_rotation(rng)

        def sdf(p):
            return rounded_box(p, np.zeros(3), half, radius, rotation)
    else:
        # A random polyline of rods, joined smoothly.
        radius = rng.uniform(0.04, 0.15)
        thickness = 2 * radius
        joints = [rng.uniform(-0.6, 0.6, 3) for _ in range(int(rng.integers(2, 5)))]
        k = rng.uniform(0, 2) * radius

        def sdf(p):
            d = capsule(p, joints[0], joints[1], radius)
            for a, b in zip(joints[1:], joints[2:]):
                d = smooth_min(d, capsule(p, a, b, radius), k)
            return d
    return kind, sdf, thickness


def contour(sdf, lo=-BOX, hi=BOX, n=GRID):
    """The zero level of `sdf` on an n^3 grid over [lo, hi]^3, outward normals:
    a closed surface, as the shape stays off the grid's border."""
    axis = np.linspace(lo, hi, n)
    z, y, x = np.meshgrid(axis, axis, axis, indexing="ij")
    values = sdf(np.stack([x, y, z], -1)).astype(np.float64)
    border = np.concatenate([values[[0, -1]].ravel(), values[:, [0, -1]].ravel(),
                             values[:, :, [0, -1]].ravel()])
    if border.min() <= 0:
        raise ValueError("the shape reaches the contouring box's border: its surface would be open")
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(lo, lo, lo)
    h = (hi - lo) / (n - 1)
    image.SetSpacing(h, h, h)
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("d")
    image.GetPointData().SetScalars(array)
    edges = vtkFlyingEdges3D()
    edges.SetInputData(image)
    edges.SetValue(0, 0.0)
    edges.ComputeNormalsOff()
    edges.ComputeGradientsOff()
    edges.ComputeScalarsOff()
    # Outward: flying edges orients triangles toward increasing values; let
    # the normals filter make the orientation consistent and outward.
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(edges.GetOutputPort())
    normals.ComputePointNormalsOff()
    normals.ConsistencyOn()
    normals.AutoOrientNormalsOn()
    normals.SplittingOff()
    normals.Update()
    return normals.GetOutput()


def random_shape(seed):
    """(surface vtkPolyData, cells, levels, description) for `seed`: a random
    shape and a random setting; a plate or rods is 2 to 5 coarse cells thick
    (fewer when that would exceed MAX_CELLS)."""
    rng = np.random.default_rng(seed)
    levels = int(rng.choice([0, 0, 1, 1, 2]))
    kind, sdf, thickness = random_sdf(rng)
    surface = contour(sdf)
    b = surface.GetBounds()
    longest = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    if thickness is None:
        cells = int(rng.integers(8, MAX_CELLS[levels] + 1))
        what = kind
    else:
        cells = int(np.clip(round(longest * rng.uniform(2, 5) / thickness), 6, MAX_CELLS[levels]))
        what = f"{kind} {thickness * cells / longest:.1f} cells thick"
    return surface, cells, levels, f"{what}, --cells {cells} --levels {levels}"
