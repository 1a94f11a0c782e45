#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""CrystalMesh beside CGAL Mesh_3 on a label image (issue "several
materials"), every label a material, at matched tet counts, both meshes
checked per material by the same checker.

    pvpython scripts/benchmark_cgal.py [--markdown] [--keep DIR] [--image IMAGE.mha]

The peer is scripts/cgal/mesh_label_image.cpp (CGAL's Labeled_mesh_domain_3
and make_mesh_3 with Lloyd, ODT, perturbation and exudation, sequential),
built here with g++ against Debian's libcgal-dev (`apt-get install
libcgal-dev`; nothing of CGAL is in this repository) into
build/cgal/mesh_label_image, or taken from CGAL_MESHER.

For each setting (the default, and --cells 32 --levels 0):
1. `build/bin/crystalmesh IMAGE --labels all -o OUT.vtu`, timed by wall clock
   (two threads);
2. the image is written as INR (what CGAL's Image_3 reads) and meshed by the
   peer with SIZE (facet and cell size; facet distance SIZE/2, facet angle
   30, radius-edge ratio 3, as CGAL's liver example scales them). SIZE
   starts from the tet count of a first run at 8 and takes secant steps on
   log(tets) against log(SIZE) (benchmark_quartet.next_dx) until CGAL's tet
   count is within 20% of CrystalMesh's, at most 6 runs; only the last is
   reported;
3. both meshes go through Testing/Python/lib/meshcheck_materials.py: per
   material tets, smallest and largest dihedral angle, largest aspect ratio
   (longest edge / shortest altitude), its volume against its voxels, and
   whether its sub-mesh is manifold.

The verdict, per material both meshes hold: CrystalMesh's smallest dihedral
angle is at least CGAL's, its largest at most CGAL's and its max aspect at
most CGAL's. CrystalMesh smooths the labels before meshing (a label thinner
than the smoothing, such as the liver's label 84 of 2 voxels, is left out
with a warning); CGAL meshes the voxels' staircase as they are."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
import benchmark_materials as bm  # noqa: E402
import benchmark_quartet as bq  # noqa: E402
import meshcheck as mc  # noqa: E402
import meshcheck_materials as mcm  # noqa: E402

SOURCE = os.path.join(ROOT, "scripts", "cgal", "mesh_label_image.cpp")
SETTINGS = bm.SETTINGS
TOLERANCE = 0.20  # the "same tet count within 20%"
MAX_RUNS = 6
FIRST_SIZE = 8.0


def cgal_binary(work):
    given = os.environ.get("CGAL_MESHER")
    if given:
        return given
    out = os.path.join(ROOT, "build", "cgal", "mesh_label_image")
    if os.path.exists(out) and os.path.getmtime(out) >= os.path.getmtime(SOURCE):
        return out
    if not os.path.isdir("/usr/include/CGAL"):
        sys.exit("benchmark_cgal: CGAL is not installed: apt-get install libcgal-dev "
                 "(or set CGAL_MESHER to a built scripts/cgal/mesh_label_image)")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    print("building the CGAL peer (about a minute)", file=sys.stderr, flush=True)
    subprocess.run(["g++", "-O2", "-DNDEBUG", "-DCGAL_NDEBUG", "-std=c++17", SOURCE, "-o", out,
                    "-lgmp", "-lmpfr"], check=True)
    return out


def write_inr(image, path):
    """The label image as INR (8-bit unsigned), and its origin (INR has none)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkMetaImageReader
    r = vtkMetaImageReader()
    r.SetFileName(image)
    r.Update()
    img = r.GetOutput()
    labels = vtk_to_numpy(img.GetPointData().GetScalars())
    if labels.min() < 0 or labels.max() > 255:
        sys.exit("benchmark_cgal: labels outside 0-255 are not written as 8-bit INR")
    d, s = img.GetDimensions(), img.GetSpacing()
    head = (f"#INRIMAGE-4#{{\nXDIM={d[0]}\nYDIM={d[1]}\nZDIM={d[2]}\nVDIM=1\nTYPE=unsigned fixed\n"
            f"PIXSIZE=8 bits\nSCALE=2**0\nCPU=decm\nVX={s[0]!r}\nVY={s[1]!r}\nVZ={s[2]!r}\n")
    head += "\n" * (256 - len(head) - 4) + "##}\n"  # the header is 256 bytes
    with open(path, "wb") as f:
        f.write(head.encode() + labels.astype(np.uint8).tobytes())
    return img.GetOrigin()


def cgal(binary, inr, origin, size, out):
    """One peer run: (tets, wall seconds, peak MiB)."""
    start = time.time()
    p = subprocess.Popen([binary, inr, repr(size), out] + [repr(o) for o in origin],
                         stdout=subprocess.PIPE, text=True)
    text = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise SystemExit(f"the CGAL peer failed at size {size}")
    return int(text.split()[1]), time.time() - start, usage.ru_maxrss / 1024.0


def match_cgal(binary, inr, origin, target, work, tag):
    size, runs, best = FIRST_SIZE, [], None
    out = os.path.join(work, f"cgal_{tag}.vtk")
    for _ in range(MAX_RUNS):
        tets, wall, mem = cgal(binary, inr, origin, size, out)
        runs.append((size, tets))
        print(f"    cgal size {size:.4g}: {tets} tets, {wall:.1f} s", file=sys.stderr, flush=True)
        if best is None or abs(np.log(tets / target)) < abs(np.log(best[1] / target)):
            best = (size, tets)
        if abs(tets / target - 1) <= TOLERANCE:
            return out, size, wall, mem, len(runs), True
        size = bq.next_dx(runs, target)
    tets, wall, mem = cgal(binary, inr, origin, best[0], out)
    return out, best[0], wall, mem, len(runs) + 1, False


def read_legacy(path):
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
    r = vtkUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def materials(rep):
    return sorted(int(k[1:-len("_tets")]) for k in rep
                  if k.startswith("m") and k.endswith("_tets") and k[1:-len("_tets")].isdigit())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--keep", help="keep the meshes in DIR")
    ap.add_argument("--image", default=bm.LIVER, help="a label image (.mha), labels 0-255")
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="cm_cgal_")
    os.makedirs(work, exist_ok=True)
    binary = cgal_binary(work)
    inr = os.path.join(work, "labels.inr")
    origin = write_inr(args.image, inr)
    voxels = bm.voxel_volumes(args.image)
    rows, verdicts = [], []
    for name, extra in SETTINGS.items():
        tag = name.replace(" ", "_").replace(",", "")
        mesh = os.path.join(work, f"crystalmesh_{tag}.vtu")
        print(f"{name}: crystalmesh", file=sys.stderr, flush=True)
        t_cm, m_cm = bm.run([args.image, "--labels", "all", "-o", mesh, "--quiet"] + extra)
        cm = mcm.check(mc.read_grid(mesh))
        out, size, t_cg, m_cg, runs, matched = match_cgal(binary, inr, origin, cm["tets"], work, tag)
        cg = mcm.check(read_legacy(out))
        for mesher, rep, wall, mem, how in (("CrystalMesh", cm, t_cm, m_cm, "2 threads"),
                                            ("CGAL Mesh_3", cg, t_cg, m_cg,
                                             f"1 thread, size {size:.3g} ({runs} runs"
                                             + ("" if matched else ", not matched") + ")")):
            for m in materials(rep):
                p = f"m{m}_"
                volume = f"{100 * (rep[p + 'volume'] / voxels[m] - 1):+.1f}%" if m in voxels else ""
                rows.append((name, mesher, m, rep[p + "tets"], f"{rep[p + 'min_dihedral']:.1f}",
                             f"{rep[p + 'max_dihedral']:.1f}", f"{rep[p + 'max_aspect']:.2f}", volume,
                             "yes" if rep[p + "manifold"] else "NO", rep["tets"], rep["inverted"],
                             f"{wall:.1f} s, {mem:.0f} MiB", how))
        for m in sorted(set(materials(cm)) | set(materials(cg))):
            p = f"m{m}_"
            if m not in materials(cm) or m not in materials(cg):
                verdicts.append(f"{name}, label {m}: only in {'CrystalMesh' if m in materials(cm) else 'CGAL'}'s mesh")
                continue
            better = (cm[p + "min_dihedral"] >= cg[p + "min_dihedral"], cm[p + "max_dihedral"] <= cg[p + "max_dihedral"],
                      cm[p + "max_aspect"] <= cg[p + "max_aspect"])
            verdicts.append(f"{name}, label {m}: min dihedral {'yes' if better[0] else 'NO'}, "
                            f"max dihedral {'yes' if better[1] else 'NO'}, max aspect {'yes' if better[2] else 'NO'}")
    head = ("setting", "mesher", "material", "tets", "min dihedral", "max dihedral", "max aspect",
            "volume vs voxels", "manifold", "mesh tets", "inverted", "wall, peak", "run")
    bm.print_table(head, rows, args.markdown)
    print()
    print("CrystalMesh at least as good as CGAL, per material:")
    for v in verdicts:
        print("- " + v)
    if args.keep:
        print(f"(meshes in {work})")
    else:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
