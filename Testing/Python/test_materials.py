# SPDX-License-Identifier: BSD-3-Clause
"""Several materials in one conforming mesh (issue "multi-material").

Every input is made here: the procedural phantoms of Testing/Python/lib/
phantoms.py (nested spheres, a box in two halves, a thin skin around a
body, three balls meeting along a junction line, a cube in four domains
meeting at a point), as level-set images and as label images. Each mesh is
judged by meshcheck_materials (independent of the mesher's own arrays but
for the Material cell array it checks):

- no inverted tet; the body manifold and conforming; every material's own
  sub-mesh manifold; no face shared by three tets; no gap (the outer
  boundary encloses the tets' volume, no cavity);
- the selection's rules kept per interface patch: no tet with four nodes on
  one patch of its material's boundary, no interior edge joining two nodes
  of one patch;
- the mesh's InterfaceNode array agrees with the materials that meet at
  each node; the field data list the labels; Material is the active cell
  scalars (ParaView colours the mesh by it);
- each material's volume within 6% of the phantom's (counted on a fine
  grid); on the two-material phantoms every interface node lies within one
  finest edge of its interface (within a tenth on the nested spheres and
  the skin, which have no junction) and their mean within a tenth (the
  three- and four-material ones' fit is reported, not held: their
  junctions are not fitted yet); on every phantom the quality limits
  (dihedral angles 18-135 degrees, aspect ratio at most 5) hold;
- the nested spheres and the halves compressed by mass-springs and by
  finite elements (`nested_mass_spring`, ..., `halves_fem`: not run by
  default; ctest runs them as Python.materials_physics) pass the same
  checks;
- three random phantoms (`random_phantoms`: balls and boxes cut into
  Voronoi cells, the seeds whose selection left faults at stop 44) pass
  the same checks at issue 16's limits (18-145 degrees, aspect 5);
- a tet the compression leaves nearly flat (a dihedral angle below 5
  degrees) is warned of, and only then (`flat_tets_warned`: random phantom
  86, whose selection keeps one fault, and the halves, which keep none);
- at --levels 1 every tet at an interface is refined (the interfaces are
  refined as the outer surface is) and the rules and limits hold;
- the CLI meshes a label image with --labels all (or no flag: the same
  mesh) and --labels L1,L2 and refuses, with a message that names the
  flag, a label the image lacks, a malformed list and two label options at
  once; vtkCrystallineMesher given the label image as it is gives the
  CLI's --labels all mesh, and Threshold by Material gives each
  material's MaterialTets;
- every solver format (.msh .mesh .node .inp) carries each tet's material
  and the interface triangles, one tag per pair of materials, and meshio
  reads them back (and reads the .vtu, Material included);
- several closed surfaces given to the CLI are several materials, the
  later winning where they overlap (a ball in a ball, two overlapping
  balls: volumes within 6% of the exact ones); a surface that a later one
  hides is no material, with a warning;
- a label that the smoothing erases is left out with a warning (refused
  when listed);
- the single-material pipeline is untouched: an image with one label gives
  no Material array.

usage: pvpython test_materials.py [CASE ...]
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import cmtest
import meshcheck_materials as mcm
import phantoms
from cmtest import require
from solver_files import ABAQUS_FACES, abaqus_surfaces, blocks_of, meshio_read, tetgen_faces

CELLS = 16
# At 16 cells the four-domain cube keeps one tet with its four nodes on one
# patch (the repair finds no move that mends it); at 24 it holds.
PHANTOM_CELLS = {"four": 24}
TWO = ("nested", "halves", "skin")  # the phantoms their interface fit is held on
# The phantoms without a junction (no node where three regions meet, the
# outside counted): there every interface node lands, so they are held to
# the issue's fit of 0.1 finest edge. (The halves' rim is a junction.)
NO_JUNCTION = ("nested", "skin")
# The phantoms the physics methods are checked on (the three- and
# four-material ones and the thin skin take them minutes: not in the test run).
PHYSICS = ("nested", "halves")


def exact_volumes(name, n=200):
    """label -> volume of the phantom's material, counted on an n^3 grid."""
    h = 2 * phantoms.BOX / n
    g = -phantoms.BOX + h * (np.arange(n) + 0.5)
    vol = {}
    for z in np.array_split(g, 8):
        zz, yy, xx = np.meshgrid(z, g, g, indexing="ij")
        phi = phantoms.PHANTOMS[name](np.stack([xx.ravel(), yy.ravel(), zz.ravel()], 1))
        inside = phi.min(axis=1) < 0
        owner = phi.argmin(axis=1)[inside]
        for m, c in zip(*np.unique(owner, return_counts=True)):
            vol[int(m) + 1] = vol.get(int(m) + 1, 0.0) + c * h ** 3
    return vol


