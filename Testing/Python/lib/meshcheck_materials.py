#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Materials mode of meshcheck (issue 16), beside the copy of the shared
checker (meshcheck.py, kept identical to shared/): checks a mesh of several
materials from its points, its cells and the cell array that names each
tet's material, nothing else the mesher wrote.

    pvpython meshcheck_materials.py MESH.vtu [--material-array Material]
        [--levelset LEVELSET.vti] [--json OUT.json] [--require 'k<=v' ...]

It reports, besides meshcheck's figures for the whole body:

- per material (key prefix m<label>_): tets, volume, meshcheck's topology
  of the material's own sub-mesh (manifold, non-manifold boundary vertices,
  the literal rules), and the faults by the patch rule (below);
- conformity of the interfaces: every boundary triangle of a material is
  either a triangle of exactly one other material's boundary or on the
  outside (a triangle shared by three tets or more is an overlap); hanging
  nodes; gaps: the outer boundary encloses the sum of the tets' volumes and
  has no cavity;
- tets_on_one_junction: tets with a face whose three nodes lie on one
  junction curve (share three regions, the outside counting as one) or an
  edge whose two ends lie on one junction point (share four): such a tet
  spans a junction flat and compression would crush it;
- interface_nodes_<k>: how many nodes k materials meet at (the outside not
  counted), and whether the mesh's InterfaceNode array agrees;
- with --levelset (an image with MaterialLabels and MaterialPhi_<label>
  arrays), how far each interface node lies from its interfaces: for a
  node of materials a and b, |phi_a - phi_b| / |grad(phi_a - phi_b)|; for a
  node on the outside, |phi| / |grad phi| of the body (the smallest phi);
  a junction node takes its worst pair (interface_max_distance).

The patch rule. The paper's rules on each material's boundary, taken
literally (no tet with four nodes on its material's boundary, no interior
edge joining two of them), cannot hold where an interface meets the outer
boundary on a lattice: a tet there has three nodes on the outside and its
fourth on the interface. A material's boundary is made of patches, one for
each neighbour across it (another material or the outside); the rule is
kept per patch: no tet has its four nodes on one patch of its material's
boundary, no interior edge of a material joins two nodes of one patch,
except edges whose two ends are on the outer boundary, which the body's own
check already covers. Documentation/materials.md has the reasons."""
import argparse
import json
import sys

import numpy as np

import meshcheck as mc

OUTSIDE = -(2 ** 31)


def face_table(tets, material):
    """Every tet face with its sorted key, owning tet and the material across
    (OUTSIDE on the body's boundary); the count of tets per face."""
    faces = tets[:, mc.TET_FACES].reshape(-1, 3)
    key = np.sort(faces, axis=1)
    owner = np.repeat(np.arange(len(tets)), 4)
    uf, inv, count = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inv = inv.reshape(-1)
    # the other tet of each shared face
    order = np.argsort(inv, kind="stable")
    across = np.full(len(faces), OUTSIDE, np.int64)
    si = inv[order]
    pair = np.nonzero(si[1:] == si[:-1])[0]
    a, b = order[pair], order[pair + 1]
    across[a] = material[owner[b]]
    across[b] = material[owner[a]]
    return key, owner, across, count[inv]


def patch_faults(tets, material, key, owner, across, npts, on_body):
    """Per material: tets with four nodes on one patch and interior edges with
    both ends on one patch (both ends on the body's boundary excepted)."""
    out = {}
    mine = material[owner]
    boundary = across != mine
    for m in np.unique(material):
        sel = boundary & (mine == m)
        # node -> set of patches (what is across), as (node, patch) pairs
        f = key[sel]
        pa = np.repeat(across[sel], 3)
        pairs = np.unique(np.stack([f.reshape(-1), pa], 1), axis=0)
        patches = {}
        for v, p in pairs:
            patches.setdefault(int(v), set()).add(int(p))
        mt = tets[material == m]
        four = 0
        for t in mt:
            s = patches.get(int(t[0]))
            if not s:
                continue
            for v in t[1:]:
                s = s & patches.get(int(v), set())
                if not s:
                    break
            four += 1 if s else 0
        edges = np.unique(np.sort(mt[:, mc.TET_EDGES].reshape(-1, 2), axis=1), axis=0)
        bedges = np.unique(np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [0, 2]]]), axis=1), axis=0)
        k = lambda E: E[:, 0].astype(np.int64) * (npts + 1) + E[:, 1]
        interior = edges[~np.isin(k(edges), k(bedges))]
        bad = 0
        for u, w in interior:
            if on_body[u] and on_body[w]:
                continue
            if patches.get(int(u), set()) & patches.get(int(w), set()):
                bad += 1
        out[int(m)] = (four, bad)
    return out


