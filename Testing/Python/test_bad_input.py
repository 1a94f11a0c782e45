#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Bad input is refused with a clear message, by the filters and by the CLI.

Run as:  pvpython --force-offscreen-rendering test_bad_input.py
Needs CRYSTALMESH_DATA (the repository's Data/ folder), CRYSTALMESH_BIN (the
crystalmesh program) and the crystalmesh python package on PYTHONPATH (all
set by ctest). Writes its scratch files to a temporary directory.

Filters (in this process): every case must raise a VTK error on the filter
(ErrorEvent), whose text names what is wrong (a few keywords, not the whole
sentence); RequestData must report failure to the executive; and the output
must be empty (no points, no cells).

  a. empty vtkPolyData -> vtkSurfaceToSignedDistance
  b. a surface with no inside (a plane) -> "no inside"; a sphere minus one
     triangle is not bad input any more: it is meshed, with a warning that
     names its hole (the winding number spans it)
  c. a level set with a NaN (and one with an infinity) -> lattice names NaN
  d. a level set without zero crossing -> "zero crossing"
  e. lattice asked for "NoSuchArray" -> names it and lists the arrays present
  f. zero and negative sizes (CellSize, NumberOfCells, VoxelSize, Dimension)
  g. memory estimate over the limit (default and a small SetMemoryLimit) ->
     refused with a coarser resolution suggested; for the lattice the
     suggestion is run and must succeed under the same limit
  h. a label that is not in the label image -> lists the labels present

CLI (subprocesses, 120 s timeout each): every case must exit with status 2
(the CLI's documented failure code: not a signal, not 0), its last stderr
line must start with "crystalmesh:" and name the problem, and stderr must
hold no Python traceback, no crash report and no stack trace.

  i. no arguments, unknown option, missing -o, unknown input extension,
     nonexistent file, --cells 0, --cells -3, --cell-size 0, --voxel-size -1,
     --cells 100000 on bunny (refused for memory within 60 s), an open
     surface (.stl and .vtp), a .vti with a NaN, a .vti without zero
     crossing, --array NoSuchArray, --label 7 on a label image without 7.
  j. positive control: bunny.ply --cells 4 -o out.vtu exits 0 and writes a
     mesh with tets; a mesher stage's warning (mass-spring stopped by
     --max-steps 1) is one "crystalmesh: warning:" line naming the flag,
     with none of VTK's raw output.

