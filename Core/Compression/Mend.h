// SPDX-License-Identifier: BSD-3-Clause
// Edge collapses and flips for the few tets that node optimization cannot
// mend. Where the shape is thinner or more curved than
// the lattice, compression can crowd two nodes of one tet together (two
// boundary nodes a third of an edge apart, or a boundary node left with four
// tets, pressed flat onto its opposite face); no position of the nodes then
// makes that tet good, but removing the short edge does. Elsewhere an
// interior node is squeezed under a long boundary edge, and a 2-3 flip of a
// face (or 3-2 of an edge) replaces the flat tets by good ones.
#ifndef crystalmesh_Mend_h
#define crystalmesh_Mend_h

#include "CrystalMeshCoreModule.h"
#include "Compression/CompressionMesh.h"
#include "Compression/QualityMetric.h"

#include <functional>
#include <vector>

namespace crystalmesh
{
/** Distance from a point to the shape the boundary fits (thread-safe). */
using ShapeDistance = std::function<double(const double* x)>;

/** What one round did. */
struct MendReport
{
  vtkIdType Collapses = 0; // edges collapsed
  vtkIdType Flips = 0;     // 2-3 and 3-2 flips
};

/**
 * The tets whose aspect ratio (longest edge / smallest altitude,
 * Common/TetQuality.h) is above `maxAspect`, worst first (ties by index),
 * measured in parallel.
 */
CRYSTALMESHCORE_EXPORT std::vector<vtkIdType> BadTets(const CompressionMesh& mesh, double maxAspect);

/**
 * One round of local changes, worst tet first, on the tets whose aspect
 * ratio (longest edge / smallest altitude, Common/TetQuality.h) is above
 * `maxAspect`. For each, the best of these that raises the worst `metric`
 * quality of the tets it replaces is taken:
 * - collapse of an edge ab onto b, which keeps its position: a boundary
 *   node only onto a boundary node along a boundary edge (so the boundary
 *   stays on the shape), and only where the link condition holds, with the
 *   boundary closed by a virtual node (so the mesh and its boundary stay
 *   manifold), and only where the boundary triangles around a neither fold
 *   nor stray from the shape (by `distance`, sampled at their centroids
 *   and edge midpoints) farther than the worst boundary triangle already
 *   does (or `tolerance`): the boundary's fit never gets worse, so a
 *   collapse cannot cut a corner or crease the boundary follows;
 * - 2-3 flip of an interior face, 3-2 flip of an interior edge with three
 *   tets (the boundary is untouched).
 * None may invert a tet, make a new tet with four boundary nodes or make an
 * interior edge join two boundary nodes (the selection's rules, paper
 * section 7).
 * Changes of one round touch disjoint neighbourhoods, so the order of the
 * tets alone decides the result (deterministic). The mesh is rebuilt
 * without the removed nodes and tets; its InputNode and InputTet still name
 * the input's indices (a new tet names one it replaced).
 */
CRYSTALMESHCORE_EXPORT MendReport MendBadTets(CompressionMesh& mesh, double maxAspect,
  const QualityMetric& metric, const ShapeDistance& distance, double tolerance);
}

#endif
