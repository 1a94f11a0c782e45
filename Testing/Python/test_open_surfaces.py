# SPDX-License-Identifier: BSD-3-Clause
"""Any surface a user brings is meshed, not refused (issue "any surface"):
open, holed, overlapping, flipped, misoriented, nested, with duplicated,
degenerate and non-manifold triangles, unwelded soups, thousands of
pieces, at tiny and huge scales. Each input is made here (Testing/Python/
lib/soups.py, or the shipped bunny with holes cut), meshed by the CLI at
--cells 32 --levels 0, and judged by the independent meshcheck:

- no inverted tet, a manifold conforming boundary, no tet with four
  boundary nodes, no interior edge joining two boundary nodes;
- every dihedral angle within 20-135 degrees, max aspect ratio at most 4;
- the volume within 3% of the winding-number volume: the union's exact
  volume for closed parts, numpy's independent winding-number volume
  (soups.winding_volume_beside) for the cup and the teapots, the closed
  bunny's mesh for the bunny with holes;
- the field data say what was found (holes, parts, orientation), and the
  CLI printed it as a warning, not an error;
- a teapot of open shells (body open at the top, lid, spout and handle
  tubes pushed into the body) is one body;
- the public Newell teapot (open lid, body, spout) and Spot (split at its
  UV seams; welded by position it is closed), as people download them;
- the cup and random soups of boxes and spheres scaled by 1e-6 and 1e6
  give the same mesh, scaled (scaled(), scaled_soup(), scaled_soups()); so does the closed
  bunny, scaled, and far from the origin to a tolerance (scaled_bunny());
- a single open sheet, which has no inside, is refused with a message that
  says so, and nothing is written.

usage: pvpython test_open_surfaces.py [CASE ...]
"""
import math
import os
import sys

import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

import cmtest
import soups
from cmtest import require

SPHERE = 4 / 3 * math.pi


def lens(r, d):
    """The volume two spheres of radius r, centres d apart, share."""
    return math.pi * (4 * r + d) * (2 * r - d) ** 2 / 12


def write(part, name):
    path = os.path.abspath(name + ".vtp")
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(soups.polydata(part))
    w.Write()
    return path


def bunny_part():
    r = cmtest.surface_reader("bunny.ply")
    r.Update()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pd = r.GetOutput()
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    tris = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return pts, tris


def mesh(path, name, cells=32, *extra):
    """Mesh with the CLI; returns (meshcheck report, field data dict, stderr, grid)."""
    out = os.path.abspath(name + ".vtu")
    if os.path.exists(out):
        os.remove(out)
    p = cmtest.run_cli(path, "-o", out, "--cells", cells, "--levels", 0, "--quiet", *extra)
    require(p.returncode == 0, f"crystalmesh failed: {p.stderr.strip()[-500:]}")
    require("error" not in p.stderr.lower(), f"the CLI printed an error: {p.stderr.strip()[-300:]}")
    grid = cmtest.read_vtu(out)
    fd = grid.GetFieldData()
    field = {fd.GetArrayName(i): fd.GetArray(i).GetTuple1(0) for i in range(fd.GetNumberOfArrays())
             if fd.GetArray(i) is not None and fd.GetArray(i).GetNumberOfComponents() == 1}
    return cmtest.meshcheck(out), field, p.stderr, grid


def judge(r, volume, tolerance=0.03):
    for key, want in (("inverted", 0), ("manifold", 1), ("conforming", 1),
                      ("tets_with_4_boundary_nodes", 0), ("interior_edges_joining_boundary_nodes", 0)):
        require(r[key] == want, f"{key} is {r[key]}, want {want}")
    require(r["min_dihedral"] >= 20 and r["max_dihedral"] <= 135,
            f"dihedral angles {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, want within 20-135")
    require(r["max_aspect"] <= 4.0, f"max aspect {r['max_aspect']:.2f}, want at most 4")
    error = r["volume"] / volume - 1
    require(abs(error) <= tolerance, f"volume {r['volume']:.5g} is {100 * error:+.2f}% from {volume:.5g}")
    return f"{r['tets']} tets, dihedral {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, " \
           f"aspect {r['max_aspect']:.2f}, volume {100 * error:+.2f}%"


def winding_volume(part):
    """The reference volume of an open input, measured beside its mesh."""
    return lambda grid: soups.winding_volume_beside(part, grid, 24)[0]


