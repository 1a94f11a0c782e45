# SPDX-License-Identifier: BSD-3-Clause
"""Small helpers shared by the pvpython tests: paths from ctest's environment,
running the CLI, checking with the independent meshcheck, and failing loudly."""
import faulthandler
import json
import os
import subprocess
import sys
import time
import traceback

DATA = os.environ.get("CRYSTALMESH_DATA", "")
BIN = os.environ.get("CRYSTALMESH_BIN", "crystalmesh")
PLUGIN = os.environ.get("CRYSTALMESH_PLUGIN", "")
BASELINE = os.environ.get("CRYSTALMESH_BASELINE", "")
SOURCE = os.environ.get("CRYSTALMESH_SOURCE", "")

_failures = []


def data(name):
    return os.path.join(DATA, name)


def plugin_xml():
    """The plugin's Server Manager XML (Plugin/*.xml, one file per stage) as
    one ElementTree root holding every ProxyGroup of every file."""
    import glob
    import xml.etree.ElementTree as ET
    root = ET.Element("ServerManagerConfiguration")
    for path in sorted(glob.glob(os.path.join(SOURCE, "Plugin", "*.xml"))):
        for group in ET.parse(path).getroot():
            root.append(group)
    return ET.ElementTree(root)


def surface_reader(shape):
    """A reader of a surface (.ply, .off, .obj, .stl or .vtp), not yet
    updated: a shipped one by name, or any file by its path."""
    from crystalmesh import vtkOFFSurfaceReader
    from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    readers = {".off": vtkOFFSurfaceReader, ".obj": vtkOBJReader, ".stl": vtkSTLReader,
               ".vtp": vtkXMLPolyDataReader}
    reader = readers.get(os.path.splitext(shape)[1].lower(), vtkPLYReader)()
    reader.SetFileName(data(shape))  # (data() keeps a path as it is)
    return reader