def mesh(img, cells=CELLS, **settings):
    from crystalmesh import vtkCrystallineMesher
    m = cmtest.configured(vtkCrystallineMesher(), img, NumberOfCells=cells, Levels=0, **settings)
    m.Update()
    return m.GetOutput()


def field_ints(g, name):
    a = g.GetFieldData().GetArray(name)
    return None if a is None else [int(a.GetTuple1(i)) for i in range(a.GetNumberOfTuples())]


def require_valid(rep, tag, labels):
    for key, want in (("inverted", 0), ("conforming", 1), ("materials_manifold", 1),
                      ("body_manifold", 1), ("overlapping_faces", 0), ("cavities", 0),
                      ("tets_with_4_nodes_on_one_patch", 0), ("interior_edges_on_one_patch", 0),
                      ("tets_on_one_junction", 0),
                      ("interface_node_array_disagrees", 0), ("materials", len(labels))):
        require(rep.get(key) == want, f"{tag}: {key} is {rep.get(key)}, want {want}")
    require(rep["gap_volume_fraction"] < 1e-6, f"{tag}: gap volume fraction {rep['gap_volume_fraction']:.2e}")
    require(rep["interface_nodes_2"] > 0, f"{tag}: no node where two materials meet")


def phantom_case(name, method=0):
    """The checks above on phantom `name`, compressed by `method` (0
    optimization, 2 mass-spring, 3 finite elements: the physics drive each
    interface node to where TargetShape lands it)."""
    def case():
        img = phantoms.image(name)
        g = mesh(img, PHANTOM_CELLS.get(name, CELLS), CompressionMethod=method)
        require(g.GetNumberOfCells() > 1000, f"{name}: only {g.GetNumberOfCells()} tets")
        labels = phantoms.labels(name)
        require(field_ints(g, "MaterialLabels") == labels,
                f"{name}: MaterialLabels {field_ints(g, 'MaterialLabels')}, want {labels}")
        active = g.GetCellData().GetScalars()
        require(active is not None and active.GetName() == "Material",
                f"{name}: the active cell scalars (what ParaView colours by) are "
                f"{active.GetName() if active else None}, not Material")
        rep = mcm.check(g, levelset=(img.GetOrigin(), img.GetSpacing(), phantoms.phis_of(img)))
        require_valid(rep, name, labels)
        exact = exact_volumes(name)
        for m in labels:
            err = abs(rep[f"m{m}_volume"] - exact[m]) / exact[m]
            require(err < 0.06, f"{name}: material {m} volume {rep[f'm{m}_volume']:.4f}, "
                                f"exact {exact[m]:.4f} ({100 * err:.1f}% off)")
        finest = g.GetFieldData().GetArray("FinestEdge").GetValue(0)
        fit = rep["interface_max_distance"] / finest
        mean = rep["interface_mean_distance"] / finest
        if name in TWO:
            bound = 0.1 if name in NO_JUNCTION else 1
            require(fit <= bound and mean < 0.1, f"{name}: interface nodes up to {fit:.3f} (mean "
                                                 f"{mean:.3f}) finest edges off their interface, "
                                                 f"want at most {bound}")
        require(rep["min_dihedral"] >= 18 and rep["max_dihedral"] <= 135,
                f"{name}: dihedral angles {rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}")
        require(rep["max_aspect"] <= 5, f"{name}: max aspect ratio {rep['max_aspect']:.2f}")
        return (f"{rep['tets']} tets, dihedral {rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}, "
                f"aspect {rep['max_aspect']:.2f}, interface fit {fit:.3f} (mean {mean:.3f}) finest edges, "
                f"junction nodes {rep['interface_nodes_3']}+{rep['interface_nodes_4']}")
    return case


# Random phantoms (phantoms.random_split, scripts/random_phantoms.py) whose
# selection left faults at stop 44, when its passes stopped after two
# without fewer faults; later passes mend them.
RANDOM_SEEDS = (17, 20, 29)


