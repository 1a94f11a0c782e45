# SPDX-License-Identifier: BSD-3-Clause
"""Image regression: the BCC lattice of Data/bunny.ply rendered headless and
compared with Testing/Data/Baseline/bunny_lattice.png by vtkImageDifference
(the comparison VTK's regression tests use). Set CRYSTALMESH_NEW_BASELINE=1 to
write a new baseline instead."""
import cmrender
import cmtest
from cmtest import check

_, lattice = cmtest.shape_lattice("bunny.ply", 64, 12)
grab = cmrender.render(lattice.GetOutputPort(), "bunny_lattice.png")
check(lattice.GetOutput().GetNumberOfCells() > 1000, "the lattice has tets")
ok, message = cmrender.compare_with_baseline(grab, "bunny_lattice.png", cmtest.BASELINE)
print(message)
check(ok, message)
cmtest.finish()
