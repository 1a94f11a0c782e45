// SPDX-License-Identifier: BSD-3-Clause
// Stage 4, method Optimization (paper section 8): the boundary moved onto the
// shape in sweeps, each followed by a pattern search on the nodes' quality,
// then a polish and the mend.
#ifndef crystalmesh_Optimizer_h
#define crystalmesh_Optimizer_h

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
 * Boundary nodes move along the mesh normal by a fraction of phi (PartialSweeps
 * sweeps of PartialFraction, then FullSweeps landing on the shape, within
 * `fitTolerance` world units), each move followed by a pattern-search sweep
 * of the nodes below the SkipFraction threshold; then PolishSweeps on the
 * neighbourhoods of the tets below PolishQuality, for shape quality
 * (QualityMetric::ShapeQuality),
 * then MendRounds of edge collapses, flips and edge removals on the tets
 * still below MendQuality, and as many again that may also split edges,
 * each followed by PolishSweeps around the new tets;
 * then, when the shape has no surface (a level set's zero), the relax: the
 * nodes of the tets still below it searched again with the boundary free to
 * stand off the shape by up to RelaxDistance x `finestEdge`, and then those
 * the fit left farther off free to keep their distance; the mend and the
 * relax then take turns again while that raises the worst shape quality,
 * MendRounds turns at most. The polish, the
 * mend and the relax leave alone the tets at least as good as in the
 * candidate mesh (the red-green lattice's own shapes). Never inverts a
 * tet. Deterministic for any thread count (groups are independent sets).
 * False with `error` on abort.
 */
CRYSTALMESHCORE_EXPORT bool OptimizeCompression(CompressionMesh& mesh, const TargetShape& shape,
  const OptimizationSettings& settings, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, std::string& error);

/**
 * OptimizeCompression's last steps, the polish, the mend and the relax, on a
 * mesh another method (the physics) has compressed onto the shape already:
 * only its bad tets change. `report` keeps what it holds and gains the mend's
 * counts, the fit and the worst quality afterwards.
 */
CRYSTALMESHCORE_EXPORT bool PolishCompressedMesh(CompressionMesh& mesh, const TargetShape& shape,
  const OptimizationSettings& settings, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, std::string& error);
}

#endif