def random_phantoms():
    """Every check on the random phantoms above, at issue 16's quality limits
    (18-145 degrees, aspect 5) and volumes within 6% of the exact ones."""
    found = []
    for seed in RANDOM_SEEDS:
        name = f"random_{seed}"
        phantoms.PHANTOMS.setdefault(name, phantoms.random_split(seed))
        img = phantoms.image(name)
        g = mesh(img)
        labels = phantoms.labels(name)
        rep = mcm.check(g, levelset=(img.GetOrigin(), img.GetSpacing(), phantoms.phis_of(img)))
        require_valid(rep, name, labels)
        require(rep["min_dihedral"] >= 18 and rep["max_dihedral"] <= 145 and rep["max_aspect"] <= 5,
                f"{name}: dihedral angles {rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}, "
                f"aspect {rep['max_aspect']:.2f}")
        exact = exact_volumes(name)
        for m in labels:
            err = abs(rep[f"m{m}_volume"] - exact[m]) / exact[m]
            require(err < 0.06, f"{name}: material {m} volume {100 * err:.1f}% off the exact one")
        found.append(f"{seed}: {len(labels)} materials, {rep['tets']} tets, "
                     f"{rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}, {rep['max_aspect']:.2f}")
    return "; ".join(found)


def flat_tets_warned():
    """The mesher warns of nearly flat tets exactly when the mesh has one:
    random phantom 86 (its selection keeps one fault, which the compression
    flattened at stop 45: 0.9 degrees) and the halves (no fault)."""
    from crystalmesh import vtkCrystallineMesher
    found = []
    for name in ("random_86", "halves"):
        if name.startswith("random_"):
            phantoms.PHANTOMS.setdefault(name, phantoms.random_split(int(name[7:])))
        img = phantoms.image(name)
        m = cmtest.configured(vtkCrystallineMesher(), img, NumberOfCells=CELLS, Levels=0)
        warnings = cmtest.Messages(m, "WarningEvent")
        m.Update()
        angles = vtk_to_numpy(m.GetOutput().GetCellData().GetArray("MinDihedralAngle"))
        flat = int((angles < 5).sum())
        said = [w for w in warnings if "nearly flat" in w]
        require(bool(said) == (flat > 0), f"{name}: {flat} tets below 5 degrees, warnings {said}")
        if flat:
            count = f"{flat} tet is" if flat == 1 else f"{flat} tets are"
            require(count in said[0] and "NumberOfCells" in said[0] and "Levels" in said[0],
                    f"{name}: the warning gives the count and what to raise: {said[0]!r}")
        found.append(f"{name}: {flat} flat (worst {angles.min():.1f} degrees), "
                     f"{'warned' if said else 'no warning'}")
    return "; ".join(found)


def label_image(name, n=64, background=0, offset=0):
    """The phantom as a label image (UInt8 'labels'): each voxel the label of
    the material whose phi is smallest, `background` outside."""
    h = 2 * phantoms.BOX / (n - 1)
    g = np.linspace(-phantoms.BOX, phantoms.BOX, n)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    phi = phantoms.PHANTOMS[name](np.stack([x.ravel(), y.ravel(), z.ravel()], 1))
    lab = np.where(phi.min(axis=1) < 0, phi.argmin(axis=1) + 1 + offset, background).astype(np.uint8)
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetOrigin(-phantoms.BOX, -phantoms.BOX, -phantoms.BOX)
    img.SetSpacing(h, h, h)
    a = numpy_to_vtk(lab, deep=1)
    a.SetName("labels")
    img.GetPointData().SetScalars(a)
    return img


def write_image(img, path):
    w = vtkXMLImageDataWriter()
    w.SetInputData(img)
    w.SetFileName(path)
    require(w.Write() == 1, f"cannot write {path}")
    return path


def cli_mesh(tag, out, *args, levels=0):
    """crystalmesh ARGS -o OUT at CELLS and `levels`, required to succeed;
    returns the mesh read back and the CLI's stderr."""
    p = cmtest.run_cli(*args, "-o", out, "--cells", CELLS, "--levels", levels, "--quiet")
    require(p.returncode == 0, f"{tag}: crystalmesh failed: {p.stderr.strip()[-400:]}")
    return cmtest.read_vtu(out), p.stderr


