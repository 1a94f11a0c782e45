// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the physics-based compression (paper section 7): forces are
// the gradients of their energies, the FEM bar follows the analytic St.
// Venant-Kirchhoff answer, strain-limiting impulses conserve momentum, and
// the implicit damping step is symmetric negative semi-definite and solved by
// conjugate gradients.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "Physics/DeformableModel.h"
#include "Physics/Integrator.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <sstream>

using namespace crystalmesh;

namespace
{
using crystalmesh_test::KuhnBox;
using crystalmesh_test::Positions;

// Elastic forces against central differences of the energy, at a random
// deformation of `mesh`.
void CheckForcesAreEnergyGradients(const CompressionMesh& mesh, const DeformableModel& model, const char* what)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  Eigen::VectorXd x = Positions(mesh);
  for (int k = 0; k < x.size(); ++k)
  {
    x[k] += jitter(random);
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  model.AddElasticForces(x, f);
  const double h = 1e-6;
  double worst = 0, scale = f.cwiseAbs().maxCoeff();
  for (int k = 0; k < x.size(); ++k)
  {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    // Altitude springs pull toward the virtual node at the foot of x.
    const double gradient = (model.ElasticEnergy(xp, &x) - model.ElasticEnergy(xm, &x)) / (2 * h);
    worst = std::max(worst, std::abs(f[k] + gradient));
  }
  std::ostringstream msg;
  msg << what << ": forces differ from -dE/dx by " << worst << " (forces up to " << scale << ")";
  CHECK(scale > 1e-3, what << ": the deformation produced no force");
  CHECK(worst <= 1e-6 * scale, msg.str());
}
}

