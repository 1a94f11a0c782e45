// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/Muscle.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
namespace
{
// Below this J a tet's volume and isochoric terms are those of J = MinJ, so
// an inverted tet gets finite (restoring) forces instead of NaNs.
constexpr double MinJ = 1e-3;

// What the stress and the energy both need of F and the fibre direction a:
// C = F^T F, J (clamped at MinJ), I1, I2, J^(-2/3), I4 = a.Ca and the
// isochoric fibre stretch.
struct Invariants
{
  Eigen::Matrix3d C;
  double J, I1, I2, J23, I4, Stretch;

  Invariants(const Eigen::Matrix3d& F, const Eigen::Vector3d& a)
    : C(F.transpose() * F)
    , J(std::max(F.determinant(), MinJ))
    , I1(C.trace())
    , I2(0.5 * (I1 * I1 - (C * C).trace()))
    , J23(std::pow(J, -2.0 / 3.0))
    , I4(a.dot(C * a))
    , Stretch(std::sqrt(J23 * I4))
  {
  }
};
}

//------------------------------------------------------------------------------
double ForceLength(double l)
{
  if (l <= 0.4 || l >= 1.6)
  {
    return 0;
  }
  if (l <= 0.6)
  {
    return 9 * (l - 0.4) * (l - 0.4);
  }
  if (l < 1.4)
  {
    return 1 - 4 * (1 - l) * (1 - l);
  }
  return 9 * (l - 1.6) * (l - 1.6);
}

//------------------------------------------------------------------------------
PhysicsMaterial EquivalentMaterial(const MuscleMaterial& m)
{
  const double mu = m.ShearModulus(), K = m.BulkModulus;
  PhysicsMaterial p;
  p.YoungsModulus = 9 * K * mu / (3 * K + mu);
  p.PoissonRatio = (3 * K - 2 * mu) / (2 * (3 * K + mu));
  p.Density = m.Density;
  p.Damping = m.Damping;
  return p;
}

//------------------------------------------------------------------------------
MuscleModel::MuscleModel(const CompressionMesh& mesh, const MuscleMaterial& material,
  std::vector<std::array<double, 3>> fibres, std::vector<Tissue> tissues)
  : HyperelasticModel(mesh, EquivalentMaterial(material), 0, 0)
  , Muscle(material)
  , Fibres(std::move(fibres))
  , Tissues(std::move(tissues))
{
  // Damping stress alpha tr(nu) I + 2 beta nu: each modulus times Damping x
  // the time its own wave takes to cross the body (shear for beta, pressure
  // for alpha; the base's crossing time is the pressure wave's), so shear and
  // volume modes are damped alike and the stiff volume term does not make the
  // implicit system ill-conditioned.
  const double mu = material.ShearModulus(), K = material.BulkModulus;
  const double pressureSpeed = std::sqrt((K + 4 * mu / 3) / material.Density);
  const double shearSpeed = std::sqrt(mu / material.Density);
  const double pressureTime = material.Damping * this->Crossing;
  const double shearTime = pressureTime * pressureSpeed / shearSpeed;
  this->SetDamping((K - 2 * mu / 3) * pressureTime, mu * shearTime);
}

double MuscleModel::FibreStress(vtkIdType t, double stretch) const
{
  const MuscleMaterial& m = this->Muscle;
  double T = stretch > 1 ? this->Scale(t) * m.FibreC3 * (std::exp(m.FibreC4 * (stretch - 1)) - 1) : 0;
  const double active = this->ActiveScale(t);
  if (active != 0)
  {
    T += active * this->Activation * m.MaxActiveStress * ForceLength(stretch / m.OptimalStretch);
  }
  return T;
}

double MuscleModel::FibreEnergy(vtkIdType t, double stretch) const
{
  // F(l) = integral from 1 to l of T(s) / s ds, by 4-point Gauss-Legendre on
  // the pieces between the kinks of T (1 and the force-length breakpoints).
  static const double gx[4] = { -0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
    0.8611363115940526 };
  static const double gw[4] = { 0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
    0.3478548451374538 };
  const double lo = std::min(1.0, stretch), hi = std::max(1.0, stretch);
  std::vector<double> cuts = { lo, hi };
  for (double b : { 0.4, 0.6, 1.4, 1.6 })
  {
    const double s = b * this->Muscle.OptimalStretch;
    if (s > lo && s < hi)
    {
      cuts.push_back(s);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k)
  {
    // 4 sub-intervals per piece: the passive exponential is steep.
    for (int sub = 0; sub < 4; ++sub)
    {
      const double a = cuts[k] + (cuts[k + 1] - cuts[k]) * sub / 4;
      const double b = cuts[k] + (cuts[k + 1] - cuts[k]) * (sub + 1) / 4;
      for (int q = 0; q < 4; ++q)
      {
        const double s = 0.5 * (a + b) + 0.5 * (b - a) * gx[q];
        sum += 0.5 * (b - a) * gw[q] * this->FibreStress(t, s) / s;
      }
    }
  }
  return stretch >= 1 ? sum : -sum;
}

Eigen::Matrix3d MuscleModel::SecondPiola(vtkIdType t, const Eigen::Matrix3d& F) const
{
  const MuscleMaterial& m = this->Muscle;
  const double scale = this->Scale(t);
  const Eigen::Map<const Eigen::Vector3d> a(this->Fibres[t].data());
  const Invariants v(F, a);
  const Eigen::Matrix3d Cinv = v.C.inverse();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // S = 2 dW/dC: volume, isochoric Mooney-Rivlin, fibre.
  Eigen::Matrix3d S = m.BulkModulus * std::log(v.J) * Cinv;
  S += 2 * scale * m.C1 * v.J23 * (I - v.I1 / 3 * Cinv);
  S += 2 * scale * m.C2 * v.J23 * v.J23 * (v.I1 * I - v.C - 2.0 / 3.0 * v.I2 * Cinv);
  S += this->FibreStress(t, v.Stretch) * (a * a.transpose() / v.I4 - Cinv / 3);
  return S;
}

double MuscleModel::EnergyDensity(vtkIdType t, const Eigen::Matrix3d& F) const
{
  const MuscleMaterial& m = this->Muscle;
  const double scale = this->Scale(t);
  const Invariants v(F, Eigen::Map<const Eigen::Vector3d>(this->Fibres[t].data()));
  const double lnJ = std::log(v.J);
  return 0.5 * m.BulkModulus * lnJ * lnJ + scale * m.C1 * (v.J23 * v.I1 - 3) +
    scale * m.C2 * (v.J23 * v.J23 * v.I2 - 3) + this->FibreEnergy(t, v.Stretch);
}
}