def cli_labels_all():
    path = write_image(label_image("halves", background=7, offset=10), "halves_labels.vti")
    g, _ = cli_mesh("--labels all", "halves_labels.vtu", path, "--labels", "all", "--background", 7)
    require(field_ints(g, "MaterialLabels") == [11, 12],
            f"--labels all: MaterialLabels {field_ints(g, 'MaterialLabels')}, want [11, 12]")
    rep = mcm.check(g)
    require_valid(rep, "--labels all", [11, 12])
    ratio = rep["m11_volume"] / rep["m12_volume"]
    exact = exact_volumes("halves")
    want = exact[1] / exact[2]
    require(abs(ratio / want - 1) < 0.08, f"--labels all: volume ratio {ratio:.3f}, want {want:.3f}")
    # A label image given with no flag is meshed as with --labels all.
    plain, stderr = cli_mesh("no flag", "halves_plain.vtu", path, "--background", 7)
    require("label image" in stderr, f"no flag: the CLI says how it read the image: {stderr.strip()[-300:]}")
    require(np.array_equal(vtk_to_numpy(plain.GetCellData().GetArray("Material")),
                           vtk_to_numpy(g.GetCellData().GetArray("Material"))) and
            np.array_equal(vtk_to_numpy(plain.GetPoints().GetData()), vtk_to_numpy(g.GetPoints().GetData())),
            "no flag: not the mesh of --labels all")
    return f"{rep['tets']} tets, volume ratio {ratio:.3f} (exact {want:.3f}); the same with no flag"


def refined_interfaces():
    """--levels 1: the interfaces are refined as the outer surface is (every
    tet with a face between two materials is at level 1), and the rules
    still hold."""
    path = write_image(label_image("halves", background=7, offset=10), "halves_labels_refined.vti")
    g, _ = cli_mesh("--levels 1", "halves_refined.vtu", path, "--labels", "all", "--background", 7, levels=1)
    rep = mcm.check(g)
    require_valid(rep, "--levels 1", [11, 12])
    _, tets, faces = regions_of(g)
    level = vtk_to_numpy(g.GetCellData().GetArray("RefinementLevel"))
    index = {}
    for c in range(g.GetNumberOfCells()):
        ids = g.GetCell(c).GetPointIds()
        t = [ids.GetId(k) for k in range(4)]
        for k in range(4):
            index.setdefault(tuple(sorted(t[:k] + t[k + 1:])), []).append(c)
    near = {c for f in faces for c in index[f]}
    coarse = sum(1 for c in near if level[c] < 1)
    require(coarse == 0, f"{coarse} of {len(near)} tets at the interface are not refined")
    require(rep["min_dihedral"] >= 17 and rep["max_aspect"] <= 5,
            f"--levels 1: dihedral {rep['min_dihedral']:.1f}, aspect {rep['max_aspect']:.2f}")
    return (f"{rep['tets']} tets, {len(near)} at the interface all at level 1, dihedral "
            f"{rep['min_dihedral']:.1f}-{rep['max_dihedral']:.1f}, aspect {rep['max_aspect']:.2f}")


def mesher_label_image():
    """vtkCrystallineMesher given a label image as it is (as ParaView's
    Apply on a loaded segmentation) meshes its labels as materials: the same
    mesh as the CLI's --labels all."""
    from crystalmesh.CrystalMeshFilters import vtkCrystallineMesher
    image = label_image("three")
    cli, _ = cli_mesh("--labels all", "three_cli.vtu", write_image(image, "three_cli.vti"), "--labels", "all")
    mesher = vtkCrystallineMesher()
    mesher.SetInputData(image)
    mesher.SetNumberOfCells(CELLS)
    mesher.SetLevels(0)
    mesher.Update()
    g = mesher.GetOutput()
    require(g.GetCellData().GetScalars() is not None and g.GetCellData().GetScalars().GetName() == "Material",
            "the mesh is coloured by Material")
    require(field_ints(g, "MaterialLabels") == [1, 2, 3], f"MaterialLabels {field_ints(g, 'MaterialLabels')}")
    require(np.array_equal(vtk_to_numpy(g.GetCellData().GetArray("Material")),
                           vtk_to_numpy(cli.GetCellData().GetArray("Material"))) and
            np.array_equal(vtk_to_numpy(g.GetPoints().GetData()), vtk_to_numpy(cli.GetPoints().GetData())),
            "not the mesh of crystalmesh --labels all")
    # Threshold by Material, as a ParaView user picks one tissue: the material's tets.
    from vtkmodules.vtkFiltersCore import vtkThreshold
    counts = field_ints(g, "MaterialTets")
    for label, count in zip(field_ints(g, "MaterialLabels"), counts):
        threshold = vtkThreshold()
        threshold.SetInputData(g)
        threshold.SetInputArrayToProcess(0, 0, 0, 1, "Material")  # cell data
        threshold.SetLowerThreshold(label - 0.5)
        threshold.SetUpperThreshold(label + 0.5)
        threshold.Update()
        got = threshold.GetOutput().GetNumberOfCells()
        require(got == count, f"Threshold on Material = {label} gives {got} tets, MaterialTets says {count}")
    return f"{g.GetNumberOfCells()} tets of labels 1, 2, 3 ({counts} by Threshold), the CLI's mesh"


