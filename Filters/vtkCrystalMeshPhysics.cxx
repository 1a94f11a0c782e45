#include "vtkCrystalMeshPhysics.h"

#include "vtkLevelSetSampler.h"
#include "vtkSMPTools.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace crystalmesh
{
namespace
{
// The other three corners of a tet, opposite corner k, in increasing order.
constexpr int Opposite[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

inline Eigen::Map<const Eigen::Vector3d> P(const double* x, vtkIdType i)
{
  return Eigen::Map<const Eigen::Vector3d>(x + 3 * i);
}

double Volume6(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
  const Eigen::Vector3d& p3)
{
  return (p1 - p0).dot((p2 - p0).cross(p3 - p0));
}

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
      const double l0 = (P(mesh.X[0].data(), ab[1]) - P(mesh.X[0].data(), ab[0])).norm();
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
        for (int j : Opposite[k])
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
      const double l = (P(px, this->Edges[e][1]) - P(px, this->Edges[e][0])).norm();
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
          foot += w[j] * P(px, tet[Opposite[k][j]]);
        }
        const double h0 = this->Altitude0[4 * t + k];
        const double d = (P(px, tet[k]) - foot).norm() - h0;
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
            r -= foot.W[j] * v[3 * tet[Opposite[k][j]] + c];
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
          f[3 * Opposite[k][j] + c] -= foot.W[j] * magnitude * foot.N[c];
        }
      }
    }
  }

  void FreezeTet(vtkIdType t, const double* x) const override { this->Feet4(t, x, this->Feet[t].data()); }

  bool HasEdgeTerms() const override { return true; }

  void FreezeEdge(vtkIdType e, const double* x) const override
  {
    const auto& ab = this->Edges[e];
    const Eigen::Vector3d d = (P(x, ab[1]) - P(x, ab[0])).normalized();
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
      Eigen::Vector3d dd = P(x, ab[1]) - P(x, ab[0]);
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
    D.col(k) = P(x, tet[k + 1]) - P(x, tet[0]);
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
  const Eigen::Map<const Eigen::Vector3d> a(p[Opposite[k][0]]), b(p[Opposite[k][1]]),
    c(p[Opposite[k][2]]), q(p[k]);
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
    const double v = Volume6(P(x, tet[0]), P(x, tet[1]), P(x, tet[2]), P(x, tet[3])) / 6;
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
  Eigen::Vector3d lo = P(x, 0), hi = lo;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lo = lo.cwiseMin(P(x, i));
    hi = hi.cwiseMax(P(x, i));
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

std::unique_ptr<DeformableModel> DeformableModel::NewMassSpring(
  const CompressionMesh& mesh, const PhysicsMaterial& material)
{
  return std::unique_ptr<DeformableModel>(new MassSpringModel(mesh, material));
}

std::unique_ptr<DeformableModel> DeformableModel::NewFiniteElement(
  const CompressionMesh& mesh, const PhysicsMaterial& material)
{
  return std::unique_ptr<DeformableModel>(new FiniteElementModel(mesh, material));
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
    x0.segment<3>(3 * i) = P(this->M.X[0].data(), i);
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
      rel -= w[j] * v.segment<3>(3 * tet[Opposite[k][j]]);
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
        dj[j] = response(tet[Opposite[k][j]]);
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
        v.segment<3>(3 * tet[Opposite[k][j]]) -= w[j] * J * dj[j];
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
bool PhysicsCompression(CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, const PhysicsSettings& settings,
  const std::function<bool(double)>& progress, CompressionReport& report, PhysicsReport& physics,
  std::string& error)
{
  report = CompressionReport();
  physics = PhysicsReport();
  const vtkIdType n = mesh.NumberOfNodes();
  std::unique_ptr<DeformableModel> model = settings.FiniteElements
    ? DeformableModel::NewFiniteElement(mesh, settings.Material)
    : DeformableModel::NewMassSpring(mesh, settings.Material);
  const auto& mass = model->Masses();
  const double dt = model->StableTimeStep(settings.TimeStepFraction);
  physics.TimeStep = dt;

  Eigen::Map<Eigen::VectorXd> x(mesh.X[0].data(), 3 * n);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(3 * n);

  std::vector<vtkIdType> boundary;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (mesh.Boundary[i])
    {
      boundary.push_back(i);
    }
  }
  const vtkIdType nb = static_cast<vtkIdType>(boundary.size());
  // Traction stiffness per boundary node: ForceStiffness x its mass x
  // (omega_max / 2)^2, about the stiffness the tets around it resist with.
  std::vector<double> traction(nb);
  for (vtkIdType b = 0; b < nb; ++b)
  {
    const double omega = 0.5 * model->LargestFrequency();
    traction[b] = settings.ForceStiffness * mass[boundary[b]] * omega * omega;
  }

  // Where each boundary node must go. Force phase (paper): along the mesh
  // normal n, by phi. Velocity phase: along the direction u to the shape
  // (to the surface's closest point c when the surface is given, else down
  // the gradient of phi), by the distance to the plane through c normal to
  // u; c and u are refreshed every few steps, the plane in between.
  std::vector<double> distance(nb, 0.0);
  std::vector<std::array<double, 3>> normals(n, { 0, 0, 0 }), directions(n, { 0, 0, 0 }),
    closest(nb, { 0, 0, 0 });
  double rms = 0, worst = 0;
  auto measure = [&](bool velocityPhase, bool refresh) {
    std::vector<double> offShape(nb, 0.0);
    vtkSMPTools::For(0, nb, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        const vtkIdType i = boundary[k];
        const double* p = mesh.X[i].data();
        const Eigen::Map<const Eigen::Vector3d> xi(p);
        mesh.BoundaryNormal(i, normals[i].data());
        const double phi = sampler->EvaluatePhi(p);
        Eigen::Map<Eigen::Vector3d> u(directions[i].data()), c(closest[k].data());
        if (!velocityPhase)
        {
          distance[k] = phi;
          offShape[k] = std::abs(phi);
          continue;
        }
        if (refresh && surface)
        {
          double cc[3];
          const double d = surface->Closest(p, cc);
          c = Eigen::Map<const Eigen::Vector3d>(cc);
          if (d > 1e-9 * settings.FinestEdge)
          {
            u = (c - xi) / d;
          }
          else if (u.squaredNorm() == 0)
          {
            u = -Eigen::Map<const Eigen::Vector3d>(normals[i].data());
          }
        }
        else if (!surface)
        {
          double g[3];
          sampler->EvaluateGradient(p, g);
          const Eigen::Map<const Eigen::Vector3d> grad(g);
          const double norm = grad.norm();
          u = norm > 0 ? Eigen::Vector3d(-grad / norm * (phi < 0 ? -1.0 : 1.0))
                       : Eigen::Vector3d(-Eigen::Map<const Eigen::Vector3d>(normals[i].data()));
          c = xi + std::abs(phi) * u;
        }
        distance[k] = (c - xi).dot(u);
        offShape[k] = surface && !refresh ? std::abs(distance[k]) : (c - xi).norm();
      }
    });
    double squares = 0;
    worst = 0;
    for (vtkIdType k = 0; k < nb; ++k)
    {
      worst = std::max(worst, offShape[k]);
      squares += offShape[k] * offShape[k];
    }
    rms = std::sqrt(squares / std::max<vtkIdType>(1, nb));
  };

  std::vector<char> constrained;
  bool forcePhase = true;
  measure(false, true);
  double lastCheck = rms;
  long long cgIterations = 0;
  Eigen::VectorXd settleFrom = x;
  int step = 0;
  for (; step < settings.MaxSteps; ++step)
  {
    if (progress && progress(static_cast<double>(step) / settings.MaxSteps))
    {
      error = "aborted";
      return false;
    }
    const bool refresh = step % 5 == 0;
    RemoveRigidMotion(x, mass, v);
    measure(!forcePhase, refresh);
    if (step % 10 == 0)
    {
      // Settled: the nodes moved less than SettleDistance finest edges (rms)
      // in the last 10 steps.
      const bool settled = step > 0 &&
        (x - settleFrom).norm() / std::sqrt(static_cast<double>(n)) <= settings.SettleDistance * settings.FinestEdge;
      settleFrom = x;
      if (!forcePhase && worst <= settings.FitTolerance && settled)
      {
        physics.Fitted = true;
        break;
      }
    }
    if (forcePhase && step > 0 && step % 20 == 0)
    {
      // Switch to velocities once the forces have done most of their work:
      // the rms distance falls less than 2% in 20 steps, or at ForceSteps.
      if ((step >= 40 && rms > 0.98 * lastCheck) || step >= settings.ForceSteps)
      {
        forcePhase = false;
        physics.ForceSteps = step;
        constrained.assign(n, 0);
        for (vtkIdType i : boundary)
        {
          constrained[i] = 1;
        }
        measure(true, true);
      }
      lastCheck = rms;
    }

    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
    model->AddElasticForces(x, f);
    if (forcePhase)
    {
      for (vtkIdType b = 0; b < nb; ++b)
      {
        const vtkIdType i = boundary[b];
        for (int c = 0; c < 3; ++c)
        {
          f[3 * i + c] -= traction[b] * distance[b] * normals[i][c];
        }
      }
    }
    Eigen::VectorXd vStar = v;
    for (vtkIdType i = 0; i < n; ++i)
    {
      vStar.segment<3>(3 * i) += dt / mass[i] * f.segment<3>(3 * i);
    }
    if (!forcePhase)
    {
      // The velocity toward the shape closes VelocityRate of the distance per step.
      for (vtkIdType b = 0; b < nb; ++b)
      {
        const vtkIdType i = boundary[b];
        const Eigen::Map<const Eigen::Vector3d> u(directions[i].data());
        const double target = settings.VelocityRate * distance[b] / dt;
        vStar.segment<3>(3 * i) += (target - vStar.segment<3>(3 * i).dot(u)) * u;
      }
    }
    bool converged = false;
    const Eigen::VectorXd xNow = x;

    cgIterations += SolveImplicitDamping(*model, xNow, dt, vStar, constrained, directions, v,
      settings.CGTolerance, settings.CGMaxIterations, converged);
    physics.LimitedAltitudes += LimitAltitudeStrain(*model, xNow, v, dt,
      settings.AltitudeStrainLimit, settings.AltitudeStrainRateLimit, constrained, directions);
    x += dt * v;
    if (!x.allFinite())
    {
      error = "the physics-based compression diverged (non-finite positions): lower "
              "TimeStepFraction or raise Damping";
      return false;
    }
  }
  if (forcePhase)
  {
    physics.ForceSteps = step;
  }
  physics.Steps = step;
  physics.MeanCGIterations = step > 0 ? static_cast<double>(cgIterations) / step : 0;
  report.Sweeps = step;

  vtkIdType inverted = 0;
  for (const auto& t : mesh.Tets)
  {
    inverted += Volume6(P(x.data(), t[0]), P(x.data(), t[1]), P(x.data(), t[2]), P(x.data(), t[3])) <= 0;
  }
  if (inverted)
  {
    std::ostringstream msg;
    msg << inverted << " tets inverted during the physics-based compression: raise Damping, "
        << "lower TimeStepFraction or ForceStiffness, or use Method Optimization";
    error = msg.str();
    return false;
  }
  MeasureBoundaryFit(mesh, sampler, surface, settings.FitTolerance, report);
  return true;
}
}
