#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""README's figure after the paper's figure 11, headless: the relative change
of the max aspect ratio against time during an isometric contraction of the
muscle shape (Data/muscle.ply, tendon cells marked by
scripts/muscle_shape.py), one curve per compression method; and, dashed,
the same for the shape as a label image (Data/muscle_labels.mha: belly 1,
tendons 2), meshed as two materials sharing their interface and simulated
with the tendons given by label (MaterialParameters "2 stiffness=10
activation=0", the tissue the Tendon marker gives).

    pvpython scripts/figure11.py [--cells 16] [--levels 1] [--steps-per-frame 40]
                                 [-o Documentation/deformation_figure11.png]

Prints a markdown table of each method's initial and worst max aspect ratio
and its peak relative change (the figures README quotes)."""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "lib", "python3", "dist-packages"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from crystalmesh import vtkDeformationSimulation  # noqa: E402
import muscle_shape  # noqa: E402

BIN = os.environ.get("CRYSTALMESH_BIN", os.path.join(ROOT, "build", "bin", "crystalmesh"))

METHODS = [("optimization", "optimization (paper 8)"), ("mass-spring", "mass-spring (7.1)"),
           ("fem", "finite elements (7.2)")]


def contraction(vtu, steps_per_frame, frames, tissues=None):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu)
    test = vtkDeformationSimulation()
    test.SetInputConnection(reader.GetOutputPort())
    if tissues:
        test.SetMaterialParameters(tissues)
    test.SetScenarioToContraction()
    test.SetStepsPerFrame(steps_per_frame)
    test.SetNumberOfFrames(frames)
    start = time.time()
    test.Update()
    seconds = time.time() - start
    table = test.GetOutputDataObject(1)
    col = lambda name: [table.GetValueByName(r, name).ToDouble() for r in range(table.GetNumberOfRows())]
    return col("Time"), col("RelativeMaxAspectChange"), col("MaxAspectRatio"), col("InvertedTets"), seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", default="16")
    ap.add_argument("--levels", default="1")
    ap.add_argument("--steps-per-frame", type=int, default=40)
    ap.add_argument("--frames", type=int, default=21)
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "Documentation", "deformation_figure11.png"))
    args = ap.parse_args()
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    rows = []
    colours = {}
    with tempfile.TemporaryDirectory() as tmp:
        def add(name, vtu, cells, tendons, tissues=None, **style):
            """Contract the mesh `vtu`: its curve on the axes, its row in the table."""
            t, change, aspect, inverted, seconds = contraction(vtu, args.steps_per_frame, args.frames, tissues)
            line, = ax.plot(t, [100 * c for c in change], markersize=3, **style)
            peak = max(change)
            rows.append(f"| {name} | {cells} ({tendons}) | {aspect[0]:.2f} | {max(aspect):.2f} | "
                        f"{100 * peak:+.1f}% at t = {t[change.index(peak)]:.2f} | {100 * change[-1]:+.1f}% | "
                        f"{max(inverted):.0f} | {seconds:.1f} |")
            return line.get_color()

        for method, label in METHODS:
            vtu = os.path.join(tmp, f"muscle_{method}.vtu")
            tendons, cells = muscle_shape.mesh(method, vtu, "--cells", args.cells, "--levels", args.levels)
            colours[method] = add(method, vtu, cells, f"{tendons} tendon", label=label, marker="o")
        # The label image: the tendons are label 2, a material of the mesh.
        for method, label in METHODS:
            vtu = os.path.join(tmp, f"muscle_labels_{method}.vtu")
            subprocess.run([BIN, muscle_shape.LABELS, "--compression", method, "-o", vtu, "--quiet",
                            "--cells", args.cells, "--levels", args.levels], check=True,
                           stderr=subprocess.DEVNULL)
            reader = vtkXMLUnstructuredGridReader()
            reader.SetFileName(vtu)
            reader.Update()
            material = vtk_to_numpy(reader.GetOutput().GetCellData().GetArray("Material"))
            add(f"{method}, labels", vtu, len(material), f"{int((material == 2).sum())} label 2",
                muscle_shape.TENDON_TISSUE, label=f"{label}, labels", marker="s", linestyle="--",
                color=colours[method])
    ax.set_xlabel("time (activation sin²(πt): 0 → 1 at t = 0.5 → 0)")
    ax.set_ylabel("max aspect ratio change (%)")
    ax.set_title(f"Isometric contraction of the muscle shape (--cells {args.cells} --levels {args.levels})",
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    os.makedirs(os.path.dirname(args.output), exist_ok=True)
    fig.savefig(args.output)
    print(f"wrote {args.output}")
    print("| compression | tets | max aspect, frame 0 | worst max aspect | peak change | at the end | inverted | seconds |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