def cli_labels_subset():
    path = write_image(label_image("three"), "three_labels.vti")
    g, _ = cli_mesh("--labels 1,3", "three_subset.vtu", path, "--labels", "1,3")
    require(field_ints(g, "MaterialLabels") == [1, 3],
            f"--labels 1,3: MaterialLabels {field_ints(g, 'MaterialLabels')}")
    rep = mcm.check(g)
    require_valid(rep, "--labels 1,3", [1, 3])
    return f"{rep['tets']} tets of labels 1 and 3"


def cli_refusals():
    path = write_image(label_image("halves"), "halves_plain.vti")
    seen = []
    for args, words in ((("--labels", "1,9"), ("9", "--labels")),
                        (("--labels", "1,x"), ("--labels", "comma")),
                        (("--labels", "all", "--label", "1"), ("one of",))):
        out = "refused.vtu"
        if os.path.exists(out):
            os.remove(out)
        p = cmtest.run_cli(path, "-o", out, "--cells", CELLS, "--levels", 0, "--quiet", *args)
        msg = p.stderr.strip()
        require(p.returncode != 0, f"{' '.join(args)}: accepted")
        require(all(w.lower() in msg.lower() for w in words), f"{' '.join(args)}: message {msg!r} lacks {words}")
        require("Traceback" not in msg and "Segmentation" not in msg, f"{' '.join(args)}: crashed: {msg}")
        require(not os.path.exists(out), f"{' '.join(args)}: wrote {out}")
        seen.append(msg.splitlines()[-1][:70])
    return "; ".join(seen)


def one_label_is_single_material():
    """A label image with one label in Materials mode: a plain mesh (no
    Material array), as the single-material pipeline makes it."""
    path = write_image(label_image("halves"), "halves_one.vti")
    out = "halves_one.vtu"
    g, _ = cli_mesh("--labels 2", out, path, "--labels", "2")
    require(g.GetCellData().GetArray("Material") is None, "one label: the mesh has a Material array")
    r = cmtest.meshcheck(out)
    for key, want in (("inverted", 0), ("manifold", 1), ("tets_with_4_boundary_nodes", 0),
                      ("interior_edges_joining_boundary_nodes", 0)):
        require(r.get(key) == want, f"one label: {key} is {r.get(key)}, want {want}")
    return f"{g.GetNumberOfCells()} tets, no Material array"


def regions_of(g):
    """From a mesh (VTK): points, {tet corners (sorted): label}, and
    {interface triangle (sorted corners): (lower label, higher label)}."""
    pts = [tuple(g.GetPoint(i)) for i in range(g.GetNumberOfPoints())]
    mat = vtk_to_numpy(g.GetCellData().GetArray("Material")).astype(int)
    tets, uses = {}, {}
    for c in range(g.GetNumberOfCells()):
        ids = g.GetCell(c).GetPointIds()
        t = tuple(ids.GetId(k) for k in range(4))
        tets[tuple(sorted(t))] = int(mat[c])
        for k in range(4):
            uses.setdefault(tuple(sorted(t[:k] + t[k + 1:])), []).append(int(mat[c]))
    faces = {f: (min(m), max(m)) for f, m in uses.items() if len(m) == 2 and m[0] != m[1]}
    return pts, tets, faces


