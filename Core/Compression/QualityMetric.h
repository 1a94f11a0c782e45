// SPDX-License-Identifier: BSD-3-Clause
// What the compression's pattern search maximizes per tet and per boundary
// triangle (paper section 8).
#ifndef crystalmesh_QualityMetric_h
#define crystalmesh_QualityMetric_h

#include "CrystalMeshCoreModule.h"

#include <cmath>

namespace crystalmesh
{
/**
 * By default the paper's a/L + AngleWeight cos(theta_M) (a smallest altitude,
 * L longest edge, theta_M largest angle between face normals, so small
 * dihedral angles score low), minus CapWeight x the cosine of the smallest
 * angle between face normals (large dihedral angles score low; the paper's
 * metric has CapWeight 0). With AspectWithBounds: a/L alone, steeply
 * penalized beyond MinDihedral..MaxDihedral degrees (the polish sweeps' metric).
 */
struct QualityMetric
{
  double AngleWeight = 0.25;
  double CapWeight = 0.25;
  bool AspectWithBounds = false;
  // The dihedral bounds (degrees) as cosines between outward normals, whose
  // angles are 180 degrees minus the dihedral ones.
  double NormalCosLow = -std::cos(20 * M_PI / 180);
  double NormalCosHigh = -std::cos(133 * M_PI / 180);

  /** The sweeps' metric with these weights. */
  static QualityMetric Weighted(double angleWeight, double capWeight)
  {
    QualityMetric m;
    m.AngleWeight = angleWeight;
    m.CapWeight = capWeight;
    return m;
  }
  /** The polish metric: a/L within minDihedral..maxDihedral degrees. */
  static QualityMetric AspectWithin(double minDihedral, double maxDihedral)
  {
    QualityMetric m;
    m.AspectWithBounds = true;
    m.NormalCosLow = -std::cos(minDihedral * M_PI / 180);
    m.NormalCosHigh = -std::cos(maxDihedral * M_PI / 180);
    return m;
  }
};

/** The metric of tet p0 p1 p2 p3; -infinity if it is not positive. */
CRYSTALMESHCORE_EXPORT double TetOptimizationQuality(const double* p0, const double* p1,
  const double* p2, const double* p3, const QualityMetric& metric = QualityMetric());

/** The metric of the regular BCC tet: the reference "good" quality. */
CRYSTALMESHCORE_EXPORT double ReferenceQuality(const QualityMetric& metric);

/** a_t/L_t + 1/psi_M of a triangle (psi_M its largest angle, radians). */
CRYSTALMESHCORE_EXPORT double TriangleOptimizationQuality(
  const double* p0, const double* p1, const double* p2);
}

#endif
