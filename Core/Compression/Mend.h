// SPDX-License-Identifier: BSD-3-Clause
// Edge collapses, flips and edge removals for the tets that node
// optimization cannot mend. Where the shape is thinner or more curved than
// the lattice, compression can crowd two nodes of one tet together (two
// boundary nodes a third of an edge apart, or a boundary node left with four
// tets, pressed flat onto its opposite face); no position of the nodes then
// makes that tet good, but removing the short edge does. Elsewhere an
// interior node is squeezed under a long boundary edge, or the boundary
// triangles meet an interior face at a wide dihedral angle along a boundary
// edge; a flip of a face or the removal of an edge (and with it a flip of
// the boundary triangulation) replaces those tets by good ones. Along a
// concave crease, two tets sharing a boundary edge split its wide angle
// between them; splitting the edge opposite gives it a third. Where a
// collapse alone leaves tets as bad, it may still be the way once the
// interior nodes beside it move.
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
  vtkIdType SettledCollapses = 0; // of those, the ones whose neighbours moved
  vtkIdType Flips = 0;     // 2-3 flips and edge removals (3-2, 4-4, ..., boundary flips)
  vtkIdType Splits = 0;    // edges split at a new interior node
  std::vector<vtkIdType> Touched; // the nodes of the new tets, in the rebuilt mesh
  std::vector<vtkIdType> Waiting; // the nodes of bad tets a nearby change kept from theirs
};

/**
 * The outer boundary triangles' worst deviation from the shape (by `distance` at
 * their centroids and edge midpoints, in parallel), or `tolerance` if that
 * is more: the most a mend may let a boundary triangle stray.
 */
CRYSTALMESHCORE_EXPORT double WorstDeviation(
  const CompressionMesh& mesh, const ShapeDistance& distance, double tolerance);

/**
 * The tets whose `metric` quality is below `minQuality`, worst first (ties
 * by index), measured in parallel. With `floors` (per tet; null or empty:
 * none), a tet whose quality is at or above its floor is left out.
 */
CRYSTALMESHCORE_EXPORT std::vector<vtkIdType> BadTets(const CompressionMesh& mesh,
  const QualityMetric& metric, double minQuality, const std::vector<double>* floors = nullptr);

/**
 * One round of local changes, worst tet first, on the tets whose `metric`
 * quality is below `minQuality`. For each, the best of these that raises
 * the worst `metric` quality of the tets it replaces is taken:
 * - collapse of an edge ab onto b, which keeps its position: a boundary
 *   node only onto a boundary node along a boundary edge (so the boundary
 *   stays on the shape), and only where the link condition holds, with the
 *   boundary closed by a virtual node (so the mesh and its boundary stay
 *   manifold), and only where the boundary triangles around a neither fold
 *   nor stray from the shape (by `distance`, sampled at their centroids
 *   and edge midpoints) farther than `maxDeviation` (WorstDeviation before
 *   the mend): the boundary's fit never gets worse, so a collapse cannot
 *   cut a corner or crease the boundary follows;
 * - 2-3 flip of an interior face;
 * - removal of an edge with up to 7 tets around it (Shewchuk's: the best
 *   triangulation of the ring around it; 3-2 and 4-4 flips are its
 *   smallest cases). An interior edge's tets are replaced exactly; a
 *   boundary edge's removal also flips the boundary triangulation (two
 *   boundary triangles abx, aby become axy, bxy), under the same fit rule
 *   as a collapse;
 * - with `split`, where none of these raises it, the split of the tet's
 *   edge opposite its widest dihedral angle, or of its longest edge, if an
 *   interior node ends it: a new interior node, placed (with the interior
 *   nodes of the tets around the edge, which move too) by a pattern
 *   search; and the best of its allowed collapses, with the interior nodes
 *   of the tets that remain moved by the same search. Either is taken only
 *   if no figure (max aspect, min and max dihedral) of the tets it changes
 *   gets worse than both their own and those of the tets the round leaves
 *   alone (the ones not below `minQuality`, or at their floor).
 * None may invert a tet, make a new tet with four boundary nodes or make an
 * interior edge join two boundary nodes (the selection's rules, paper
 * section 7). With several materials (mesh.Material), a change may only
 * replace tets of one material, a collapse may not remove a node on an
 * interface, and no new tet may lie flat on a junction (JunctionFaults): the
 * interfaces stay as they are, and each material keeps its region (interface
 * nodes count as boundary nodes for the rules above). With `changed` (per
 * node), only the bad tets with a changed node are tried: the others were
 * tried in the last round, and had no change or are among its Waiting. The
 * bad tets' best changes are found in parallel and taken worst tet first
 * where their neighbourhoods are still untouched (a tet whose neighbourhood
 * a change touched is not searched, and waits for the next round), so the
 * result does not depend on the thread count. With `floors`, the tets BadTets
 * leaves out are left alone. The mesh is rebuilt without the removed nodes
 * and tets; its InputNode and InputTet still name the input's indices (a new
 * tet names one it replaced).
 */
CRYSTALMESHCORE_EXPORT MendReport MendBadTets(CompressionMesh& mesh, double minQuality,
  const QualityMetric& metric, const ShapeDistance& distance, double maxDeviation,
  const std::vector<char>* changed = nullptr, const std::vector<double>* floors = nullptr,
  bool split = false);
}

#endif
