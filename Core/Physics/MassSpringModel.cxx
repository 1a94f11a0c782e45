// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/DeformableModel.h"

#include "Common/Geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
namespace
{
double Harmonic(double a, double b)
{
  return 2 * a * b / (a + b);
}

// ---------------------------------------------------------------------------
// Mass-springs (paper 7.1): a linear spring with its rest length on every
// edge and four altitude springs per tet, each between a node and the virtual
// node at the foot of its altitude; stiffness c^2 m / l0 with m the harmonic
// mean of the end masses (node and face for altitudes), so the sound speed c
// does not depend on the refinement; damping proportional to stiffness.
class MassSpringModel : public DeformableModel
{
public:
  MassSpringModel(const CompressionMesh& mesh, const PhysicsMaterial& material)
    : DeformableModel(mesh, material)
  {
    const double c2 = material.YoungsModulus / material.Density;
    this->DampingTime = material.Damping * this->Crossing;
    this->EdgeRest.resize(this->Edges.size());
    this->EdgeStiffness.resize(this->Edges.size());
    for (size_t e = 0; e < this->Edges.size(); ++e)
    {
      const auto& ab = this->Edges[e];
      const double l0 = (NodeVector(mesh.X[0].data(), ab[1]) - NodeVector(mesh.X[0].data(), ab[0])).norm();
      this->EdgeRest[e] = l0;
      this->EdgeStiffness[e] = c2 * Harmonic(this->Mass[ab[0]], this->Mass[ab[1]]) / l0;
    }
    this->Feet.resize(mesh.Tets.size());
    this->Directions.resize(this->Edges.size());
    this->AltitudeStiffness.resize(4 * mesh.Tets.size());
    for (size_t t = 0; t < mesh.Tets.size(); ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        double face = 0;
        for (int j : OtherCorners[k])
        {
          face += this->Mass[mesh.Tets[t][j]];
        }
        this->AltitudeStiffness[4 * t + k] =
          c2 * Harmonic(this->Mass[mesh.Tets[t][k]], face) / this->Altitude0[4 * t + k];
      }
    }
  }

  double ElasticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd* feetAt) const override
  {
    const double* px = x.data();
    const double* pw = feetAt ? feetAt->data() : px;
    double energy = 0;
    for (size_t e = 0; e < this->Edges.size(); ++e)
    {
      const double l = (NodeVector(px, this->Edges[e][1]) - NodeVector(px, this->Edges[e][0])).norm();
      const double d = l - this->EdgeRest[e];
      energy += 0.5 * this->EdgeStiffness[e] / this->EdgeRest[e] * d * d;
    }
    for (size_t t = 0; t < this->M.Tets.size(); ++t)
    {
      const auto& tet = this->M.Tets[t];
      const double* pts[4];
      for (int k = 0; k < 4; ++k)
      {
        pts[k] = pw + 3 * tet[k];
      }
      for (int k = 0; k < 4; ++k)
      {
        double w[3], n[3], h;
        AltitudeFoot(pts, k, w, n, h);
        Eigen::Vector3d foot = Eigen::Vector3d::Zero();
        for (int j = 0; j < 3; ++j)
        {
          foot += w[j] * NodeVector(px, tet[OtherCorners[k][j]]);
        }
        const double h0 = this->Altitude0[4 * t + k];
        const double d = (NodeVector(px, tet[k]) - foot).norm() - h0;
        energy += 0.5 * this->AltitudeStiffness[4 * t + k] / h0 * d * d;
      }
    }
    return energy;
  }

protected:
  void TetTerm(vtkIdType t, const double* x, const double* v, double f[12]) const override
  {
    const auto& tet = this->M.Tets[t];
    std::fill(f, f + 12, 0.0);
    Foot feet[4];
    if (x)
    {
      this->Feet4(t, x, feet);
    }
    for (int k = 0; k < 4; ++k)
    {
      const Foot& foot = x ? feet[k] : this->Feet[t][k];
      const double h0 = this->Altitude0[4 * t + k];
      const double stiffness = this->AltitudeStiffness[4 * t + k] / h0;
      double magnitude; // along n, on the node (the face gets the opposite)
      if (x)
      {
        magnitude = -stiffness * (foot.H - h0);
      }
      else
      {
        double rel = 0;
        for (int c = 0; c < 3; ++c)
        {
          double r = v[3 * tet[k] + c];
          for (int j = 0; j < 3; ++j)
          {
            r -= foot.W[j] * v[3 * tet[OtherCorners[k][j]] + c];
          }
          rel += r * foot.N[c];
        }
        magnitude = -stiffness * this->DampingTime * rel;
      }
      for (int c = 0; c < 3; ++c)
      {
        f[3 * k + c] += magnitude * foot.N[c];
        for (int j = 0; j < 3; ++j)
        {
          f[3 * OtherCorners[k][j] + c] -= foot.W[j] * magnitude * foot.N[c];
        }
      }
    }
  }

  void FreezeTet(vtkIdType t, const double* x) const override { this->Feet4(t, x, this->Feet[t].data()); }

  bool HasEdgeTerms() const override { return true; }

  void FreezeEdge(vtkIdType e, const double* x) const override
  {
    const auto& ab = this->Edges[e];
    const Eigen::Vector3d d = (NodeVector(x, ab[1]) - NodeVector(x, ab[0])).normalized();
    this->Directions[e] = { d[0], d[1], d[2] };
  }

  void EdgeTerm(vtkIdType e, const double* x, const double* v, double f[3]) const override
  {
    const auto& ab = this->Edges[e];
    const double stiffness = this->EdgeStiffness[e] / this->EdgeRest[e];
    double magnitude;
    const double* d;
    double unit[3];
    if (x)
    {
      Eigen::Vector3d dd = NodeVector(x, ab[1]) - NodeVector(x, ab[0]);
      const double l = dd.norm();
      dd /= l;
      unit[0] = dd[0], unit[1] = dd[1], unit[2] = dd[2];
      d = unit;
      magnitude = stiffness * (l - this->EdgeRest[e]);
    }
    else
    {
      d = this->Directions[e].data();
      double rel = 0;
      for (int c = 0; c < 3; ++c)
      {
        rel += (v[3 * ab[1] + c] - v[3 * ab[0] + c]) * d[c];
      }
      magnitude = stiffness * this->DampingTime * rel;
    }
    for (int c = 0; c < 3; ++c)
    {
      f[c] = magnitude * d[c];
    }
  }

private:
  struct Foot
  {
    double W[3], N[3], H;
  };
  void Feet4(vtkIdType t, const double* x, Foot feet[4]) const
  {
    const auto& tet = this->M.Tets[t];
    const double* pts[4];
    for (int k = 0; k < 4; ++k)
    {
      pts[k] = x + 3 * tet[k];
    }
    for (int k = 0; k < 4; ++k)
    {
      AltitudeFoot(pts, k, feet[k].W, feet[k].N, feet[k].H);
    }
  }

  double DampingTime = 0;
  std::vector<double> EdgeRest, EdgeStiffness, AltitudeStiffness;
  mutable std::vector<std::array<Foot, 4>> Feet;
  mutable std::vector<std::array<double, 3>> Directions;
};
}

//------------------------------------------------------------------------------
std::unique_ptr<DeformableModel> DeformableModel::NewMassSpring(
  const CompressionMesh& mesh, const PhysicsMaterial& material)
{
  return std::unique_ptr<DeformableModel>(new MassSpringModel(mesh, material));
}
}
