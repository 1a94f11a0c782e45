// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/TargetShape.h"

#include "Compression/CompressionMesh.h"
#include "Compression/SurfaceProjector.h"
#include "LevelSet/LevelSetGrid.h"
#include "LevelSet/MaterialLevelSets.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
//------------------------------------------------------------------------------
TargetShape::TargetShape(const LevelSetGrid& levelSet, const SurfaceProjector* surface)
  : Phi(levelSet)
  , Projector(surface)
{
}

//------------------------------------------------------------------------------
double TargetShape::Distance(const double x[3]) const
{
  double c[3];
  return this->Projector ? this->Projector->Closest(x, c) : std::abs(this->Phi.EvaluatePhi(x));
}

//------------------------------------------------------------------------------
void TargetShape::Land(double x[3], double slack, double tolerance) const
{
  if (this->Projector)
  {
    double c[3];
    const double d = this->Projector->Closest(x, c);
    const double keep = d > slack ? slack / d : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      x[k] = c[k] + keep * (x[k] - c[k]);
    }
    return;
  }
  const double phi = this->Phi.EvaluatePhi(x);
  if (std::abs(phi) > slack)
  {
    this->Phi.ProjectToLevel(x, std::copysign(slack, phi), tolerance, 3);
  }
}

//------------------------------------------------------------------------------
void TargetShape::SetMaterials(const MaterialLevelSets* materials, const std::vector<uint64_t>* regions)
{
  const bool several = materials && !materials->Empty() && regions;
  this->Materials = several ? materials : nullptr;
  this->Regions = several ? regions : nullptr;
}

//------------------------------------------------------------------------------
int TargetShape::Pair(vtkIdType i, int& a, int& b) const
{
  int found[2] = { -1, -1 };
  int count = 0;
  for (uint64_t bits = (*this->Regions)[i]; bits; bits &= bits - 1, ++count)
  {
    int r = 0;
    while (!((bits >> r) & 1))
    {
      ++r;
    }
    if (count < 2)
    {
      found[count] = r;
    }
  }
  // Two materials: their surface; one material and the outside: the union's.
  const bool pair = count == 2 && found[1] != Outside;
  a = pair ? found[0] : -1;
  b = pair ? found[1] : -1;
  return count;
}

//------------------------------------------------------------------------------
double TargetShape::PairPhi(int a, int b, const double x[3], double gradient[3]) const
{
  const LevelSetGrid& pa = *this->Materials->Phi[a];
  const LevelSetGrid& pb = *this->Materials->Phi[b];
  if (gradient)
  {
    double ga[3], gb[3];
    pa.EvaluateGradient(x, ga);
    pb.EvaluateGradient(x, gb);
    for (int k = 0; k < 3; ++k)
    {
      gradient[k] = 0.5 * (ga[k] - gb[k]);
    }
  }
  return 0.5 * (pa.EvaluatePhi(x) - pb.EvaluatePhi(x));
}

//------------------------------------------------------------------------------
double TargetShape::Level(vtkIdType i, const double x[3]) const
{
  if (!this->Materials)
  {
    return this->Phi.EvaluatePhi(x);
  }
  int a, b;
  const int count = this->Pair(i, a, b);
  if (a >= 0)
  {
    return this->PairPhi(a, b, x, nullptr);
  }
  return count == 2 ? this->Phi.EvaluatePhi(x) : 0.0;
}

//------------------------------------------------------------------------------
void TargetShape::ProjectToLevel(
  vtkIdType i, double x[3], double target, double tolerance, int iterations) const
{
  if (!this->Materials)
  {
    this->Phi.ProjectToLevel(x, target, tolerance, iterations);
    return;
  }
  int a, b;
  const int count = this->Pair(i, a, b);
  if (a < 0)
  {
    if (count == 2)
    {
      this->Phi.ProjectToLevel(x, target, tolerance, iterations);
    }
    else if (count > 2)
    {
      this->ProjectJunction(i, x, tolerance);
    }
    return;
  }
  for (int k = 0; k < iterations; ++k)
  {
    double g[3];
    const double gap = this->PairPhi(a, b, x, g) - target;
    const double g2 = Dot(g, g);
    if (std::abs(gap) <= tolerance || g2 < 1e-24)
    {
      return;
    }
    for (int c = 0; c < 3; ++c)
    {
      x[c] -= gap * g[c] / g2;
    }
  }
}

