// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/QualityMetric.h"

#include "Common/Geometry.h"
#include "Compression/CompressionMesh.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// The shape quality's constants (see the header): the regular tet's
// dihedral angle, the largest deviation from it, and the lattice tet's
// deviation (its dihedral angles are 60 and 90 degrees) and a/L.
const double RegularDihedral = std::acos(1.0 / 3.0);
const double LargestDeviation = M_PI - RegularDihedral;
const double LatticeDeviation = M_PI / 2 - RegularDihedral;
const double LatticeAOverL = std::sqrt(0.5);

// acos to within 2e-8 radians (Abramowitz and Stegun 4.4.46), several times
// faster than std::acos: the shape quality runs in every trial of the
// polish and the mend.
double FastAcos(double x)
{
  const double a = std::min(std::abs(x), 1.0);
  const double p = 1.5707963050 +
    a * (-0.2145988016 +
      a * (0.0889789874 +
        a * (-0.0501743046 +
          a * (0.0308918810 + a * (-0.0170881256 + a * (0.0066700901 + a * -0.0012624911))))));
  const double r = std::sqrt(1 - a) * p;
  return x < 0 ? M_PI - r : r;
}
}

//------------------------------------------------------------------------------
double TetOptimizationQuality(const double* p0, const double* p1, const double* p2,
  const double* p3, const QualityMetric& metric)
{
  // This runs for every trial of the pattern search: edges once, no acos.
  double e01[3], e02[3], e03[3], e12[3], e13[3], e23[3];
  Sub(p1, p0, e01);
  Sub(p2, p0, e02);
  Sub(p3, p0, e03);
  Sub(p2, p1, e12);
  Sub(p3, p1, e13);
  Sub(p3, p2, e23);
  double n[4][3]; // outward face normals of a positive tet, face k opposite corner k
  Cross(e12, e13, n[0]);
  Cross(e03, e02, n[1]);
  Cross(e01, e03, n[2]);
  Cross(e02, e01, n[3]);
  const double vol6 = -Dot(n[3], e03);
  if (!(vol6 > 0))
  {
    return -Infinity;
  }
  const double longest2 = std::max({ Dot(e01, e01), Dot(e02, e02), Dot(e03, e03), Dot(e12, e12),
    Dot(e13, e13), Dot(e23, e23) });
  double inv[4], largestArea2 = 0;
  for (int f = 0; f < 4; ++f)
  {
    const double len = std::sqrt(Dot(n[f], n[f]));
    largestArea2 = std::max(largestArea2, len);
    inv[f] = 1.0 / len;
  }
  // The smallest cosine between outward normals is the smallest dihedral
  // angle's, the largest cosine the largest dihedral angle's.
  double cosMax = 1, cosMin = -1;
  for (int f = 0; f < 4; ++f)
  {
    for (int g = f + 1; g < 4; ++g)
    {
      const double c = Dot(n[f], n[g]) * inv[f] * inv[g];
      cosMax = std::min(cosMax, c);
      cosMin = std::max(cosMin, c);
    }
  }
  const double aOverL = vol6 / (largestArea2 * std::sqrt(longest2));
  if (metric.Shape)
  {
    // The dihedral angles are 180 degrees minus the normals' angles.
    const double smallest = FastAcos(-cosMax);
    const double largest = FastAcos(-cosMin);
    const double deviation =
      std::max(RegularDihedral - smallest, largest - RegularDihedral);
    return (aOverL / LatticeAOverL) * (LargestDeviation - deviation) /
      (LargestDeviation - LatticeDeviation);
  }
  return aOverL + metric.AngleWeight * cosMax - metric.CapWeight * cosMin;
}

//------------------------------------------------------------------------------
std::vector<double> TetQualities(const CompressionMesh& mesh, const QualityMetric& metric)
{
  std::vector<double> q(mesh.Tets.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Tets.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      const auto& t = mesh.Tets[c];
      q[c] = TetOptimizationQuality(
        mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data(), metric);
    }
  });
  return q;
}

//------------------------------------------------------------------------------
double TriangleOptimizationQuality(const double* p0, const double* p1, const double* p2)
{
  double e[3][3];
  Sub(p2, p1, e[0]); // opposite p0
  Sub(p0, p2, e[1]);
  Sub(p1, p0, e[2]);
  double l2[3] = { Dot(e[0], e[0]), Dot(e[1], e[1]), Dot(e[2], e[2]) };
  const int k = static_cast<int>(std::max_element(l2, l2 + 3) - l2);
  double n[3];
  Cross(e[2], e[1], n);
  const double area2 = std::sqrt(Dot(n, n));
  const double longest = std::sqrt(l2[k]);
  if (!(area2 > 0) || !(longest > 0))
  {
    return 1.0 / M_PI;
  }
  // Largest angle, opposite the longest edge.
  const double b2 = l2[(k + 1) % 3], c2 = l2[(k + 2) % 3];
  const double cosPsi = std::clamp((b2 + c2 - l2[k]) / (2 * std::sqrt(b2 * c2)), -1.0, 1.0);
  return (area2 / longest) / longest + 1.0 / std::acos(cosPsi);
}

//------------------------------------------------------------------------------
double ReferenceQuality(const QualityMetric& metric)
{
  const double p[4][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 1, 1 }, { 1, 1, -1 } };
  const double q = TetOptimizationQuality(p[0], p[1], p[2], p[3], metric);
  return std::isfinite(q) ? q : TetOptimizationQuality(p[0], p[1], p[3], p[2], metric);
}
}
