// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/DeformableModel.h"

#include <Eigen/Dense>

namespace crystalmesh
{
namespace
{
// ---------------------------------------------------------------------------
// Finite elements (paper 7.2): linear tets, Green strain
// G = (F^T F - I) / 2, St. Venant-Kirchhoff stress S = lambda tr(G) I + 2 mu G
// and damping stress alpha tr(nu) I + 2 beta nu on the strain rate nu, with
// alpha, beta proportional to lambda, mu (Damping x the crossing time).
class FiniteElementModel : public HyperelasticModel
{
public:
  FiniteElementModel(const CompressionMesh& mesh, const PhysicsMaterial& material)
    : HyperelasticModel(mesh, material, 0, 0)
  {
    this->Lambda = material.Lambda();
    this->Mu = material.Mu();
    const double time = material.Damping * this->Crossing;
    this->SetDamping(this->Lambda * time, this->Mu * time);
  }

  Eigen::Matrix3d SecondPiola(vtkIdType, const Eigen::Matrix3d& F) const override
  {
    const Eigen::Matrix3d G = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
    return this->Lambda * G.trace() * Eigen::Matrix3d::Identity() + 2 * this->Mu * G;
  }

  double EnergyDensity(vtkIdType, const Eigen::Matrix3d& F) const override
  {
    const Eigen::Matrix3d G = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
    const double tr = G.trace();
    return this->Mu * G.squaredNorm() + 0.5 * this->Lambda * tr * tr;
  }

private:
  double Lambda = 0, Mu = 0;
};
}

//------------------------------------------------------------------------------
std::unique_ptr<DeformableModel> DeformableModel::NewFiniteElement(
  const CompressionMesh& mesh, const PhysicsMaterial& material)
{
  return std::unique_ptr<DeformableModel>(new FiniteElementModel(mesh, material));
}
}
