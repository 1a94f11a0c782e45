#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""Are the meshes still bit-identical? A refactoring's guard.

    pvpython scripts/identical_outputs.py --record FILE.json [--bin PATH] [--keep DIR]
    pvpython scripts/identical_outputs.py --against FILE.json [--bin PATH] [--keep DIR]

Runs `crystalmesh` on every shipped surface and on Data/liver.mha --label 255,
each at --cells 16 --levels 1, --cells 32 --levels 0 and --cells 8 --levels 3
(optimization compression), plus mass-spring and FEM compression of the bunny
at --cells 8 --levels 2: 20 meshes. Of each it takes a SHA-256 digest of the
points, the connectivity, the offsets, the cell types and every point, cell
and field array (its name, type, shape and bytes), one digest per item.
--record writes them; --against compares them with a recorded file and names
every recorded item that differs or is missing (arrays added since the
recording are listed as new, and do not count as a difference). The field array StageSeconds (wall times) is left
out: it differs from run to run. So do the means of the quality summary
(the third component of AspectRatioStats, MinDihedralAngleStats,
MaxDihedralAngleStats, VolumeStats, and MeshMeanAspectRatio): each thread
sums its own share of the tets, in whatever order the threads ran, so even
the same build differs in their last bits between runs. Their values are
recorded and must agree to 1e-12 relative; their minima and maxima exactly.

scripts/identical_outputs.json holds the digests recorded at stop 44 (the
surfaces meshed in their scale-free frame, and the mend and the relax
taking turns where the relax applies: all 15 surface meshes and the two
physics ones changed with the frame, at rounding level first; the liver's
at 16/1 and 8/3, level-set fits, with the turns; the liver's at 32/0 is
bit-identical to the record before), before that at stop 42 (main
at 8b2d539: a surface's level set in double, computed in voxels, and the
mend's and selection's ties broken the same way at every scale; 9 of the
20 meshes, the elephant's, the fandisk's and the liver's label 255 (a label
image's level set stays float), were bit-identical to the record before;
the others changed at rounding level), before that at stop 41 (main
at b282d59: the liver's meshes at 16/1 and 8/3, level-set fits, had
changed with the relax's second pass, 7cbc97b; the other 18 were
bit-identical to the record before), before that those of the meshes made with
the surface's points in double (recorded with the build of 23a1961, which
changed the nine of the OFF shapes, read as doubles, at rounding level;
before, those of the mend that skips the searches of locked tets, recorded
with the build of 1f3461a, which changed two: the bunny's at 8/3 and its
FEM mesh at 8/2; before, those of the
mend's settled collapses of issue 17, recorded with the build of the commit
that added them; before that, those made with its edge splits, recorded
with the build of 22d1892, and before that those of the shape-quality polish and
mend of issue 12, and before that those made before the restructure of
issue 9, commit a7f4fd4, which every commit up to 9193d26 reproduced bit
for bit), on this project's Debian 12 toolchain (the same compiler and flags
give the same bits; another compiler may not). Exit status 1 when anything
differs.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The arrays two runs of one mesh may differ in, shared with the test that
# compares a mesh in pieces with the mesh in one file.
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python", "lib"))
from pieces import MEANS, TEXTS, TIMINGS, same_means  # noqa: E402

SHAPES = ["bunny.ply", "dragon.ply", "elephant.off", "fandisk.off", "eight.off"]
SETTINGS = [(16, 1), (32, 0), (8, 3)]


def runs():
    """(name, arguments after the input) of every mesh compared."""
    out = []
    for shape in SHAPES + ["liver.mha"]:
        extra = ["--label", "255"] if shape == "liver.mha" else []
        for cells, levels in SETTINGS:
            out.append((f"{shape}_{cells}_{levels}", shape,
                        ["--cells", str(cells), "--levels", str(levels)] + extra))
    for method in ("mass-spring", "fem"):
        out.append((f"bunny.ply_8_2_{method}", "bunny.ply",
                    ["--cells", "8", "--levels", "2", "--compression", method]))
    return out


# Text records (TEXTS): string arrays in memory, UTF-8 bytes in the .vtu files
# the CLI writes since issue 11 (for meshio; see Documentation/formats.md).
# They are digested as the strings they hold, so the digests recorded before match.