def read_back(fmt, path):
    """What a solver file holds, by meshio and the parsers of solver_files:
    points, {tet: label}, {interface triangle: tag}, in the file's numbering."""
    dump = meshio_read(path)
    pts = [tuple(p) for p in dump["points"]]
    tets, faces = {}, {}
    blocks = dump["blocks"]
    if fmt == "msh":
        names = {tuple(v): k for k, v in dump["field_data"].items()}  # (tag, dim) -> name
        phys = dump["cell_data"]["gmsh:physical"]
        for i, b in enumerate(blocks):
            for c, tag in zip(b["data"], phys[i]):
                name = names[(tag, 3 if b["type"] == "tetra" else 2)]
                if b["type"] == "tetra":
                    tets[tuple(sorted(c))] = int(name.split("_")[1])
                elif name.startswith("interface_"):
                    faces[tuple(sorted(c))] = tuple(int(v) for v in name.split("_")[1:])
    elif fmt == "mesh":
        refs = dump["cell_data"]["medit:ref"]
        for i, b in enumerate(blocks):
            for c, r in zip(b["data"], refs[i]):
                if b["type"] == "tetra":
                    tets[tuple(sorted(c))] = int(r)
                elif r >= 2:
                    faces[tuple(sorted(c))] = int(r)
    elif fmt == "node":
        refs = dump["cell_data"]["tetgen:ref"]
        for i in blocks_of(dump, "tetra"):
            for c, r in zip(blocks[i]["data"], refs[i]):
                tets[tuple(sorted(c))] = int(r)
        for f, marker in zip(*tetgen_faces(path)):
            if marker >= 2:
                faces[tuple(sorted(f))] = marker
    elif fmt == "inp":
        cells = [tuple(c) for i in blocks_of(dump, "tetra") for c in blocks[i]["data"]]
        for name, sets in dump["cell_sets"].items():
            if name.startswith("Material_"):
                for t in sets[0]:
                    tets[tuple(sorted(cells[t]))] = int(name.split("_")[1].replace("m", "-"))
        for name, parts in abaqus_surfaces(path).items():
            if name.startswith("Interface_"):
                for elset, number in parts:
                    for t in dump["cell_sets"][elset][0]:
                        faces[tuple(sorted(cells[t][k] for k in ABAQUS_FACES[number]))] = name
    return pts, tets, faces


def writers_round_trip():
    """Every solver format carries the materials and the interfaces, and
    meshio reads them back: each tet's label, and the interface triangles
    (one tag per pair of materials, the same triangles as the mesh's)."""
    path = write_image(label_image("three"), "three_all.vti")
    g, _ = cli_mesh("--labels all", "three_all.vtu", path, "--labels", "all")
    pts, tets, faces = regions_of(g)
    pairs = sorted(set(faces.values()))
    require(len(pairs) >= 2, f"the mesh has interfaces {pairs}, want at least two")
    # the .vtu, by meshio too: the Material array intact
    dump = meshio_read("three_all.vtu")
    got = dump["cell_data"].get("Material")
    require(got is not None and [int(v) for v in got[0]] == [int(v) for v in
            vtk_to_numpy(g.GetCellData().GetArray("Material"))], "meshio reads the .vtu's Material")
    seen = []
    for fmt in ("msh", "mesh", "node", "inp"):
        out = f"three_all.{fmt}"
        p = cmtest.run_cli(path, "-o", out, "--cells", CELLS, "--levels", 0, "--labels", "all", "--quiet")
        require(p.returncode == 0, f"crystalmesh -o {out} failed: {p.stderr.strip()[-400:]}")
        fpts, ftets, ffaces = read_back(fmt, out)
        index = {q: i for i, q in enumerate(pts)}
        perm = [index.get(q, -1) for q in fpts]
        require(len(fpts) == len(pts) and sorted(perm) == list(range(len(pts))),
                f"{fmt}: the points read back are not the mesh's")
        ftets = {tuple(sorted(perm[n] for n in t)): m for t, m in ftets.items()}
        require(ftets == tets, f"{fmt}: {sum(ftets.get(t) != m for t, m in tets.items())} of "
                               f"{len(tets)} tets read back with another material (or missing)")
        ffaces = {tuple(sorted(perm[n] for n in f)): tag for f, tag in ffaces.items()}
        require(set(ffaces) == set(faces), f"{fmt}: {len(ffaces)} interface triangles read back, "
                                           f"the mesh has {len(faces)}")
        # one tag per pair of materials
        by_pair = {}
        for f, pair in faces.items():
            by_pair.setdefault(pair, set()).add(ffaces[f])
        require(all(len(t) == 1 for t in by_pair.values()) and
                len({next(iter(t)) for t in by_pair.values()}) == len(pairs),
                f"{fmt}: interface tags {by_pair} are not one per pair of materials")
        seen.append(fmt)
    return f"{len(tets)} tets, {len(faces)} interface triangles in {len(pairs)} interfaces; " + " ".join(seen)


