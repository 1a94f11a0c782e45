// SPDX-License-Identifier: BSD-3-Clause
// Stage 2: adaptive red-green refinement of the lattice, driven by |phi| and
// principal curvature (paper sections 4 and 5).
#ifndef crystalmesh_Refinement_h
#define crystalmesh_Refinement_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Lattice/Lattice.h"
#include "Lattice/RedGreen.h"
#include "Settings.h"

#include <string>
#include <vector>

namespace crystalmesh
{
class LevelSetGrid;
struct MaterialLevelSets;

/** An empty string, or what is wrong with `settings` (in property names). */
CRYSTALMESHCORE_EXPORT std::string CheckRefinementSettings(const RefinementSettings& settings);

/**
 * Refine `hierarchy` (a stage's red leaves: see LeavesFromCells, `deepest`
 * its deepest level) to the fixed point of the criteria, grading and green
 * closure: RefineInterface splits the tets that contain part of phi = 0 (a
 * sign change at the nodes, or phi sampled at the voxel size), RefineCurvature
 * such tets while their longest edge exceeds CurvatureFactor / (|k1| + |k2|),
 * and a leaf whose Indicator exceeds IndicatorThreshold is split once. No tet
 * goes below MaxLevel. `frame`'s unit is refined to express the new levels.
 * The leaves end canonically ordered and closed: `masks` holds each leaf's
 * green pattern, so the result does not depend on how many runs led to it.
 * With `materials` (several), "phi = 0" is the body's surface and every
 * material's boundary, so the interfaces are refined as the surface is.
 * False with `error` (in property names) when the coordinates would overflow,
 * the estimate exceeds the memory limit, or on abort.
 */
CRYSTALMESHCORE_EXPORT bool RefineHierarchy(RedGreenHierarchy& hierarchy, int deepest,
  LatticeFrame& frame, const LevelSetGrid& levelSet, const RefinementSettings& settings,
  const Progress& progress, std::vector<uint8_t>& masks, std::string& error,
  const MaterialLevelSets* materials = nullptr);
}

#endif
