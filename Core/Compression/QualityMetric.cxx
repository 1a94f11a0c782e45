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
// The metric's pieces are inlined into every caller (GCC otherwise leaves
// some of them calls): they run in every trial of the searches.
#define CRYSTALMESH_INLINE [[gnu::always_inline]] inline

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
CRYSTALMESH_INLINE double FastAcos(double x)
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
namespace
{
// The normal of face k (opposite corner k) is the cross product of these
// two edges (TetEdges order): outward for a positive tet.
constexpr int NormalEdges[4][2] = { { 3, 4 }, { 2, 1 }, { 0, 2 }, { 1, 0 } };

// What a tet's metric is made of: its edges (TetEdges order), their squared
// lengths, its face normals and their lengths.
struct TetParts
{
  double Edge[6][3];
  double Edge2[6];
  double Normal[4][3];
  double NormalLength[4];
};

CRYSTALMESH_INLINE void ComputeEdge(const double* const p[4], int e, TetParts& t)
{
  Sub(p[TetEdges[e][1]], p[TetEdges[e][0]], t.Edge[e]);
  t.Edge2[e] = Dot(t.Edge[e], t.Edge[e]);
}

CRYSTALMESH_INLINE void ComputeNormal(int f, TetParts& t)
{
  Cross(t.Edge[NormalEdges[f][0]], t.Edge[NormalEdges[f][1]], t.Normal[f]);
  t.NormalLength[f] = std::sqrt(Dot(t.Normal[f], t.Normal[f]));
}

// The metric from the parts (the same operations, in the same order,
// whichever parts were computed once for many trials).
CRYSTALMESH_INLINE double Quality(const TetParts& t, const QualityMetric& metric)
{
  const double vol6 = -Dot(t.Normal[3], t.Edge[2]);
  if (!(vol6 > 0))
  {
    return -Infinity;
  }
  const double longest2 =
    std::max({ t.Edge2[0], t.Edge2[1], t.Edge2[2], t.Edge2[3], t.Edge2[4], t.Edge2[5] });
  double inv[4], largestArea2 = 0;
  for (int f = 0; f < 4; ++f)
  {
    largestArea2 = std::max(largestArea2, t.NormalLength[f]);
    inv[f] = 1.0 / t.NormalLength[f];
  }
  // The smallest cosine between outward normals is the smallest dihedral
  // angle's, the largest cosine the largest dihedral angle's.
  double cosMax = 1, cosMin = -1;
  for (int f = 0; f < 4; ++f)
  {
    for (int g = f + 1; g < 4; ++g)
    {
      const double c = Dot(t.Normal[f], t.Normal[g]) * inv[f] * inv[g];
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
}

//------------------------------------------------------------------------------
double TetOptimizationQuality(const double* p0, const double* p1, const double* p2,
  const double* p3, const QualityMetric& metric)
{
  // This runs for every trial of the pattern search: edges once, no acos.
  const double* const p[4] = { p0, p1, p2, p3 };
  TetParts t;
  for (int e = 0; e < 6; ++e)
  {
    ComputeEdge(p, e, t);
  }
  for (int f = 0; f < 4; ++f)
  {
    ComputeNormal(f, t);
  }
  return Quality(t, metric);
}

//------------------------------------------------------------------------------
TetWithMovingCorner::TetWithMovingCorner(
  const double* p0, const double* p1, const double* p2, const double* p3, int moving)
  : Corner{ p0, p1, p2, p3 }
  , Moving(moving)
{
  TetParts t;
  for (int k = 0; k < 3; ++k)
  {
    const int e = FaceEdges[moving][k];
    ComputeEdge(this->Corner, e, t);
    std::copy(t.Edge[e], t.Edge[e] + 3, this->Edge[k]);
    this->Edge2[k] = t.Edge2[e];
  }
  ComputeNormal(moving, t);
  std::copy(t.Normal[moving], t.Normal[moving] + 3, this->Normal);
  this->NormalLength = t.NormalLength[moving];
}

//------------------------------------------------------------------------------
namespace
{
// TetWithMovingCorner::Quality for corner K (a constant, so that the
// compiler lays out the parts' copies and products without lookups).
template <int K>
double MovingCornerQuality(const double* const corner[4], const double* x, const double (&edge)[3][3],
  const double (&edge2)[3], const double (&normal)[3], double normalLength, const QualityMetric& metric)
{
  const double* p[4] = { corner[0], corner[1], corner[2], corner[3] };
  p[K] = x;
  TetParts t;
  for (int k = 0; k < 3; ++k)
  {
    const int e = FaceEdges[K][k];
    t.Edge[e][0] = edge[k][0];
    t.Edge[e][1] = edge[k][1];
    t.Edge[e][2] = edge[k][2];
    t.Edge2[e] = edge2[k];
    ComputeEdge(p, CornerEdges[K][k], t);
  }
  for (int f = 0; f < 4; ++f)
  {
    if (f != K)
    {
      ComputeNormal(f, t);
    }
  }
  t.Normal[K][0] = normal[0];
  t.Normal[K][1] = normal[1];
  t.Normal[K][2] = normal[2];
  t.NormalLength[K] = normalLength;
  return Quality(t, metric);
}
}

//------------------------------------------------------------------------------
double TetWithMovingCorner::Quality(const double* x, const QualityMetric& metric) const
{
  switch (this->Moving)
  {
    case 0:
      return MovingCornerQuality<0>(
        this->Corner, x, this->Edge, this->Edge2, this->Normal, this->NormalLength, metric);
    case 1:
      return MovingCornerQuality<1>(
        this->Corner, x, this->Edge, this->Edge2, this->Normal, this->NormalLength, metric);
    case 2:
      return MovingCornerQuality<2>(
        this->Corner, x, this->Edge, this->Edge2, this->Normal, this->NormalLength, metric);
    default:
      return MovingCornerQuality<3>(
        this->Corner, x, this->Edge, this->Edge2, this->Normal, this->NormalLength, metric);
  }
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