def case(name, part, volume, expect, winding=True):
    """A made input: mesh it, judge it, and check what the field data say
    (`winding`: the winding number gave the sign; welded soups are closed;
    `volume` a number, or a function of the mesh)."""
    def run():
        r, field, stderr, grid = mesh(write(part, name), name)
        reference = volume(grid) if callable(volume) else volume
        for key, test in expect.items():
            require(key in field and test(field[key]), f"{key} is {field.get(key)}")
        require(field.get("SurfaceWindingNumber") == (1 if winding else 0),
                f"signed by the {'winding number' if winding else 'closed surface'}")
        require(not winding or "winding number" in stderr, "the CLI warned what it found")
        return judge(r, reference) + f"; holes {field.get('SurfaceHoles'):.0f}, parts {field.get('SurfaceParts'):.0f}"
    return run


def teapot():
    """The teapot of open shells; and without the relax (--relax-distance 0)
    its spout's and handle's creases squash tets (max aspect 3.65 against
    3.35), which the relax mends."""
    part = soups.teapot_like()
    run = case("teapot_open_shells", part, winding_volume(part),
               {"SurfaceParts": lambda v: v == 4, "SurfaceHoles": lambda v: v >= 4})

    def both():
        figures = run()
        relaxed = cmtest.meshcheck(os.path.abspath("teapot_open_shells.vtu"))
        pinned, _, _, _ = mesh(os.path.abspath("teapot_open_shells.vtp"), "teapot_pinned", 32,
                               "--relax-distance", 0)
        require(pinned["max_aspect"] > relaxed["max_aspect"] + 0.2,
                f"max aspect {pinned['max_aspect']:.2f} without the relax, {relaxed['max_aspect']:.2f} "
                "with it: this input no longer shows the relax at work")
        return figures + f"; without the relax {pinned['min_dihedral']:.1f}-{pinned['max_dihedral']:.1f}, " \
            f"aspect {pinned['max_aspect']:.2f}"
    return both


def public_model(name, holes, parts):
    """A public model as people download it (Data/teapot.obj: the Newell
    teapot's open lid, body and spout; Data/spot.obj: split at its UV
    seams), meshed as it is; its volume against the exact enclosed volume
    (divergence theorem) when it is closed, else numpy's winding-number
    volume measured beside the mesh."""
    def run():
        path = cmtest.data(name)
        reader = cmtest.surface_reader(name)
        reader.Update()
        from vtkmodules.util.numpy_support import vtk_to_numpy
        pd = reader.GetOutput()
        part = (vtk_to_numpy(pd.GetPoints().GetData()).astype(float),
                vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64))
        r, field, stderr, grid = mesh(path, name.split(".")[0])
        require(field.get("SurfaceHoles") == holes and field.get("SurfaceParts") == parts,
                f"found {field.get('SurfaceHoles')} holes and {field.get('SurfaceParts')} parts, "
                f"want {holes} and {parts}")
        if holes == 0:
            p, t = part
            volume = abs(np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum()) / 6
        else:
            volume = winding_volume(part)(grid)
        return judge(r, volume) + f"; {holes} holes, {parts} parts"
    return run


def bunny_with_holes():
    part = bunny_part()
    p = part[0]
    lo, hi = p.min(axis=0), p.max(axis=0)
    base = p[p[:, 1] < lo[1] + 0.04 * (hi[1] - lo[1])]
    rng = np.random.default_rng(3)
    centres = np.vstack([base.mean(axis=0), p[rng.choice(len(p), 3, replace=False)]])
    holed = soups.cut_holes(part, centres, 0.03 * (hi - lo).max())
    holed = (holed[0], holed[1][~np.all(holed[0][holed[1]][:, :, 1] < lo[1] + 0.04 * (hi[1] - lo[1]), axis=1)])

    def run():
        closed, _, _, _ = mesh(cmtest.data("bunny.ply"), "bunny_closed")
        r, field, stderr, _ = mesh(write(holed, "bunny_holes"), "bunny_holes")
        require(field.get("SurfaceHoles", 0) >= 4, f"holes found: {field.get('SurfaceHoles')}")
        require(field.get("FitToSurface") == 0, "over holes the boundary fits the level set")
        require("hole" in stderr, "the CLI warned of the holes")
        return judge(r, closed["volume"]) + f"; {field['SurfaceHoles']:.0f} holes, " \
            f"boundary {field['SurfaceHoleLength']:.3f}"
    return run


def sheet():
    """A flat open sheet has no inside: a clear error, nothing written."""
    p = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    part = (p, np.array([[0, 1, 2], [0, 2, 3]]))
    out = os.path.abspath("sheet.vtu")
    if os.path.exists(out):
        os.remove(out)
    proc = cmtest.run_cli(write(part, "sheet"), "-o", out, "--cells", 16, "--levels", 0, "--quiet")
    require(proc.returncode != 0, "a sheet is refused")
    require("no inside" in proc.stderr, f"the message says why: {proc.stderr.strip()[-300:]}")
    require(not os.path.exists(out), "nothing is written")
    return proc.stderr.strip().splitlines()[-1][:160]


