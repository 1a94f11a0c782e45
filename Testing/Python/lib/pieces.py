# SPDX-License-Identifier: BSD-3-Clause
"""A mesh in pieces (.pvtu) against the mesh in one file (.vtu), item by item.

Each piece is read alone, as a user would open it in ParaView; the pieces
are then merged by their GlobalIds (points and cells; ghost cells, which
ParaView's writer asks for, left out), checking on the way
that they make one mesh: every global id present, every point owned by
exactly one piece (vtkGhostType), a point held by several pieces the same in
each. The merged mesh is compared with the one-file mesh bit for bit: the
points, the tets, every point and cell array (but the two the pieces add)
and the field data (but the wall times, and the means summed in thread
order, which must agree to 1e-12 relative as in scripts/identical_outputs.py).
"""
import os
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

ADDED = {"GlobalIds", "vtkGhostType"}  # what a piece adds to the mesh's arrays
# What two runs of the same mesh may differ in (scripts/identical_outputs.py
# uses these too). Field arrays that are measurements of the run, not of the mesh:
TIMINGS = {"StageSeconds"}
# Field arrays holding a mean summed in thread order (last component, or the only one):
MEANS = {"AspectRatioStats", "MinDihedralAngleStats", "MaxDihedralAngleStats", "VolumeStats",
         "MeshMeanAspectRatio"}
MEAN_TOLERANCE = 1e-12
# Text records, UTF-8 bytes in the .vtu files crystalmesh writes:
TEXTS = {"StageNames", "CompressionMethod", "CompressionStop"}
DUPLICATEPOINT = 1


def same_means(want, got):
    """Two records of a MEANS array (their components in order, the mean
    last): the others equal, the mean within MEAN_TOLERANCE relative."""
    return len(want) == len(got) and all(w == g for w, g in zip(want[:-1], got[:-1])) and \
        abs(want[-1] - got[-1]) <= MEAN_TOLERANCE * max(abs(want[-1]), 1e-300)


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode():
        raise ValueError(f"cannot read {path}")
    return r.GetOutput()


def piece_files(pvtu):
    """The .vtu files a .pvtu names, in piece order."""
    root = ET.parse(pvtu).getroot()
    folder = os.path.dirname(pvtu)
    return [os.path.join(folder, p.get("Source")) for p in root.iter("Piece")]


def values(array):
    """An array's values: numpy for numbers; a text record (a string array,
    or its UTF-8 bytes as crystalmesh writes them) as a tuple of strings."""
    if array.IsA("vtkStringArray"):
        return tuple(array.GetValue(i) for i in range(array.GetNumberOfValues()))
    v = vtk_to_numpy(array)
    if array.IsA("vtkUnsignedCharArray") and array.GetNumberOfComponents() == 1 and \
            array.GetName() in TEXTS:
        return tuple(bytes(v.tolist()).decode().split("\0")[:-1])
    return v


def arrays(data, skip=()):
    return {data.GetAbstractArray(a).GetName(): data.GetAbstractArray(a)
            for a in range(data.GetNumberOfArrays()) if data.GetAbstractArray(a).GetName() not in skip}


def tets_of(grid):
    return vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)