A watchdog (faulthandler) ends the script with a traceback if any single
case, including one stuck inside C++, runs longer than 300 s.
"""
import cmtest
import math
import os
import re
import subprocess
import sys
import tempfile
import time

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, vtkImageData, vtkPolyData,
                                            vtkUnstructuredGrid)
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkIOXML import (
    vtkXMLImageDataWriter,
    vtkXMLPolyDataWriter,
)

from crystalmesh import (
    vtkBCCLatticeSource,
    vtkBoundaryCompressor,
    vtkCrystallineMesher,
    vtkLabelsToSignedDistance,
    vtkSurfaceToSignedDistance,
)

DATA = os.environ.get("CRYSTALMESH_DATA")
BIN = os.environ.get("CRYSTALMESH_BIN")
if not DATA or not os.path.isfile(os.path.join(DATA, "bunny.ply")):
    sys.exit("test_bad_input: set CRYSTALMESH_DATA to the repository's Data/ folder "
             f"(got {DATA!r})")
if not BIN or not os.access(BIN, os.X_OK):
    sys.exit(f"test_bad_input: set CRYSTALMESH_BIN to the crystalmesh program (got {BIN!r})")
BUNNY = os.path.join(DATA, "bunny.ply")

CASE_WATCHDOG_S = 300
CLI_TIMEOUT_S = 120
MEMORY_REFUSAL_MAX_S = 60
ARRAY = "SignedDistance"

from cmtest import CheckFailed, require  # noqa: E402,F401


def one_line(text, limit=400):
    text = " | ".join(s.strip() for s in text.strip().splitlines() if s.strip())
    return text if len(text) <= limit else text[:limit] + " ..."


def run(name, check):
    """Run one case; print PASS/FAIL with what was fed and what came back."""
    cmtest.run_case(name, check, lambda r: f"fed {r[0]} -> {r[1]!r}", CASE_WATCHDOG_S)


# ---------------------------------------------------------------------------
# Filters
# ---------------------------------------------------------------------------
VTK_PREFIX = re.compile(r"(?:ERROR|Warning): In [^\n]*, line \d+\n\w+ \(0x[0-9a-fA-F]+\): ")


def strip_vtk_prefix(message):
    """The user-facing text: drop every "ERROR: In file, line N / class (ptr): "."""
    return VTK_PREFIX.sub("", message).strip()


class ErrorWatch:
    """Collects the ErrorEvent messages of an algorithm and of its executive."""

    def __init__(self, alg):
        self.errors = []
        self.executive_errors = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, message):
            self.errors.append(message)

        @calldata_type(VTK_STRING)
        def on_executive_error(obj, event, message):
            self.executive_errors.append(message)

        # Keep the callbacks alive as long as the watch.
        self._callbacks = (on_error, on_executive_error)
        alg.AddObserver("ErrorEvent", on_error)
        # The executive says "Algorithm X returned failure" when RequestData
        # returns 0; observing it keeps that dump off stderr and lets us check it.
        alg.GetExecutive().AddObserver("ErrorEvent", on_executive_error)


def expect_filter_error(alg, keywords, fed):
    """Update `alg` and require an error naming `keywords` and an empty output."""
    watch = ErrorWatch(alg)
    alg.Update()
    require(watch.errors, f"{fed}: no error was raised (output has "
            f"{alg.GetOutput().GetNumberOfPoints()} points)")
    message = strip_vtk_prefix("\n".join(watch.errors))
    missing = [k for k in keywords if k.lower() not in message.lower()]
    require(not missing, f"{fed}: the message lacks {missing}: {message!r}")
    require(any("returned failure" in m for m in watch.executive_errors),
            f"{fed}: RequestData did not report failure to the executive "
            f"(executive said {watch.executive_errors!r})")
    out = alg.GetOutput()
    require(out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0,
            f"{fed}: the output is not empty ({out.GetNumberOfPoints()} points, "
            f"{out.GetNumberOfCells()} cells)")
    return fed, one_line(message)


def sphere_surface(resolution=24):
    s = vtkSphereSource()
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    s.SetRadius(1.0)
    s.Update()
    out = vtkPolyData()
    out.DeepCopy(s.GetOutput())
    return out


def open_sphere():
    """A sphere with its first triangle deleted: three boundary edges."""
    surface = sphere_surface()
    surface.BuildLinks()
    surface.DeleteCell(0)
    surface.RemoveDeletedCells()
    return surface


def plane_surface():
    p = vtkPlaneSource()
    p.SetResolution(4, 4)
    p.Update()
    return p.GetOutput()


def level_set_image(f, n=16, arrays=(ARRAY,)):
    """An n^3 unit-spacing image whose point arrays hold f(x, y, z) about its centre."""
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(1, 1, 1)
    c = 0.5 * (n - 1)
    values = [f(i - c, j - c, k - c) for k in range(n) for j in range(n) for i in range(n)]
    for name in arrays:
        a = vtkFloatArray()
        a.SetName(name)
        a.SetNumberOfTuples(len(values))
        for p, v in enumerate(values):
            a.SetValue(p, v)
        image.GetPointData().AddArray(a)
    return image


def ball(radius):
    return lambda x, y, z: math.sqrt(x * x + y * y + z * z) - radius


def ball_with(bad_value, radius=4.0):
    """A ball's distance with `bad_value` at one voxel near a corner."""
    image = level_set_image(ball(radius))
    image.GetPointData().GetArray(ARRAY).SetValue(1, bad_value)
    return image


def label_image(n=14):
    """Labels 0 outside and 1 in a central cube."""
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    a = vtkUnsignedCharArray()
    a.SetName("Labels")
    a.SetNumberOfTuples(n ** 3)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                inside = all(3 <= q < n - 3 for q in (i, j, k))
                a.SetValue(i + n * (j + n * k), 1 if inside else 0)
    image.GetPointData().SetScalars(a)
    return image


def sdf(surface, **settings):
    return cmtest.configured(vtkSurfaceToSignedDistance(), surface, **settings)


