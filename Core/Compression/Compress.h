// SPDX-License-Identifier: BSD-3-Clause
// Stage 4: compression of the candidate mesh onto the shape, by the method
// the settings name (paper sections 7 and 8).
#ifndef crystalmesh_Compress_h
#define crystalmesh_Compress_h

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
 * Compress `mesh` onto `shape` by settings.Method: Optimization
 * (OptimizeCompression), MassSpring or FiniteElement (PhysicsCompression),
 * or None (the fit is measured only). FitTolerance is in units of
 * `finestEdge`, the candidate mesh's shortest edge. False with `error` (in
 * property names) when the method fails or is aborted.
 */
CRYSTALMESHCORE_EXPORT bool Compress(CompressionMesh& mesh, const TargetShape& shape,
  const CompressionSettings& settings, double finestEdge, const Progress& progress,
  CompressionReport& report, PhysicsReport& physics, std::string& error);

/** The method's name, as the output's CompressionMethod field says it. */
CRYSTALMESHCORE_EXPORT const char* CompressionMethodName(int method);
}

#endif
