# SPDX-License-Identifier: BSD-3-Clause
"""The deformation simulation (issue 8) end to end, small enough for ctest: the
bunny at --cells 6 --levels 1, compressed by each method (optimization,
mass-spring, fem), runs every scenario (contraction, compression, twist)
through crystalmesh-deform to its end with no inverted tet, and the .pvd,
its frames and the quality table are written and agree; so does the
shipped muscle shape (tendon cells marked), every scenario on every
method; and the label-image muscle with its tendons given by label
(MaterialParameters, --tissues). Through the filter:
the output is temporal, scrubbing time reuses the cached run, the held ends
stay put, and bad input is refused. Short runs (--frames 6
--steps-per-frame 15) keep it fast; the full-length figures are
scripts/benchmark_deform.py's."""
import csv
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from crystalmesh import vtkDeformationSimulation

import cmtest
from cmtest import require, run_case

DEFORM = os.environ.get("CRYSTALMESH_DEFORM_BIN", "crystalmesh-deform")
METHODS = ["optimization", "mass-spring", "fem"]
SCENARIOS = ["contraction", "compression", "twist"]
COLUMNS = ["Time", "MaxAspectRatio", "MinDihedralAngle", "MaxDihedralAngle", "InvertedTets",
           "RelativeMaxAspectChange"]
# Compression and twist take more steps than asked when the moved end would
# outrun the mesh (225 and 375 here).
SHORT = ["--frames", "6", "--steps-per-frame", "15"]


def bunny(method):
    out = f"bunny_{method}.vtu"
    if not os.path.exists(out):
        p = cmtest.run_cli(cmtest.data("bunny.ply"), "--cells", 6, "--levels", 1,
                           "--compression", method, "-o", out, "--quiet")
        require(p.returncode == 0, f"crystalmesh failed: {p.stderr.strip()[-400:]}")
    return out


def muscle(method):
    """The shipped muscle shape meshed by `method`, tendon cells marked."""
    out = f"muscle_{method}.vtu"
    if not os.path.exists(out):
        sys.path.insert(0, os.path.join(cmtest.SOURCE, "scripts"))
        import muscle_shape
        muscle_shape.mesh(method, out, "--cells", "12", "--levels", "1", binary=cmtest.BIN)
    return out


def scenario_case(method, scenario, shape="bunny"):
    def case():
        mesh = bunny(method) if shape == "bunny" else muscle(method)
        stem = f"{shape}_{method}_{scenario}"
        p = subprocess.run([DEFORM, mesh, "--scenario", scenario, "-o", stem + ".pvd",
                            "--table", stem + ".csv", *SHORT], capture_output=True, text=True,
                           timeout=600)
        require(p.returncode == 0, f"crystalmesh-deform failed: {p.stderr.strip()[-400:]}")
        require("simulate" in p.stderr and "100%" in p.stderr, "a progress line")
        with open(stem + ".csv") as f:
            rows = list(csv.DictReader(f))
        require(len(rows) == 6, f"{len(rows)} table rows, not 6")
        require(all(c in rows[0] for c in COLUMNS), f"columns {list(rows[0])}")
        inverted = max(float(r["InvertedTets"]) for r in rows)
        require(inverted == 0, f"{inverted:.0f} inverted tets")
        require(float(rows[0]["RelativeMaxAspectChange"]) == 0, "frame 0 is the reference")
        require(abs(float(rows[-1]["Time"]) - 1) < 1e-12, "runs to the end (time 1)")
        files = [d.get("file") for d in ET.parse(stem + ".pvd").getroot().iter("DataSet")]
        require(len(files) == 6, f"{len(files)} frames in the .pvd")
        last = cmtest.read_vtu(files[-1])
        rest = cmtest.read_vtu(mesh)
        require(last.GetNumberOfCells() == rest.GetNumberOfCells(), "frames keep every tet")
        cd = last.GetCellData()
        for name in ("AspectRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume", "FibreDirection"):
            require(cd.GetArray(name) is not None, f"frame has no {name} array")
        if shape == "muscle":
            tendon = cd.GetArray("Tendon")
            require(tendon is not None and 0 < tendon.GetRange()[1], "the muscle's tendon cells are marked")
        aspect = vtk_to_numpy(cd.GetArray("AspectRatio")).max()
        require(abs(aspect - float(rows[-1]["MaxAspectRatio"])) < 1e-6 * aspect,
                "the last frame's AspectRatio agrees with the table")
        moved = abs(vtk_to_numpy(last.GetPointData().GetArray("Displacement"))).max()
        require(moved > 0, "the mesh moved")
        change = max(float(r["RelativeMaxAspectChange"]) for r in rows)
        return f"worst max-aspect change {100 * change:+.1f}%, moved {moved:.3g}"
    return case


