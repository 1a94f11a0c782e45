# SPDX-License-Identifier: BSD-3-Clause
"""The conservative discard never removes a tet that meets the surface: on an
analytic sphere, every tet the discard removed is checked by brute force
(dense barycentric samples, and its nearest point to the centre)."""
import itertools
import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from crystalmesh import vtkBCCLatticeSource

import cmtest
from cmtest import check

R = 0.7
n = 61
h = 2.0 / (n - 1)
img = vtkImageData()
img.SetDimensions(n, n, n)
img.SetOrigin(-1, -1, -1)
img.SetSpacing(h, h, h)
z, y, x = np.meshgrid(*(np.linspace(-1, 1, n),) * 3, indexing="ij")
phi = numpy_to_vtk((np.sqrt(x * x + y * y + z * z) - R).ravel().astype(np.float32), deep=True)
phi.SetName("SignedDistance")
img.GetPointData().AddArray(phi)


def lattice(cells, discard):
    alg = cmtest.configured(vtkBCCLatticeSource(), img, NumberOfCells=cells, Discard=discard)
    alg.Update()
    g = alg.GetOutput()
    lc = vtk_to_numpy(g.GetPointData().GetArray("LatticeCoordinates"))
    pts = vtk_to_numpy(g.GetPoints().GetData())
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4)
    keys = {tuple(sorted(map(tuple, lc[t]))): pts[t] for t in conn}
    return keys


# Barycentric sample weights: all (i, j, k, l) with i + j + k + l = m.
m = 12
W = np.array([c for c in itertools.product(range(m + 1), repeat=4) if sum(c) == m], float) / m


def min_distance_to_origin(P):
    """Distance from the sphere's centre to the tet (projected gradient on the simplex)."""
    w = np.full(4, 0.25)
    for _ in range(400):
        g = 2 * P @ (P.T @ w)
        w = w - 0.5 / max(np.linalg.norm(P, axis=1).max() ** 2, 1e-12) * g
        # project onto the simplex
        u = np.sort(w)[::-1]
        css = np.cumsum(u)
        k = np.nonzero(u * np.arange(1, 5) > (css - 1))[0][-1]
        w = np.maximum(w - (css[k] - 1) / (k + 1), 0)
    return np.linalg.norm(P.T @ w)


for cells in (6, 12, 24):
    full = lattice(cells, False)
    kept = lattice(cells, True)
    check(set(kept) <= set(full), f"cells {cells}: kept tets are lattice tets")
    keys = list(full)
    P = np.array([full[k] for k in keys])                  # (tets, 4, 3)
    r = np.linalg.norm(np.einsum("sv,tvd->tsd", W, P), axis=2)  # sample radii (tets, samples)
    is_kept = np.array([k in kept for k in keys])
    meets = (r.min(axis=1) < R) & (r.max(axis=1) > R)
    check((~is_kept).sum() > 0, f"cells {cells}: the discard removed something")
    check(meets.sum() > 0, f"cells {cells}: some tets meet the sphere")
    check(not np.any(meets & ~is_kept),
          f"cells {cells}: {int((meets & ~is_kept).sum())} tets that meet the sphere were discarded")
    worst = r[~is_kept].min() - R
    check(worst > 0, f"cells {cells}: a discarded sample lies inside the sphere ({worst})")
    # The exact nearest point of the 50 closest discarded tets, beyond sampling.
    closest = np.argsort(r.min(axis=1) + np.where(is_kept, np.inf, 0))[:50]
    exact = min(min_distance_to_origin(P[t]) for t in closest)
    check(exact > R, f"cells {cells}: a discarded tet comes within {exact} of the centre (R={R})")
    print(f"cells {cells}: {len(keys)} tets, {(~is_kept).sum()} discarded, {meets.sum()} meet the "
          f"sphere; nearest discarded point is {(exact - R) / h:.2f} voxels outside it")
cmtest.finish()
