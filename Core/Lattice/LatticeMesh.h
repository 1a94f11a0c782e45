// SPDX-License-Identifier: BSD-3-Clause
// The data contract between the stages in plain C++: tets on the lattice with
// their nodes numbered once, the same way by every stage, and the red leaves
// that a stage's output holds.
#ifndef crystalmesh_LatticeMesh_h
#define crystalmesh_LatticeMesh_h

#include "CrystalMeshCoreModule.h"
#include "Common/MeshFaces.h"
#include "Lattice/Lattice.h"
#include "Lattice/RedGreen.h"

#include <string>
#include <vector>

namespace crystalmesh
{
class LevelSetGrid;

/** Emitted tets as a mesh: nodes numbered in increasing lattice-key order. */
struct CRYSTALMESHCORE_EXPORT LatticeMesh
{
  std::vector<uint64_t> Keys; // per node, increasing
  std::vector<Tet> Tets;      // node numbers, corners in the emitted order

  explicit LatticeMesh(const std::vector<EmittedTet>& tets);
  vtkIdType NumberOfNodes() const { return static_cast<vtkIdType>(this->Keys.size()); }
  LatticePoint Node(vtkIdType i) const { return RedGreenHierarchy::Unkey(this->Keys[i]); }
  /**
   * Phi at every node (the level set's value at its position), in double: a
   * float rounds differently at each scale, and the selection's comparisons
   * of phi would then part the meshes of one shape at two scales.
   */
  std::vector<double> SamplePhi(const LatticeFrame& frame, const LevelSetGrid& levelSet) const;
};

/** A stage's tets as read back from its arrays (LatticeCoordinates, RefinementLevel, RedGreen, GreenParent). */
struct LatticeCells
{
  std::vector<LatticePoint> Nodes;
  std::vector<Tet> Tets;
  std::vector<int> Level;
  std::vector<char> Green;
  std::vector<vtkIdType> Family;
  std::vector<float> Indicator; // a user's refinement indicator per tet; empty: none
};

/**
 * The red leaves of a stage's output: its red tets, and the red parent of
 * each green family (the family's nodes that are no midpoint of two others).
 * A leaf's Indicator is its tet's (a family's largest). `deepest` is the
 * deepest level found; `hierarchy.MaxLevel` becomes `finestLevel`. False
 * with `error` when a green family outlines no red parent.
 */
CRYSTALMESHCORE_EXPORT bool LeavesFromCells(const LatticeCells& cells, int finestLevel,
  RedGreenHierarchy& hierarchy, int& deepest, std::string& error);
}

#endif
