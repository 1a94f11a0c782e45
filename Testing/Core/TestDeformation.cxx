// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the deformation simulation's muscle (issue 8): the fibre stress of
// a single tet under uniaxial stretch along the fibre against the closed
// form, forces are the gradients of the energy, the quasi-incompressible
// term keeps the volume within 1% in a stretch at the default bulk modulus,
// a damped static solve with fully constrained ends loses energy every step
// and the held nodes never move.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "Physics/DeformationSimulation.h"
#include "Physics/Integrator.h"
#include "Physics/Muscle.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace crystalmesh;

namespace
{
using crystalmesh_test::KuhnBox;
using crystalmesh_test::Positions;

double TotalVolume(const CompressionMesh& mesh, const double* x)
{
  double v = 0;
  for (const auto& t : mesh.Tets)
  {
    const Eigen::Map<const Eigen::Vector3d> p0(x + 3 * t[0]), p1(x + 3 * t[1]), p2(x + 3 * t[2]),
      p3(x + 3 * t[3]);
    v += (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6;
  }
  return v;
}

void TestForceLength()
{
  CHECK(ForceLength(1.0) == 1.0, "fL(1) = 1");
  CHECK(ForceLength(0.4) == 0 && ForceLength(1.6) == 0 && ForceLength(0.3) == 0 && ForceLength(2) == 0,
    "fL vanishes outside 0.4..1.6");
  CHECK(std::abs(ForceLength(0.6 - 1e-12) - ForceLength(0.6 + 1e-12)) < 1e-9 &&
      std::abs(ForceLength(1.4 - 1e-12) - ForceLength(1.4 + 1e-12)) < 1e-9,
    "fL is continuous at its breakpoints");
  CHECK(std::abs(ForceLength(0.6) - 0.36) < 1e-12, "fL(0.6) = 0.36");
}

// A single tet stretched isochorically along its fibre, F = diag(l, l^-1/2,
// l^-1/2) in the fibre's frame: the Cauchy stress is diag(2D/3, -D/3, -D/3)
// with D = 2 C1 (l^2 - 1/l) + T(l), T = C3 (exp(C4 (l - 1)) - 1) (l > 1) +
// activation sigma_max fL(l) (the volume term vanishes at J = 1). The nodal
// forces must be -V0 P Bm^T with P = J sigma F^-T.
void TestSingleTetFibreStress()
{
  // A general rest tet, the fibre along a tilted axis.
  const Eigen::Vector3d fibre = Eigen::Vector3d(1, 2, 0.5).normalized();
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), fibre).toRotationMatrix();
  std::vector<std::array<double, 3>> rest = { { 0.1, 0, 0 }, { 1.2, 0.1, -0.1 }, { 0.2, 0.9, 0.1 }, { 0, 0.2, 1.1 } };
  CompressionMesh tet;
  std::string error;
  CHECK(tet.Build(rest, { { 0, 1, 2, 3 } }, error), "single tet builds: " << error);
  MuscleMaterial material;
  material.C1 = 700;
  material.C2 = 0;
  material.FibreC3 = 40;
  material.FibreC4 = 8;
  material.MaxActiveStress = 5000;
  MuscleModel model(tet, material, { { fibre[0], fibre[1], fibre[2] } });
  const Eigen::VectorXd x0 = Positions(tet);
  Eigen::Matrix3d D0;
  for (int k = 0; k < 3; ++k)
    D0.col(k) = x0.segment<3>(3 * (k + 1)) - x0.segment<3>(0);
  const double V0 = D0.determinant() / 6;
  double worst = 0;
  for (double activation : { 0.0, 0.5, 1.0 })
  {
    model.SetActivation(activation);
    for (double l : { 0.7, 0.95, 1.0, 1.1, 1.3 })
    {
      const Eigen::Matrix3d F =
        R * Eigen::Vector3d(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal() * R.transpose();
      Eigen::VectorXd x(12);
      for (int k = 0; k < 4; ++k)
        x.segment<3>(3 * k) = F * x0.segment<3>(3 * k);
      Eigen::VectorXd f = Eigen::VectorXd::Zero(12);
      model.AddElasticForces(x, f);

      const double T = (l > 1 ? material.FibreC3 * (std::exp(material.FibreC4 * (l - 1)) - 1) : 0) +
        activation * material.MaxActiveStress * ForceLength(l);
      CHECK(std::abs(model.FibreStress(0, l) - T) <= 1e-12 * (1 + std::abs(T)), "T(l) closed form at l " << l);
      const double Dff = 2 * material.C1 * (l * l - 1 / l) + T;
      const Eigen::Matrix3d sigma =
        R * Eigen::Vector3d(2 * Dff / 3, -Dff / 3, -Dff / 3).asDiagonal() * R.transpose();
      const Eigen::Matrix3d P = sigma * F.inverse().transpose(); // J = 1
      const Eigen::Matrix3d H = -V0 * P * D0.inverse().transpose();
      Eigen::VectorXd expected(12);
      for (int c = 0; c < 3; ++c)
      {
        expected[c] = -(H(c, 0) + H(c, 1) + H(c, 2));
        for (int k = 0; k < 3; ++k)
          expected[3 * (k + 1) + c] = H(c, k);
      }
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      worst = std::max(worst, (f - expected).cwiseAbs().maxCoeff() / scale);
    }
  }
  std::cout << "single tet fibre stress: worst relative force error " << worst << "\n";
  CHECK(worst < 1e-9, "single-tet forces match the closed-form fibre stress (" << worst << ")");
}

// Elastic forces against central differences of the energy at a random
// deformation, with tilted fibres, part activation and tendon cells.
void TestForcesAreEnergyGradients()
{
  const CompressionMesh bar = KuhnBox(3);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1, 1);
  MuscleMaterial material;
  material.C2 = 300;
  std::vector<std::array<double, 3>> fibres(bar.Tets.size());
  // Muscle, tendon (stiffer, never active) and a soft, half-active tissue.
  std::vector<Tissue> tissues(bar.Tets.size());
  for (size_t t = 0; t < fibres.size(); ++t)
  {
    Eigen::Vector3d d(1 + 0.3 * u(random), 0.3 * u(random), 0.3 * u(random));
    d.normalize();
    fibres[t] = { d[0], d[1], d[2] };
    tissues[t] = t < 6 ? Tissue{ material.TendonStiffness, 0 } : t < 9 ? Tissue{ 0.3, 0.5 } : Tissue();
  }
  MuscleModel model(bar, material, fibres, tissues);
  model.SetActivation(0.7);
  Eigen::VectorXd x = Positions(bar);
  for (int k = 0; k < x.size(); ++k)
  {
    x[k] *= (k % 3 == 0) ? 1.15 : 0.95;
    x[k] += 0.05 * u(random);
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  model.AddElasticForces(x, f);
  const double h = 1e-6;
  double worst = 0;
  const double scale = f.cwiseAbs().maxCoeff();
  for (int k = 0; k < x.size(); ++k)
  {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const double g = (model.ElasticEnergy(xp) - model.ElasticEnergy(xm)) / (2 * h);
    worst = std::max(worst, std::abs(-g - f[k]) / scale);
  }
  std::cout << "muscle forces vs energy gradient: worst relative error " << worst << "\n";
  CHECK(worst < 1e-5, "muscle forces are the energy's gradient (" << worst << ")");
  CHECK(std::abs(model.ElasticEnergy(Positions(bar))) < 1e-9, "zero energy at rest");
}

// Stretch a bar 20% along its axis (compression scenario with strain -0.2,
// passive): the quasi-incompressible term at the default bulk modulus keeps
// the volume within 1%; the held ends are where they were told to be.
void TestVolumeUnderStretch()
{
  const CompressionMesh bar = KuhnBox(8, 2, 2);
  DeformationSettings settings;
  settings.Scenario = DeformationSettings::COMPRESSION;
  settings.Strain = -0.2;
  settings.Frames = 6;
  settings.StepsPerFrame = 60;
  settings.EndFraction = 0.05;
  DeformationResult result;
  std::string error;
  const bool ok = SimulateDeformation(bar, settings, {}, {}, nullptr, result, error);
  CHECK(ok && result.Warning.empty(), "stretch runs: " << error << result.Warning);
  if (!ok || result.Frames.size() != 6)
  {
    CHECK(false, "6 frames");
    return;
  }
  const double v0 = TotalVolume(bar, result.Frames[0].X.data());
  const auto& last = result.Frames.back().X;
  const double v1 = TotalVolume(bar, last.data());
  double xmin = 1e300, xmax = -1e300;
  for (size_t i = 0; i < last.size(); i += 3)
  {
    xmin = std::min(xmin, last[i]);
    xmax = std::max(xmax, last[i]);
  }
  std::cout << "stretch: length " << (xmax - xmin) / 8 << " x, volume change " << 100 * (v1 / v0 - 1)
            << "%, " << result.Steps << " steps, mean CG " << result.MeanCGIterations << "\n";
  CHECK(std::abs((xmax - xmin) / 8 - 1.2) < 1e-9, "stretched to 1.2 x its length");
  CHECK(result.StepsPerFrame >= settings.StepsPerFrame, "at least the steps per frame asked for");
  CHECK(std::abs(v1 / v0 - 1) < 0.01, "volume within 1% (" << 100 * (v1 / v0 - 1) << "%)");
  // Held nodes: the low end never moves, the high end is exactly at its target.
  const Eigen::Vector3d axis(result.Axis[0], result.Axis[1], result.Axis[2]);
  CHECK(std::abs(std::abs(axis[0]) - 1) < 1e-9, "the principal axis of the bar is x");
  int held = 0;
  for (vtkIdType i = 0; i < bar.NumberOfNodes(); ++i)
  {
    if (!result.Fixed[i])
      continue;
    ++held;
    for (const auto& frame : result.Frames)
    {
      const double dx = frame.X[3 * i] - bar.X[i][0];
      const double expected = bar.X[i][0] < 4 ? 0.0 : 0.2 * 8 * ScenarioLoad(settings.Scenario, frame.Time, 1);
      CHECK(std::abs(dx - expected) < 1e-9 && frame.X[3 * i + 1] == bar.X[i][1] &&
          frame.X[3 * i + 2] == bar.X[i][2],
        "held node " << i << " is where the scenario puts it at t " << frame.Time);
    }
  }
  CHECK(held == 2 * 9, "both end faces are held (" << held << ")");
}

// Contraction: both ends held; they do not move at all, the belly does.
void TestContractionEndsFixed()
{
  const CompressionMesh bar = KuhnBox(6, 2, 2);
  DeformationSettings settings;
  settings.Frames = 5;
  settings.StepsPerFrame = 30;
  settings.EndFraction = 0.05;
  DeformationResult result;
  std::string error;
  const bool ok = SimulateDeformation(bar, settings, {}, {}, nullptr, result, error);
  CHECK(ok && result.Frames.size() == 5, "contraction runs: " << error);
  if (!ok)
    return;
  double moved = 0, heldMoved = 0;
  for (const auto& frame : result.Frames)
  {
    for (vtkIdType i = 0; i < bar.NumberOfNodes(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = std::abs(frame.X[3 * i + c] - bar.X[i][c]);
        (result.Fixed[i] ? heldMoved : moved) = std::max(result.Fixed[i] ? heldMoved : moved, d);
      }
    }
  }
  std::cout << "contraction: free nodes moved up to " << moved << ", held " << heldMoved << "\n";
  CHECK(heldMoved == 0, "held ends do not move (" << heldMoved << ")");
  CHECK(moved > 0.01, "the activated belly moves (" << moved << ")");
  CHECK(result.Frames[2].Load > 0.99 && result.Frames[4].Load < 1e-12, "activation 0 -> 1 -> 0");
}

// A damped static solve: a bar pulled out of shape, ends held, released with
// the integrator's steps (central differences, implicit CG damping with
// FullyConstrained ends): elastic + kinetic energy falls step after step.
void TestDampedStaticSolveLosesEnergy()
{
  const CompressionMesh bar = KuhnBox(6, 2, 2);
  MuscleMaterial material;
  MuscleModel model(bar, material, std::vector<std::array<double, 3>>(bar.Tets.size(), { 1, 0, 0 }));
  const vtkIdType n = bar.NumberOfNodes();
  const auto& mass = model.Masses();
  const double dt = model.StableTimeStep(0.5);
  std::vector<char> constrained(n, 0);
  for (vtkIdType i = 0; i < n; ++i)
    constrained[i] = (bar.X[i][0] == 0 || bar.X[i][0] == 6) ? FullyConstrained : 0;
  const std::vector<std::array<double, 3>> normals(n, { 0, 0, 0 });
  Eigen::VectorXd x = Positions(bar);
  const Eigen::VectorXd rest = x;
  for (vtkIdType i = 0; i < n; ++i)
    if (!constrained[i])
      x[3 * i + 1] += 0.3 * std::sin(M_PI * bar.X[i][0] / 6); // bent sideways
  Eigen::VectorXd v = Eigen::VectorXd::Zero(3 * n);
  auto energy = [&]() {
    double e = model.ElasticEnergy(x);
    for (vtkIdType i = 0; i < n; ++i)
      e += 0.5 * mass[i] * v.segment<3>(3 * i).squaredNorm();
    return e;
  };
  const double e0 = energy();
  double previous = e0;
  int rises = 0;
  for (int step = 0; step < 400; ++step)
  {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
    model.AddElasticForces(x, f);
    Eigen::VectorXd vStar = v;
    for (vtkIdType i = 0; i < n; ++i)
      vStar.segment<3>(3 * i) += constrained[i] ? Eigen::Vector3d::Zero() : Eigen::Vector3d(dt / mass[i] * f.segment<3>(3 * i));
    bool converged = false;
    SolveImplicitDamping(model, x, dt, vStar, constrained, normals, v, 1e-8, 500, converged);
    x += dt * v;
    const double e = energy();
    if (e > previous * (1 + 1e-6))
      ++rises;
    previous = e;
  }
  double heldMoved = 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (constrained[i])
      heldMoved = std::max(heldMoved, (x.segment<3>(3 * i) - rest.segment<3>(3 * i)).norm());
  std::cout << "damped static solve: energy " << e0 << " -> " << previous << ", rises " << rises << "\n";
  CHECK(rises == 0, "energy never rises over a step (" << rises << " rises)");
  CHECK(previous < 0.05 * e0, "most of the energy is gone after 400 steps (" << previous / e0 << ")");
  CHECK(heldMoved == 0, "fully constrained nodes keep their zero velocity (" << heldMoved << ")");
}

void TestBadSettings()
{
  const CompressionMesh bar = KuhnBox(2);
  DeformationSettings settings;
  settings.Material.BulkModulus = 0;
  DeformationResult result;
  std::string error;
  CHECK(!SimulateDeformation(bar, settings, {}, {}, nullptr, result, error) && !error.empty(),
    "a zero bulk modulus is refused");
  settings = DeformationSettings();
  settings.Frames = 3;
  settings.StepsPerFrame = 2;
  CHECK(!SimulateDeformation(bar, settings, {}, {}, [](double f) { return f > 0.2; }, result, error) &&
      error == "aborted",
    "progress returning true aborts");
}
}

int main()
{
  TestForceLength();
  TestSingleTetFibreStress();
  TestForcesAreEnergyGradients();
  TestVolumeUnderStretch();
  TestContractionEndsFixed();
  TestDampedStaticSolveLosesEnergy();
  TestBadSettings();
  return TEST_RESULT();
}
