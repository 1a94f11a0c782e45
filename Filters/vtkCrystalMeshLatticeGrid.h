// SPDX-License-Identifier: BSD-3-Clause
// The data contract between stages in VTK's terms, in one place: every stage
// that outputs lattice tets builds its vtkUnstructuredGrid here, and every
// stage that reads one reads its frame and cells back here.
#ifndef vtkCrystalMeshLatticeGrid_h
#define vtkCrystalMeshLatticeGrid_h

#include "Lattice/LatticeMesh.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkUnstructuredGrid;

namespace crystalmesh
{
class LevelSetGrid;

/**
 * Fill `out` with `tets`: points numbered as LatticeMesh numbers them,
 * VTK_TETRA cells, point arrays LatticeCoordinates and SignedDistance (from
 * `levelSet`; zero without one), cell arrays RefinementLevel, RedGreen,
 * GreenParent, the quality arrays, and the frame as field data (LatticeOrigin,
 * LatticeUnit, CoarseCellSize).
 */
void BuildLatticeGrid(const std::vector<EmittedTet>& tets, const LatticeFrame& frame,
  const LevelSetGrid* levelSet, vtkUnstructuredGrid* out);

/**
 * Read the frame of a stage's output; false with a message for a user when
 * the mesh is not all tets, lacks the data contract's arrays, or its points
 * have left their lattice positions.
 */
bool ReadLatticeFrame(vtkUnstructuredGrid* mesh, LatticeFrame& frame, std::string& error);

/** The cells of a stage's output (after ReadLatticeFrame), with `indicator` (may be null) per tet. */
LatticeCells ReadLatticeCells(vtkUnstructuredGrid* mesh, vtkDataArray* indicator);
}

#endif
