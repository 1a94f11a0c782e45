# SPDX-License-Identifier: BSD-3-Clause
"""Every solver writer's output, read back by an independent reader.

The reader is meshio from PyPI, in the virtual environment that
scripts/setup-venv.sh makes (CRYSTALMESH_MESHIO_PYTHON, set by ctest): a
subprocess reads each file with meshio and dumps what it found as JSON
(lib/meshio_dump.py). meshio reads no TetGen .face file and no Abaqus
*SURFACE, so for those two this test parses those few lines itself; every
point, tet, node set and element set still comes from meshio.

For every file the test requires, against the mesh that was written:
  - the same number of points and exactly the same coordinates (the writers
    write the shortest text that reads back to the same double), matched
    one to one (Gmsh lists the boundary nodes first);
  - the same tets, corner for corner, in the same order (index base removed);
  - the same set of boundary triangles as the test computes from the tets
    alone (faces used once), no triangle twice, each wound outward: its
    normal points away from the fourth node of the tet it belongs to;
  - the tags: Gmsh physical groups "volume" (tets) and "boundary"
    (triangles); Medit refs; TetGen markers; Abaqus Volume, BoundaryNodes and
    the surface Boundary (element faces S1..S4, turned into triangles with
    Abaqus's C3D4 face table), and boundary node sets equal to the corners
    of the boundary triangles.

Meshes: the bunny through the CLI (--cells 8 --levels 1) for every extension,
compared with the same run's .vtu as VTK reads it; that .vtu itself read
by meshio (every point, tet and array; its text records are UTF-8 bytes, since
meshio stops at VTK's String arrays, the control); a small hand-made grid (float points, one
inverted tet) through the writer classes from pvpython; the mesher's output
through ParaView's File > Save Data (paraview.simple.SaveData picks the
plugin's writer by extension). Negative controls: corrupted copies of good
files must be caught by the same comparison. Bad input (non-tet cells, an
empty mesh, no file name, an unwritable path, a wrong data type, no input, a
non-conforming mesh, a degenerate tet, a NaN point) must give an error event
naming the problem, Write() == 0 and no file, for every writer; and the CLI
must refuse an unknown output extension, listing the supported ones.
"""
import json
import os
import re
import subprocess

import cmtest
from cmtest import require
from solver_files import (ABAQUS_FACES, DUMP, MESHIO_PYTHON, abaqus_surfaces, blocks_of, cells_of,
                          meshio_read, tetgen_faces)

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkPoints, VTK_FLOAT
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, vtkPolyData,
                                            vtkUnstructuredGrid)

from crystalmesh import (vtkAbaqusMeshWriter, vtkGmshMeshWriter, vtkMeditMeshWriter,
                         vtkTetGenMeshWriter)

WRITERS = {"msh": vtkGmshMeshWriter, "mesh": vtkMeditMeshWriter, "node": vtkTetGenMeshWriter,
           "inp": vtkAbaqusMeshWriter}
WORK = os.getcwd()


# ---------------------------------------------------------------------------
# The reference: what was written, and its boundary computed here from the tets.
# ---------------------------------------------------------------------------
class Reference:
    def __init__(self, grid):
        self.points = [tuple(grid.GetPoint(i)) for i in range(grid.GetNumberOfPoints())]
        self.tets = []
        for c in range(grid.GetNumberOfCells()):
            ids = grid.GetCell(c).GetPointIds()
            self.tets.append(tuple(ids.GetId(k) for k in range(ids.GetNumberOfIds())))
        # Faces used once, each with the tet it belongs to and that tet's
        # fourth node.
        uses = {}
        for t, tet in enumerate(self.tets):
            for k in range(4):
                face = tuple(sorted(tet[:k] + tet[k + 1:]))
                uses.setdefault(face, []).append((t, tet[k], k))
        self.boundary = {f: u[0] for f, u in uses.items() if len(u) == 1}
        self.boundary_nodes = {n for f in self.boundary for n in f}


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def side(a, b, c, d):
    """(b - a) x (c - a) . (d - a)"""
    u, v, w = sub(b, a), sub(c, a), sub(d, a)
    return ((u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1]
            + (u[0] * v[1] - u[1] * v[0]) * w[2])


