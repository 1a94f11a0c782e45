// SPDX-License-Identifier: BSD-3-Clause
// What the compression's pattern search maximizes per tet and per boundary
// triangle (paper section 8).
#ifndef crystalmesh_QualityMetric_h
#define crystalmesh_QualityMetric_h

#include "CrystalMeshCoreModule.h"

#include <cmath>
#include <vector>

namespace crystalmesh
{
struct CompressionMesh;

/**
 * By default the paper's a/L + AngleWeight cos(theta_M) (a smallest altitude,
 * L longest edge, theta_M largest angle between face normals, so small
 * dihedral angles score low), minus CapWeight x the cosine of the smallest
 * angle between face normals (large dihedral angles score low; the paper's
 * metric has CapWeight 0): what the sweeps maximize.
 *
 * With Shape, the shape quality that the polish and the mend maximize, 1
 * for the lattice's own tet and 0 for a flat one: (a/L) / (a/L of the
 * lattice tet) x (D - d) / (D - d of the lattice tet), where d is the largest
 * deviation of a dihedral angle from the regular tet's (70.53 degrees) and D
 * its largest possible value (109.47, a dihedral angle of 180). The first
 * factor scores short altitudes and uneven edges, the second both dihedral
 * extremes at once, with no bound set by hand.
 */
struct QualityMetric
{
  double AngleWeight = 0.25;
  double CapWeight = 0.25;
  bool Shape = false;

  /** The sweeps' metric with these weights. */
  static QualityMetric Weighted(double angleWeight, double capWeight)
  {
    QualityMetric m;
    m.AngleWeight = angleWeight;
    m.CapWeight = capWeight;
    return m;
  }
  /** The shape quality (the polish's and the mend's). */
  static QualityMetric ShapeQuality()
  {
    QualityMetric m;
    m.Shape = true;
    return m;
  }
};

/**
 * Whether quality `a` beats quality `b` by more than rounding. Qualities
 * have no units, and two that are equal in exact arithmetic (symmetric
 * lattice tets tie often) come out either way by the last bits, differently
 * for the same shape at another scale; with this margin a tie keeps what is
 * there, whatever the scale.
 */
inline bool Better(double a, double b)
{
  constexpr double Tie = 1e-12;
  return a > b + Tie;
}

/** The metric of tet p0 p1 p2 p3; -infinity if it is not positive. */
CRYSTALMESHCORE_EXPORT double TetOptimizationQuality(const double* p0, const double* p1,
  const double* p2, const double* p3, const QualityMetric& metric = QualityMetric());

/**
 * A tet's metric for trials that move only its corner `moving` (0-3): the
 * three edges and the face that do not touch it are computed once, on
 * construction. Quality(x) is TetOptimizationQuality with that corner at x,
 * bit for bit. The other corners' coordinates are read through the given
 * pointers, and must not change while it is used.
 */
class CRYSTALMESHCORE_EXPORT TetWithMovingCorner
{
public:
  TetWithMovingCorner(
    const double* p0, const double* p1, const double* p2, const double* p3, int moving);
  double Quality(const double* x, const QualityMetric& metric) const;

private:
  const double* Corner[4];
  int Moving;
  double Edge[3][3]; // the edges of the face opposite Moving, FaceEdges order
  double Edge2[3];
  double Normal[3];  // that face's outward normal, and its length
  double NormalLength;
};

/** Every tet's metric, in parallel. */
CRYSTALMESHCORE_EXPORT std::vector<double> TetQualities(
  const CompressionMesh& mesh, const QualityMetric& metric);

/** The metric of the regular BCC tet: the reference "good" quality. */
CRYSTALMESHCORE_EXPORT double ReferenceQuality(const QualityMetric& metric);

/** a_t/L_t + 1/psi_M of a triangle (psi_M its largest angle, radians). */
CRYSTALMESHCORE_EXPORT double TriangleOptimizationQuality(
  const double* p0, const double* p1, const double* p2);

/**
 * Sorts `order`, indices into `scores`, worst score first: the order the
 * searches score a node's tets in, so that a losing trial gives up soonest.
 * An insertion sort, as one search step leaves the last order nearly sorted.
 */
template <typename Index>
void SortWorstFirst(std::vector<Index>& order, const double* scores)
{
  for (size_t j = 1; j < order.size(); ++j)
  {
    const Index c = order[j];
    size_t h = j;
    for (; h > 0 && scores[order[h - 1]] > scores[c]; --h)
    {
      order[h] = order[h - 1];
    }
    order[h] = c;
  }
}
}

#endif
