// SPDX-License-Identifier: BSD-3-Clause
// The optimization method's work on one node (paper section 8): the boundary
// move along the normal, and the pattern search on the node's quality.
// Internal to Compression/Optimizer.cxx.
#ifndef crystalmesh_NodeSearch_h
#define crystalmesh_NodeSearch_h

#include "Compression/CompressionMesh.h"
#include "Compression/QualityMetric.h"
#include "Compression/TargetShape.h"
#include "Settings.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace crystalmesh
{
/**
 * A sweep runs it over the nodes of a group (an independent set): each node
 * is moved by only one thread, and no other node of the group shares a tet
 * with it, so writing X[i] in place is race-free and order-independent.
 */
struct NodeSearch
{
  CompressionMesh& Mesh;
  const TargetShape& Shape;
  const OptimizationSettings& Settings;
  QualityMetric Metric; // what the search maximizes
  double Tolerance;     // level-set projection accuracy
  double Slack;         // how far from the shape a landed boundary node may stay
  // When each node last moved and was last searched to a standstill, in
  // group steps: a node none of whose neighbours moved since is skipped.
  // Each stamp is written only by its node's thread.
  mutable std::vector<int64_t> Moved, Settled;
  int64_t Clock = 0;
  // Set in the relax: boundary node i searches in 3D and may stand off the
  // shape by up to Band[i] instead of landing on it.
  std::vector<double> Band = {};
  // The worst metric of a node's tets found by a Search that it skipped,
  // and the Clock after that: until a node of those tets moves, the next
  // threshold test reads it instead of scoring them again (most interior
  // nodes stay above every sweep's threshold). Empty: no such memory; the
  // caller sizes both to the nodes before the sweeps (KeepWorst).
  mutable std::vector<double> KnownWorst = {};
  mutable std::vector<int64_t> KnownAt = {};

  /** Let Search remember skipped nodes' worst tets (see KnownWorst). */
  void KeepWorst()
  {
    this->KnownWorst.assign(this->Mesh.NumberOfNodes(), 0);
    this->KnownAt.assign(this->Mesh.NumberOfNodes(), std::numeric_limits<int64_t>::min());
  }

  /** Move boundary node i by `fraction` of phi along the mesh normal (see the .cxx). */
  void MoveBoundaryNode(vtkIdType i, double fraction) const;

  /**
   * Pattern search on node i: first improving direction wins; no improvement
   * at a step size is a strike and halves the step. Boundary nodes stay on
   * the shape (`onShape`) or their own level of phi. Skips (returns false)
   * a settled node or one whose worst tet is at least `threshold`.
   */
  bool Search(vtkIdType i, int sweep, double threshold, bool onShape, int scale = 1) const;

  /**
   * Node i's tets, each with what does not depend on i's position computed
   * once: a search's trials move only node i (no other node of its group
   * shares a tet with it), so each trial computes only what it changes.
   */
  using Star = std::vector<TetWithMovingCorner>;
  Star MakeStar(vtkIdType i) const;

  /** The worst metric of node i's tets. */
  double MinTetQuality(vtkIdType i) const;
  /**
   * The same, with every tet's metric in `scores` (in NodeTets order; left
   * empty if a tet is inverted).
   */
  double MinTetQuality(vtkIdType i, std::vector<double>& scores) const;
  /** The quality of the BCC lattice's tet under Metric. */
  double LatticeQuality() const;

private:
  // The latest Moved stamp of node i and its neighbours.
  int64_t LatestMove(vtkIdType i) const;
  // Whether node i or a node within two edges of it is on a junction
  // (TargetShape::OnJunction: three or more regions, the outside counted).
  bool NearJunction(vtkIdType i) const;
  // The metric of node i's k-th tet (from `star`, if given).
  double TetQuality(vtkIdType i, int k, const Star* star) const;
  double MinTriangleQuality(vtkIdType i) const;
  // The order a search scores node i's tets in (see SoftTetQuality).
  using Order = std::vector<int>;
  double SoftTetQuality(vtkIdType i, const Star* star, double floor, double offset, Order* order,
    const std::vector<double>* scores) const;
  // Node i's objective, or -Infinity once it is sure to be at most `floor`
  // (with `scores`, its tets' metrics where it is, known already).
  double Objective(vtkIdType i, const Star* star = nullptr,
    double floor = -std::numeric_limits<double>::infinity(), Order* order = nullptr,
    const std::vector<double>* scores = nullptr) const;
  double SmallestAltitude(vtkIdType i) const;
  void Constrain(vtkIdType i, double x[3], bool onShape, double level) const;
  int Directions(vtkIdType i, uint64_t& seed, int scale, double dirs[32][3]) const;
  bool TryLaplacian(
    vtkIdType i, bool onShape, double level, double& best, const Star* star, Order* order) const;
};
}

#endif