# ---------------------------------------------------------------------------
# Reading back
# ---------------------------------------------------------------------------
def boundary_in_file(fmt, path, dump):
    """The boundary triangles a file carries, in its node numbering, and the
    problems found with its tags. Orientation is the file's (Abaqus: None,
    its surface is element faces, oriented by the element)."""
    problems = []
    if fmt == "msh":
        names = dump["field_data"]
        if names.get("volume") != [1, 3] or names.get("boundary") != [2, 2]:
            problems.append(f"physical names {names} (want volume = [1, 3], boundary = [2, 2])")
        tri_blocks, tet_blocks = blocks_of(dump, "triangle"), blocks_of(dump, "tetra")
        sets = dump["cell_sets"]
        for name, wanted in (("boundary", tri_blocks), ("volume", tet_blocks)):
            got = [i for i, s in enumerate(sets.get(name, [])) if s]
            if got != wanted:
                problems.append(f"physical group {name} holds blocks {got}, want {wanted}")
        phys = dump["cell_data"].get("gmsh:physical", [])
        for i in tri_blocks:
            if set(phys[i]) != {2}:
                problems.append(f"triangle block {i} has physical tags {set(phys[i])}")
        for i in tet_blocks:
            if set(phys[i]) != {1}:
                problems.append(f"tet block {i} has physical tags {set(phys[i])}")
        # Boundary nodes are classified on the surface entity (dimension 2).
        flags = [1 if dim == 2 else 0 for dim, _ in dump["point_data"]["gmsh:dim_tags"]]
        return cells_of(dump, "triangle"), flags, problems
    if fmt == "mesh":
        refs = dump["cell_data"]["medit:ref"]
        for i, b in enumerate(dump["blocks"]):
            if set(refs[i]) != {1}:
                problems.append(f"{b['type']} refs {sorted(set(refs[i]))[:5]}, want all 1")
        return cells_of(dump, "triangle"), dump["point_data"]["medit:ref"], problems
    if fmt == "node":
        faces, markers = tetgen_faces(path)
        if set(markers) != {1}:
            problems.append(f".face boundary markers {sorted(set(markers))[:5]}, want all 1")
        return faces, dump["point_data"].get("tetgen:ref"), problems
    if fmt == "inp":
        tets = cells_of(dump, "tetra")
        sets = dump["cell_sets"]
        volume = sets.get("Volume", [[]])[0]
        if sorted(volume) != list(range(len(tets))):
            problems.append(f"element set Volume holds {len(volume)} of {len(tets)} tets")
        surfaces = abaqus_surfaces(path)
        if list(surfaces) != ["Boundary"]:
            problems.append(f"surfaces {list(surfaces)}, want ['Boundary']")
        triangles = []
        for elset, number in surfaces.get("Boundary", []):
            for t in sets.get(elset, [[]])[0]:
                tet = tets[t]
                triangles.append(tuple(tet[k] for k in ABAQUS_FACES[number]))
        flags = [0] * len(dump["points"])
        for n in dump["point_sets"].get("BoundaryNodes", []):
            flags[n] = 1
        if "BoundaryNodes" not in dump["point_sets"]:
            problems.append("no node set BoundaryNodes")
        return triangles, flags, problems + ["__unoriented__"]
    raise ValueError(fmt)


