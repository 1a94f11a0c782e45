// SPDX-License-Identifier: BSD-3-Clause
// Several materials in one body (issue 11): one signed distance per material
// on a common grid. A point belongs to the material whose phi is smallest;
// the body is their union, min over the materials, which the lattice, the
// refinement and the selection mesh as one shape.
#ifndef crystalmesh_MaterialLevelSets_h
#define crystalmesh_MaterialLevelSets_h

#include "CrystalMeshCoreModule.h"
#include "LevelSet/LevelSetGrid.h"

#include <vector>

namespace crystalmesh
{
struct CRYSTALMESHCORE_EXPORT MaterialLevelSets
{
  std::vector<int> Labels;               // each material's label value
  std::vector<const LevelSetGrid*> Phi;  // each material's signed distance (not owned)

  size_t Size() const { return this->Phi.size(); }
  bool Empty() const { return this->Phi.empty(); }

  /** The material whose phi is smallest at x (its index, not its label). */
  int Winner(const double x[3]) const;
};
}

#endif