def labels(**settings):
    return cmtest.configured(vtkLabelsToSignedDistance(), label_image(), **settings)


def lattice(image, array=None, **settings):
    alg = cmtest.configured(vtkBCCLatticeSource(), image, **settings)
    if array:
        alg.SetInputArrayToProcess(0, 0, 0, 0, array)
    return alg


def case_a_empty_polydata():
    return expect_filter_error(sdf(vtkPolyData()), ["no polygons"],
                               "empty vtkPolyData -> vtkSurfaceToSignedDistance")


def case_b_open_sphere():
    """Not an error: a level set, a warning naming the hole, and the field data."""
    alg = sdf(open_sphere(), Dimension=32)
    watch = ErrorWatch(alg)
    warnings = cmtest.Messages(alg, "WarningEvent")
    alg.Update()
    fed = "sphere minus one triangle -> vtkSurfaceToSignedDistance"
    require(not watch.errors, f"{fed}: no error ({watch.errors})")
    out = alg.GetOutput()
    holes = out.GetFieldData().GetArray("SurfaceHoles")
    require(out.GetNumberOfPoints() > 0 and holes is not None and holes.GetTuple1(0) == 1,
            f"{fed}: a level set with SurfaceHoles 1 ({holes.GetTuple1(0) if holes else None})")
    message = strip_vtk_prefix("\n".join(warnings))
    require("1 hole" in message and "3 open edges" in message, f"{fed}: the warning names the hole: {message!r}")
    return fed, one_line(message)


def case_b_plane():
    return expect_filter_error(sdf(plane_surface(), Dimension=32), ["no inside", "sheet"],
                               "4x4 vtkPlaneSource -> vtkSurfaceToSignedDistance")


def case_c_nan():
    return expect_filter_error(lattice(ball_with(float("nan"))), ["holds 1 NaN", ARRAY],
                               "16^3 ball SignedDistance with one NaN -> vtkBCCLatticeSource")


def case_c_inf():
    return expect_filter_error(lattice(ball_with(float("inf"))), ["infinite", ARRAY],
                               "16^3 ball SignedDistance with one +inf -> vtkBCCLatticeSource")


def case_d_all_positive():
    image = level_set_image(lambda x, y, z: 1.0 + x * x + y * y + z * z)
    return expect_filter_error(lattice(image), ["zero crossing"],
                               "16^3 SignedDistance all positive -> vtkBCCLatticeSource")


def case_d_all_negative():
    image = level_set_image(lambda x, y, z: -1.0 - x * x - y * y - z * z)
    return expect_filter_error(lattice(image), ["zero crossing"],
                               "16^3 SignedDistance all negative -> vtkBCCLatticeSource")


def case_e_missing_array():
    image = level_set_image(ball(4.0), arrays=(ARRAY, "Other"))
    return expect_filter_error(lattice(image, array="NoSuchArray"),
                               ["NoSuchArray", "'SignedDistance'", "'Other'"],
                               "lattice array 'NoSuchArray' on an image with "
                               "'SignedDistance' and 'Other'")


def case_f_cell_size_negative():
    return expect_filter_error(lattice(level_set_image(ball(4.0)), CellSize=-1.0),
                               ["CellSize", "positive", "-1"], "lattice SetCellSize(-1)")


def case_f_cells_zero():
    return expect_filter_error(lattice(level_set_image(ball(4.0)), NumberOfCells=0),
                               ["NumberOfCells", "at least 1", "NumberOfCells 0"],
                               "lattice SetNumberOfCells(0)")


def case_f_cells_negative():
    return expect_filter_error(lattice(level_set_image(ball(4.0)), NumberOfCells=-3),
                               ["NumberOfCells", "at least 1", "-3"],
                               "lattice SetNumberOfCells(-3)")


def case_f_voxel_size_negative():
    return expect_filter_error(sdf(sphere_surface(), VoxelSize=-1.0),
                               ["VoxelSize", "positive", "-1"], "SDF SetVoxelSize(-1)")


def case_f_dimension_zero():
    return expect_filter_error(sdf(sphere_surface(), Dimension=0),
                               ["Dimension", "at least 2", "Dimension 0"], "SDF SetDimension(0)")


MEMORY_WORDS = ["would need", "GiB", "allowed", "use at most"]