def case_filter_temporal():
    rest = cmtest.read_vtu(bunny("fem"))
    test = vtkDeformationSimulation()
    test.SetInputData(rest)
    test.SetScenarioToContraction()
    test.SetNumberOfFrames(5)
    test.SetStepsPerFrame(20)
    test.UpdateInformation()
    info = test.GetOutputInformation(0)
    times = info.Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    require(list(times) == [0, 0.25, 0.5, 0.75, 1.0], f"TIME_STEPS {times}")
    runs = []
    test.AddObserver(vtkCommand.StartEvent, lambda *a: runs.append(1))
    test.UpdateTimeStep(1.0)
    first = test.GetOutput().GetFieldData().GetArray("SimulationSeconds").GetValue(0)
    end = vtk_to_numpy(test.GetOutput().GetPoints().GetData()).copy()
    test.UpdateTimeStep(0.5)
    mid = vtk_to_numpy(test.GetOutput().GetPoints().GetData()).copy()
    test.UpdateTimeStep(1.0)
    again = test.GetOutput().GetFieldData().GetArray("SimulationSeconds").GetValue(0)
    require(again == first, "scrubbing time reran the simulation")
    require((vtk_to_numpy(test.GetOutput().GetPoints().GetData()) == end).all(), "same frame again")
    require(not (mid == end).all(), "another time is another frame")
    require(test.GetOutput().GetFieldData().GetArray("Time").GetValue(0) == 1.0, "frame time")
    table = test.GetOutputDataObject(1)
    require(table.GetNumberOfRows() == 5, "table rows")
    # Held ends: both stay exactly put in a contraction; the rest moves.
    held = vtk_to_numpy(test.GetOutput().GetPointData().GetArray("HeldNode"))
    x0 = vtk_to_numpy(rest.GetPoints().GetData())
    d = abs(mid - x0).max(axis=1)
    require(held.sum() > 0, "some nodes are held")
    require(d[held == 1].max() == 0, "the held ends do not move")
    require(d[held == 0].max() > 0, "the belly moves")
    test.SetMaxActiveStress(5000)  # a property change does rerun it
    test.UpdateTimeStep(1.0)
    rerun = test.GetOutput().GetFieldData().GetArray("SimulationSeconds").GetValue(0)
    require(rerun != first or len(runs) >= 4, "a property change reruns")
    return f"{table.GetNumberOfRows()} frames, {int(held.sum())} held nodes, cache reused"


def case_fibre_array():
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    rest = cmtest.read_vtu(bunny("fem"))
    mesh = vtkUnstructuredGrid()
    mesh.ShallowCopy(rest)
    fibres = numpy_to_vtk(np.tile([0.0, 0.0, 2.0], (mesh.GetNumberOfCells(), 1)), deep=True)
    fibres.SetName("Fibres")
    mesh.GetCellData().AddArray(fibres)
    test = vtkDeformationSimulation()
    test.SetInputData(mesh)
    test.SetFibreArrayName("Fibres")
    test.SetNumberOfFrames(2)
    test.SetStepsPerFrame(5)
    test.Update()
    got = vtk_to_numpy(test.GetOutput().GetCellData().GetArray("FibreDirection"))
    require(np.allclose(got, [0, 0, 1]), "FibreDirection is the array's, normalised")
    errors = []
    test.SetFibreArrayName("NoSuchArray")
    test.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    test.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
    test.Update()
    require(errors, "a missing fibre array is an error")
    return "cell fibre array used; a missing one refused"