def compare(fmt, path, ref, dump=None):
    """Every difference between the file read back and the reference, as a
    list of problems (empty when the file is right)."""
    dump = dump or meshio_read(path)
    problems = []
    points = [tuple(p) for p in dump["points"]]
    if len(points) != len(ref.points):
        return [f"{len(points)} points read, {len(ref.points)} written"]
    # Match read points to written ones by their exact coordinates.
    index = {p: i for i, p in enumerate(ref.points)}
    if len(index) != len(ref.points):
        return ["the reference has coincident points; cannot match by coordinates"]
    perm = [index.get(p, -1) for p in points]
    unmatched = [k for k, i in enumerate(perm) if i < 0]
    if unmatched:
        k = unmatched[0]
        nearest = min(ref.points, key=lambda q: sum((a - b) ** 2 for a, b in zip(q, points[k])))
        dev = max(abs(a - b) for a, b in zip(nearest, points[k]))
        return [f"{len(unmatched)} points read back differ from every written point "
                f"(first: read {points[k]}, nearest written {nearest}, off by {dev:.3g})"]
    if sorted(perm) != list(range(len(ref.points))):
        return ["two points read back are the same written point"]
    # Tets: corner for corner, in order.
    tets = [tuple(perm[n] for n in t) for t in cells_of(dump, "tetra")]
    if len(tets) != len(ref.tets):
        problems.append(f"{len(tets)} tets read, {len(ref.tets)} written")
    else:
        bad = [t for t in range(len(tets)) if tets[t] != ref.tets[t]]
        if bad:
            problems.append(f"{len(bad)} tets differ (first: tet {bad[0]} read {tets[bad[0]]}, "
                            f"written {ref.tets[bad[0]]})")
    # Boundary triangles and tags.
    triangles, node_flags, tag_problems = boundary_in_file(fmt, path, dump)
    oriented = "__unoriented__" not in tag_problems
    problems += [p for p in tag_problems if p != "__unoriented__"]
    triangles = [tuple(perm[n] for n in t) for t in triangles]
    keys = [tuple(sorted(t)) for t in triangles]
    if len(set(keys)) != len(keys):
        problems.append(f"{len(keys) - len(set(keys))} boundary triangles appear twice")
    got, want = set(keys), set(ref.boundary)
    if got != want:
        extra, missing = got - want, want - got
        problems.append(f"boundary triangles: {len(got)} in the file, {len(want)} faces used once; "
                        f"{len(extra)} not on the boundary (e.g. {sorted(extra)[:2]}), "
                        f"{len(missing)} missing (e.g. {sorted(missing)[:2]})")
    if oriented:
        inward = 0
        for tri, key in zip(triangles, keys):
            if key in ref.boundary:
                d = ref.boundary[key][1]
                if not side(*(ref.points[n] for n in tri), ref.points[d]) < 0:
                    inward += 1
        if inward:
            problems.append(f"{inward} of {len(triangles)} boundary triangles do not point away "
                            "from their tet's fourth node")
    if node_flags is not None:
        flagged = {perm[k] for k, v in enumerate(node_flags) if v == 1}
        others = {v for v in node_flags} - {0, 1}
        if flagged != ref.boundary_nodes or others:
            problems.append(f"boundary node markers: {len(flagged)} nodes marked, "
                            f"{len(ref.boundary_nodes)} corners of boundary faces"
                            + (f", unexpected values {sorted(others)}" if others else ""))
    return problems


def check_file(fmt, path, ref):
    problems = compare(fmt, path, ref)
    require(not problems, f"{os.path.basename(path)}: " + "; ".join(problems))
    return (f"{len(ref.points)} points, {len(ref.tets)} tets, {len(ref.boundary)} boundary "
            "triangles read back by meshio")


# ---------------------------------------------------------------------------
# Meshes
# ---------------------------------------------------------------------------
_bunny = {}


def bunny_reference():
    if "ref" not in _bunny:
        out = os.path.join(WORK, "bunny.vtu")
        p = cmtest.run_cli(cmtest.data("bunny.ply"), "--cells", 8, "--levels", 1, "-o", out,
                           "--quiet")
        require(p.returncode == 0, f"crystalmesh -o bunny.vtu failed: {p.stderr.strip()}")
        _bunny["grid"] = cmtest.read_vtu(out)
        _bunny["ref"] = Reference(_bunny["grid"])
    return _bunny["ref"]


def small_grid():
    """A 2 x 2 x 2 block of cubes, each cut into 6 tets around its diagonal,
    float points at non-round positions, one tet inverted (two corners
    swapped): the boundary is 48 triangles and must still come out outward."""
    points = vtkPoints()
    points.SetDataType(VTK_FLOAT)
    ids = {}
    for k in range(3):
        for j in range(3):
            for i in range(3):
                ids[i, j, k] = points.InsertNextPoint(0.1 + i / 3.0, -0.7 + j * 0.45,
                                                      1e3 + k * 0.3)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    # Kuhn's 6 tets of the unit cube along the 0-7 diagonal.
    paths = [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)]
    corner = lambda i, j, k, c: ids[i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)]
    count = 0
    for k in range(2):
        for j in range(2):
            for i in range(2):
                for a, c in paths:
                    tet = [corner(i, j, k, 0), corner(i, j, k, a), corner(i, j, k, c),
                           corner(i, j, k, 7)]
                    p = [points.GetPoint(n) for n in tet]
                    if side(*p) < 0:
                        tet[1], tet[2] = tet[2], tet[1]
                    if count == 5:  # one inverted tet
                        tet[1], tet[2] = tet[2], tet[1]
                    grid.InsertNextCell(VTK_TETRA, 4, tet)
                    count += 1
    return grid


