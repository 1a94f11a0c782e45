// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/SurfaceProjector.h"

#include "Common/Geometry.h"

#include <openvdb/math/Proximity.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// OpenVDB's closest point on a triangle treats two corners within 1e-7 of
// each other, absolute or relative, as one point, and then returns the
// closest point of a segment or a corner: so every triangle of a surface a
// few micrometres across, or of a small part far from the origin, would be
// one. Such a triangle is measured in its own frame instead: moved to its
// first corner and scaled by a power of two (exact) to a size near 1.
bool NeedsOwnFrame(const openvdb::Vec3d& a, const openvdb::Vec3d& b, const openvdb::Vec3d& c)
{
  using openvdb::math::isApproxEqual;
  return isApproxEqual(a, b) || isApproxEqual(a, c) || isApproxEqual(b, c);
}

openvdb::Vec3d ClosestInOwnFrame(
  const openvdb::Vec3d& a, const openvdb::Vec3d& b, const openvdb::Vec3d& c, const openvdb::Vec3d& x)
{
  const openvdb::Vec3d ab = b - a, ac = c - a, bc = c - b;
  const double size = std::max({ ab.lengthSqr(), ac.lengthSqr(), bc.lengthSqr() });
  if (!(size > 0))
  {
    return a; // one point
  }
  const double scale = std::exp2(-std::ilogb(std::sqrt(size)));
  openvdb::Vec3d uvw;
  const openvdb::Vec3d q = openvdb::math::closestPointOnTriangleToPoint(
    openvdb::Vec3d(0, 0, 0), ab * scale, ac * scale, (x - a) * scale, uvw);
  return a + q / scale;
}
}

