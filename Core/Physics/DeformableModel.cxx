// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/DeformableModel.h"

#include "Common/Geometry.h"

#include "vtkSMPTools.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace crystalmesh
{
//------------------------------------------------------------------------------
DeformableModel::DeformableModel(const CompressionMesh& mesh, const PhysicsMaterial& material)
  : M(mesh)
  , Material(material)
{
  const vtkIdType n = mesh.NumberOfNodes();
  const double* x = mesh.X[0].data();
  this->Mass.assign(n, 0.0);
  this->Volume0.resize(mesh.Tets.size());
  this->Altitude0.resize(4 * mesh.Tets.size());
  for (size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const auto& tet = mesh.Tets[t];
    const double* pts[4];
    for (int k = 0; k < 4; ++k)
    {
      pts[k] = x + 3 * tet[k];
    }
    const double v = Volume6(x + 3 * tet[0], x + 3 * tet[1], x + 3 * tet[2], x + 3 * tet[3]) / 6;
    this->Volume0[t] = v;
    for (int k = 0; k < 4; ++k)
    {
      this->Mass[tet[k]] += material.Density * v / 4;
      double w[3], nn[3];
      AltitudeFoot(pts, k, w, nn, this->Altitude0[4 * t + k]);
    }
  }
  // Edges from the node-node adjacency, each once (first node the smaller).
  this->NodeEdge.assign(mesh.NodeNodes.Items.size(), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType k = mesh.NodeNodes.Start[i]; k < mesh.NodeNodes.Start[i + 1]; ++k)
    {
      const vtkIdType j = mesh.NodeNodes.Items[k];
      if (i < j)
      {
        this->NodeEdge[k] = static_cast<vtkIdType>(this->Edges.size());
        this->Edges.push_back({ i, j });
      }
      else
      {
        // j < i: j's row was done; find i in it.
        const vtkIdType* row = mesh.NodeNodes.Begin(j);
        const vtkIdType* at = std::lower_bound(row, mesh.NodeNodes.End(j), i);
        this->NodeEdge[k] = this->NodeEdge[at - mesh.NodeNodes.Items.data()];
      }
    }
  }
  this->NodeSlot.resize(mesh.NodeTets.Items.size());
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType k = mesh.NodeTets.Start[i]; k < mesh.NodeTets.Start[i + 1]; ++k)
    {
      const auto& tet = mesh.Tets[mesh.NodeTets.Items[k]];
      this->NodeSlot[k] = static_cast<signed char>(std::find(tet.begin(), tet.end(), i) - tet.begin());
    }
  }
  Eigen::Vector3d lo = NodeVector(x, 0), hi = lo;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lo = lo.cwiseMin(NodeVector(x, i));
    hi = hi.cwiseMax(NodeVector(x, i));
  }
  const double nu = material.PoissonRatio;
  const double waveSpeed = std::sqrt(
    material.YoungsModulus * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / material.Density);
  this->Crossing = (hi - lo).norm() / waveSpeed;
}

//------------------------------------------------------------------------------
void DeformableModel::Gather(const double* x, const double* v, Eigen::VectorXd& f) const
{
  const vtkIdType numTets = static_cast<vtkIdType>(this->M.Tets.size());
  const vtkIdType numEdges = static_cast<vtkIdType>(this->Edges.size());
  this->TetBuffer.resize(12 * numTets);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      this->TetTerm(t, x, v, this->TetBuffer.data() + 12 * t);
    }
  });
  const bool edges = this->HasEdgeTerms();
  if (edges)
  {
    this->EdgeBuffer.resize(3 * numEdges);
    vtkSMPTools::For(0, numEdges, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        this->EdgeTerm(k, x, v, this->EdgeBuffer.data() + 3 * k);
      }
    });
  }
  // Each node sums its own terms: no two threads write the same node.
  vtkSMPTools::For(0, this->M.NumberOfNodes(), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      double sum[3] = { 0, 0, 0 };
      for (vtkIdType k = this->M.NodeTets.Start[i]; k < this->M.NodeTets.Start[i + 1]; ++k)
      {
        const double* term = this->TetBuffer.data() + 12 * this->M.NodeTets.Items[k] + 3 * this->NodeSlot[k];
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += term[c];
        }
      }
      if (edges)
      {
        for (vtkIdType k = this->M.NodeNodes.Start[i]; k < this->M.NodeNodes.Start[i + 1]; ++k)
        {
          const vtkIdType edge = this->NodeEdge[k];
          const double sign = this->Edges[edge][0] == i ? 1.0 : -1.0;
          for (int c = 0; c < 3; ++c)
          {
            sum[c] += sign * this->EdgeBuffer[3 * edge + c];
          }
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        f[3 * i + c] += sum[c];
      }
    }
  });
}

void DeformableModel::AddElasticForces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const
{
  this->Gather(x.data(), nullptr, f);
}

void DeformableModel::FreezeDampingGeometry(const Eigen::VectorXd& x) const
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->M.Tets.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      this->FreezeTet(t, x.data());
    }
  });
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Edges.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      this->FreezeEdge(k, x.data());
    }
  });
}

void DeformableModel::AddDampingForces(const Eigen::VectorXd& v, Eigen::VectorXd& f) const
{
  this->Gather(nullptr, v.data(), f);
}

