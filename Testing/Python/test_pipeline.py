# SPDX-License-Identifier: BSD-3-Clause
"""The four stages built one by one in pvpython give exactly the mesh
vtkCrystallineMesher gives in one step (same points, tets and quality), on a
surface (bunny: the stages given it in the mesher's scale-free frame, their
mesh taken back to world units) and on a level-set image with the surface
for the fit (elephant); compression gives the same mesh on 1 and 2 threads; and the
mesher's progress (ParaView's bar, the CLI's line) only moves forward, overall
and within each stage, from 0 to 1."""

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from crystalmesh import (vtkBCCLatticeSource, vtkBoundaryCompressor, vtkCrystallineMesher,
                         vtkEnvelopedNodeSelector, vtkRedGreenRefiner, vtkSurfaceToSignedDistance)

import cmtest
from cmtest import require, run_case

CELLS, LEVELS = 10, 2


def read_surface(name):
    reader = cmtest.surface_reader(name)
    reader.Update()
    return reader.GetOutput()


def stage_by_stage(surface):
    sdf = vtkSurfaceToSignedDistance()
    sdf.SetInputData(surface)
    sdf.SetDimension(vtkCrystallineMesher.AutomaticVoxels(CELLS, LEVELS))
    lattice = vtkBCCLatticeSource()
    lattice.SetInputConnection(sdf.GetOutputPort())
    lattice.SetNumberOfCells(CELLS)
    refiner = vtkRedGreenRefiner()
    refiner.SetInputConnection(0, lattice.GetOutputPort())
    refiner.SetLevelSetConnection(sdf.GetOutputPort())
    refiner.SetMaxLevel(LEVELS)
    selector = vtkEnvelopedNodeSelector()
    selector.SetInputConnection(0, refiner.GetOutputPort())
    selector.SetInputConnection(1, sdf.GetOutputPort())
    compressor = vtkBoundaryCompressor()
    compressor.SetInputConnection(0, selector.GetOutputPort())
    compressor.SetLevelSetConnection(sdf.GetOutputPort())
    compressor.SetInputData(2, surface)
    compressor.Update()
    sdf.Update()
    return compressor.GetOutput(), sdf.GetOutput()


def same_mesh(a, b, what):
    require(a.GetNumberOfCells() > 1000, f"{what}: only {a.GetNumberOfCells()} tets")
    require(a.GetNumberOfCells() == b.GetNumberOfCells(),
            f"{what}: {a.GetNumberOfCells()} tets against {b.GetNumberOfCells()}")
    require(a.GetNumberOfPoints() == b.GetNumberOfPoints(),
            f"{what}: {a.GetNumberOfPoints()} points against {b.GetNumberOfPoints()}")
    pa, pb = (vtk_to_numpy(m.GetPoints().GetData()) for m in (a, b))
    ca, cb = (vtk_to_numpy(m.GetCells().GetConnectivityArray()) for m in (a, b))
    require(np.array_equal(ca, cb), f"{what}: the tets differ")
    worst = float(np.abs(pa - pb).max())
    require(worst == 0.0, f"{what}: points differ by up to {worst:g}")
    qa, qb = (vtk_to_numpy(m.GetCellData().GetArray("AspectRatio")) for m in (a, b))
    require(np.array_equal(qa, qb), f"{what}: AspectRatio differs")
    return f"{a.GetNumberOfCells()} tets, {a.GetNumberOfPoints()} points identical"


def case_surface():
    surface = read_surface("bunny.ply")
    # The mesher meshes a surface in its frame: the stages, given the surface
    # in that frame, make the same mesh, which goes back to world units.
    framed, centre, size = cmtest.in_frame(surface)
    staged, _ = stage_by_stage(framed)
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.util.numpy_support import numpy_to_vtk
    world = vtkPoints()
    world.SetDataTypeToDouble()
    world.SetData(numpy_to_vtk(centre + size * vtk_to_numpy(staged.GetPoints().GetData()), deep=1))
    staged.SetPoints(world)
    mesher = cmtest.configured(vtkCrystallineMesher(), surface, NumberOfCells=CELLS, Levels=LEVELS)
    mesher.Update()
    out = mesher.GetOutput()
    names = out.GetFieldData().GetAbstractArray("StageNames")
    stages = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
    require(stages == ["level set", "lattice", "refine", "select", "compress"],
            f"stage record {stages}")
    return same_mesh(staged, out, "bunny") + f"; stages {stages}"


def case_level_set_with_surface():
    surface = read_surface("elephant.off")
    staged, level_set = stage_by_stage(surface)
    mesher = cmtest.configured(vtkCrystallineMesher(), level_set, NumberOfCells=CELLS, Levels=LEVELS)
    mesher.SetInputData(1, surface)
    mesher.Update()
    return same_mesh(staged, mesher.GetOutput(), "elephant level set")


def case_threads():
    outs = []
    for threads in (1, 2):
        out = f"threads{threads}.vtu"
        p = cmtest.run_cli(cmtest.data("bunny.ply"), "-o", out, "--cells", 14, "--levels", 1,
                           "--threads", threads, "--quiet")
        require(p.returncode == 0, f"--threads {threads}: {p.stderr.strip()[-300:]}")
        outs.append(cmtest.read_vtu(out))
    return same_mesh(outs[0], outs[1], "1 against 2 threads")


def case_progress():
    from vtkmodules.vtkCommonCore import vtkCommand
    surface = read_surface("bunny.ply")
    mesher = cmtest.configured(vtkCrystallineMesher(), surface, NumberOfCells=CELLS, Levels=LEVELS)
    seen = []
    mesher.AddObserver(vtkCommand.ProgressEvent, lambda o, e: seen.append(
        (o.GetProgressText() or "", o.GetProgress(), o.GetStageProgress())))
    mesher.Update()
    require(len(seen) > 20, f"only {len(seen)} progress events")
    overall = [p for _, p, _ in seen]
    back = [(seen[i - 1], seen[i]) for i in range(1, len(seen)) if overall[i] < overall[i - 1]]
    require(not back, f"the progress went back {len(back)} times, first {back[:1]}")
    require(overall[0] <= 0.01 and overall[-1] == 1.0, f"progress runs {overall[0]} .. {overall[-1]}")
    stages = []
    for i, (text, _, f) in enumerate(seen):
        if text and (not stages or stages[-1][0] != text):
            stages.append((text, []))
        if text:
            stages[-1][1].append(f)
    for text, fs in stages:
        bad = [k for k in range(1, len(fs)) if fs[k] < fs[k - 1]]
        require(not bad, f"stage {text}: its progress went back at event {bad[:1]} "
                f"({fs[bad[0] - 1]:.3f} -> {fs[bad[0]]:.3f})" if bad else "")
    return f"{len(seen)} events, forward only through {[t for t, _ in stages]}"


run_case("stage by stage = vtkCrystallineMesher (surface)", case_surface)
run_case("stage by stage = vtkCrystallineMesher (level set + surface)", case_level_set_with_surface)
run_case("1 thread = 2 threads", case_threads)
run_case("progress moves forward", case_progress)
cmtest.finish()
