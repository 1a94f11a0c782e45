// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/LevelSetGrid.h"

#include "Common/Geometry.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
namespace
{
// Calls visit(w, di, dj, dk) for the eight corners of a grid cell with their
// trilinear weights at local coordinates t.
template <typename Visit>
void ForEachCorner(const double t[3], Visit visit)
{
  for (int corner = 0; corner < 8; ++corner)
  {
    const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    const double w = (d[0] ? t[0] : 1 - t[0]) * (d[1] ? t[1] : 1 - t[1]) * (d[2] ? t[2] : 1 - t[2]);
    visit(w, d[0], d[1], d[2]);
  }
}
}

//------------------------------------------------------------------------------
void LevelSetGrid::Set(const int dimensions[3], const double origin[3], const double spacing[3],
  std::vector<double> phi)
{
  this->Phi = std::move(phi);
  this->Owner.reset();
  this->Set(dimensions, origin, spacing, this->Phi.data(), nullptr);
}

//------------------------------------------------------------------------------
void LevelSetGrid::Set(const int dimensions[3], const double origin[3], const double spacing[3],
  const double* phi, std::shared_ptr<const void> owner)
{
  this->Values = phi;
  this->FloatValues = nullptr;
  this->Adopt(dimensions, origin, spacing, std::move(owner));
}

//------------------------------------------------------------------------------
void LevelSetGrid::Set(const int dimensions[3], const double origin[3], const double spacing[3],
  const float* phi, std::shared_ptr<const void> owner)
{
  this->Values = nullptr;
  this->FloatValues = phi;
  this->Adopt(dimensions, origin, spacing, std::move(owner));
}

//------------------------------------------------------------------------------
void LevelSetGrid::Adopt(const int dimensions[3], const double origin[3], const double spacing[3],
  std::shared_ptr<const void> owner)
{
  if (owner)
  {
    this->Phi.clear();
    this->Phi.shrink_to_fit();
    this->Owner = std::move(owner);
  }
  std::copy(dimensions, dimensions + 3, this->Dimensions);
  std::copy(origin, origin + 3, this->Origin);
  std::copy(spacing, spacing + 3, this->Spacing);
  const size_t n = static_cast<size_t>(dimensions[0]) * dimensions[1] * dimensions[2];
  auto range = [&](const auto* values) {
    auto mm = std::minmax_element(values, values + n);
    this->MinPhi = *mm.first;
    this->MaxPhi = *mm.second;
  };
  this->Values ? range(this->Values) : range(this->FloatValues);

  int lo[3] = { this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] };
  int hi[3] = { -1, -1, -1 };
  for (int k = 0; k < this->Dimensions[2]; ++k)
  {
    for (int j = 0; j < this->Dimensions[1]; ++j)
    {
      for (int i = 0; i < this->Dimensions[0]; ++i)
      {
        if (this->Value(i, j, k) <= 0)
        {
          const int ijk[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min(lo[a], ijk[a]);
            hi[a] = std::max(hi[a], ijk[a]);
          }
        }
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->InsideBounds[2 * a] = this->Origin[a] + (lo[a] - 1) * this->Spacing[a];
    this->InsideBounds[2 * a + 1] = this->Origin[a] + (hi[a] + 1) * this->Spacing[a];
  }
}

//------------------------------------------------------------------------------
double LevelSetGrid::Value(int i, int j, int k) const
{
  i = std::clamp(i, 0, this->Dimensions[0] - 1);
  j = std::clamp(j, 0, this->Dimensions[1] - 1);
  k = std::clamp(k, 0, this->Dimensions[2] - 1);
  const size_t at =
    i + static_cast<size_t>(this->Dimensions[0]) * (j + static_cast<size_t>(this->Dimensions[1]) * k);
  return this->Values ? this->Values[at] : this->FloatValues[at];
}

//------------------------------------------------------------------------------
void LevelSetGrid::NodeGradient(int i, int j, int k, double g[3]) const
{
  const int ijk[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    int lo[3] = { i, j, k }, hi[3] = { i, j, k };
    lo[a] = std::max(ijk[a] - 1, 0);
    hi[a] = std::min(ijk[a] + 1, this->Dimensions[a] - 1);
    g[a] = (this->Value(hi[0], hi[1], hi[2]) - this->Value(lo[0], lo[1], lo[2])) /
      ((hi[a] - lo[a]) * this->Spacing[a]);
  }
}

//------------------------------------------------------------------------------
void LevelSetGrid::NodeHessian(int i, int j, int k, double h[9]) const
{
  // Nodes on the grid's border reuse their inner neighbour's stencil.
  int c[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    c[a] = std::clamp(c[a], 1, std::max(1, this->Dimensions[a] - 2));
  }
  const double f0 = this->Value(c[0], c[1], c[2]);
  auto at = [&](int a, int da, int b, int db) {
    int q[3] = { c[0], c[1], c[2] };
    q[a] += da;
    q[b] += db;
    return this->Value(q[0], q[1], q[2]);
  };
  for (int a = 0; a < 3; ++a)
  {
    h[4 * a] = (at(a, 1, a, 0) - 2 * f0 + at(a, -1, a, 0)) / (this->Spacing[a] * this->Spacing[a]);
    for (int b = a + 1; b < 3; ++b)
    {
      const double v = (at(a, 1, b, 1) - at(a, 1, b, -1) - at(a, -1, b, 1) + at(a, -1, b, -1)) /
        (4 * this->Spacing[a] * this->Spacing[b]);
      h[3 * a + b] = h[3 * b + a] = v;
    }
  }
}

//------------------------------------------------------------------------------
double LevelSetGrid::Locate(const double x[3], int ijk[3], double t[3]) const
{
  double outside2 = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double hi = this->Origin[a] + (this->Dimensions[a] - 1) * this->Spacing[a];
    const double c = std::clamp(x[a], this->Origin[a], hi);
    outside2 += (x[a] - c) * (x[a] - c);
    const double u = (c - this->Origin[a]) / this->Spacing[a];
    ijk[a] = std::min(static_cast<int>(std::floor(u)), this->Dimensions[a] - 2);
    t[a] = u - ijk[a];
  }
  return std::sqrt(outside2);
}