def merge(pvtu, problems):
    """The pieces of `pvtu` as one mesh: (points, tets, point arrays, cell
    arrays, field data of piece 0), with numpy values. Appends to `problems`
    whatever keeps them from being one mesh."""
    pieces = [read_vtu(f) for f in piece_files(pvtu)]
    if not pieces:
        problems.append("the .pvtu names no piece")
        return None
    n_points = 1 + max(int(vtk_to_numpy(p.GetPointData().GetGlobalIds()).max()) for p in pieces)
    n_tets = 1 + max(int(vtk_to_numpy(p.GetCellData().GetGlobalIds()).max()) for p in pieces)
    points = np.full((n_points, 3), np.nan)
    owners = np.zeros(n_points, dtype=int)
    held = np.zeros(n_points, dtype=bool)
    tets = np.full((n_tets, 4), -1, dtype=np.int64)
    cell_seen = np.zeros(n_tets, dtype=int)
    point_arrays, cell_arrays = {}, {}
    for k, piece in enumerate(pieces):
        pd, cd = piece.GetPointData(), piece.GetCellData()
        if pd.GetGlobalIds() is None or cd.GetGlobalIds() is None:
            problems.append(f"piece {k} has no point or cell GlobalIds")
            return None
        if piece.GetNumberOfCells() == 0:
            problems.append(f"piece {k} is empty")
        gid = vtk_to_numpy(pd.GetGlobalIds()).astype(np.int64)
        cid = vtk_to_numpy(cd.GetGlobalIds()).astype(np.int64)
        # Ghost cells (ParaView's writer asks for a ghost level) belong to another piece.
        own = vtk_to_numpy(cd.GetArray("vtkGhostType")) == 0 if cd.GetArray("vtkGhostType") else \
            np.ones(len(cid), dtype=bool)
        ghost = vtk_to_numpy(pd.GetArray("vtkGhostType")) if pd.GetArray("vtkGhostType") else np.zeros(len(gid))
        xyz = vtk_to_numpy(piece.GetPoints().GetData())
        again = held[gid]
        if not np.array_equal(points[gid[again]], xyz[again]):
            problems.append(f"piece {k} places a shared point elsewhere than a lower piece")
        points[gid] = xyz
        held[gid] = True
        owners[gid[ghost != DUPLICATEPOINT]] += 1
        tets[cid[own]] = gid[tets_of(piece)[own]]
        cell_seen[cid[own]] += 1
        for kind, data, store, ids, n in (("point", pd, point_arrays, gid, n_points),
                                          ("cell", cd, cell_arrays, cid[own], n_tets)):
            for name, array in arrays(data, ADDED).items():
                v = vtk_to_numpy(array) if kind == "point" else vtk_to_numpy(array)[own]
                if name not in store:
                    store[name] = np.zeros((n,) + v.shape[1:], dtype=v.dtype)
                elif kind == "point" and not np.array_equal(store[name][ids[again]], v[again]):
                    problems.append(f"piece {k}'s point array {name} differs at a shared point")
                store[name][ids] = v
    if not held.all():
        problems.append(f"{int((~held).sum())} point ids held by no piece")
    if (owners != 1).any():
        problems.append(f"{int((owners != 1).sum())} points not owned by exactly one piece")
    if (cell_seen != 1).any():
        problems.append(f"{int((cell_seen != 1).sum())} tet ids not in exactly one piece")
    return points, tets, point_arrays, cell_arrays, pieces[0].GetFieldData()


def differences(vtu, pvtu, skip_field=()):
    """What differs between the mesh in `vtu` and the one in the pieces of
    `pvtu` (an empty list: the same mesh, bit for bit); field arrays whose
    name starts with one of `skip_field` are not compared."""
    problems = []
    merged = merge(pvtu, problems)
    if merged is None:
        return problems
    points, tets, point_arrays, cell_arrays, field = merged
    whole = read_vtu(vtu)
    if not np.array_equal(vtk_to_numpy(whole.GetPoints().GetData()), points):
        problems.append("the points differ")
    if not np.array_equal(tets_of(whole), tets):
        problems.append("the tets differ")
    for kind, data, got in (("point", whole.GetPointData(), point_arrays),
                            ("cell", whole.GetCellData(), cell_arrays)):
        want = arrays(data)
        if set(want) != set(got):
            problems.append(f"{kind} arrays {sorted(want)} in the file, {sorted(got)} in the pieces")
        for name in set(want) & set(got):
            if not np.array_equal(vtk_to_numpy(want[name]), got[name]):
                problems.append(f"{kind} array {name} differs")
    want, got = arrays(whole.GetFieldData(), TIMINGS), arrays(field, TIMINGS)
    for name in [n for n in set(want) | set(got) if skip_field and n.startswith(tuple(skip_field))]:
        want.pop(name, None)
        got.pop(name, None)
    if set(want) != set(got):
        problems.append(f"field arrays {sorted(set(want) ^ set(got))} in one only")
    for name in set(want) & set(got):
        a, b = values(want[name]), values(got[name])
        if name in MEANS:
            same = a.shape == b.shape and same_means(a.reshape(-1), b.reshape(-1))
        elif isinstance(a, tuple) or isinstance(b, tuple):
            same = a == b
        else:
            same = a.dtype == b.dtype and np.array_equal(a, b)
        if not same:
            problems.append(f"field array {name} differs")
    return problems


def write_merged(pvtu, out):
    """The merged mesh as a .vtu (points and tets only), for the independent meshcheck."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid, VTK_TETRA
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
    problems = []
    points, tets, _, cell_arrays, _ = merge(pvtu, problems)
    grid = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(points, deep=True))
    grid.SetPoints(p)
    cells = vtkCellArray()
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(tets.reshape(-1).astype(np.int64), deep=True))
    grid.SetCells(VTK_TETRA, cells)
    if "Material" in cell_arrays:
        m = numpy_to_vtk(cell_arrays["Material"], deep=True)
        m.SetName("Material")
        grid.GetCellData().AddArray(m)
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(out)
    w.SetInputData(grid)
    w.Write()
    return out
