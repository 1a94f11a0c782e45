// SPDX-License-Identifier: BSD-3-Clause
// Stage 1: the coarse BCC lattice over a level set (paper section 3) and the
// frame that ties integer lattice coordinates to space.
#ifndef crystalmesh_Lattice_h
#define crystalmesh_Lattice_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Lattice/RedGreen.h"
#include "Settings.h"

#include <string>
#include <vector>

namespace crystalmesh
{
class LevelSetGrid;

/**
 * Position = Origin + Unit * LatticeCoordinates; CoarseCellSize is H, the
 * edge of the level-0 cubes, so H / Unit = 2^(finest level + 1).
 */
struct CRYSTALMESHCORE_EXPORT LatticeFrame
{
  double Origin[3] = { 0, 0, 0 };
  double Unit = 1;
  double CoarseCellSize = 2;
  /** The finest level the unit expresses: log2(H / Unit) - 1. */
  int FinestLevel() const;
  /** The position of lattice point p. */
  void Position(const LatticePoint& p, double x[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Origin[a] + this->Unit * p[a];
    }
  }
};

/** Bytes a lattice of nx x ny x nz cubes needs, before discard. */
CRYSTALMESHCORE_EXPORT double EstimateLatticeBytes(double nx, double ny, double nz);

/**
 * Plan the lattice over a shape with `bounds`: the cube size H and the cubes
 * per axis (the bounds grown by one cube on every side). Returns an empty
 * string, or a refusal for a user when the sizes are not finite and positive
 * or the lattice would exceed the memory limit, naming a resolution that fits.
 */
CRYSTALMESHCORE_EXPORT std::string PlanLattice(
  const double bounds[6], const LatticeSettings& settings, int cubes[3], double& cubeSize);

/**
 * The coarse BCC lattice over the region phi <= 0 of `levelSet` grown by one
 * cube on every side, positively oriented, after the conservative discard
 * (section 6: a tet goes when phi at all four nodes exceeds its longest
 * edge, which it can only do outside the zero isocontour). False with
 * `error` for a refusal of PlanLattice, an abort, or when every tet is
 * discarded. The order of the tets does not depend on the thread count.
 */
CRYSTALMESHCORE_EXPORT bool BuildBCCLattice(const LevelSetGrid& levelSet,
  const LatticeSettings& settings, const Progress& progress, LatticeFrame& frame,
  std::vector<EmittedTet>& tets, std::string& error);
}

#endif