//------------------------------------------------------------------------------
bool SurfaceProjector::Build(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles, double binSize)
{
  this->Points = points;
  this->Triangles = triangles;
  if (triangles.empty() || points.empty())
  {
    return false;
  }
  double lo[3] = { Infinity, Infinity, Infinity }, hi[3] = { -Infinity, -Infinity, -Infinity };
  for (const auto& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30 });
  double meanEdge = 0;
  for (const auto& t : triangles)
  {
    double d[3];
    Sub(this->Points[t[0]].data(), this->Points[t[1]].data(), d);
    meanEdge += std::sqrt(Dot(d, d));
  }
  meanEdge /= static_cast<double>(triangles.size());
  this->Spheres.resize(triangles.size());
  this->OwnFrame.resize(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    this->OwnFrame[t] = NeedsOwnFrame(openvdb::Vec3d(this->Points[triangles[t][0]].data()),
      openvdb::Vec3d(this->Points[triangles[t][1]].data()),
      openvdb::Vec3d(this->Points[triangles[t][2]].data()));
    auto& s = this->Spheres[t];
    for (int k = 0; k < 3; ++k)
    {
      s[k] = (this->Points[triangles[t][0]][k] + this->Points[triangles[t][1]][k] +
               this->Points[triangles[t][2]][k]) / 3;
    }
    double r2 = 0;
    for (vtkIdType v : triangles[t])
    {
      double d[3];
      Sub(this->Points[v].data(), s.data(), d);
      r2 = std::max(r2, Dot(d, d));
    }
    // A hair larger than the true radius, so rounding never skips a closer one.
    s[3] = std::sqrt(r2) * (1 + 1e-9) + 1e-12 * extent;
  }
  // Bins of a few triangles: a query near the surface mostly ends in its own bin.
  this->Bin = std::max({ std::min(binSize, 2 * meanEdge), extent / 300, 1e-30 }); // <= ~27 M bins
  for (int k = 0; k < 3; ++k)
  {
    this->Origin[k] = lo[k];
    this->Dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / this->Bin)) + 1);
  }
  auto binRange = [this](const std::array<vtkIdType, 3>& t, int b0[3], int b1[3]) {
    for (int k = 0; k < 3; ++k)
    {
      double mn = Infinity, mx = -Infinity;
      for (vtkIdType v : t)
      {
        mn = std::min(mn, this->Points[v][k]);
        mx = std::max(mx, this->Points[v][k]);
      }
      b0[k] = std::clamp(static_cast<int>((mn - this->Origin[k]) / this->Bin), 0, this->Dims[k] - 1);
      b1[k] = std::clamp(static_cast<int>((mx - this->Origin[k]) / this->Bin), 0, this->Dims[k] - 1);
    }
  };
  const size_t bins = static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  this->Start.assign(bins + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<vtkIdType> cursor;
    if (pass == 1)
    {
      std::partial_sum(this->Start.begin(), this->Start.end(), this->Start.begin());
      this->Items.resize(this->Start[bins]);
      cursor.assign(this->Start.begin(), this->Start.end() - 1);
    }
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      int b0[3], b1[3];
      binRange(triangles[t], b0, b1);
      for (int k = b0[2]; k <= b1[2]; ++k)
        for (int j = b0[1]; j <= b1[1]; ++j)
          for (int i = b0[0]; i <= b1[0]; ++i)
          {
            const size_t b = (static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i;
            if (pass == 0)
              ++this->Start[b + 1];
            else
              this->Items[cursor[b]++] = static_cast<vtkIdType>(t);
          }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
double SurfaceProjector::Closest(const double x[3], double c[3]) const
{
  int home[3];
  for (int k = 0; k < 3; ++k)
  {
    const double f = (x[k] - this->Origin[k]) / this->Bin;
    home[k] = std::clamp(static_cast<int>(std::floor(f)), 0, this->Dims[k] - 1);
  }
  double best2 = Infinity;
  auto searchBin = [&](int i, int j, int k) {
    const size_t b = (static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i;
    for (vtkIdType n = this->Start[b]; n < this->Start[b + 1]; ++n)
    {
      const auto& s = this->Spheres[this->Items[n]];
      double e[3];
      Sub(x, s.data(), e);
      const double gap = std::sqrt(Dot(e, e)) - s[3]; // no point of the triangle is nearer
      if (gap > 0 && gap * gap >= best2)
      {
        continue;
      }
      const auto& t = this->Triangles[this->Items[n]];
      const openvdb::Vec3d p0(this->Points[t[0]].data()), p1(this->Points[t[1]].data()),
        p2(this->Points[t[2]].data()), xv(x);
      openvdb::Vec3d uvw;
      const openvdb::Vec3d qv = this->OwnFrame[this->Items[n]]
        ? ClosestInOwnFrame(p0, p1, p2, xv)
        : openvdb::math::closestPointOnTriangleToPoint(p0, p1, p2, xv, uvw);
      const double q[3] = { qv[0], qv[1], qv[2] };
      double d[3];
      Sub(q, x, d);
      const double d2 = Dot(d, d);
      if (d2 < best2)
      {
        best2 = d2;
        c[0] = q[0];
        c[1] = q[1];
        c[2] = q[2];
      }
    }
  };
  // A first candidate: the home bin, else growing rings of bins around it.
  const int maxRing = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
  for (int r = 0; r <= maxRing && best2 == Infinity; ++r)
  {
    for (int k = std::max(0, home[2] - r); k <= std::min(this->Dims[2] - 1, home[2] + r); ++k)
      for (int j = std::max(0, home[1] - r); j <= std::min(this->Dims[1] - 1, home[1] + r); ++j)
        for (int i = std::max(0, home[0] - r); i <= std::min(this->Dims[0] - 1, home[0] + r); ++i)
        {
          if (std::max({ std::abs(i - home[0]), std::abs(j - home[1]), std::abs(k - home[2]) }) == r)
          {
            searchBin(i, j, k);
          }
        }
  }
  // Then every bin the ball through that candidate reaches: a closer
  // triangle has a point in the ball, so it is listed in one of them.
  const double radius = std::sqrt(best2);
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::clamp(static_cast<int>(std::floor((x[k] - radius - this->Origin[k]) / this->Bin)),
      0, this->Dims[k] - 1);
    hi[k] = std::clamp(static_cast<int>(std::floor((x[k] + radius - this->Origin[k]) / this->Bin)),
      0, this->Dims[k] - 1);
  }
  // A bin no nearer than the best so far cannot hold a closer point.
  auto gap2 = [&](int k, int i) {
    const double a = this->Origin[k] + i * this->Bin;
    const double g = std::max({ a - x[k], x[k] - (a + this->Bin), 0.0 });
    return g * g;
  };
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        if (gap2(0, i) + gap2(1, j) + gap2(2, k) < best2)
        {
          searchBin(i, j, k); // the first bins again: cheap, and keeps this simple
        }
      }
  return std::sqrt(best2);
}
}