def as_strings(array):
    """A UInt8 text record of a .vtu as the vtkStringArray it was in memory."""
    from vtkmodules.vtkCommonCore import vtkStringArray
    from vtkmodules.util.numpy_support import vtk_to_numpy
    strings = vtkStringArray()
    strings.SetName(array.GetName())
    for value in bytes(vtk_to_numpy(array).tolist()).decode().split("\0")[:-1]:
        strings.InsertNextValue(value)
    return strings


def digest_array(array):
    """Name, type, shape and content of a VTK array, as one hex digest."""
    if array.GetName() in TEXTS and array.IsA("vtkUnsignedCharArray"):
        array = as_strings(array)
    h = hashlib.sha256()
    h.update(f"{array.GetName()}|{array.GetClassName()}|{array.GetNumberOfComponents()}|"
             f"{array.GetNumberOfTuples()}".encode())
    if array.IsA("vtkStringArray"):
        for i in range(array.GetNumberOfValues()):
            h.update(array.GetValue(i).encode() + b"\0")
    else:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        h.update(vtk_to_numpy(array).tobytes())
    return h.hexdigest()


def digests(vtu):
    """Every item of the mesh in `vtu` and its digest."""
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(vtu)
    r.Update()
    grid = r.GetOutput()
    items = {"points": digest_array(grid.GetPoints().GetData()),
             "connectivity": digest_array(grid.GetCells().GetConnectivityArray()),
             "offsets": digest_array(grid.GetCells().GetOffsetsArray()),
             "cell types": digest_array(grid.GetCellTypesArray())}
    for kind, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData()),
                       ("field", grid.GetFieldData())):
        for a in range(data.GetNumberOfArrays()):
            array = data.GetAbstractArray(a)
            if array.GetName() in MEANS:
                items[f"{kind} {array.GetName()}"] = [array.GetComponent(0, c)
                                                      for c in range(array.GetNumberOfComponents())]
            elif array.GetName() not in TIMINGS:
                items[f"{kind} {array.GetName()}"] = digest_array(array)
    return items


def same(want, got):
    """Digests equal; for a mean array, its min and max equal and its mean within MEAN_TOLERANCE."""
    if isinstance(want, list) and isinstance(got, list):
        return same_means(want, got)
    return want == got


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--record", metavar="FILE.json")
    mode.add_argument("--against", metavar="FILE.json")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "crystalmesh"))
    ap.add_argument("--keep", metavar="DIR", help="keep the meshes in DIR")
    ap.add_argument("--meshes", metavar="DIR",
                    help="digest the meshes already in DIR (NAME.vtu) instead of running crystalmesh")
    args = ap.parse_args()

    reference = None
    if args.against:
        with open(args.against) as f:
            reference = json.load(f)
    outdir = args.keep or tempfile.mkdtemp()
    os.makedirs(outdir, exist_ok=True)
    result, different = {}, 0
    for name, shape, extra in runs():
        vtu = os.path.join(args.meshes or outdir, name + ".vtu")
        if not args.meshes:
            subprocess.run([args.bin, os.path.join(ROOT, "Data", shape), "-o", vtu, "--quiet", *extra],
                           check=True)
        result[name] = digests(vtu)
        if reference is None:
            print(f"{name}: {len(result[name])} items recorded", flush=True)
            continue
        want = reference.get(name, {})
        # Arrays the recorded meshes did not have yet (new figures, such as
        # issue 10's Surface* fields) are listed apart: the mesh can still be
        # bit-identical. Every recorded item must be there and equal.
        bad = sorted(k for k in want if not same(want[k], result[name].get(k)))
        new = sorted(k for k in result[name] if k not in want)
        different += bool(bad)
        print(f"{name}: {'identical' if not bad else 'DIFFERS in ' + ', '.join(bad)} "
              f"({len(want)} items{'; new: ' + ', '.join(new) if new else ''})", flush=True)
    if args.record:
        with open(args.record, "w") as f:
            json.dump(result, f, indent=1, sort_keys=True)
        return 0
    print(f"{len(result) - different} of {len(result)} meshes bit-identical")
    return 1 if different else 0


if __name__ == "__main__":
    sys.exit(main())
