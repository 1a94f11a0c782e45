# SPDX-License-Identifier: BSD-3-Clause
"""The mesher under MPI (issue "past one machine"): crystalmesh-mpi and pvbatch.

- `mpirun -np N crystalmesh-mpi --threads 1` for N = 1, 2, 3 and 4
  (oversubscribed on a 2-core machine; the processes divide the
  compression's sweeps) writes a .pvtu of N pieces that, each read alone and then
  merged by GlobalIds, is crystalmesh's mesh of the same input bit for bit:
  points, tets, every point and cell array and the field data (lib/pieces.py
  says what is compared and what the merge checks: every point owned by
  exactly one piece, shared points the same in each). For the bunny, uniform
  and adaptive, the dragon, and the liver label image with all its labels
  (at 2 mm voxels: at the image's own the level set alone takes a minute).
  The 4-piece mesh, merged, is also judged by the independent meshcheck: no
  inverted tet, conforming, a manifold boundary.
- `mpirun -np 2 pvbatch Examples/mesh_in_parallel.py`: ParaView's own
  parallel engine asks the Crystalline Mesher for one piece per process;
  the pieces ParaView writes are again crystalmesh's mesh. So are those a
  client connected to `mpirun -np 2 pvserver` saves.
- Asked for a piece with one ghost level (as ParaView's views ask), the
  mesher adds the tets around the piece, marked DUPLICATECELL.
- Faults: a bad option stops every process with one message and writes
  nothing; a process that cannot write its piece (a folder is in the way)
  ends the job with its message, naming its rank, on rank 0's output, and no
  .pvtu nor any other piece is left; an output that is no .pvtu is refused.

Open MPI's shared-memory single copy hangs in containers (a job of two
pvbatch processes never ends): OMPI_MCA_btl_vader_single_copy_mechanism=none
turns it off. --allow-run-as-root: CI runs as root. --bind-to none: a pvbatch
or pvserver process runs on 2 threads, which Open MPI's default binding
would put on one core.
"""
import glob
import os
import shutil
import subprocess
import sys

import cmtest
import pieces
from cmtest import data, require, run_case

MPI_BIN = os.environ.get("CRYSTALMESH_MPI_BIN", "crystalmesh-mpi")
# pvpython is itself an MPI singleton: the variables Open MPI gave it would
# make mpirun's processes join pvpython's job instead of their own.
ENV = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
ENV["OMPI_MCA_btl_vader_single_copy_mechanism"] = "none"
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]