//------------------------------------------------------------------------------
// The nearest point of the junction by Gauss-Newton: each region after the
// first gives one equation (the union's phi = 0 for the outside, phi_first =
// phi_r for a material), least-norm steps.
void TargetShape::ProjectJunction(vtkIdType i, double x[3], double tolerance) const
{
  std::vector<int> regions;
  for (int r = 0; r < 64; ++r)
  {
    if (((*this->Regions)[i] >> r) & 1)
    {
      regions.push_back(r);
    }
  }
  const int first = regions[0];
  const int equations = std::min<int>(3, static_cast<int>(regions.size()) - 1);
  for (int iteration = 0; iteration < 8; ++iteration)
  {
    Eigen::Matrix<double, Eigen::Dynamic, 3> J(equations, 3);
    Eigen::VectorXd f(equations);
    double worst = 0;
    for (int e = 0; e < equations; ++e)
    {
      const int r = regions[e + 1];
      double g[3];
      if (r == Outside)
      {
        f[e] = this->Phi.EvaluatePhi(x);
        this->Phi.EvaluateGradient(x, g);
      }
      else
      {
        f[e] = this->PairPhi(first, r, x, g);
      }
      J.row(e) << g[0], g[1], g[2];
      worst = std::max(worst, std::abs(f[e]));
    }
    if (worst <= tolerance)
    {
      return;
    }
    const Eigen::MatrixXd JJt = J * J.transpose();
    const Eigen::VectorXd y = JJt.completeOrthogonalDecomposition().solve(f);
    const Eigen::Vector3d step = J.transpose() * y;
    for (int c = 0; c < 3; ++c)
    {
      x[c] -= step[c];
    }
  }
}

//------------------------------------------------------------------------------
void TargetShape::Land(vtkIdType i, double x[3], double slack, double tolerance) const
{
  int a = -1, b = -1;
  const int count = this->Materials ? this->Pair(i, a, b) : 2;
  if (count <= 2 && a < 0)
  {
    this->Land(x, slack, tolerance); // the union's surface, as with one material
    return;
  }
  if (count > 2)
  {
    this->ProjectJunction(i, x, tolerance);
    return;
  }
  const double psi = this->PairPhi(a, b, x, nullptr);
  if (std::abs(psi) > slack)
  {
    this->ProjectToLevel(i, x, std::copysign(slack, psi), tolerance, 3);
  }
}

//------------------------------------------------------------------------------
double TargetShape::Distance(vtkIdType i, const double x[3]) const
{
  int a = -1, b = -1;
  const int count = this->Materials ? this->Pair(i, a, b) : 2;
  if (count <= 2 && a < 0)
  {
    return this->Distance(x);
  }
  if (a >= 0)
  {
    return std::abs(this->PairPhi(a, b, x, nullptr));
  }
  // A junction: how far its projection moves x.
  double y[3] = { x[0], x[1], x[2] };
  this->ProjectJunction(i, y, 1e-9 * this->Phi.GetVoxelSize());
  double d[3];
  Sub(y, x, d);
  return std::sqrt(Dot(d, d));
}

//------------------------------------------------------------------------------
void TargetShape::MeasureFit(
  const CompressionMesh& mesh, double tolerance, CompressionReport& report) const
{
  report.MaxBoundaryDistance = 0;
  report.BoundaryNodesOff = 0;
  for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
  {
    if (mesh.Boundary[i])
    {
      const double d = this->Distance(i, mesh.X[i].data());
      report.MaxBoundaryDistance = std::max(report.MaxBoundaryDistance, d);
      report.BoundaryNodesOff += d > tolerance ? 1 : 0;
    }
  }
}
}
