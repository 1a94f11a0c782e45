#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark of the deformation simulation (issue 8): steps per second and total
time per scenario on bunny meshes of about 20,000 and 100,000 tets.

    pvpython scripts/benchmark_deform.py [--cells 11,21] [--frames 21]
        [--steps-per-frame 40] [--scenarios contraction,compression,twist]
        [--threads N] [--markdown]

Each mesh is made once by crystalmesh (--levels 1, default compression);
each scenario then runs in-process through vtkDeformationSimulation. The time is
the simulation's own (SimulationSeconds: model set-up, the stable step's
power iterations and every step), not the table or the frame output."""
import argparse
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "lib", "python3", "dist-packages"))
from crystalmesh import vtkDeformationSimulation  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402

BIN = os.environ.get("CRYSTALMESH_BIN", os.path.join(ROOT, "build", "bin", "crystalmesh"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", default="11,21")
    ap.add_argument("--frames", type=int, default=21)
    ap.add_argument("--steps-per-frame", type=int, default=40)
    ap.add_argument("--scenarios", default="contraction,compression,twist")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    if args.threads:
        os.environ["VTK_SMP_MAX_THREADS"] = str(args.threads)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for cells in args.cells.split(","):
            vtu = os.path.join(tmp, f"bunny_{cells}.vtu")
            subprocess.run([BIN, os.path.join(ROOT, "Data", "bunny.ply"), "--cells", cells, "--levels", "1",
                            "-o", vtu, "--quiet"], check=True)
            reader = vtkXMLUnstructuredGridReader()
            reader.SetFileName(vtu)
            reader.Update()
            tets = reader.GetOutput().GetNumberOfCells()
            for scenario in args.scenarios.split(","):
                test = vtkDeformationSimulation()
                test.SetInputConnection(reader.GetOutputPort())
                test.SetScenario({"contraction": 0, "compression": 1, "twist": 2}[scenario])
                test.SetNumberOfFrames(args.frames)
                test.SetStepsPerFrame(args.steps_per_frame)
                start = time.time()
                test.Update()
                wall = time.time() - start
                fd = test.GetOutput().GetFieldData()
                seconds = fd.GetArray("SimulationSeconds").GetValue(0)
                steps = fd.GetArray("Steps").GetValue(0)
                cg = fd.GetArray("MeanCGIterations").GetValue(0)
                table = test.GetOutputDataObject(1)
                n = table.GetNumberOfRows()
                if n < args.frames:
                    print(f"  only {n} of {args.frames} frames: the run diverged", flush=True)
                change = max(table.GetValueByName(r, "RelativeMaxAspectChange").ToDouble() for r in range(n))
                inverted = max(table.GetValueByName(r, "InvertedTets").ToDouble() for r in range(n))
                rows.append((cells, tets, scenario, int(steps), seconds, steps / seconds, cg, wall, change, inverted))
                print(f"--cells {cells}: {tets} tets, {scenario}: {steps:.0f} steps in {seconds:.1f} s "
                      f"({steps / seconds:.1f} steps/s, mean CG {cg:.1f}), filter {wall:.1f} s, "
                      f"worst max-aspect change {100 * change:+.1f}%, inverted {inverted:.0f}", flush=True)
    if args.markdown:
        print("| --cells | tets | scenario | steps | simulation s | steps/s | mean CG iterations | filter s | worst max-aspect change | inverted |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]:.1f} | {r[5]:.1f} | {r[6]:.1f} | {r[7]:.1f} | "
                  f"{100 * r[8]:+.1f}% | {r[9]:.0f} |")


if __name__ == "__main__":
    main()