def in_frame(surface):
    """`surface` in the mesher's scale-free frame (crystalmesh::SurfaceFrame:
    centred on its bounds, divided by their longest side, rounded to 2^-24
    of it), computed as the mesher does, and the frame's centre and size: a
    point x of the frame is centre + size * x in world units."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    b = np.array(surface.GetBounds()).reshape(3, 2)
    centre, size = 0.5 * (b[:, 0] + b[:, 1]), float((b[:, 1] - b[:, 0]).max())
    step = 2.0 ** -24
    x = np.rint((vtk_to_numpy(surface.GetPoints().GetData()).astype(float) - centre) / size / step) * step
    out = vtkPolyData()
    out.ShallowCopy(surface)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(x, deep=1))
    out.SetPoints(pts)
    return out, centre, size


def configured(alg, input_data=None, **settings):
    """`alg` fed `input_data` (when given), each setting applied through its Set method."""
    if input_data is not None:
        alg.SetInputData(input_data)
    for key, value in settings.items():
        getattr(alg, "Set" + key)(value)
    return alg


def shape_lattice(shape, voxels, cells):
    """The first stages on a shipped surface, not yet updated: its reader ->
    vtkSurfaceToSignedDistance (`voxels` along the longest side) ->
    vtkBCCLatticeSource (`cells` along it). Returns (sdf, lattice)."""
    from crystalmesh import vtkBCCLatticeSource, vtkSurfaceToSignedDistance
    reader = surface_reader(shape)  # held until connected: an output port does not keep its producer
    sdf = configured(vtkSurfaceToSignedDistance(), Dimension=voxels)
    sdf.SetInputConnection(reader.GetOutputPort())
    lattice = configured(vtkBCCLatticeSource(), NumberOfCells=cells)
    lattice.SetInputConnection(sdf.GetOutputPort())
    return sdf, lattice


def shape_mesher(shape, cells, levels, **settings):
    """vtkCrystallineMesher on a shipped surface with `settings`, not yet updated."""
    from crystalmesh import vtkCrystallineMesher
    mesher = configured(vtkCrystallineMesher(), NumberOfCells=cells, Levels=levels, **settings)
    reader = surface_reader(shape)  # held until connected: an output port does not keep its producer
    mesher.SetInputConnection(reader.GetOutputPort())
    return mesher


def read_vtu(path):
    """The vtkUnstructuredGrid in a .vtu file."""
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def check(cond, what):
    """Record a failed property and go on, so one run lists every failure."""
    if not cond:
        print("FAILED: " + what, flush=True)
        _failures.append(what)
    return cond


class CheckFailed(Exception):
    """A property a case checks does not hold."""


def check_report(rep, tag, **want):
    """check() each meshcheck figure named in `want` has its wanted value."""
    for key, value in want.items():
        check(rep[key] == value, f"{tag}: {key} is {rep[key]}, want {value}")


def require(condition, message):
    if not condition:
        raise CheckFailed(message)


class Messages(list):
    """The messages of `event` ("WarningEvent", "ErrorEvent") that `alg`
    sends from now on, as a list that fills as they come."""

    def __init__(self, alg, event):
        super().__init__()
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.vtkCommonCore import VTK_STRING

        @calldata_type(VTK_STRING)
        def on_message(obj, ev, message):
            self.append(message)
        self._callback = on_message  # alive as long as the list
        alg.AddObserver(event, on_message)


# pvpython replaces sys.stderr by an object without a file descriptor; the
# watchdog writes to a duplicate of the real one.
_watchdog_stream = os.fdopen(os.dup(2), "w")


def run_case(name, case, describe=str, watchdog_s=300):
    """Run one case (a function that returns what it measured, or raises
    CheckFailed); print PASS/FAIL with its figures. A case still running after
    `watchdog_s` ends the script with a traceback, so nothing can hang."""
    faulthandler.dump_traceback_later(watchdog_s, exit=True, file=_watchdog_stream)
    start = time.time()
    try:
        result = case()
        print(f"PASS {name}: {describe(result)} ({time.time() - start:.1f} s)", flush=True)
    except CheckFailed as e:
        _failures.append(name)
        print(f"FAIL {name}: {e} ({time.time() - start:.1f} s)", flush=True)
    except Exception:  # an exception in a case is a failure too, with its trace
        _failures.append(name)
        print(f"FAIL {name}: exception", flush=True)
        traceback.print_exc()
        sys.stdout.flush()
    finally:
        faulthandler.cancel_dump_traceback_later()


def seeds(argv):
    """The seeds a seeded test runs: `FIRST COUNT`, or `--seeds S [S ...]`."""
    if argv and argv[0] == "--seeds":
        return [int(s) for s in argv[1:]]
    first, count = int(argv[0]), int(argv[1])
    return list(range(first, first + count))


def finish():
    if _failures:
        print(f"{len(_failures)} checks failed")
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)


def run_cli(*args, timeout=600):
    """Run crystalmesh; returns the CompletedProcess (text mode)."""
    return subprocess.run([BIN, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def meshcheck(vtu, surface=None):
    """The independent checker's report for a .vtu, as a dict."""
    import meshcheck as mc
    out = vtu + ".meshcheck.json"
    argv = [vtu, "--json", out] + (["--surface", surface] if surface else [])
    with open(os.devnull, "w") as devnull:
        old = sys.stdout
        sys.stdout = devnull
        try:
            mc.main(argv)
        finally:
            sys.stdout = old
    with open(out) as f:
        return json.load(f)


def mesh_shape(shape, cells, levels, *extra):
    """Mesh a shipped shape with the CLI; returns meshcheck's report against
    the true surface and the stats record of the compress stage."""
    out = f"{shape.split('.')[0]}_{cells}_{levels}{''.join(extra).replace('-', '_')}.vtu"
    stats = out + ".json"
    p = run_cli(data(shape), "-o", out, "--cells", cells, "--levels", levels,
                "--stats", stats, "--quiet", *extra)
    require(p.returncode == 0, f"crystalmesh failed: {p.stderr.strip()[-400:]}")
    with open(stats) as f:
        compress = {s["name"]: s for s in json.load(f)["stages"]}["compress"]
    return meshcheck(out, data(shape)), compress


def require_valid_fitted_mesh(r, compress):
    """What every compressed mesh must be: no inverted tet, a manifold
    conforming boundary, the selection's topology rules, and every boundary
    node within a tenth of the finest edge of the surface. Returns the fit in
    finest edges."""
    for key, want in (("inverted", 0), ("manifold", 1), ("conforming", 1),
                      ("tets_with_4_boundary_nodes", 0),
                      ("interior_edges_joining_boundary_nodes", 0)):
        require(r[key] == want, f"{key} is {r[key]}, want {want}")
    fit = r["boundary_to_surface_max"] * r["surface_bbox_diagonal"] / compress["FinestEdge"]
    require(fit < 0.1, f"boundary up to {fit:.3f} finest edges from the surface (limit 0.1)")
    return fit
