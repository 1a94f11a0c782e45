// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/Integrator.h"

#include "Common/Geometry.h"

#include "vtkSMPTools.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
//------------------------------------------------------------------------------
vtkIdType LimitAltitudeStrain(const DeformableModel& model, const Eigen::VectorXd& x,
  Eigen::VectorXd& v, double dt, double strainLimit, double rateLimit,
  const std::vector<char>& constrained, const std::vector<std::array<double, 3>>& normals)
{
  const CompressionMesh& mesh = model.Mesh();
  const auto& mass = model.Masses();
  const vtkIdType numTets = static_cast<vtkIdType>(mesh.Tets.size());
  // The altitude's length after the step, and the range it may have.
  auto predict = [&](vtkIdType t, int k, double w[3], double n[3], double& after, double& target) {
    const auto& tet = mesh.Tets[t];
    const double* pts[4];
    for (int j = 0; j < 4; ++j)
    {
      pts[j] = x.data() + 3 * tet[j];
    }
    double h;
    AltitudeFoot(pts, k, w, n, h);
    const Eigen::Map<const Eigen::Vector3d> normal(n);
    Eigen::Vector3d rel = v.segment<3>(3 * tet[k]);
    for (int j = 0; j < 3; ++j)
    {
      rel -= w[j] * v.segment<3>(3 * tet[OtherCorners[k][j]]);
    }
    after = h + dt * rel.dot(normal);
    const double h0 = model.RestAltitude(t, k);
    const double lo = std::max(h0 * (1 - strainLimit), h - rateLimit * h0);
    const double hi = std::min(h0 * (1 + strainLimit), h + rateLimit * h0);
    target = lo <= hi ? std::min(std::max(after, lo), hi) : (h < h0 ? hi : lo);
    return target != after;
  };
  // Find the tets that need it in parallel, then fix them in order (each fix
  // changes its neighbours' velocities).
  std::vector<char> flagged(numTets, 0);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4 && !flagged[t]; ++k)
      {
        double w[3], n[3], after, target;
        flagged[t] = predict(t, k, w, n, after, target) ? 1 : 0;
      }
    }
  });
  // Fixing one altitude moves its neighbours: a few Gauss-Seidel passes.
  vtkIdType changed = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
  vtkIdType changedInPass = 0;
  for (vtkIdType t = 0; t < numTets; ++t)
  {
    if (!flagged[t])
    {
      continue;
    }
    const auto& tet = mesh.Tets[t];
    for (int k = 0; k < 4; ++k)
    {
      double w[3], n[3], after, target;
      if (!predict(t, k, w, n, after, target))
      {
        continue;
      }
      // Impulse J n on the node and -w_j J n on the face's nodes: the
      // relative normal velocity changes by J (1/m_k + sum w_j^2 / m_j). A
      // node whose velocity is prescribed along a direction (the boundary,
      // in the velocity phase) takes no impulse along it.
      const Eigen::Map<const Eigen::Vector3d> nn(n);
      auto response = [&](vtkIdType node) -> Eigen::Vector3d {
        Eigen::Vector3d r = nn / mass[node];
        if (!constrained.empty() && constrained[node] == FullyConstrained)
        {
          r.setZero();
        }
        else if (!constrained.empty() && constrained[node])
        {
          const Eigen::Map<const Eigen::Vector3d> c(normals[node].data());
          r -= r.dot(c) * c;
        }
        return r;
      };
      Eigen::Vector3d dk = response(tet[k]);
      Eigen::Vector3d dj[3];
      double inverseMass = dk.dot(nn);
      for (int j = 0; j < 3; ++j)
      {
        dj[j] = response(tet[OtherCorners[k][j]]);
        inverseMass += w[j] * w[j] * dj[j].dot(nn);
      }
      if (inverseMass <= 1e-12 / mass[tet[k]])
      {
        continue;
      }
      const double J = (target - after) / dt / inverseMass;
      v.segment<3>(3 * tet[k]) += J * dk;
      for (int j = 0; j < 3; ++j)
      {
        v.segment<3>(3 * tet[OtherCorners[k][j]]) -= w[j] * J * dj[j];
      }
      ++changedInPass;
    }
  }
  changed += changedInPass;
  if (changedInPass == 0)
  {
    break;
  }
  }
  return changed;
}
}