LATTICE_ADVICE = ["cells along the longest side", "smaller NumberOfCells"]
SDF_ADVICE = ["voxels along the longest side", "voxel size of at least"]


def expect_coarser_advice(alg, advice, fed, asked):
    """`alg` refuses a request too large for its memory limit and suggests a
    count of cells or voxels coarser than the `asked` one; returns it too."""
    fed, message = expect_filter_error(alg, MEMORY_WORDS + advice, fed)
    m = re.search(r"use at most (\d+)", message)
    require(m, f"no suggested resolution in {message!r}")
    n = int(m.group(1))
    require(1 <= n < asked, f"the suggested {n} is not coarser than {asked}")
    return fed, message, n


def case_g_lattice_default_limit():
    cells = 100000
    fed, message, _ = expect_coarser_advice(
        lattice(level_set_image(ball(4.0)), NumberOfCells=cells), LATTICE_ADVICE,
        f"lattice SetNumberOfCells({cells}), default memory limit", cells)
    return fed, message


def case_g_lattice_small_limit():
    limit = 1.0e6
    fed, message, n = expect_coarser_advice(
        lattice(level_set_image(ball(4.0)), NumberOfCells=16, MemoryLimit=limit), LATTICE_ADVICE,
        f"lattice SetNumberOfCells(16), SetMemoryLimit({limit:g})", 16)
    # Taking the advice must work under the same limit.
    retry = lattice(level_set_image(ball(4.0)), NumberOfCells=n, MemoryLimit=limit)
    watch = ErrorWatch(retry)
    retry.Update()
    require(not watch.errors and retry.GetOutput().GetNumberOfCells() > 0,
            f"the suggested NumberOfCells {n} fails too: "
            f"{strip_vtk_prefix(' '.join(watch.errors))!r}")
    return fed, f"{message} [retry with {n} cells: {retry.GetOutput().GetNumberOfCells()} tets]"


def case_g_sdf_default_limit():
    dim = 100000
    fed, message, _ = expect_coarser_advice(
        sdf(sphere_surface(), Dimension=dim), SDF_ADVICE,
        f"SDF SetDimension({dim}), default memory limit", dim)
    return fed, message


def case_g_sdf_small_limit():
    limit = 1.0e6
    fed, message, _ = expect_coarser_advice(
        sdf(sphere_surface(), MemoryLimit=limit), SDF_ADVICE,
        f"SDF default Dimension 128, SetMemoryLimit({limit:g})", 128)
    return fed, message


def case_g_labels_small_limit():
    return expect_filter_error(labels(LabelValue=1, MemoryLimit=1000), MEMORY_WORDS,
                               "label image (label 1 present), SetMemoryLimit(1000)")


def case_h_missing_label():
    return expect_filter_error(labels(Mode=0, LabelValue=7), ["label 7", "values 0 1"],
                               "label image of 0 and 1, SetLabelValue(7)")


def case_h_threshold_too_high():
    return expect_filter_error(labels(Mode=1, Threshold=5), ["threshold 5", "from 0 to 1"],
                               "label image of 0 and 1, Threshold mode, SetThreshold(5)")


def ball_lattice():
    """The lattice of a radius-4 ball: a small valid tet mesh."""
    alg = lattice(level_set_image(ball(4.0)), NumberOfCells=4)
    alg.Update()
    return alg.GetOutput()


def compressor(mesh, image, surface=None):
    alg = vtkBoundaryCompressor()
    alg.SetInputData(0, mesh)
    alg.SetInputData(1, image)
    if surface is not None:
        alg.SetInputData(2, surface)
    return alg


def case_k_compress_empty():
    return expect_filter_error(compressor(vtkUnstructuredGrid(), level_set_image(ball(4.0))),
                               ["candidate mesh is empty", "vtkEnvelopedNodeSelector"],
                               "empty vtkUnstructuredGrid -> vtkBoundaryCompressor")


def case_k_compress_hexahedron():
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for k in range(8):
        points.InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1)
    grid.SetPoints(points)
    grid.InsertNextCell(VTK_HEXAHEDRON, 8, [0, 1, 3, 2, 4, 5, 7, 6])
    return expect_filter_error(compressor(grid, level_set_image(ball(4.0))),
                               ["not a tetrahedron", "cell 0"],
                               "one hexahedron -> vtkBoundaryCompressor")


