// SPDX-License-Identifier: BSD-3-Clause
// Stage 4, methods MassSpring and FiniteElement (paper section 7): the
// candidate mesh made a deformable body at rest in its own shape, its
// boundary driven onto the shape first by forces, then by velocities.
#ifndef crystalmesh_PhysicsCompression_h
#define crystalmesh_PhysicsCompression_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Compression/CompressionMesh.h"
#include "Compression/CompressionReport.h"
#include "Compression/TargetShape.h"
#include "Settings.h"

#include <string>

namespace crystalmesh
{
/**
 * Compress `mesh` as a body of mass-springs (an edge spring per edge, four
 * altitude springs per tet) or of linear St. Venant-Kirchhoff finite
 * elements (`finiteElements`), stepped by CentralDifferenceStep, each
 * altitude's strain limited. The run stops when the boundary is within
 * `fitTolerance` (world units) of the shape and the mesh has settled (moved
 * less than SettleDistance x `finestEdge`, rms, in 10 steps), or after
 * MaxSteps. Never returns an inverted tet: if one inverts, the result is an
 * error saying what to change. `report` gets the shared figures, `physics`
 * the method's own.
 */
CRYSTALMESHCORE_EXPORT bool PhysicsCompression(CompressionMesh& mesh, const TargetShape& shape,
  const PhysicsSettings& settings, bool finiteElements, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, PhysicsReport& physics, std::string& error);
}

#endif