//------------------------------------------------------------------------------
// The implicit damping step as a matrix-free operator for Eigen's conjugate
// gradients: A = S (I - dt M^-1/2 D M^-1/2) S in mass-scaled velocities, S
// removing the constrained normal components.
namespace crystalmesh
{
namespace
{
class DampingOperator;
}
}
namespace Eigen
{
namespace internal
{
template <>
struct traits<crystalmesh::DampingOperator> : public Eigen::internal::traits<Eigen::SparseMatrix<double>>
{
};
}
}

namespace crystalmesh
{
namespace
{
class DampingOperator : public Eigen::EigenBase<DampingOperator>
{
public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum
  {
    ColsAtCompileTime = Eigen::Dynamic,
    MaxColsAtCompileTime = Eigen::Dynamic,
    IsRowMajor = false
  };

  DampingOperator(const DeformableModel& model, double dt,
    const std::vector<char>& constrained, const std::vector<std::array<double, 3>>& normals)
    : Model(model)
    , Dt(dt)
    , Constrained(constrained)
    , Normals(normals)
  {
    const auto& mass = model.Masses();
    this->InvSqrtMass.resize(3 * mass.size());
    for (size_t k = 0; k < 3 * mass.size(); ++k)
    {
      this->InvSqrtMass[k] = 1 / std::sqrt(mass[k / 3]);
    }
  }

  Eigen::Index rows() const { return this->InvSqrtMass.size(); }
  Eigen::Index cols() const { return this->InvSqrtMass.size(); }

  template <typename Rhs>
  Eigen::Product<DampingOperator, Rhs, Eigen::AliasFreeProduct> operator*(
    const Eigen::MatrixBase<Rhs>& x) const
  {
    return Eigen::Product<DampingOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  void Project(Eigen::VectorXd& y) const
  {
    if (this->Constrained.empty())
    {
      return;
    }
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Constrained.size()), [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        if (this->Constrained[i] == FullyConstrained)
        {
          y.segment<3>(3 * i).setZero();
        }
        else if (this->Constrained[i])
        {
          const Eigen::Map<const Eigen::Vector3d> n(this->Normals[i].data());
          y.segment<3>(3 * i) -= y.segment<3>(3 * i).dot(n) * n;
        }
      }
    });
  }

  void Apply(const Eigen::VectorXd& in, Eigen::VectorXd& out) const
  {
    Eigen::VectorXd u = in;
    this->Project(u);
    const Eigen::VectorXd v = this->InvSqrtMass.cwiseProduct(u);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(v.size());
    this->Model.AddDampingForces(v, d);
    out = u - this->Dt * this->InvSqrtMass.cwiseProduct(d);
    this->Project(out);
  }

  const DeformableModel& Model;
  double Dt;
  const std::vector<char>& Constrained;
  const std::vector<std::array<double, 3>>& Normals;
  Eigen::VectorXd InvSqrtMass;
};
}
}

namespace Eigen
{
namespace internal
{
template <typename Rhs>
struct generic_product_impl<crystalmesh::DampingOperator, Rhs, SparseShape, DenseShape, GemvProduct>
  : generic_product_impl_base<crystalmesh::DampingOperator, Rhs,
      generic_product_impl<crystalmesh::DampingOperator, Rhs>>
{
  using Scalar = typename Product<crystalmesh::DampingOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(
    Dest& dst, const crystalmesh::DampingOperator& lhs, const Rhs& rhs, const Scalar& alpha)
  {
    Eigen::VectorXd out;
    lhs.Apply(rhs, out);
    dst += alpha * out;
  }
};
}
}