def case_k_compress_nan():
    return expect_filter_error(compressor(ball_lattice(), ball_with(float("nan"))),
                               ["NaN", ARRAY], "ball lattice + level set with a NaN -> "
                               "vtkBoundaryCompressor")


def case_k_compress_surface_without_polygons():
    return expect_filter_error(
        compressor(ball_lattice(), level_set_image(ball(4.0)), vtkPolyData()),
        ["surface on port 2 has no polygons"],
        "ball lattice + empty vtkPolyData on the surface port -> vtkBoundaryCompressor")


def mesher(data, **settings):
    alg = vtkCrystallineMesher()
    alg.SetInputData(data)
    for key, value in settings.items():
        getattr(alg, "Set" + key)(value)
    return alg


def case_l_mesher_empty_polydata():
    return expect_filter_error(mesher(vtkPolyData()), ["level set", "no polygons"],
                               "empty vtkPolyData -> vtkCrystallineMesher")


def case_l_mesher_open_surface():
    return expect_filter_error(mesher(plane_surface(), NumberOfCells=4, Levels=0),
                               ["level set", "no inside"],
                               "4x4 vtkPlaneSource -> vtkCrystallineMesher")


def case_l_mesher_cells_zero():
    return expect_filter_error(mesher(level_set_image(ball(4.0)), NumberOfCells=0),
                               ["lattice", "NumberOfCells", "at least 1"],
                               "ball level set -> vtkCrystallineMesher SetNumberOfCells(0)")


def multiblock(*blocks):
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    m = vtkMultiBlockDataSet()
    for i, block in enumerate(blocks):
        m.SetBlock(i, block)
    return m


def case_l_mesher_multiblock_with_image():
    return expect_filter_error(mesher(multiblock(sphere_surface(), ball_lattice_image()), NumberOfCells=4),
                               ["block", "vtkImageData", "triangle surface"],
                               "multiblock of a surface and an image -> vtkCrystallineMesher")


def case_a_sdf_empty_multiblock():
    return expect_filter_error(sdf(multiblock()), ["no surface"],
                               "empty vtkMultiBlockDataSet -> vtkSurfaceToSignedDistance")


def ball_lattice_image():
    return level_set_image(ball(4.0))


def case_l_mesher_no_zero_crossing():
    image = level_set_image(lambda x, y, z: 1.0 + x * x + y * y + z * z)
    return expect_filter_error(mesher(image), ["lattice", "zero crossing"],
                               "all-positive level set -> vtkCrystallineMesher")


def case_stale_output_cleared():
    """A filter that succeeded, then fails, must not keep its old output."""
    alg = lattice(level_set_image(ball(4.0)), NumberOfCells=4)
    alg.Update()
    require(alg.GetOutput().GetNumberOfCells() > 0, "the good lattice run made no tets")
    alg.SetNumberOfCells(0)
    fed, message = expect_filter_error(alg, ["NumberOfCells"],
                                       "lattice run with 4 cells, then rerun with 0")
    s = sdf(sphere_surface(), Dimension=16)
    s.Update()
    require(s.GetOutput().GetNumberOfPoints() > 0, "the good SDF run made no image")
    s.SetVoxelSize(-1.0)
    fed2, message2 = expect_filter_error(s, ["VoxelSize"],
                                         "SDF run with Dimension 16, then VoxelSize -1")
    return f"{fed}; {fed2}", f"{message} // {message2}"


# ---------------------------------------------------------------------------
# CLI
# ---------------------------------------------------------------------------
CRASH_SIGNS = ["Traceback (most recent call last)", "Segmentation fault", "Stack trace",
               "Loguru caught a signal", "terminate called", "core dumped"]


