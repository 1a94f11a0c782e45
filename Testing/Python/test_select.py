# SPDX-License-Identifier: BSD-3-Clause
"""Enveloped-node selection on the shipped surfaces, checked by meshcheck:
manifold, conforming, no tet with four boundary nodes, no interior edge joining
two boundary nodes, nothing inverted, one boundary component per piece, and the
boundary's Euler characteristic where the genus is resolved. The repair's
passes and bisections are counted, and an unmet requirement must come with an
error that says so."""
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from crystalmesh import vtkBCCLatticeSource, vtkEnvelopedNodeSelector

import cmtest
from cmtest import check

# Genus of each shape (Data/README.md) and the resolutions (cells, levels) at
# which the lattice resolves it, measured with scripts/benchmark_select.py.
GENUS = {"bunny.ply": 0, "dragon.ply": 1, "elephant.off": 3, "fandisk.off": 0, "eight.off": 2}
RESOLVED = {"bunny.ply": {(8, 0), (16, 0), (32, 0), (8, 3)}, "dragon.ply": {(16, 0), (32, 0), (8, 3)},
            "elephant.off": {(8, 3)}, "fandisk.off": {(8, 0), (16, 0), (32, 0), (8, 3)},
            "eight.off": {(8, 0), (16, 0), (32, 0), (8, 3)}}
CASES = [(c, 0) for c in (8, 16, 32)] + [(8, 3)]

for shape in GENUS:
    for cells, levels in CASES:
        out = f"{shape}.{cells}.{levels}.selected.vtu"
        p = cmtest.run_cli(cmtest.data(shape), "-o", out, "--cells", cells, "--levels", levels,
                           "--stop-after", "select", "--stats", out + ".json", "--quiet")
        tag = f"{shape} --cells {cells} --levels {levels}"
        if p.returncode != 0:
            # Allowed only with an error naming the requirement that failed.
            check("topology still fails" in p.stderr, f"{tag}: exit {p.returncode}: {p.stderr}")
            print(f"{tag}: refused: {p.stderr.strip()}")
            continue
        rep = cmtest.meshcheck(out)
        g = cmtest.read_vtu(out)
        fd = g.GetFieldData()
        passes = fd.GetArray("SelectionPasses").GetValue(0)
        bisected = fd.GetArray("EdgesBisected").GetValue(0)
        added = fd.GetArray("NodesAdded").GetValue(0)
        euler = rep["boundary_euler_characteristic"]
        print(f"{tag}: {rep['tets']} tets, {passes} passes, {bisected} edges bisected, {added} nodes "
              f"added; manifold {rep['manifold']}, conforming {rep['conforming']}, 4-boundary "
              f"{rep['tets_with_4_boundary_nodes']}, bad edges "
              f"{rep['interior_edges_joining_boundary_nodes']}, inverted {rep['inverted']}, "
              f"components {rep['boundary_components']}, Euler {euler}")
        cmtest.check_report(rep, tag, manifold=1, conforming=1, tets_with_4_boundary_nodes=0,
                            interior_edges_joining_boundary_nodes=0, inverted=0,
                            boundary_components=1)
        check(passes >= 1 and bisected >= 0 and added >= 0, f"{tag}: repair figures present")
        check(fd.GetArray("Manifold").GetValue(0) == rep["manifold"], f"{tag}: Manifold figure agrees")
        bn = g.GetPointData().GetArray("BoundaryNode")
        check(bn is not None and int(sum(bn.GetValue(i) for i in range(bn.GetNumberOfTuples())))
              == rep["boundary_vertices"], f"{tag}: BoundaryNode marks the boundary")
        if (cells, levels) in RESOLVED[shape]:
            check(euler == 2 - 2 * GENUS[shape],
                  f"{tag}: Euler characteristic {euler}, shape's {2 - 2 * GENUS[shape]}")

# An unmet requirement without repair must come with an error that says so.
sdf, lattice = cmtest.shape_lattice("dragon.ply", 64, 8)
messages = []


@calldata_type(VTK_STRING)
def on_error(obj, event, message):
    messages.append(message)


bare = vtkEnvelopedNodeSelector()
bare.SetInputConnection(0, lattice.GetOutputPort())
bare.SetInputConnection(1, sdf.GetOutputPort())
bare.SetBisectionPasses(0)
bare.SetAddProblemNodes(False)
bare.SetAddDegreeThreeNodes(False)
bare.SetMaxIterations(1)
bare.AddObserver("ErrorEvent", on_error)
bare.Update()
fd = bare.GetOutput().GetFieldData()
unmet = fd.GetArray("Manifold").GetValue(0) == 0 or \
    fd.GetArray("NoInteriorEdgeJoiningBoundaryNodes").GetValue(0) == 0
print(f"dragon --cells 8 without repair: Manifold {fd.GetArray('Manifold').GetValue(0)}, "
      f"NoInteriorEdgeJoiningBoundaryNodes {fd.GetArray('NoInteriorEdgeJoiningBoundaryNodes').GetValue(0)}; "
      f"errors: {[m.split('): ')[-1].strip() for m in messages]}")
check(unmet, "the dragon at 8 cells needs repair (else this check tests nothing)")
check(messages and "topology still fails" in messages[-1], "an unmet requirement raises an error")

# No enveloped node at all: the lattice is too coarse.
messages.clear()
coarse = vtkBCCLatticeSource()
coarse.SetInputConnection(sdf.GetOutputPort())
coarse.SetNumberOfCells(1)
sel = vtkEnvelopedNodeSelector()
sel.SetInputConnection(0, coarse.GetOutputPort())
sel.SetInputConnection(1, sdf.GetOutputPort())
sel.SetEnvelopeFraction(0.9)
sel.AddObserver("ErrorEvent", on_error)
sel.Update()
# The filter's message speaks in property names (the command line adds its flags).
check(messages and "NumberOfCells" in messages[0] and "MaxLevel" in messages[0]
      and "--" not in messages[0] and sel.GetOutput().GetNumberOfCells() == 0,
      f"no enveloped node: {messages}")
print("no enveloped node ->", messages[0].split("): ")[-1].strip() if messages else None)
cmtest.finish()