int main()
{
  PhysicsMaterial material;
  material.YoungsModulus = 3.0;
  material.PoissonRatio = 0.3;
  material.Density = 2.0;
  material.Damping = 0.5;

  // ---- A single tet: forces are the energy's gradients.
  {
    CompressionMesh tet;
    std::string error;
    CHECK(tet.Build({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.2, 1.1, 0 }, { 0.3, 0.4, 0.9 } }, { { 0, 1, 2, 3 } }, error),
      "single tet builds: " << error);
    auto springs = DeformableModel::NewMassSpring(tet, material);
    auto fem = DeformableModel::NewFiniteElement(tet, material);
    CheckForcesAreEnergyGradients(tet, *springs, "mass-spring tet");
    CheckForcesAreEnergyGradients(tet, *fem, "FEM tet");
    // At rest: no force, no energy.
    Eigen::VectorXd x = Positions(tet), f = Eigen::VectorXd::Zero(12);
    fem->AddElasticForces(x, f);
    springs->AddElasticForces(x, f);
    CHECK(f.norm() < 1e-12, "forces at rest " << f.norm());
    CHECK(std::abs(fem->ElasticEnergy(x)) < 1e-15 && std::abs(springs->ElasticEnergy(x)) < 1e-15,
      "energy at rest");
    // Masses: a quarter of the tet's mass each.
    double total = 0;
    for (double m : fem->Masses())
    {
      total += m;
    }
    const double volume = 0.9 * 1.1 / 6;
    CHECK(std::abs(total - material.Density * volume) < 1e-12, "total mass " << total);
  }

  // ---- The same on a mesh (shared nodes: the gather sums every term once).
  CompressionMesh bar = KuhnBox(4);
  {
    auto springs = DeformableModel::NewMassSpring(bar, material);
    auto fem = DeformableModel::NewFiniteElement(bar, material);
    CheckForcesAreEnergyGradients(bar, *springs, "mass-spring bar");
    CheckForcesAreEnergyGradients(bar, *fem, "FEM bar");
  }

  // ---- A bar stretched uniaxially (lateral stress free) by s along x:
  // StVK gives G11 = (s^2 - 1)/2, lateral G22 = G33 = -lambda G11 / (2 (lambda
  // + mu)), and the end force P11 x area with P11 = s (lambda tr G + 2 mu G11).
  {
    auto fem = DeformableModel::NewFiniteElement(bar, material);
    const double lambda = material.Lambda(), mu = material.Mu();
    for (double s : { 1.3, 0.8 })
    {
      const double G11 = 0.5 * (s * s - 1);
      const double G22 = -lambda * G11 / (2 * (lambda + mu));
      const double t = std::sqrt(1 + 2 * G22);
      const double P11 = s * (lambda * (G11 + 2 * G22) + 2 * mu * G11);
      Eigen::VectorXd x = Positions(bar);
      for (vtkIdType i = 0; i < bar.NumberOfNodes(); ++i)
      {
        x[3 * i] *= s;
        x[3 * i + 1] = 0.5 + (x[3 * i + 1] - 0.5) * t;
        x[3 * i + 2] = 0.5 + (x[3 * i + 2] - 0.5) * t;
      }
      Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
      fem->AddElasticForces(x, f);
      Eigen::Vector3d end = Eigen::Vector3d::Zero(), start = Eigen::Vector3d::Zero();
      double interior = 0, lateral = 0;
      for (vtkIdType i = 0; i < bar.NumberOfNodes(); ++i)
      {
        const double X = bar.X[i][0];
        const Eigen::Vector3d fi = f.segment<3>(3 * i);
        if (X == 4)
          end += fi;
        else if (X == 0)
          start += fi;
        else
        {
          // Nodes between the ends feel no net x force (uniform stress).
          interior = std::max(interior, std::abs(fi[0]));
          lateral += fi[1] + fi[2];
        }
      }
      // The force the bar's end exerts on the node = -P11 x area (1x1).
      CHECK(std::abs(end[0] + P11) < 1e-9 * std::abs(P11),
        "stretch " << s << ": end force " << end[0] << " against analytic " << -P11);
      CHECK(std::abs(start[0] - P11) < 1e-9 * std::abs(P11),
        "stretch " << s << ": start force " << start[0] << " against analytic " << P11);
      CHECK(interior < 1e-9 * std::abs(P11), "stretch " << s << ": interior x forces " << interior);
      CHECK(std::abs(end[1]) + std::abs(end[2]) + std::abs(lateral) < 1e-9 * std::abs(P11),
        "stretch " << s << ": lateral forces (the lateral stress is zero)");
    }
  }

  // ---- Strain limiting conserves momentum and enforces the limits.
  {
    for (int model = 0; model < 2; ++model)
    {
      auto m = model ? DeformableModel::NewFiniteElement(bar, material)
                     : DeformableModel::NewMassSpring(bar, material);
      std::mt19937 random(11);
      std::normal_distribution<double> speed(0.0, 2.0);
      Eigen::VectorXd x = Positions(bar), v(x.size());
      for (int k = 0; k < v.size(); ++k)
      {
        v[k] = speed(random);
      }
      const double dt = 0.1;
      auto momentum = [&](const Eigen::VectorXd& vel) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (vtkIdType i = 0; i < bar.NumberOfNodes(); ++i)
          p += m->Masses()[i] * vel.segment<3>(3 * i);
        return p;
      };
      const Eigen::Vector3d before = momentum(v);
      const vtkIdType changed = LimitAltitudeStrain(*m, x, v, dt, 0.5, 0.1);
      const Eigen::Vector3d after = momentum(v);
      CHECK(changed > 10, "the random velocities should break many limits, broke " << changed);
      CHECK((after - before).norm() < 1e-12 * (1 + before.norm()),
        "momentum " << before.transpose() << " became " << after.transpose());
    }
    // One tet alone, node 3 rushing toward the opposite face: afterwards its
    // altitude closes at 10% of its rest length per step (to first order),
    // and no altitude of the tet changes faster (within 1%: the passes are
    // Gauss-Seidel, a few of them).
    CompressionMesh tet;
    std::string error;
    tet.Build({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, { { 0, 1, 2, 3 } }, error);
    auto m = DeformableModel::NewMassSpring(tet, material);
    Eigen::VectorXd x = Positions(tet), v = Eigen::VectorXd::Zero(12);
    v[9 + 2] = -5;
    const double dt = 0.1;
    LimitAltitudeStrain(*m, x, v, dt, 0.5, 0.1);
    const double* p[4] = { x.data(), x.data() + 3, x.data() + 6, x.data() + 9 };
    for (int k = 0; k < 4; ++k)
    {
      double w[3], n[3], h;
      AltitudeFoot(p, k, w, n, h);
      const int others[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
      Eigen::Vector3d rel = v.segment<3>(3 * k);
      for (int j = 0; j < 3; ++j)
        rel -= w[j] * v.segment<3>(3 * others[k][j]);
      const double change = dt * rel.dot(Eigen::Map<Eigen::Vector3d>(n)) / m->RestAltitude(0, k);
      CHECK(std::abs(change) <= 0.101, "altitude " << k << " changes by " << change);
      if (k == 3)
        CHECK(std::abs(change + 0.1) < 1e-9, "node 3's altitude closes by " << change << ", not 0.1");
    }
  }

  // ---- The implicit damping step: D symmetric negative semi-definite on a
  // deformed mesh, and conjugate gradients solve (M - dt D) v = M v*.
  {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    Eigen::VectorXd x = Positions(bar);
    for (int k = 0; k < x.size(); ++k)
    {
      x[k] += jitter(random);
    }
    for (int model = 0; model < 2; ++model)
    {
      auto m = model ? DeformableModel::NewFiniteElement(bar, material)
                     : DeformableModel::NewMassSpring(bar, material);
      const char* what = model ? "FEM" : "mass-spring";
      const int size = static_cast<int>(x.size());
      m->FreezeDampingGeometry(x);
      Eigen::MatrixXd D(size, size);
      for (int k = 0; k < size; ++k)
      {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(size), col = Eigen::VectorXd::Zero(size);
        e[k] = 1;
        m->AddDampingForces(e, col);
        D.col(k) = col;
      }
      const double norm = D.norm();
      CHECK(norm > 0, what << ": damping matrix is zero");
      CHECK((D - D.transpose()).norm() <= 1e-12 * norm, what << ": damping matrix not symmetric");
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (D + D.transpose()));
      CHECK(eig.eigenvalues().maxCoeff() <= 1e-12 * norm,
        what << ": damping matrix has a positive eigenvalue " << eig.eigenvalues().maxCoeff());
      // Rigid translations are not damped.
      Eigen::VectorXd shift(size), response = Eigen::VectorXd::Zero(size);
      for (int k = 0; k < size; ++k)
        shift[k] = k % 3 == 0 ? 1.0 : 0.0;
      m->AddDampingForces(shift, response);
      CHECK(response.norm() <= 1e-10 * norm, what << ": a translation is damped");

      const double dt = 0.05;
      Eigen::VectorXd vStar(size), v = Eigen::VectorXd::Zero(size);
      for (int k = 0; k < size; ++k)
        vStar[k] = jitter(random);
      bool converged = false;
      const int iterations = SolveImplicitDamping(*m, x, dt, vStar, {}, {}, v, 1e-10, 500, converged);
      Eigen::VectorXd Mv(size), MvStar(size);
      for (int k = 0; k < size; ++k)
      {
        Mv[k] = m->Masses()[k / 3] * v[k];
        MvStar[k] = m->Masses()[k / 3] * vStar[k];
      }
      const Eigen::VectorXd residual = Mv - dt * D * v - MvStar;
      CHECK(converged && iterations > 0 && iterations < 500,
        what << ": CG converged " << converged << " in " << iterations << " iterations");
      CHECK(residual.norm() <= 1e-8 * MvStar.norm(), what << ": residual " << residual.norm());
      // With constraints: the constrained nodes keep their normal velocity.
      std::vector<char> constrained(bar.NumberOfNodes(), 0);
      std::vector<std::array<double, 3>> normals(bar.NumberOfNodes(), { 0, 0, 1 });
      constrained[0] = constrained[5] = 1;
      SolveImplicitDamping(*m, x, dt, vStar, constrained, normals, v, 1e-10, 500, converged);
      CHECK(converged && std::abs(v[2] - vStar[2]) < 1e-12 && std::abs(v[17] - vStar[17]) < 1e-12,
        what << ": constrained normal velocities kept");
    }
  }

  // ---- Stable time step: explicit steps at it do not blow up.
  {
    auto fem = DeformableModel::NewFiniteElement(bar, material);
    const double dt = fem->StableTimeStep(0.9);
    Eigen::VectorXd x = Positions(bar), v = Eigen::VectorXd::Zero(x.size());
    std::mt19937 random(3);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    for (int k = 0; k < x.size(); ++k)
      x[k] += jitter(random);
    const double e0 = fem->ElasticEnergy(x);
    double peak = 0;
    for (int step = 0; step < 2000; ++step)
    {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
      fem->AddElasticForces(x, f);
      for (int k = 0; k < x.size(); ++k)
        v[k] += dt * f[k] / fem->Masses()[k / 3];
      x += dt * v;
      peak = std::max(peak, fem->ElasticEnergy(x));
    }
    CHECK(dt > 0 && peak < 10 * e0, "undamped explicit steps at 0.9 x the stable step: energy "
        << e0 << " grew to " << peak);
  }
  return TEST_RESULT();
}