def run_cli(args, workdir):
    start = time.time()
    try:
        proc = subprocess.run([BIN] + args, cwd=workdir, capture_output=True, text=True,
                              timeout=CLI_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise CheckFailed(f"crystalmesh {' '.join(args)} hung (> {CLI_TIMEOUT_S} s)")
    return proc, time.time() - start


def expect_cli_error(args, keywords, workdir, max_seconds=None):
    fed = "crystalmesh " + " ".join(args) if args else "crystalmesh (no arguments)"
    proc, seconds = run_cli(args, workdir)
    require(proc.returncode >= 0,
            f"{fed}: killed by signal {-proc.returncode}; stderr: {one_line(proc.stderr)}")
    require(proc.returncode == 2,
            f"{fed}: exit status {proc.returncode}, expected 2; stderr: {one_line(proc.stderr)}")
    for sign in CRASH_SIGNS:
        require(sign not in proc.stderr, f"{fed}: stderr shows a crash ({sign!r})")
    lines = [s for s in proc.stderr.splitlines() if s.strip()]
    require(lines, f"{fed}: nothing on stderr")
    last = lines[-1]
    require(last.startswith("crystalmesh: "),
            f"{fed}: the last stderr line does not start with 'crystalmesh:': {last!r}")
    missing = [k for k in keywords if k.lower() not in last.lower()]
    require(not missing, f"{fed}: the message lacks {missing}: {last!r}")
    if max_seconds is not None:
        stages = "; ".join(s.split("crystalmesh: ", 1)[1] for s in lines if " done in " in s)
        require(seconds < max_seconds,
                f"{fed}: the refusal took {seconds:.1f} s (limit {max_seconds} s; stages: "
                f"{stages or 'none finished'}); the message itself was right: {last!r}")
    # Lines that are neither our progress/messages nor blank: VTK's own
    # reports that slipped past the CLI's error watch.
    noise = [s for s in lines if not s.startswith("crystalmesh:")]
    note = f" [exit 2, {seconds:.1f} s"
    note += f", plus {len(noise)} other stderr lines, e.g. {noise[0].strip()[:90]!r}]" if noise else "]"
    return fed, last + note


def write_inputs(tmp):
    files = {}
    vtp = vtkXMLPolyDataWriter()
    vtp.SetFileName(os.path.join(tmp, "plane.vtp"))
    vtp.SetInputData(plane_surface())
    require(vtp.Write() == 1, "could not write plane.vtp")
    files["open_vtp"] = vtp.GetFileName()

    def vti(name, image):
        w = vtkXMLImageDataWriter()
        w.SetFileName(os.path.join(tmp, name))
        w.SetInputData(image)
        require(w.Write() == 1, f"could not write {name}")
        return w.GetFileName()

    files["nan_vti"] = vti("nan.vti", ball_with(float("nan")))
    files["positive_vti"] = vti("positive.vti",
                                level_set_image(lambda x, y, z: 1.0 + x * x + y * y + z * z))
    files["good_vti"] = vti("ball.vti", level_set_image(ball(4.0), arrays=(ARRAY, "Other")))
    files["labels_vti"] = vti("labels.vti", label_image())

    xyz = os.path.join(tmp, "shape.xyz")
    with open(xyz, "w") as f:
        f.write("0 0 0\n1 0 0\n0 1 0\n")
    files["xyz"] = xyz
    return files


def cli_cases(tmp, files):
    out = os.path.join(tmp, "out.vtu")
    missing = os.path.join(tmp, "no_such_file.ply")
    return [
        ("i.cli no arguments", [], ["no INPUT"]),
        ("i.cli unknown option", [BUNNY, "--bogus", "-o", out], ["unknown option", "--bogus"]),
        ("i.cli missing -o", [BUNNY], ["no output", "-o"]),
        ("i.cli unknown extension", [files["xyz"], "-o", out],
         ["unknown input format", "shape.xyz", ".stl"]),
        ("i.cli nonexistent file", [missing, "-o", out], ["cannot read", "no_such_file.ply"]),
        ("i.cli --cells 0", [BUNNY, "--cells", "0", "-o", out], ["--cells", "at least 1", "0"]),
        ("i.cli --cells -3", [BUNNY, "--cells", "-3", "-o", out], ["--cells", "at least 1", "-3"]),
        ("i.cli --cell-size 0", [BUNNY, "--cell-size", "0", "-o", out],
         ["--cell-size", "positive", "0"]),
        ("i.cli --voxel-size -1", [BUNNY, "--voxel-size", "-1", "-o", out],
         ["--voxel-size", "positive", "-1"]),
        ("i.cli plane .vtp", [files["open_vtp"], "-o", out], ["no inside", "sheet"]),
        ("i.cli NaN in .vti", [files["nan_vti"], "-o", out], ["NaN", ARRAY]),
        ("i.cli no zero crossing .vti", [files["positive_vti"], "-o", out], ["zero crossing"]),
        ("i.cli --array NoSuchArray", [files["good_vti"], "--array", "NoSuchArray", "-o", out],
         ["NoSuchArray", "'SignedDistance'", "'Other'"]),
        ("i.cli --compression bogus", [BUNNY, "--compression", "bogus", "-o", out],
         ["--compression", "optimization, mass-spring, fem or none", "bogus"]),
        ("i.cli --label 7 missing", [files["labels_vti"], "--label", "7", "-o", out],
         ["label 7", "values 0 1"]),
    ]


def case_cli_memory_refusal(tmp):
    out = os.path.join(tmp, "big.vtu")
    fed, answer = expect_cli_error(
        [BUNNY, "--cells", "100000", "-o", out],
        ["would need", "GiB", "use at most", "cells along the longest side"], tmp,
        max_seconds=MEMORY_REFUSAL_MAX_S)
    require(not os.path.exists(out), f"{fed}: wrote {out} although it failed")
    return fed, answer


def case_cli_memory_limit(tmp):
    """--memory-limit: a run that would not fit is refused after the lattice,
    before selection and compression allocate, with a --cells that fits; the
    retry with that --cells succeeds, and its peak resident memory, measured
    by the OS (getrusage of a fresh parent), is within the limit."""
    limit_gib = 0.2
    out = os.path.join(tmp, "limited.vtu")
    fed, answer = expect_cli_error(
        [BUNNY, "--cells", "40", "--levels", "0", "--memory-limit", str(limit_gib), "-o", out],
        ["needs about", "GiB", "allowed", "--memory-limit", "use at most",
         "cells along the longest side"], tmp)
    require(not os.path.exists(out), f"{fed}: wrote {out} although it failed")
    m = re.search(r"use at most (\d+) cells", answer)
    require(m and 1 <= int(m.group(1)) < 40, f"{fed}: no coarser --cells suggested: {answer!r}")
    cells = m.group(1)
    measure = ("import resource, subprocess, sys; p = subprocess.run(sys.argv[1:]); "
               "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); sys.exit(p.returncode)")
    args = [BUNNY, "--cells", cells, "--levels", "0", "--memory-limit", str(limit_gib), "-o", out,
            "--quiet"]
    proc = subprocess.run(["/usr/bin/python3", "-c", measure, BIN] + args, cwd=tmp,
                          capture_output=True, text=True, timeout=CLI_TIMEOUT_S)
    require(proc.returncode == 0, f"the suggested --cells {cells} fails too: {one_line(proc.stderr)}")
    peak = int(proc.stdout.split()[-1]) * 1024
    require(peak <= limit_gib * 2 ** 30,
            f"--cells {cells} under --memory-limit {limit_gib} peaked at {peak / 2 ** 30:.3f} GiB")
    tets = cmtest.read_vtu(out).GetNumberOfCells()
    return fed, (f"{answer}; retry with --cells {cells}: {tets} tets, peak "
                 f"{peak / 2 ** 30:.3f} GiB of {limit_gib}")


def case_cli_good_run(tmp):
    out = os.path.join(tmp, "good.vtu")
    args = [BUNNY, "--cells", "4", "-o", out]
    proc, seconds = run_cli(args, tmp)
    fed = "crystalmesh " + " ".join(args)
    require(proc.returncode == 0,
            f"{fed}: exit status {proc.returncode}; stderr: {one_line(proc.stderr)}")
    require(os.path.isfile(out) and os.path.getsize(out) > 0, f"{fed}: {out} was not written")
    tets = cmtest.read_vtu(out).GetNumberOfCells()
    require(tets > 0, f"{fed}: {out} holds no cells")
    last = [s for s in proc.stderr.splitlines() if s.strip()][-1]
    return fed, f"{last} [exit 0, {seconds:.1f} s, {tets} tets read back]"


def case_cli_stage_warning(tmp):
    out = os.path.join(tmp, "warned.vtu")
    args = [BUNNY, "--cells", "8", "--levels", "0", "--compression", "mass-spring", "--max-steps", "1",
            "-o", out, "--quiet"]
    proc, seconds = run_cli(args, tmp)
    fed = "crystalmesh " + " ".join(args)
    require(proc.returncode == 0, f"{fed}: exit status {proc.returncode}; stderr: {one_line(proc.stderr)}")
    require(os.path.isfile(out), f"{fed}: {out} was not written")
    lines = [s for s in proc.stderr.splitlines() if s.strip()]
    noise = [s for s in lines if not s.startswith("crystalmesh: ")]
    require(not noise, f"{fed}: VTK's raw output on stderr: {one_line(' | '.join(noise))}")
    warned = [s for s in lines if s.startswith("crystalmesh: warning: compress: ")]
    require(len(warned) == 1 and "--max-steps" in warned[0],
            f"{fed}: expected one compress warning naming --max-steps: {one_line(proc.stderr)}")
    return fed, f"{warned[0][:160]} [exit 0, {seconds:.1f} s]"


# ---------------------------------------------------------------------------
def main():
    start = time.time()
    filter_cases = [
        ("a.sdf empty polydata", case_a_empty_polydata),
        ("b.sdf open sphere", case_b_open_sphere),
        ("b.sdf plane", case_b_plane),
        ("c.lattice NaN", case_c_nan),
        ("c.lattice infinity", case_c_inf),
        ("d.lattice all positive", case_d_all_positive),
        ("d.lattice all negative", case_d_all_negative),
        ("e.lattice missing array", case_e_missing_array),
        ("f.lattice CellSize -1", case_f_cell_size_negative),
        ("f.lattice NumberOfCells 0", case_f_cells_zero),
        ("f.lattice NumberOfCells -3", case_f_cells_negative),
        ("f.sdf VoxelSize -1", case_f_voxel_size_negative),
        ("f.sdf Dimension 0", case_f_dimension_zero),
        ("g.lattice 100000 cells", case_g_lattice_default_limit),
        ("g.lattice small MemoryLimit", case_g_lattice_small_limit),
        ("g.sdf Dimension 100000", case_g_sdf_default_limit),
        ("g.sdf small MemoryLimit", case_g_sdf_small_limit),
        ("g.labels small MemoryLimit", case_g_labels_small_limit),
        ("h.labels missing label", case_h_missing_label),
        ("h.labels threshold too high", case_h_threshold_too_high),
        ("stale output cleared on failure", case_stale_output_cleared),
        ("k.compress empty mesh", case_k_compress_empty),
        ("k.compress hexahedron", case_k_compress_hexahedron),
        ("k.compress NaN level set", case_k_compress_nan),
        ("k.compress surface without polygons", case_k_compress_surface_without_polygons),
        ("l.mesher empty polydata", case_l_mesher_empty_polydata),
        ("l.mesher plane", case_l_mesher_open_surface),
        ("l.mesher NumberOfCells 0", case_l_mesher_cells_zero),
        ("l.mesher no zero crossing", case_l_mesher_no_zero_crossing),
        ("l.mesher multiblock with an image block", case_l_mesher_multiblock_with_image),
        ("a.sdf empty multiblock", case_a_sdf_empty_multiblock),
    ]
    for name, check in filter_cases:
        run(name, check)

    with tempfile.TemporaryDirectory(prefix="crystalmesh_bad_input_") as tmp:
        files = {}

        def prepare():
            files.update(write_inputs(tmp))
            return "the scratch inputs", ", ".join(sorted(os.path.basename(f)
                                                           for f in files.values()))

        run("i.cli write inputs", prepare)
        if files:
            for name, args, keywords in cli_cases(tmp, files):
                run(name, lambda a=args, k=keywords: expect_cli_error(a, k, tmp))
        run("i.cli --cells 100000 memory refusal", lambda: case_cli_memory_refusal(tmp))
        run("i.cli --memory-limit refusal and retry", lambda: case_cli_memory_limit(tmp))
        run("j.cli good run", lambda: case_cli_good_run(tmp))
        run("j.cli stage warning", lambda: case_cli_stage_warning(tmp))

    print(f"test_bad_input: {time.time() - start:.1f} s", flush=True)
    cmtest.finish()


if __name__ == "__main__":
    main()