//------------------------------------------------------------------------------
double LevelSetGrid::EvaluatePhi(const double x[3]) const
{
  int c[3];
  double t[3];
  const double outside = this->Locate(x, c, t);
  double v = 0;
  ForEachCorner(t, [&](double w, int di, int dj, int dk) {
    v += w * this->Value(c[0] + di, c[1] + dj, c[2] + dk);
  });
  return v + outside;
}

//------------------------------------------------------------------------------
void LevelSetGrid::EvaluateGradient(const double x[3], double gradient[3]) const
{
  int c[3];
  double t[3];
  this->Locate(x, c, t);
  gradient[0] = gradient[1] = gradient[2] = 0;
  ForEachCorner(t, [&](double w, int di, int dj, int dk) {
    double g[3];
    this->NodeGradient(c[0] + di, c[1] + dj, c[2] + dk, g);
    for (int a = 0; a < 3; ++a)
    {
      gradient[a] += w * g[a];
    }
  });
}

//------------------------------------------------------------------------------
void LevelSetGrid::EvaluateHessian(const double x[3], double hessian[9]) const
{
  int c[3];
  double t[3];
  this->Locate(x, c, t);
  std::fill(hessian, hessian + 9, 0.0);
  ForEachCorner(t, [&](double w, int di, int dj, int dk) {
    double h[9];
    this->NodeHessian(c[0] + di, c[1] + dj, c[2] + dk, h);
    for (int m = 0; m < 9; ++m)
    {
      hessian[m] += w * h[m];
    }
  });
}

//------------------------------------------------------------------------------
void LevelSetGrid::EvaluatePrincipalCurvatures(const double x[3], double k[2]) const
{
  double g[3], h[9];
  this->EvaluateGradient(x, g);
  this->EvaluateHessian(x, h);
  const Eigen::Vector3d grad(g[0], g[1], g[2]);
  const double norm = grad.norm();
  if (norm == 0)
  {
    k[0] = k[1] = 0;
    return;
  }
  const Eigen::Vector3d n = grad / norm;
  const Eigen::Matrix3d H = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h);
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d S = P * H * P / norm;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (S + S.transpose()));
  // Discard the eigenvalue whose eigenvector is the normal.
  int normalIndex = 0;
  double best = -1;
  for (int e = 0; e < 3; ++e)
  {
    const double alignment = std::abs(solver.eigenvectors().col(e).dot(n));
    if (alignment > best)
    {
      best = alignment;
      normalIndex = e;
    }
  }
  double kk[2];
  int m = 0;
  for (int e = 0; e < 3; ++e)
  {
    if (e != normalIndex)
    {
      kk[m++] = solver.eigenvalues()(e);
    }
  }
  k[0] = std::max(kk[0], kk[1]);
  k[1] = std::min(kk[0], kk[1]);
}

//------------------------------------------------------------------------------
void LevelSetGrid::ProjectToLevel(double x[3], double target, double tolerance, int iterations) const
{
  for (int it = 0; it < iterations; ++it)
  {
    const double p = this->EvaluatePhi(x) - target;
    if (std::abs(p) <= tolerance)
    {
      return;
    }
    double g[3];
    this->EvaluateGradient(x, g);
    const double g2 = Dot(g, g);
    if (!(g2 > 1e-12))
    {
      return;
    }
    for (int c = 0; c < 3; ++c)
    {
      x[c] -= p * g[c] / g2;
    }
  }
}

//------------------------------------------------------------------------------
double LevelSetGrid::GetVoxelSize() const
{
  return std::min({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
}

//------------------------------------------------------------------------------
void LevelSetGrid::GetInsideBounds(double bounds[6]) const
{
  std::copy(this->InsideBounds, this->InsideBounds + 6, bounds);
}
}