def read_levelset(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import vtkmodules.all as vtk
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    labels = img.GetFieldData().GetArray("MaterialLabels")
    if labels is None:
        raise SystemExit(f"meshcheck_materials: {path} has no MaterialLabels field array")
    dims = img.GetDimensions()
    phis = {}
    for i in range(labels.GetNumberOfTuples()):
        lab = int(labels.GetComponent(i, 0))
        a = img.GetPointData().GetArray(f"MaterialPhi_{lab}")
        if a is None:
            raise SystemExit(f"meshcheck_materials: {path} has no MaterialPhi_{lab}")
        phis[lab] = vtk_to_numpy(a).astype(float).reshape(dims[2], dims[1], dims[0])
    return np.array(img.GetOrigin()), np.array(img.GetSpacing()), phis


def trilinear(grid, origin, spacing, x):
    """grid indexed [k, j, i]; values at points x (n, 3), clamped to the box."""
    shape = np.array(grid.shape[::-1])
    u = np.clip((x - origin) / spacing, 0, shape - 1 - 1e-9)
    i0 = np.floor(u).astype(int)
    t = u - i0
    out = np.zeros(len(x))
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                w = (np.where(dx, t[:, 0], 1 - t[:, 0]) * np.where(dy, t[:, 1], 1 - t[:, 1]) *
                     np.where(dz, t[:, 2], 1 - t[:, 2]))
                out += w * grid[i0[:, 2] + dz, i0[:, 1] + dy, i0[:, 0] + dx]
    return out


def distance(field, origin, spacing, x):
    """|f| / |grad f| at x: the distance to f's zero set, to first order."""
    g = np.gradient(field, spacing[2], spacing[1], spacing[0])
    grad = np.stack([trilinear(g[2], origin, spacing, x), trilinear(g[1], origin, spacing, x),
                     trilinear(g[0], origin, spacing, x)], 1)
    return np.abs(trilinear(field, origin, spacing, x)) / np.maximum(np.linalg.norm(grad, axis=1), 1e-12)


def check(g, material_array="Material", levelset=None):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pts, tets, non_tets = mc.grid_arrays(g)
    arr = g.GetCellData().GetArray(material_array)
    if arr is None:
        raise SystemExit(f"meshcheck_materials: the mesh has no cell array {material_array}")
    material = vtk_to_numpy(arr).astype(np.int64).reshape(-1)
    if non_tets:
        raise SystemExit("meshcheck_materials: the mesh has cells other than tetrahedra")
    vol, elen, aspect, dihedral = mc.quality(pts, tets)
    npts = len(pts)
    rep = dict(tets=int(len(tets)), materials=int(len(np.unique(material))))
    body, bfaces, bverts = mc.topology(pts, tets, vol)
    rep.update({"body_" + k: v for k, v in body.items()})
    rep["inverted"] = int(min((vol > 0).sum(), (vol < 0).sum()) + (vol == 0).sum())
    rep["min_dihedral"], rep["max_dihedral"] = float(dihedral.min()), float(dihedral.max())
    rep["max_aspect"] = float(aspect[np.isfinite(aspect)].max())
    on_body = np.zeros(npts, bool)
    on_body[bverts] = True

    key, owner, across, count = face_table(tets, material)
    rep["overlapping_faces"] = int((count > 2).sum())
    # Gaps: the outer boundary encloses exactly the tets (an inner gap would
    # be a cavity of the body's boundary, or lower the tets' volume).
    enclosed = mc.enclosed_volume(pts, bfaces) if len(bfaces) else 0.0
    total = float(np.abs(vol).sum())
    rep["volume"] = total
    rep["gap_volume_fraction"] = abs(abs(enclosed) - total) / total
    rep["cavities"] = body["cavity_boundary_components"]

    faults = patch_faults(tets, material, key, owner, across, npts, on_body)
    manifold_all, four_all, bad_all = 1, 0, 0
    for m in np.unique(material):
        sel = material == m
        mt = tets[sel]
        topo, _, _ = mc.topology(pts, mt, vol[sel])
        p = f"m{m}_"
        rep[p + "tets"] = int(sel.sum())
        rep[p + "volume"] = float(np.abs(vol[sel]).sum())
        rep[p + "min_dihedral"] = float(dihedral[sel].min())
        rep[p + "max_dihedral"] = float(dihedral[sel].max())
        rep[p + "max_aspect"] = float(aspect[sel][np.isfinite(aspect[sel])].max())
        for k in ("manifold", "nonmanifold_boundary_vertices", "faces_shared_by_more_than_2",
                  "boundary_edges_not_shared_by_2_faces", "tets_with_4_boundary_nodes",
                  "interior_edges_joining_boundary_nodes", "boundary_components"):
            rep[p + k] = topo[k]
        four, bad = faults[int(m)]
        rep[p + "tets_with_4_nodes_on_one_patch"] = four
        rep[p + "interior_edges_on_one_patch"] = bad
        manifold_all &= topo["manifold"]
        four_all += four
        bad_all += bad
    rep["materials_manifold"] = int(manifold_all)
    rep["tets_with_4_nodes_on_one_patch"] = four_all
    rep["interior_edges_on_one_patch"] = bad_all
    rep["conforming"] = int(body["conforming"] and rep["overlapping_faces"] == 0)

    # The materials meeting at each node, the outside counting as one.
    meets = np.unique(np.concatenate([np.stack([tets.reshape(-1), np.repeat(material, 4)], 1),
                                      np.stack([bverts, np.full(len(bverts), OUTSIDE)], 1)]), axis=0)
    count_at = np.bincount(meets[:, 0], minlength=npts)
    materials_at = np.bincount(meets[meets[:, 1] != OUTSIDE, 0], minlength=npts)
    for k in range(2, 6):
        rep[f"interface_nodes_{k}"] = int((materials_at == k).sum())
    # The junction rule: no tet face with its three nodes on one junction
    # curve (three regions or more in common, the outside counting as one),
    # no tet edge with its two ends on one junction point (four or more).
    labs = np.unique(material)
    if len(labs) <= 63:
        bit = {int(l): np.uint64(1) << np.uint64(i) for i, l in enumerate(labs)}
        bit[OUTSIDE] = np.uint64(1) << np.uint64(63)
        regions = np.zeros(npts, np.uint64)
        for v, m in meets:
            regions[v] |= bit[int(m)]

        def popcount(x):
            x = x.copy()
            c = np.zeros(x.shape, np.int64)
            while x.any():
                c += (x & np.uint64(1)).astype(np.int64)
                x >>= np.uint64(1)
            return c
        r = regions[tets]
        faces = np.stack([r[:, f[0]] & r[:, f[1]] & r[:, f[2]] for f in mc.TET_FACES], 1)
        edges = np.stack([r[:, e[0]] & r[:, e[1]] for e in mc.TET_EDGES], 1)
        bad = (popcount(faces) >= 3).any(axis=1) | (popcount(edges) >= 4).any(axis=1)
        rep["tets_on_one_junction"] = int(bad.sum())
    ours = g.GetPointData().GetArray("InterfaceNode")
    if ours is not None:
        rep["interface_node_array_disagrees"] = int((vtk_to_numpy(ours).astype(int) != materials_at).sum())
    if levelset:
        origin, spacing, phis = levelset
        missing = set(np.unique(material).tolist()) - set(phis)
        if missing:
            raise SystemExit(f"meshcheck_materials: the level set has no material {sorted(missing)}")
        worst = np.zeros(npts)
        nodes_of = {}
        for v, m in meets[count_at[meets[:, 0]] >= 2]:
            nodes_of.setdefault(int(m), []).append(int(v))
        labs = sorted(phis)
        body_phi = np.min(np.stack([phis[l] for l in labs]), axis=0)
        sets = {m: np.array(v) for m, v in nodes_of.items()}
        for m, vs in sets.items():
            if m == OUTSIDE:
                worst[vs] = np.maximum(worst[vs], distance(body_phi, origin, spacing, pts[vs]))
                continue
            for n_, vs2 in sets.items():
                if n_ == OUTSIDE or n_ <= m:
                    continue
                both = np.intersect1d(vs, vs2)
                if len(both):
                    d = distance((phis[m] - phis[n_]) / 2, origin, spacing, pts[both])
                    worst[both] = np.maximum(worst[both], d)
        iface = count_at >= 2
        rep["interface_max_distance"] = float(worst[iface].max()) if iface.any() else 0.0
        rep["interface_mean_distance"] = float(worst[iface].mean()) if iface.any() else 0.0
    return rep


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh")
    ap.add_argument("--material-array", default="Material")
    ap.add_argument("--levelset", help="level-set image (.vti) with MaterialPhi_<label> arrays")
    ap.add_argument("--json")
    ap.add_argument("--require", action="append", default=[])
    args = ap.parse_args(argv)
    rep = check(mc.read_grid(args.mesh), args.material_array,
                read_levelset(args.levelset) if args.levelset else None)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rep, f, indent=1, sort_keys=True)
    width = max(len(k) for k in rep)
    for k in sorted(rep):
        v = rep[k]
        print(f"{k:<{width}}  {v:.6g}" if isinstance(v, float) else f"{k:<{width}}  {v}")
    failed = mc.check_requirements(rep, args.require)
    for f in failed:
        print(f"FAILED: {f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
