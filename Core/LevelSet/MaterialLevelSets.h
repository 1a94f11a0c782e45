// SPDX-License-Identifier: BSD-3-Clause
// Several materials in one body (issue 11): one signed distance per material
// on a common grid. A point belongs to the material whose phi is smallest;
// the body is their union, min over the materials, which the lattice, the
// refinement and the selection mesh as one shape.
#ifndef crystalmesh_MaterialLevelSets_h
#define crystalmesh_MaterialLevelSets_h

#include "LevelSet/LevelSetGrid.h"

#include <cstdint>
#include <vector>

namespace crystalmesh
{
/**
 * The regions that meet at a node, as the bits of a 64-bit word (the
 * selection's repair and the compression's targets): bit m for material m
 * (an index), bit OutsideRegion for the outside. So at most MaxMaterials
 * materials are meshed together.
 */
constexpr int OutsideRegion = 63;
constexpr int MaxMaterials = OutsideRegion;

/** How many regions a node's bits hold. */
inline int CountRegions(uint64_t regions)
{
  int n = 0;
  for (; regions; regions &= regions - 1)
  {
    ++n;
  }
  return n;
}

struct MaterialLevelSets
{
  std::vector<int> Labels;               // each material's label value
  std::vector<const LevelSetGrid*> Phi;  // each material's signed distance (not owned)

  size_t Size() const { return this->Phi.size(); }
  bool Empty() const { return this->Phi.empty(); }
};
}

#endif