namespace crystalmesh
{
//------------------------------------------------------------------------------
int SolveImplicitDamping(const DeformableModel& model, const Eigen::VectorXd& x, double dt,
  const Eigen::VectorXd& rhsVelocity, const std::vector<char>& constrained,
  const std::vector<std::array<double, 3>>& normals, Eigen::VectorXd& v, double tolerance,
  int maxIterations, bool& converged)
{
  model.FreezeDampingGeometry(x);
  DampingOperator A(model, dt, constrained, normals);
  // Scaled unknown w = M^1/2 v; the constrained part c (normal components
  // of rhsVelocity at constrained nodes) is fixed, the rest is solved for.
  Eigen::VectorXd sqrtMass = A.InvSqrtMass.cwiseInverse();
  Eigen::VectorXd b = sqrtMass.cwiseProduct(rhsVelocity);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(b.size());
  for (size_t i = 0; i < constrained.size(); ++i)
  {
    if (constrained[i] == FullyConstrained)
    {
      c.segment<3>(3 * i) = b.segment<3>(3 * i);
    }
    else if (constrained[i])
    {
      const Eigen::Map<const Eigen::Vector3d> n(normals[i].data());
      c.segment<3>(3 * i) = b.segment<3>(3 * i).dot(n) * n;
    }
  }
  Eigen::VectorXd rhs = b;
  if (!constrained.empty())
  {
    // rhs = S (b - A_full c): A_full is I - dt M^-1/2 D M^-1/2 unprojected.
    Eigen::VectorXd d = Eigen::VectorXd::Zero(b.size());
    model.AddDampingForces(A.InvSqrtMass.cwiseProduct(c), d);
    rhs = b - (c - dt * A.InvSqrtMass.cwiseProduct(d));
    A.Project(rhs);
  }
  Eigen::VectorXd guess = sqrtMass.cwiseProduct(v);
  A.Project(guess);
  Eigen::ConjugateGradient<DampingOperator, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(maxIterations);
  cg.compute(A);
  Eigen::VectorXd w = cg.solveWithGuess(rhs, guess);
  A.Project(w);
  v = A.InvSqrtMass.cwiseProduct(w + c);
  converged = cg.info() == Eigen::Success;
  return static_cast<int>(cg.iterations());
}

//------------------------------------------------------------------------------
void RemoveRigidMotion(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<double>& mass,
  Eigen::VectorXd& v)
{
  const vtkIdType n = static_cast<vtkIdType>(mass.size());
  double total = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), momentum = Eigen::Vector3d::Zero();
  for (vtkIdType i = 0; i < n; ++i)
  {
    total += mass[i];
    center += mass[i] * x.segment<3>(3 * i);
    momentum += mass[i] * v.segment<3>(3 * i);
  }
  center /= total;
  const Eigen::Vector3d velocity = momentum / total;
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const Eigen::Vector3d r = x.segment<3>(3 * i) - center;
    angular += mass[i] * r.cross(v.segment<3>(3 * i) - velocity);
    inertia += mass[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const Eigen::Vector3d omega = inertia.ldlt().solve(angular);
  for (vtkIdType i = 0; i < n; ++i)
  {
    v.segment<3>(3 * i) -= velocity + omega.cross(x.segment<3>(3 * i) - center);
  }
}

//------------------------------------------------------------------------------
int CentralDifferenceStep(const DeformableModel& model, Eigen::Ref<Eigen::VectorXd> x,
  Eigen::VectorXd& v, double dt, const std::function<void(Eigen::VectorXd&)>& addForces,
  const std::function<void(Eigen::VectorXd&)>& prescribe, const StepConstraints& constraints,
  const StepSettings& settings, vtkIdType& limited)
{
  const vtkIdType n = model.Mesh().NumberOfNodes();
  const auto& mass = model.Masses();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
  model.AddElasticForces(x, f);
  if (addForces)
  {
    addForces(f);
  }
  Eigen::VectorXd vStar = v;
  for (vtkIdType i = 0; i < n; ++i)
  {
    vStar.segment<3>(3 * i) += dt / mass[i] * f.segment<3>(3 * i);
  }
  if (prescribe)
  {
    prescribe(vStar);
  }
  bool converged = false;
  const Eigen::VectorXd xNow = x;
  const int iterations = SolveImplicitDamping(model, xNow, dt, vStar, constraints.Kind,
    constraints.Directions, v, settings.CGTolerance, settings.CGMaxIterations, converged);
  limited = settings.StrainLimit > 0
    ? LimitAltitudeStrain(model, xNow, v, dt, settings.StrainLimit, settings.StrainRateLimit,
        constraints.Kind, constraints.Directions)
    : 0;
  x += dt * v;
  return iterations;
}
}