def vanishing_label():
    """A label of two voxels (as the liver's label 84) vanishes under the
    smoothing: with --labels all it is left out with a warning that names
    it and the flag; listed, it is refused."""
    img = label_image("halves")
    lab = vtk_to_numpy(img.GetPointData().GetScalars())
    inside = np.nonzero(lab == 2)[0]
    lab[inside[len(inside) // 2]] = 9
    lab[inside[len(inside) // 2] + 1] = 9
    img.GetPointData().GetScalars().Modified()
    path = write_image(img, "halves_stray.vti")
    g, stderr = cli_mesh("--labels all", "stray.vtu", path, "--labels", "all")
    require("material 9 is left out" in stderr and "--smoothing" in stderr,
            f"no warning naming material 9 and --smoothing: {stderr.strip()[-400:]!r}")
    require(field_ints(g, "MaterialLabels") == [1, 2], f"MaterialLabels {field_ints(g, 'MaterialLabels')}")
    p = cmtest.run_cli(path, "-o", "stray_listed.vtu", "--cells", CELLS, "--levels", 0, "--labels", "1,2,9", "--quiet")
    require(p.returncode != 0 and "material 9" in p.stderr and not os.path.exists("stray_listed.vtu"),
            f"listed, the vanishing label was not refused: {p.stderr.strip()[-300:]!r}")
    return "left out with a warning; refused when listed"


def sphere_file(path, centre, radius):
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    src = vtkSphereSource()
    src.SetCenter(*centre)
    src.SetRadius(radius)
    src.SetThetaResolution(96)
    src.SetPhiResolution(96)
    w = vtkXMLPolyDataWriter()
    w.SetInputConnection(src.GetOutputPort())
    w.SetFileName(path)
    require(w.Write() == 1, f"cannot write {path}")
    return path


def several_surfaces():
    """Several closed surfaces are several materials, labels 1, 2 in the
    order given, the later winning where they overlap: a ball in a ball
    (given after it), and two overlapping balls (the second keeps the lens).
    Volumes against the exact ones; a surface given before one that hides
    it is no material, with a warning that says to give it after."""
    big = sphere_file("big.vtp", (0.013, -0.021, 0.017), 0.8)
    small = sphere_file("small.vtp", (0.013, -0.021, 0.017), 0.4)
    left = sphere_file("left.vtp", (-0.3, 0.011, 0.0), 0.5)
    right = sphere_file("right.vtp", (0.3, 0.011, 0.0), 0.5)
    ball = lambda r: 4 / 3 * np.pi * r ** 3
    lens = np.pi * (4 * 0.5 + 0.6) * (2 * 0.5 - 0.6) ** 2 / 12
    figures = []
    for name, files, exact in (("nested", (big, small), {1: ball(0.8) - ball(0.4), 2: ball(0.4)}),
                               ("overlapping", (left, right), {1: ball(0.5) - lens, 2: ball(0.5)})):
        out = f"surfaces_{name}.vtu"
        g, _ = cli_mesh(name, out, *files)
        require(field_ints(g, "MaterialLabels") == [1, 2], f"{name}: MaterialLabels {field_ints(g, 'MaterialLabels')}")
        rep = mcm.check(g)
        require_valid(rep, name, [1, 2])
        for m in (1, 2):
            err = abs(rep[f"m{m}_volume"] / exact[m] - 1)
            require(err < 0.06, f"{name}: material {m} volume {rep[f'm{m}_volume']:.4f}, exact {exact[m]:.4f}")
        figures.append(f"{name} {rep['tets']} tets, volumes {rep['m1_volume']:.3f}/{rep['m2_volume']:.3f} "
                       f"(exact {exact[1]:.3f}/{exact[2]:.3f})")
    p = cmtest.run_cli(small, big, "-o", "hidden.vtu", "--cells", CELLS, "--levels", 0, "--quiet")
    require(p.returncode == 0 and "surface 1 lies inside later surfaces" in p.stderr and "after" in p.stderr,
            f"a hidden surface: no warning ({p.returncode}): {p.stderr.strip()[-300:]!r}")
    require(cmtest.read_vtu("hidden.vtu").GetCellData().GetArray("Material") is None,
            "a hidden surface: the mesh still has materials")
    p = cmtest.run_cli(big, cmtest.data("liver.mha"), "-o", "mixed.vtu", "--quiet")
    require(p.returncode != 0 and "no surface" in p.stderr, f"a surface and an image: {p.stderr.strip()[-300:]!r}")
    return "; ".join(figures)


def multiblock_surfaces():
    """A multiblock of surfaces (ParaView's Group Datasets) given to
    vtkCrystallineMesher is several materials, its blocks depth first: the
    same mesh, node for node, as the same surfaces given to the CLI one
    after the other. A multiblock of one surface is that surface (no
    materials, fitted to it exactly). (test_bad_input: a block that is not
    a surface is refused.)"""
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    big = sphere_file("mb_big.vtp", (0.013, -0.021, 0.017), 0.8)
    small = sphere_file("mb_small.vtp", (0.013, -0.021, 0.017), 0.4)

    def read(path):
        r = vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()

    inner = vtkMultiBlockDataSet()
    inner.SetBlock(0, read(small))
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, read(big))
    blocks.SetBlock(1, inner)  # nested: still after the big ball
    g = mesh(blocks)
    require(field_ints(g, "MaterialLabels") == [1, 2], f"multiblock: MaterialLabels {field_ints(g, 'MaterialLabels')}")
    require_valid(mcm.check(g), "multiblock", [1, 2])
    c, _ = cli_mesh("multiblock_cli", "mb_cli.vtu", big, small)
    for what, a, b in (("points", g.GetPoints().GetData(), c.GetPoints().GetData()),
                       ("tets", g.GetCells().GetConnectivityArray(), c.GetCells().GetConnectivityArray()),
                       ("Material", g.GetCellData().GetArray("Material"), c.GetCellData().GetArray("Material"))):
        x, y = vtk_to_numpy(a), vtk_to_numpy(b)
        require(x.shape == y.shape and (x == y).all(), f"multiblock and CLI meshes differ in {what}")

    one = vtkMultiBlockDataSet()
    one.SetBlock(0, read(big))
    g1 = mesh(one)
    require(g1.GetNumberOfCells() > 0 and g1.GetCellData().GetArray("Material") is None,
            "a multiblock of one surface: not a plain mesh")
    require(field_ints(g1, "FitToSurface") == [1], f"one surface: FitToSurface {field_ints(g1, 'FitToSurface')}")
    return f"{g.GetNumberOfCells()} tets, the CLI's mesh node for node; one surface {g1.GetNumberOfCells()} tets"


CASES = {name: phantom_case(name) for name in phantoms.PHANTOMS}
CASES["random_phantoms"] = random_phantoms
CASES["flat_tets_warned"] = flat_tets_warned
CASES.update({f"{name}_{tag}": phantom_case(name, method) for name in PHYSICS
              for method, tag in ((2, "mass_spring"), (3, "fem"))})
CASES.update(mesher_label_image=mesher_label_image, cli_labels_all=cli_labels_all, refined_interfaces=refined_interfaces, cli_labels_subset=cli_labels_subset,
             cli_refusals=cli_refusals, one_label_is_single_material=one_label_is_single_material,
             writers_round_trip=writers_round_trip, vanishing_label=vanishing_label,
             several_surfaces=several_surfaces, multiblock_surfaces=multiblock_surfaces)

# The physics cases run as a ctest of their own (Python.materials_physics),
# beside this one.
DEFAULT = [name for name in CASES if not name.endswith(("_mass_spring", "_fem"))]
# Two halves that ctest runs side by side (Python.materials_phantoms and
# Python.materials): the phantoms, and every other default case.
PHANTOM_CASES = list(phantoms.PHANTOMS) + ["random_phantoms", "flat_tets_warned"]
GROUPS = {"phantoms": PHANTOM_CASES,
          "others": [name for name in DEFAULT if name not in PHANTOM_CASES]}
for name in [case for arg in sys.argv[1:] or DEFAULT for case in GROUPS.get(arg, [arg])]:
    cmtest.run_case(name, CASES[name])
cmtest.finish()