def require_same_mesh(label, scaled, at_one, size):
    """`scaled` = (report, points scaled back, connectivity) has the tets of
    `at_one` on the same nodes, each within 1e-9 of `size` of where it is
    there; returns how far the farthest is."""
    (r, p, c), (r1, p1, c1) = scaled, at_one
    require(p.shape == p1.shape and np.array_equal(c, c1),
            f"at {label}: {r['tets']} tets on {len(p)} nodes, at 1: {r1['tets']} on {len(p1)}"
            + ("" if p.shape != p1.shape else ", not the same tets"))
    moved = np.linalg.norm(p - p1, axis=1).max() / size
    require(moved < 1e-9, f"at {label} a node is {moved:.2e} of the size from where it is at 1")
    return moved


def same_mesh_scaled(part, name, cells, *extra):
    """`part` at 1e-6 and 1e6 gives the mesh it gives at 1, scaled: the same
    tets on the same nodes, each node where it is at scale 1 to within 1e-9
    of the size (double rounding)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    runs = {}
    for scale in (1.0, 1e-6, 1e6):
        label = f"{name}_scaled_{scale:g}"
        r, field, _, grid = mesh(write((part[0] * scale, part[1]), label), label, cells, *extra)
        runs[scale] = (r, vtk_to_numpy(grid.GetPoints().GetData()) / scale,
                       vtk_to_numpy(grid.GetCells().GetConnectivityArray()))
    size = np.ptp(part[0], axis=0).max()
    worst = max(require_same_mesh(f"{scale:g}", runs[scale], runs[1.0], size) for scale in (1e-6, 1e6))
    return f"{runs[1.0][0]['tets']} tets, the same at 1e-6 and 1e6, nodes within {worst:.1e} of the size"


def scaled():
    """The cup (open: signed by the winding number, fitted with the relax)
    at 1e-6 and 1e6 gives the mesh at scale 1, scaled. The level set is
    computed in voxels and kept in double, and the mend takes a change only
    if it is better by more than rounding, so no choice depends on the
    scale."""
    return same_mesh_scaled(soups.cylinder_cup(), "cup", 16)


def scaled_soup():
    """So does random soup 9 of the fuzz test (boxes and spheres, two
    parts), at --cells 32: nodes beside a box's flat face tie in depth, and
    the selection used to break the tie by rounding (130,102 tets selected
    at 1, 130,113 at 3)."""
    return same_mesh_scaled(soups.random_soup(9)[0], "soup9", 32)


def scaled_soups():
    """And soups 6 and 7 at the defaults (--cells 16 --levels 1), whose axis-
    aligned boxes put nodes in mirror-image stars: with the stages in world
    units their trial positions tied, rounding broke the ties differently at
    each scale, and every scale gave other tets (72,715 tets at 1 and 72,809
    at 3 for soup 6 at stop 43). The mesher now meshes a surface in its
    scale-free frame (crystalmesh::SurfaceFrame), the same coordinates bit
    for bit at every scale."""
    return "; ".join(f"soup {seed}: " + same_mesh_scaled(soups.random_soup(seed)[0], f"soup{seed}", 16,
                                                          "--levels", 1) for seed in (6, 7))


def scaled_bunny():
    """The shipped bunny (closed, 70 thousand small triangles) scaled by 1e-6
    and 1e6 gives the same tets on the same nodes as at 1, each node within
    1e-9 of the size of where it is there; moved 1e6 from the origin, where
    a coordinate keeps only about 1e-10 of the size, every figure is within
    rounding of it (tet counts within 0.5%, angles within 1 degree), and the
    boundary fits. Until stop 39 OpenVDB's closest point on a
    triangle, which treats corners within 1e-7 (absolute or relative) as
    one, took every triangle at 1e-6 or 1e6 away for a point or a segment,
    and the surface's points were floats, which round the far bunny to
    1/16: 2.6 and 1.4 degrees, aspect 36 and 70, and no fit."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pts, tris = bunny_part()
    size = np.ptp(pts, axis=0).max()
    runs = {}
    for label, forward, back in (("1", 1.0, 0.0), ("1e-06", 1e-6, 0.0), ("1e+06", 1e6, 0.0), ("far", 1.0, 1e6)):
        name = f"bunny_scaled_{label}"
        r, field, _, grid = mesh(write((pts * forward + back, tris), name), name, 16)
        judge(r, r["volume"])
        require(field.get("BoundaryFits") == 1, f"at {label} the boundary does not fit the surface")
        runs[label] = (r, (vtk_to_numpy(grid.GetPoints().GetData()) - back) / forward,
                       vtk_to_numpy(grid.GetCells().GetConnectivityArray()))
    for label in ("1e-06", "1e+06"):
        require_same_mesh(label, runs[label], runs["1"], size)
    r1, r = runs["1"][0], runs["far"][0]
    require(abs(r["tets"] / r1["tets"] - 1) <= 0.005, f"far: {r['tets']} tets, at 1: {r1['tets']}")
    volume = r["volume"] / r1["volume"] - 1
    require(abs(volume) < 1e-3, f"far: the volume differs by {100 * volume:+.3f}%")
    for key, tolerance in (("min_dihedral", 1.0), ("max_dihedral", 1.0), ("max_aspect", 0.1)):
        require(abs(r[key] - r1[key]) <= tolerance, f"far: {key} is {r[key]:.2f}, at 1 {r1[key]:.2f}")
    return "; ".join(f"{k}: {v[0]['tets']} tets, {v[0]['min_dihedral']:.1f}-{v[0]['max_dihedral']:.1f}, "
                     f"aspect {v[0]['max_aspect']:.2f}" for k, v in runs.items()) + f" (size {size:.2f})"