def case_tissues():
    """Tissues by label: the label-image muscle (Data/muscle_labels.mha, belly
    1, tendons 2) with MaterialParameters "2 stiffness=10 activation=0" runs
    bit for bit as the same mesh with label 2 marked by the Tendon array, and
    otherwise than with label 2 active; the CLI's --tissues is the same; a
    bad table is refused, saying what is wrong."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    out = "muscle_labels.vtu"
    if not os.path.exists(out):
        p = cmtest.run_cli(cmtest.data("muscle_labels.mha"), "--cells", 12, "--levels", 0, "-o", out, "--quiet")
        require(p.returncode == 0, f"crystalmesh failed: {p.stderr.strip()[-400:]}")
    rest = cmtest.read_vtu(out)
    labels = vtk_to_numpy(rest.GetCellData().GetArray("Material"))
    require(set(labels.tolist()) == {1, 2}, f"labels {sorted(set(labels.tolist()))}")

    def run(mesh, table=None):
        test = vtkDeformationSimulation()
        test.SetInputData(mesh)
        test.SetNumberOfFrames(4)
        test.SetStepsPerFrame(15)
        if table is not None:
            test.SetMaterialParameters(table)
        errors = []
        test.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(o.GetClassName()))
        test.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
        test.UpdateTimeStep(0.5)
        points = test.GetOutput().GetPoints()
        return test, None if points is None else vtk_to_numpy(points.GetData()).copy(), errors

    marked = vtkUnstructuredGrid()
    marked.ShallowCopy(rest)
    tendon = numpy_to_vtk((labels == 2).astype(np.int8), deep=True)
    tendon.SetName("Tendon")
    marked.GetCellData().AddArray(tendon)
    _, by_marker, _ = run(marked)
    _, by_table, _ = run(rest, "2 stiffness=10 activation=0")
    _, all_muscle, _ = run(rest)
    require((by_table == by_marker).all(), "the table's tendon is the Tendon marker's, bit for bit")
    require(not (by_table == all_muscle).all(), "a passive, stiffer label 2 changes the contraction")
    p = subprocess.run([DEFORM, out, "--tissues", "2 stiffness=10 activation=0", "--frames", "3",
                        "--steps-per-frame", "10", "-o", "tissues.pvd", "--quiet"], capture_output=True, text=True)
    require(p.returncode == 0, f"--tissues failed: {p.stderr.strip()[-300:]}")
    said = []
    for table, words in (("7 stiffness=2", "no cell"), ("2 stiffness=-1", "stiffness=s"),
                         ("2 stiff=10", "stiffness=s"), ("x stiffness=2", "not a material label"),
                         ("2 activation=0; 2 stiffness=3", "twice")):
        p = subprocess.run([DEFORM, out, "--tissues", table, "-o", "bad.pvd", "--quiet"],
                           capture_output=True, text=True, timeout=60)
        require(p.returncode != 0, f"--tissues {table!r} accepted")
        require(words in p.stderr.lower() and "--tissues" in p.stderr, f"{table!r}: {p.stderr.strip()!r}")
        said.append(p.stderr.strip().splitlines()[-1])
    bunny_mesh = cmtest.read_vtu(bunny("fem"))
    _, points, errors = run(bunny_mesh, "1 stiffness=2")
    require(errors and points is None, "a table on a mesh without Material is refused")
    moved = np.abs(by_table - vtk_to_numpy(rest.GetPoints().GetData())).max()
    return (f"{len(labels)} tets ({int((labels == 2).sum())} of label 2), tendon by table = by marker, "
            f"max move {moved:.3g}; refused: {said[0][:90]}")


def case_bad_input():
    test = vtkDeformationSimulation()
    test.SetInputData(vtkUnstructuredGrid())
    errors = []
    test.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    test.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
    test.Update()
    require(errors, "an empty input is an error")
    out = []
    for args, words in ((["--scenario", "bend"], "scenario"), (["--frames", "1"], "frames"),
                        (["--strain", "1.5"], "strain"), (["-o", "x.vtu"], ".pvd"),
                        (["--bulk-modulus", "0"], "bulk")):
        argv = [DEFORM, bunny("fem")] + (args if "-o" in args else args + ["-o", "bad.pvd"])
        p = subprocess.run(argv, capture_output=True, text=True, timeout=60)
        require(p.returncode != 0, f"{args} accepted")
        require(words in p.stderr.lower(), f"{args}: message {p.stderr.strip()!r}")
        out.append(p.stderr.strip().splitlines()[-1])
    p = subprocess.run([DEFORM, cmtest.data("bunny.ply"), "-o", "bad.pvd"], capture_output=True, text=True)
    require(p.returncode != 0 and "format" in p.stderr, "a surface is not a tet mesh")
    return "; ".join(out)


def case_plugin_proxy():
    from paraview import simple as pv
    pv.LoadPlugin(cmtest.PLUGIN, remote=False)
    reader = pv.XMLUnstructuredGridReader(FileName=[bunny("fem")])
    test = pv.DeformationSimulation(Input=reader, Scenario="Compression", NumberOfFrames=4,
                              StepsPerFrame=10)
    times = list(test.TimestepValues)
    require(len(times) == 4 and times[-1] == 1, f"TimestepValues {times}")
    test.UpdatePipeline(times[-1])
    arrays = [test.CellData[i].Name for i in range(len(test.CellData))]
    require("AspectRatio" in arrays and "FibreDirection" in arrays, f"cell arrays {arrays}")
    table = pv.servermanager.Fetch(test, idx=1)
    require(table.GetNumberOfRows() == 4, f"{table.GetNumberOfRows()} table rows via the proxy")
    require(table.GetColumnByName("RelativeMaxAspectChange") is not None, "figure 11's column")
    return f"{len(times)} time steps, table of {table.GetNumberOfRows()} rows on port 1"


for method in METHODS:
    for scenario in SCENARIOS:
        run_case(f"bunny {method}: {scenario}", scenario_case(method, scenario))
for method in METHODS:
    for scenario in SCENARIOS:
        run_case(f"muscle {method}: {scenario}", scenario_case(method, scenario, "muscle"))
run_case("filter: temporal output, cached run", case_filter_temporal)
run_case("fibre directions from a cell array", case_fibre_array)
run_case("tissues by material label", case_tissues)
run_case("bad input refused", case_bad_input)
run_case("plugin proxy: time steps and the table port", case_plugin_proxy)
cmtest.finish()