def mpirun(n, *args, timeout=600):
    return subprocess.run(MPIRUN + ["-np", str(n), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=ENV)


def serial(name, inputs, options):
    out = f"{name}_serial.vtu"
    p = cmtest.run_cli(*inputs, "-o", out, "--quiet", *options)
    require(p.returncode == 0, f"crystalmesh failed: {p.stderr.strip()[-400:]}")
    return out


def same_in_pieces(name, inputs, options):
    def case():
        vtu = serial(name, inputs, options)
        told = []
        for n in (1, 2, 3, 4):
            out = f"{name}_{n}.pvtu"
            # (One thread a process, where crystalmesh ran on two: fewer
            # threads than cores' turns, and the mesh must not depend on it.)
            p = mpirun(n, MPI_BIN, *inputs, "-o", out, "--quiet", "--threads", 1, *options)
            require(p.returncode == 0, f"-np {n}: crystalmesh-mpi failed: {p.stderr.strip()[-600:]}")
            files = pieces.piece_files(out)
            require(len(files) == n, f"-np {n}: {len(files)} pieces")
            diff = pieces.differences(vtu, out)
            require(not diff, f"-np {n}: not the serial mesh: {'; '.join(diff)}")
            told.append(f"{n}: {[pieces.read_vtu(f).GetNumberOfCells() for f in files]}")
        r = cmtest.meshcheck(pieces.write_merged(f"{name}_4.pvtu", f"{name}_4_merged.vtu"))
        for key, want in (("inverted", 0), ("conforming", 1), ("manifold", 1)):
            require(r[key] == want, f"merged 4 pieces: meshcheck {key} is {r[key]}, want {want}")
        return f"{r['tets']} tets, the serial mesh bit for bit in 1-4 pieces (tets per piece {'; '.join(told)})"
    return case


def pvbatch_example():
    vtu = serial("pvbatch", [data("bunny.ply")], ["--cells", "8", "--levels", "1"])
    example = os.path.join(cmtest.SOURCE, "Examples", "mesh_in_parallel.py")
    shutil.rmtree("pvbatch_out", ignore_errors=True)
    p = mpirun(2, "pvbatch", example, "pvbatch_out", "--cells", 8, "--levels", 1, "--input", data("bunny.ply"))
    require(p.returncode == 0, f"pvbatch failed: {(p.stdout + p.stderr).strip()[-600:]}")
    out = os.path.join("pvbatch_out", "bunny.pvtu")
    require(len(pieces.piece_files(out)) == 2, "two pieces")
    # (The stage records differ: the mesher makes the level set itself here,
    # where crystalmesh makes it before the mesher.)
    diff = pieces.differences(vtu, out, skip_field=["Stage"])
    require(not diff, f"not crystalmesh's mesh: {'; '.join(diff)}")
    return p.stdout.strip().splitlines()[-1]


def pvserver_session():
    """A ParaView client connected to `mpirun -np 2 pvserver`: the mesher runs
    on both server processes, and Save Data writes their two pieces."""
    import socket
    import time
    from paraview import simple as pv
    vtu = serial("served", [data("bunny.ply")], ["--cells", "8", "--levels", "1"])
    with socket.socket() as s:  # a free port
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    log = open("pvserver.log", "w")
    server = subprocess.Popen(MPIRUN + ["-np", "2", "pvserver", f"--server-port={port}"], stdout=log,
                              stderr=subprocess.STDOUT, env=ENV)
    try:
        for _ in range(120):
            time.sleep(0.5)
            if "Accepting connection" in open("pvserver.log").read():
                break
        require(server.poll() is None, f"pvserver did not start: {open('pvserver.log').read()[-400:]}")
        pv.Connect("localhost", port)
        pv.LoadPlugin(cmtest.PLUGIN, remote=True)
        mesher = pv.CrystallineMesher(Input=pv.PLYReader(FileNames=[data("bunny.ply")]), NumberOfCells=8,
                                      Levels=1)
        out = os.path.abspath("served.pvtu")
        pv.SaveData(out, proxy=mesher)
        pv.Disconnect()
    finally:
        try:
            server.wait(timeout=10)  # (it exits when its client has gone: not always at once)
        except subprocess.TimeoutExpired:
            server.terminate()
            server.wait(timeout=30)
    require(len(pieces.piece_files(out)) == 2, "two pieces, one per server process")
    diff = pieces.differences(vtu, out, skip_field=["Stage"])
    require(not diff, f"not crystalmesh's mesh: {'; '.join(diff)}")
    return f"{pieces.read_vtu(vtu).GetNumberOfCells()} tets in 2 pieces from 2 server processes"


def ghost_levels():
    """vtkCrystallineMesher asked for piece p of 3 with one ghost level (as
    ParaView's views ask): the piece's own tets are a third of the mesh,
    the ghost tets (vtkGhostType DUPLICATECELL) are exactly the other tets
    that share a point with them, and the owned tets of the three pieces are
    the mesh, each once."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    from crystalmesh import vtkCrystallineMesher
    reader = cmtest.surface_reader("bunny.ply")  # (kept: the connection does not hold it)
    mesher = vtkCrystallineMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetNumberOfCells(8)
    mesher.SetLevels(0)
    mesher.UpdatePiece(0, 1, 0)
    whole = vtkUnstructuredGrid()
    whole.DeepCopy(mesher.GetOutput())
    tets = pieces.tets_of(whole)
    owned = np.zeros(len(tets), dtype=int)
    told = []
    for p in range(3):
        mesher.UpdatePiece(p, 3, 1)
        piece = mesher.GetOutput()
        cid = vtk_to_numpy(piece.GetCellData().GetGlobalIds())
        ghost = vtk_to_numpy(piece.GetCellData().GetArray("vtkGhostType"))
        own, extra = cid[ghost == 0], cid[ghost != 0]
        require((ghost[ghost != 0] == 1).all(), "ghost cells are marked DUPLICATECELL (1)")
        owned[own] += 1
        touched = np.zeros(whole.GetNumberOfPoints(), dtype=bool)
        touched[tets[own].reshape(-1)] = True
        neighbours = np.flatnonzero(touched[tets].any(axis=1))
        want = np.setdiff1d(neighbours, own)
        require(np.array_equal(np.sort(extra), want),
                f"piece {p}: {len(extra)} ghost tets, {len(want)} tets share a point with its own")
        told.append(f"{len(own)} own + {len(extra)} ghost")
    require((owned == 1).all(), f"{int((owned != 1).sum())} tets not owned by exactly one piece")
    return f"{len(tets)} tets in 3 pieces: {'; '.join(told)}"


def left_behind(stem):
    return sorted(glob.glob(stem + ".pvtu") + [f for f in glob.glob(stem + "_*.vtu") if os.path.isfile(f)])


def bad_option():
    p = mpirun(3, MPI_BIN, data("bunny.ply"), "-o", "bad.pvtu", "--envelope-fraction", 7)
    require(p.returncode != 0, "a bad option fails the job")
    said = p.stderr.count("--envelope-fraction must be")
    require(said == 1, f"the message comes once, not {said} times: {p.stderr[-400:]}")
    require(not left_behind("bad"), f"nothing written: {left_behind('bad')}")
    return p.stderr.strip().splitlines()[0]


def piece_not_written():
    os.makedirs("blocked_1.vtu", exist_ok=True)  # rank 1's piece cannot be written
    p = mpirun(3, MPI_BIN, data("bunny.ply"), "-o", "blocked.pvtu", "--cells", 6, "--levels", 0, "--quiet")
    require(p.returncode != 0, "a piece that cannot be written fails the job")
    require("[rank 1] crystalmesh-mpi: cannot write piece 1" in p.stderr,
            f"rank 1's message is printed: {p.stderr[-600:]}")
    require(not left_behind("blocked"), f"no .pvtu and no piece left: {left_behind('blocked')}")
    return [line for line in p.stderr.splitlines() if "[rank 1]" in line][0]


def not_pvtu():
    p = mpirun(2, MPI_BIN, data("bunny.ply"), "-o", "one.vtu")
    require(p.returncode != 0 and "give -o OUTPUT.pvtu" in p.stderr, f"refused: {p.stderr[-300:]}")
    require(not os.path.exists("one.vtu"), "nothing written")
    return p.stderr.strip().splitlines()[0]


CASES = {
    "bunny_uniform": same_in_pieces("bunny_uniform", [data("bunny.ply")], ["--cells", "12", "--levels", "0"]),
    "bunny_adaptive": same_in_pieces("bunny_adaptive", [data("bunny.ply")], ["--cells", "8", "--levels", "2"]),
    "dragon": same_in_pieces("dragon", [data("dragon.ply")], ["--cells", "10", "--levels", "1"]),
    "liver_all_labels": same_in_pieces("liver", [data("liver.mha")],
                                       ["--labels", "all", "--cells", "10", "--levels", "0",
                                        "--voxel-size", "2"]),
    "pvbatch_example": pvbatch_example,
    "pvserver_session": pvserver_session,
    "ghost_levels": ghost_levels,
    "bad_option": bad_option,
    "piece_not_written": piece_not_written,
    "not_pvtu": not_pvtu,
}

if __name__ == "__main__":
    for name in sys.argv[1:] or CASES:
        run_case(name, CASES[name], watchdog_s=900)
    cmtest.finish()