//------------------------------------------------------------------------------
double DeformableModel::StableTimeStep(double fraction) const
{
  // Power iterations on M^-1/2 K M^-1/2, K y from a finite difference of the
  // elastic forces about the rest state (where they vanish).
  const vtkIdType n = this->M.NumberOfNodes();
  Eigen::VectorXd x0(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    x0.segment<3>(3 * i) = NodeVector(this->M.X[0].data(), i);
  }
  Eigen::VectorXd y(3 * n), invSqrtMass(3 * n);
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (vtkIdType k = 0; k < 3 * n; ++k)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    y[k] = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    invSqrtMass[k] = 1 / std::sqrt(this->Mass[k / 3]);
  }
  y.normalize();
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(3 * n);
  this->AddElasticForces(x0, f0);
  const double minMass = *std::min_element(this->Mass.begin(), this->Mass.end());
  const double scale = 1e-7 * this->Crossing * std::sqrt(this->Material.YoungsModulus / this->Material.Density);
  double lambda = 0;
  for (int it = 0; it < 40; ++it)
  {
    const double eps = scale * std::sqrt(minMass);
    Eigen::VectorXd f = -f0;
    this->AddElasticForces(x0 + eps * invSqrtMass.cwiseProduct(y), f);
    const Eigen::VectorXd Ay = -invSqrtMass.cwiseProduct(f) / eps;
    lambda = y.dot(Ay);
    const double norm = Ay.norm();
    if (norm == 0)
    {
      break;
    }
    y = Ay / norm;
  }
  // Power iterations approach omega_max from below: allow 10% more.
  this->OmegaMax = 1.1 * std::sqrt(std::max(lambda, 1e-300));
  return fraction * 2 / this->OmegaMax;
}

//------------------------------------------------------------------------------
HyperelasticModel::HyperelasticModel(
  const CompressionMesh& mesh, const PhysicsMaterial& material, double alpha, double beta)
  : DeformableModel(mesh, material)
  , Alpha(alpha)
  , Beta(beta)
{
  this->RestInverse.resize(mesh.Tets.size());
  this->Frozen.resize(mesh.Tets.size());
  for (size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    this->RestInverse[t] = this->Shape(mesh.X[0].data(), static_cast<vtkIdType>(t)).inverse();
  }
}

double HyperelasticModel::ElasticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd*) const
{
  double energy = 0;
  for (size_t t = 0; t < this->M.Tets.size(); ++t)
  {
    const Eigen::Matrix3d F = this->Shape(x.data(), t) * this->RestInverse[t];
    energy += this->Volume0[t] * this->EnergyDensity(static_cast<vtkIdType>(t), F);
  }
  return energy;
}

Eigen::Matrix3d HyperelasticModel::Shape(const double* x, vtkIdType t) const
{
  const auto& tet = this->M.Tets[t];
  Eigen::Matrix3d D;
  for (int k = 0; k < 3; ++k)
  {
    D.col(k) = NodeVector(x, tet[k + 1]) - NodeVector(x, tet[0]);
  }
  return D;
}

void HyperelasticModel::TetTerm(vtkIdType t, const double* x, const double* v, double f[12]) const
{
  const Eigen::Matrix3d& Bm = this->RestInverse[t];
  Eigen::Matrix3d F, S;
  if (x)
  {
    F = this->Shape(x, t) * Bm;
    S = this->SecondPiola(t, F);
  }
  else
  {
    F = this->Frozen[t];
    const Eigen::Matrix3d Fdot = this->Shape(v, t) * Bm;
    const Eigen::Matrix3d nu = 0.5 * (Fdot.transpose() * F + F.transpose() * Fdot);
    S = this->Alpha * nu.trace() * Eigen::Matrix3d::Identity() + 2 * this->Beta * nu;
  }
  const Eigen::Matrix3d H = -this->Volume0[t] * (F * S) * Bm.transpose();
  for (int c = 0; c < 3; ++c)
  {
    f[c] = -(H(c, 0) + H(c, 1) + H(c, 2));
    for (int k = 0; k < 3; ++k)
    {
      f[3 * (k + 1) + c] = H(c, k);
    }
  }
}

void HyperelasticModel::FreezeTet(vtkIdType t, const double* x) const
{
  this->Frozen[t] = this->Shape(x, t) * this->RestInverse[t];
}

//------------------------------------------------------------------------------
void AltitudeFoot(const double* const p[4], int k, double w[3], double n[3], double& h)
{
  const Eigen::Map<const Eigen::Vector3d> a(p[OtherCorners[k][0]]), b(p[OtherCorners[k][1]]),
    c(p[OtherCorners[k][2]]), q(p[k]);
  Eigen::Vector3d N = (b - a).cross(c - a);
  const double N2 = N.squaredNorm();
  // For a positive tet the face normal above points toward odd corners.
  const double sign = (k & 1) ? 1.0 : -1.0;
  const Eigen::Vector3d unit = sign * N / std::sqrt(N2);
  h = (q - a).dot(unit);
  const Eigen::Vector3d foot = q - h * unit;
  w[1] = (foot - a).cross(c - a).dot(N) / N2;
  w[2] = (b - a).cross(foot - a).dot(N) / N2;
  w[0] = 1 - w[1] - w[2];
  for (int i = 0; i < 3; ++i)
  {
    n[i] = unit[i];
  }
}

}
