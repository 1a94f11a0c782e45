# SPDX-License-Identifier: BSD-3-Clause
"""Independent structural checks of a red-green lattice mesh, from points,
cells and the hierarchy arrays (LatticeCoordinates, RefinementLevel, RedGreen,
GreenParent) alone: no quality array of CrystalMesh's is trusted."""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import meshcheck

EDGES = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
FACES = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]


def arrays(g):
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
    tets = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
    cd = g.GetCellData()
    return dict(
        pts=pts, tets=tets,
        lc=vtk_to_numpy(g.GetPointData().GetArray("LatticeCoordinates")).astype(np.int64),
        level=vtk_to_numpy(cd.GetArray("RefinementLevel")).astype(int),
        green=vtk_to_numpy(cd.GetArray("RedGreen")).astype(bool),
        family=vtk_to_numpy(cd.GetArray("GreenParent")).astype(np.int64))


def red_quality(a):
    """Worst deviation of red tets from the BCC tet: (aspect - sqrt2, |dihedral - {60, 90}|)."""
    red = a["tets"][~a["green"]]
    _, _, aspect, dihedral = meshcheck.quality(a["pts"], red)
    dev_aspect = np.abs(aspect - np.sqrt(2)).max() if len(red) else 0.0
    d = np.sort(dihedral, axis=1)
    # a BCC tet's six dihedral angles: four of 60 degrees and two of 90
    expect = np.array([60, 60, 60, 60, 90, 90], float)
    dev_dihedral = np.abs(d - expect).max() if len(red) else 0.0
    return dev_aspect, dev_dihedral, len(red)


def green_quality(a):
    green = a["tets"][a["green"]]
    if not len(green):
        return 0.0, 0
    _, _, aspect, _ = meshcheck.quality(a["pts"], green)
    return float(aspect.max()), len(green)


def green_patterns(a):
    """Classify every green family; returns (counts per pattern, list of bad family ids)."""
    counts = {"edge": 0, "face": 0, "opposite": 0}
    bad = []
    lc = a["lc"]
    idx = np.nonzero(a["green"])[0]
    order = np.argsort(a["family"][idx], kind="stable")
    idx = idx[order]
    fam = a["family"][idx]
    starts = np.r_[0, np.nonzero(np.diff(fam))[0] + 1, len(fam)]
    for s, e in zip(starts[:-1], starts[1:]):
        cells = idx[s:e]
        nodes = {tuple(lc[p]) for t in a["tets"][cells] for p in t}
        pts = np.array(sorted(nodes))
        # corners: nodes that are no midpoint of two others
        mids = set()
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                m = pts[i] + pts[j]
                if not (m % 2).any():
                    mids.add(tuple(m // 2))
        corners = [p for p in map(tuple, pts) if p not in mids]
        midpoints = [p for p in map(tuple, pts) if p in mids]
        if len(corners) != 4:
            bad.append(int(fam[s]))
            continue
        C = np.array(corners)
        marked = set()
        for k, (i, j) in enumerate(EDGES):
            if tuple((C[i] + C[j]) // 2) in set(midpoints) and not ((C[i] + C[j]) % 2).any():
                marked.add(k)
        n = len(cells)
        if len(marked) != len(midpoints):
            bad.append(int(fam[s]))
        elif len(marked) == 1 and n == 2:
            counts["edge"] += 1
        elif len(marked) == 2 and n == 4 and marked in ({0, 5}, {1, 4}, {2, 3}):
            counts["opposite"] += 1
        elif len(marked) == 3 and n == 4 and marked in ({0, 1, 3}, {0, 2, 4}, {1, 2, 5}, {3, 4, 5}):
            counts["face"] += 1
        else:
            bad.append(int(fam[s]))
    return counts, bad


def level_jumps(a):
    """Largest |level difference| between face-adjacent tets."""
    tets, level = a["tets"], a["level"]
    faces = np.sort(tets[:, FACES].reshape(-1, 3), axis=1)
    owner = np.repeat(np.arange(len(tets)), 4)
    order = np.lexsort(faces.T[::-1])
    f, o = faces[order], owner[order]
    same = np.all(f[1:] == f[:-1], axis=1)
    if not same.any():
        return 0
    return int(np.abs(level[o[1:][same]] - level[o[:-1][same]]).max())