# ---------------------------------------------------------------------------
# Cases
# ---------------------------------------------------------------------------
def case_cli(fmt):
    def case():
        ref = bunny_reference()
        out = os.path.join(WORK, "bunny." + fmt)
        p = cmtest.run_cli(cmtest.data("bunny.ply"), "--cells", 8, "--levels", 1, "-o", out)
        require(p.returncode == 0, f"crystalmesh -o {out} exited {p.returncode}: "
                f"{p.stderr.strip()[-800:]}")
        last = p.stderr.strip().splitlines()[-1]
        require(f"{len(ref.boundary)} boundary faces" in last,
                f"the CLI's last line does not say {len(ref.boundary)} boundary faces: {last!r}")
        if fmt == "node":
            for ext in (".ele", ".face"):
                require(os.path.isfile(os.path.join(WORK, "bunny" + ext)), f"no bunny{ext}")
        return check_file(fmt, out, ref)
    return case


def case_cli_vtu():
    """The CLI's .vtu read by meshio: every point, tet and array as VTK reads
    them, and the text records (StageNames, CompressionMethod) as UTF-8 bytes
    that decode to what the run did. Control: the same grid written by a plain
    vtkXMLUnstructuredGridWriter, with its String arrays, is refused by meshio."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    ref = bunny_reference()
    grid = _bunny["grid"]
    dump = meshio_read(os.path.join(WORK, "bunny.vtu"))
    require([tuple(p) for p in dump["points"]] == ref.points, "meshio's points differ from VTK's")
    require(cells_of(dump, "tetra") == ref.tets, "meshio's tets differ from VTK's")
    for kind, data, found in (("point", grid.GetPointData(), dump["point_data"]),
                              ("cell", grid.GetCellData(), None)):
        for k in range(data.GetNumberOfArrays()):
            name = data.GetArrayName(k)
            want = vtk_to_numpy(data.GetArray(k)).tolist()
            got = found.get(name) if found is not None else (dump["cell_data"].get(name) or [None])[0]
            require(got == want, f"meshio's {kind} array {name} differs from VTK's")
    fd = grid.GetFieldData()
    texts = {}
    for k in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(k)
        name = a.GetName()
        require(name in dump["field_data"], f"meshio has no field array {name}")
        got = np.array(dump["field_data"][name]).ravel()
        want = vtk_to_numpy(a).ravel()
        require(got.shape == want.shape and np.array_equal(got, want),
                f"meshio's field array {name} differs from VTK's")
        if a.GetDataTypeAsString() == "unsigned char":
            texts[name] = bytes(got.astype(np.uint8).tolist()).decode().split("\0")[:-1]
    stages = texts.get("StageNames")
    require(stages is not None and len(stages) == fd.GetArray("StageSeconds").GetNumberOfTuples(),
            f"StageNames decodes to {stages}, want one name per StageSeconds")
    require(stages[-1] == "compress" and set(stages) <= {"level set", "lattice", "refine", "select",
                                                         "compress"},
            f"StageNames decodes to {stages}")
    require(texts.get("CompressionMethod") == ["Optimization"],
            f"CompressionMethod decodes to {texts.get('CompressionMethod')}")
    # The control: String arrays as VTK writes them stop meshio.
    plain = os.path.join(WORK, "plain_strings.vtu")
    from vtkmodules.vtkCommonCore import vtkStringArray
    s = vtkStringArray()
    s.SetName("StageNames")
    s.InsertNextValue("compress")
    copy = vtkUnstructuredGrid()
    copy.ShallowCopy(grid)
    copy.GetFieldData().AddArray(s)
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(plain)
    w.SetInputData(copy)
    w.Write()
    p = subprocess.run([MESHIO_PYTHON, DUMP, plain, plain + ".json"], capture_output=True, text=True,
                       timeout=300)
    require(p.returncode != 0 and "String" in p.stdout + p.stderr,
            f"control: meshio read String arrays (exit {p.returncode}): {p.stderr.strip()[-300:]}")
    return (f"{len(ref.points)} points, {len(ref.tets)} tets, every array; StageNames {stages}, "
            f"CompressionMethod {texts['CompressionMethod']}; control refused")


def case_classes(fmt):
    def case():
        grid = small_grid()
        ref = Reference(grid)
        require(len(ref.boundary) == 48, f"the test grid has {len(ref.boundary)} boundary faces")
        w = WRITERS[fmt]()
        out = os.path.join(WORK, "small." + fmt)
        w.SetFileName(out)
        w.SetInputData(grid)
        require(w.Write() == 1, f"{w.GetClassName()}.Write() failed")
        require(w.GetNumberOfBoundaryFaces() == 48 and w.GetNumberOfBoundaryNodes() == 26,
                f"{w.GetClassName()} reports {w.GetNumberOfBoundaryFaces()} faces, "
                f"{w.GetNumberOfBoundaryNodes()} nodes (want 48, 26)")
        # Float points written as doubles read back as the same floats.
        return check_file(fmt, out, ref)
    return case


def case_paraview_save_data():
    from paraview import simple as pv
    from paraview import servermanager as sm
    pv.LoadPlugin(cmtest.PLUGIN, remote=False)
    bunny = pv.PLYReader(FileNames=[cmtest.data("bunny.ply")])
    mesh = pv.CrystallineMesher(Input=bunny, NumberOfCells=6, Levels=0)
    mesh.UpdatePipeline()
    grid = sm.Fetch(mesh)
    ref = Reference(grid)
    written = []
    for fmt, proxy in (("msh", "GmshMeshWriter"), ("mesh", "MeditMeshWriter"),
                       ("node", "TetGenMeshWriter"), ("inp", "AbaqusMeshWriter")):
        out = os.path.join(WORK, "paraview." + fmt)
        writer = pv.CreateWriter(out, mesh)
        require(writer is not None and writer.GetXMLName() == proxy,
                f"File > Save Data picks {writer.GetXMLName() if writer else None} for .{fmt}, "
                f"want {proxy}")
        writer.UpdatePipeline()
        del writer
        require(os.path.isfile(out), f"Save Data wrote no {out}")
        problems = compare(fmt, out, ref)
        require(not problems, f"{out}: " + "; ".join(problems))
        written.append(fmt)
    # SaveData, the call File > Save Data makes, to one of them.
    pv.SaveData(os.path.join(WORK, "savedata.msh"), proxy=mesh)
    problems = compare("msh", os.path.join(WORK, "savedata.msh"), ref)
    require(not problems, "SaveData .msh: " + "; ".join(problems))
    return f"{', '.join(written)} and SaveData(.msh) of a {len(ref.tets)}-tet mesh read back"


def corrupt(src, dst, edit):
    with open(src) as f:
        lines = f.read().split("\n")
    edit(lines)
    with open(dst, "w") as f:
        f.write("\n".join(lines))


def section_start(lines, header):
    return lines.index(header) + 2  # header, count, then the data


def case_negative_controls():
    """The comparison catches a flipped triangle, a wrong triangle, a moved
    point, a face filed under the wrong Abaqus face number and a wrong tag."""
    ref = bunny_reference()
    good = {fmt: os.path.join(WORK, "bunny." + fmt) for fmt in ("mesh", "inp", "msh")}
    for fmt, path in good.items():
        require(os.path.isfile(path), f"{path} missing (its CLI case failed?)")
    caught = []

    def expect(name, fmt, path, pattern):
        problems = compare(fmt, path, ref)
        require(any(re.search(pattern, p) for p in problems),
                f"{name}: the comparison did not catch it (problems: {problems})")
        caught.append(name)

    def flip(lines):
        i = section_start(lines, "Triangles")
        a, b, c, r = lines[i].split()
        lines[i] = " ".join((a, c, b, r))
    corrupt(good["mesh"], "flipped.mesh", flip)
    expect("flipped triangle", "mesh", "flipped.mesh", "do not point away")

    def wrong_node(lines):
        i = section_start(lines, "Triangles")
        a, b, c, r = lines[i].split()
        lines[i] = " ".join((a, b, str(int(c) % len(ref.points) + 1), r))
    corrupt(good["mesh"], "wrong.mesh", wrong_node)
    expect("wrong triangle", "mesh", "wrong.mesh", "not on the boundary")

    def moved(lines):
        i = section_start(lines, "Vertices")
        x, y, z, r = lines[i].split()
        lines[i] = " ".join((repr(float(x) + 1e-9), y, z, r))
    corrupt(good["mesh"], "moved.mesh", moved)
    expect("moved point", "mesh", "moved.mesh", "differ from every written point")

    def ref_tag(lines):
        i = section_start(lines, "Tetrahedra")
        lines[i] = " ".join(lines[i].split()[:4] + ["7"])
    corrupt(good["mesh"], "tag.mesh", ref_tag)
    expect("wrong Medit ref", "mesh", "tag.mesh", "refs")

    def refile(lines):
        # Move the first element of Boundary_S1 to Boundary_S2.
        s1 = lines.index("*ELSET, ELSET=Boundary_S1") + 1
        s2 = lines.index("*ELSET, ELSET=Boundary_S2") + 1
        ids = [v.strip() for v in lines[s1].split(",")]
        lines[s1] = ", ".join(ids[1:])
        lines[s2] = ids[0] + ", " + lines[s2]
    corrupt(good["inp"], "refiled.inp", refile)
    expect("Abaqus face number", "inp", "refiled.inp", "boundary triangles:")

    def swap_tet(lines):
        i = lines.index("*ELEMENT, TYPE=C3D4, ELSET=Volume") + 1
        e, a, b, c, d = [v.strip() for v in lines[i].split(",")]
        lines[i] = ", ".join((e, b, a, c, d))
    corrupt(good["inp"], "swapped.inp", swap_tet)
    expect("tet corners swapped", "inp", "swapped.inp", "tets differ")

    def no_group(lines):
        lines[lines.index('2 2 "boundary"')] = '2 2 "walls"'
    corrupt(good["msh"], "renamed.msh", no_group)
    expect("Gmsh group renamed", "msh", "renamed.msh", "physical")
    return ", ".join(caught) + " caught"


# ---- Bad input -------------------------------------------------------------
def watch_errors(obj):
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(o, e, message):
        errors.append(message)
    obj.AddObserver("ErrorEvent", on_error)
    obj.GetExecutive().AddObserver("ErrorEvent", on_error)
    return errors, on_error


def hex_grid(with_tets=False):
    grid = small_grid() if with_tets else vtkUnstructuredGrid()
    if not with_tets:
        pts = vtkPoints()
        grid.SetPoints(pts)
    pts = grid.GetPoints()
    base = pts.GetNumberOfPoints()
    for c in range(8):
        pts.InsertNextPoint(5 + (c & 1), 5 + ((c >> 1) & 1), 5 + ((c >> 2) & 1))
    grid.InsertNextCell(VTK_HEXAHEDRON, 8, [base + i for i in (0, 1, 3, 2, 4, 5, 7, 6)])
    return grid


def tet_grid(points, tets):
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    for t in tets:
        grid.InsertNextCell(VTK_TETRA, 4, t)
    return grid


BAD_INPUTS = [
    ("hexahedron", lambda: hex_grid(), "x", ["vtkHexahedron", "VTK_TETRA", "tetrahedralize"]),
    ("tets and a hexahedron", lambda: hex_grid(True), "x",
     ["cell 48", "vtkHexahedron", "VTK_TETRA"]),
    ("empty mesh", lambda: vtkUnstructuredGrid(), "x", ["empty", "0 points"]),
    ("no file name", small_grid, None, ["no file name", "SetFileName"]),
    ("unwritable path", small_grid, "/nonexistent_dir/sub/x",
     ["cannot write", "/nonexistent_dir/sub/x", "No such file or directory"]),
    ("polydata input", lambda: vtkPolyData(), "x", ["vtkPolyData", "vtkUnstructuredGrid"]),
    ("no input", None, "x", ["no input", "SetInputConnection"]),
    ("three tets on one face",
     lambda: tet_grid([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -1), (1, 1, 1)],
                      [(0, 1, 2, 3), (0, 2, 1, 4), (0, 1, 2, 5)]), "x",
     ["not conforming", "3 tets"]),
    ("degenerate tet", lambda: tet_grid([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2, 1)]), "x",
     ["twice", "degenerate"]),
    ("NaN point", lambda: tet_grid([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, float("nan"))],
                                   [(0, 1, 2, 3)]), "x", ["non-finite", "point 3"]),
]


def case_bad_input(name, make, stem, keywords):
    def case():
        seen = []
        for fmt, cls in WRITERS.items():
            w = cls()
            out = None
            if stem is not None:
                out = (stem if stem.startswith("/") else os.path.join(WORK, "bad_" + stem)) + "." + fmt
                for ext in ("", ".ele", ".face"):
                    if os.path.exists(out + ext):
                        os.remove(out + ext)
                w.SetFileName(out)
            if make is not None:
                w.SetInputData(make())
            errors, _keep = watch_errors(w)
            ok = w.Write()
            message = " ".join(errors)
            require(ok == 0, f"{cls.__name__}: Write() returned {ok} for {name}")
            require(errors, f"{cls.__name__}: no error event for {name}")
            missing = [k for k in keywords if k.lower() not in message.lower()]
            require(not missing, f"{cls.__name__}: the message lacks {missing}: {message!r}")
            if out:
                stem_out = out[:-len(".node")] if fmt == "node" else out
                for path in ((stem_out + ".node", stem_out + ".ele", stem_out + ".face")
                             if fmt == "node" else (out,)):
                    require(not os.path.exists(path), f"{cls.__name__} wrote {path} for {name}")
            seen.append(re.sub(r"^.*?\): ", "", errors[0].strip().splitlines()[-1])[:150])
        return f"refused by all 4 writers, e.g. {seen[0]!r}"
    return case


def case_cli_bad_output():
    out = os.path.join(WORK, "bunny.stl")
    p = cmtest.run_cli(cmtest.data("bunny.ply"), "--cells", 4, "-o", out)
    last = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
    require(p.returncode == 2, f"-o bunny.stl exited {p.returncode}, want 2: {p.stderr!r}")
    for k in ("unknown output format", "bunny.stl", ".vtu", ".msh", ".mesh", ".node", ".inp"):
        require(k in last, f"-o bunny.stl: {k!r} not in {last!r}")
    require(not os.path.exists(out), "wrote bunny.stl anyway")
    out = "/nonexistent_dir/bunny.msh"
    p = cmtest.run_cli(cmtest.data("bunny.ply"), "--cells", 4, "-o", out, "--quiet")
    last = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
    require(p.returncode == 2 and "cannot write" in last and out in last,
            f"-o {out} exited {p.returncode}: {last!r}")
    help_text = cmtest.run_cli("--help").stdout
    for k in (".msh", ".mesh", ".node", ".inp", "Gmsh 4.1", "Abaqus"):
        require(k in help_text, f"--help does not mention {k}")
    return f"{last!r}; --help lists the formats"


def main():
    print("meshio python:", MESHIO_PYTHON, flush=True)
    for fmt in ("msh", "mesh", "node", "inp"):
        cmtest.run_case(f"cli .{fmt}", case_cli(fmt))
    cmtest.run_case("cli .vtu", case_cli_vtu)
    for fmt in ("msh", "mesh", "node", "inp"):
        cmtest.run_case(f"class {WRITERS[fmt].__name__}", case_classes(fmt))
    cmtest.run_case("paraview Save Data", case_paraview_save_data)
    cmtest.run_case("negative controls", case_negative_controls)
    for name, make, stem, keywords in BAD_INPUTS:
        cmtest.run_case(f"bad input: {name}", case_bad_input(name, make, stem, keywords))
    cmtest.run_case("cli bad output", case_cli_bad_output)
    cmtest.finish()


main()
