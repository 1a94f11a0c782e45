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

/**
 * The junction rule on one tet, from its four nodes' regions: how many of
 * its faces have their three nodes on one junction curve (three regions or
 * more in common: compression would put them on one line) and of its edges
 * their two ends on one junction point (four or more). The selection
 * repairs these; the mend makes none.
 */
inline int JunctionFaults(const uint64_t regions[4])
{
  int n = 0;
  for (int f = 0; f < 4; ++f)
  {
    const int a = (f + 1) % 4, b = (f + 2) % 4, d = (f + 3) % 4;
    n += CountRegions(regions[a] & regions[b] & regions[d]) >= 3 ? 1 : 0;
  }
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      n += CountRegions(regions[a] & regions[b]) >= 4 ? 1 : 0;
    }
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