def cases():
    rng = np.random.default_rng(11)
    one = soups.sphere(radius=0.5)
    # (At 0.5 the two spheres' grids share points on the circle where they
    # meet, equal to 5.6e-17: the mesher's frame rounds them to one, which
    # joins the spheres into one part. Overlapping parts are the case here.)
    d = 0.55
    misoriented = soups.sphere(radius=0.5)
    flips = rng.random(len(misoriented[1])) < 0.3
    misoriented[1][flips] = misoriented[1][flips][:, [0, 2, 1]]
    dup = soups.sphere(radius=0.5)
    extra = dup[1][rng.choice(len(dup[1]), 100)]
    degenerate = np.column_stack([dup[1][:20, 0], dup[1][:20, 0], dup[1][:20, 1]])
    fin_pts = np.vstack([dup[0], [[0.9, 0, 0.3]]])
    fin = np.array([[dup[1][0, 0], dup[1][0, 1], len(dup[0])]])
    pieces = [soups.box((0.9 * i, 0.9 * j, 0.9 * k), (0.9 * i + 1, 0.9 * j + 1, 0.9 * k + 1))
              for i in range(12) for j in range(12) for k in range(12)]
    side = 0.9 * 11 + 1
    cup = soups.cylinder_cup()
    yield "bunny_holes", bunny_with_holes()
    yield "cup", case("cup", cup, winding_volume(cup), {"SurfaceHoles": lambda v: v == 1})
    yield "overlapping", case("overlapping", soups.join(one, soups.sphere((d, 0, 0), 0.5)),
                              2 * SPHERE / 8 - lens(0.5, d), {"SurfaceParts": lambda v: v == 2})
    yield "flipped_part", case("flipped_part", soups.join(one, soups.flip(soups.sphere((1.5, 0, 0), 0.5))),
                               2 * SPHERE / 8, {"SurfaceParts": lambda v: v == 2})
    yield "misoriented", case("misoriented", misoriented, SPHERE / 8,
                              {"SurfaceFlippedTriangles": lambda v: v > 0})
    yield "nested_hollow", case("nested_hollow", soups.join(soups.sphere(radius=1.0),
                                                            soups.flip(soups.sphere(radius=0.5))),
                                SPHERE * (1 - 0.125), {"SurfaceParts": lambda v: v == 2})
    yield "duplicated_degenerate_nonmanifold", case(
        "duplicated_degenerate_nonmanifold", (fin_pts, np.vstack([dup[1], extra, degenerate, fin])),
        SPHERE / 8, {"SurfaceDroppedTriangles": lambda v: v >= 100})
    yield "soup_welded", case("soup_welded", soups.unweld(one), SPHERE / 8,
                              {"SurfaceParts": lambda v: v == 1}, winding=False)
    yield "soup_gaps", case("soup_gaps", soups.unweld(one, 1e-4, rng), SPHERE / 8,
                            {"SurfaceHoles": lambda v: v > 100})
    yield "many_pieces", case("many_pieces", soups.join(*pieces), side ** 3,
                              {"SurfaceParts": lambda v: v == 1728})
    yield "teapot_open_shells", teapot()
    yield "newell_teapot", public_model("teapot.obj", 6, 3)
    yield "spot_uv_seams", public_model("spot.obj", 0, 1)
    yield "scaled", scaled
    yield "scaled_soup", scaled_soup
    yield "scaled_soups", scaled_soups
    yield "scaled_bunny", scaled_bunny
    yield "sheet_refused", sheet


wanted = set(sys.argv[1:])
for name, run in cases():
    if not wanted or name in wanted:
        cmtest.run_case(name, run, watchdog_s=600)
cmtest.finish()
