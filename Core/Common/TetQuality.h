// SPDX-License-Identifier: BSD-3-Clause
// The quality figures of one tetrahedron, as every stage's output reports them.
#ifndef crystalmesh_TetQuality_h
#define crystalmesh_TetQuality_h

#include "CrystalMeshCoreModule.h"

namespace crystalmesh
{
struct TetQuality
{
  double AspectRatio;  // longest edge / smallest altitude (sqrt 2 for a BCC tet)
  double MinDihedral;  // degrees
  double MaxDihedral;  // degrees
  double Volume;       // signed: positive when (p1-p0, p2-p0, p3-p0) is right-handed
};

/**
 * The quality of tet p0 p1 p2 p3. A degenerate tet gets an infinite aspect
 * ratio and dihedral angles of 0 and 180.
 */
CRYSTALMESHCORE_EXPORT TetQuality ComputeTetQuality(
  const double p0[3], const double p1[3], const double p2[3], const double p3[3]);
}

#endif
