// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/DeformationSimulation.h"

#include "Physics/Integrator.h"
#include "Physics/Muscle.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace crystalmesh
{
//------------------------------------------------------------------------------
void PrincipalAxis(const std::vector<Point>& points, double axis[3], double center[3])
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : points)
  {
    c += Eigen::Map<const Eigen::Vector3d>(p.data());
  }
  c /= std::max<size_t>(1, points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
  {
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(p.data()) - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d a = eig.eigenvectors().col(2);
  // A deterministic sign: the largest component positive.
  int k;
  a.cwiseAbs().maxCoeff(&k);
  if (a[k] < 0)
  {
    a = -a;
  }
  for (int i = 0; i < 3; ++i)
  {
    axis[i] = a[i];
    center[i] = c[i];
  }
}

//------------------------------------------------------------------------------
double ScenarioLoad(int scenario, double t, double duration)
{
  const double s = std::min(1.0, std::max(0.0, duration > 0 ? t / duration : 1.0));
  if (scenario == DeformationSettings::CONTRACTION)
  {
    const double r = std::sin(M_PI * s);
    return r * r;
  }
  return s * s * (3 - 2 * s);
}

namespace
{
// What is wrong with the settings, for a user; empty when nothing is.
std::string CheckSettings(const DeformationSettings& settings)
{
  const MuscleMaterial& mat = settings.Material;
  if (!(mat.C1 >= 0 && mat.C2 >= 0 && mat.ShearModulus() > 0))
  {
    return "the matrix moduli C1, C2 must be >= 0 with C1 + C2 > 0";
  }
  if (!(mat.BulkModulus > 0) || !(mat.Density > 0) || !(mat.Damping >= 0))
  {
    return "the bulk modulus and density must be > 0 and the damping >= 0";
  }
  if (!(mat.FibreC3 >= 0) || !(mat.FibreC4 >= 0) || !(mat.MaxActiveStress >= 0) ||
    !(mat.OptimalStretch > 0) || !(mat.TendonStiffness > 0))
  {
    return "the fibre parameters must be >= 0 (optimal stretch and tendon stiffness > 0)";
  }
  if (settings.Frames < 2 || settings.StepsPerFrame < 1 || !(settings.Duration > 0))
  {
    return "at least 2 frames, 1 step per frame and a duration > 0 are needed";
  }
  if (!(settings.EndFraction > 0 && settings.EndFraction < 0.5))
  {
    return "the end fraction must be in (0, 0.5)";
  }
  if (!(settings.TimeStepFraction > 0 && settings.TimeStepFraction <= 1))
  {
    return "the time step fraction must be in (0, 1]";
  }
  if (!(settings.Strain > -1 && settings.Strain < 1) || !std::isfinite(settings.Angle))
  {
    return "the compression strain must be in (-1, 1) and the twist angle finite";
  }
  return std::string();
}

// The scenario's geometry: the axis, the centre, the length along the axis,
// and per node 0 (free), 1 (the fixed end, low) or 2 (the driven end, high;
// fixed in a contraction), and where the held nodes are at load s.
struct Scenario
{
  const DeformationSettings& Settings;
  Eigen::VectorXd X0; // rest positions
  double Axis[3], Center[3];
  double Length = 0;
  std::vector<char> End;

  Scenario(const CompressionMesh& mesh, const DeformationSettings& settings)
    : Settings(settings)
    , X0(3 * mesh.NumberOfNodes())
  {
    const vtkIdType n = mesh.NumberOfNodes();
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->X0.segment<3>(3 * i) = Eigen::Map<const Eigen::Vector3d>(mesh.X[i].data());
    }
    PrincipalAxis(mesh.X, this->Axis, this->Center);
    const Eigen::Vector3d given(settings.Axis[0], settings.Axis[1], settings.Axis[2]);
    if (given.norm() > 0)
    {
      Eigen::Map<Eigen::Vector3d> out(this->Axis);
      out = given.normalized();
    }
    const Eigen::Map<const Eigen::Vector3d> a(this->Axis), c(this->Center);
    double lo = std::numeric_limits<double>::max(), hi = -std::numeric_limits<double>::max();
    std::vector<double> along(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      along[i] = (Eigen::Map<const Eigen::Vector3d>(mesh.X[i].data()) - c).dot(a);
      lo = std::min(lo, along[i]);
      hi = std::max(hi, along[i]);
    }
    this->Length = hi - lo;
    this->End.assign(n, 0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->End[i] = along[i] <= lo + settings.EndFraction * this->Length ? 1
        : along[i] >= hi - settings.EndFraction * this->Length            ? 2
                                                                          : 0;
    }
  }

  Eigen::Vector3d Target(vtkIdType i, double s) const
  {
    const Eigen::Vector3d p = this->X0.segment<3>(3 * i);
    if (this->End[i] != 2 || this->Settings.Scenario == DeformationSettings::CONTRACTION)
    {
      return p;
    }
    const Eigen::Map<const Eigen::Vector3d> a(this->Axis), c(this->Center);
    if (this->Settings.Scenario == DeformationSettings::COMPRESSION)
    {
      return p - this->Settings.Strain * this->Length * s * a;
    }
    const Eigen::Vector3d foot = c + (p - c).dot(a) * a;
    return foot + Eigen::AngleAxisd(this->Settings.Angle * M_PI / 180 * s, a) * (p - foot);
  }

  // Held nodes must not outrun the mesh: at the ramp's steepest (1.5 x its
  // mean rate) no held node travels more than MaxHeldTravel of the shortest
  // edge in a step, else the driven end sends a shock through the body (a
  // 66,000-tet bunny diverged compressed in 50 steps). More steps per frame
  // than asked for are taken when needed.
  int StepsPerFrame(const CompressionMesh& mesh) const
  {
    const Eigen::Map<const Eigen::Vector3d> a(this->Axis), c(this->Center);
    const double angle = this->Settings.Angle * M_PI / 180;
    double shortest = std::numeric_limits<double>::max(), travel = 0;
    for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
    {
      for (const vtkIdType* j = mesh.NodeNodes.Begin(i); j != mesh.NodeNodes.End(i); ++j)
      {
        shortest = std::min(shortest, (this->X0.segment<3>(3 * i) - this->X0.segment<3>(3 * *j)).norm());
      }
      if (this->End[i] == 2 && this->Settings.Scenario == DeformationSettings::COMPRESSION)
      {
        travel = std::max(travel, std::abs(this->Settings.Strain) * this->Length);
      }
      else if (this->End[i] == 2 && this->Settings.Scenario == DeformationSettings::TWIST)
      {
        const Eigen::Vector3d p = this->X0.segment<3>(3 * i);
        const Eigen::Vector3d foot = c + (p - c).dot(a) * a;
        travel = std::max(travel, std::abs(angle) * (p - foot).norm()); // the arc
      }
    }
    int stepsPerFrame = this->Settings.StepsPerFrame;
    if (travel > 0 && shortest < std::numeric_limits<double>::max())
    {
      const double needed = 1.5 * travel / (DeformationSettings::MaxHeldTravel * shortest);
      const double perFrame = std::min(std::ceil(needed / (this->Settings.Frames - 1)), 1e7); // no int overflow
      stepsPerFrame = std::max(stepsPerFrame, static_cast<int>(perFrame));
    }
    return stepsPerFrame;
  }
};

// The fibre direction of every tet, of unit length (the axis when none are given).
bool UnitFibres(std::vector<Point>& fibres, const double axis[3], size_t numTets,
  const std::vector<Tissue>& tissues, std::string& error)
{
  if (fibres.empty())
  {
    fibres.assign(numTets, { axis[0], axis[1], axis[2] });
  }
  if (fibres.size() != numTets || (!tissues.empty() && tissues.size() != numTets))
  {
    error = "one fibre direction (and tissue) per tet is needed";
    return false;
  }
  for (const Tissue& s : tissues)
  {
    if (!(s.Stiffness >= 1e-6 && s.Stiffness <= 1e6) || !(s.Activation >= 0 && s.Activation <= 1))
    {
      error = "a tissue's stiffness must be between 1e-6 and 1e6 times the muscle's, and its "
              "activation between 0 and 1";
      return false;
    }
  }
  for (auto& f : fibres)
  {
    Eigen::Map<Eigen::Vector3d> d(f.data());
    const double norm = d.norm();
    if (!(norm > 0) || !std::isfinite(norm))
    {
      error = "a fibre direction is zero or not finite";
      return false;
    }
    d /= norm;
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool SimulateDeformation(const CompressionMesh& mesh, const DeformationSettings& settings,
  std::vector<Point> fibres, const std::vector<Tissue>& tissues, const Progress& progress,
  DeformationResult& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = DeformationResult();
  error = CheckSettings(settings);
  if (!error.empty())
  {
    return false;
  }
  const vtkIdType n = mesh.NumberOfNodes();
  const Scenario scenario(mesh, settings);
  if (!UnitFibres(fibres, scenario.Axis, mesh.Tets.size(), tissues, error))
  {
    return false;
  }
  MuscleModel model(mesh, settings.Material, std::move(fibres), tissues);
  const auto& mass = model.Masses();
  const double dt = model.StableTimeStep(settings.TimeStepFraction);
  result.TimeStep = dt;
  result.Length = scenario.Length;
  std::copy(scenario.Axis, scenario.Axis + 3, result.Axis.begin());
  std::copy(scenario.Center, scenario.Center + 3, result.Center.begin());

  std::vector<char> constrained(n, 0);
  result.Fixed.assign(n, 0);
  std::vector<vtkIdType> held;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (scenario.End[i])
    {
      constrained[i] = FullyConstrained;
      result.Fixed[i] = 1;
      held.push_back(i);
    }
  }
  const std::vector<std::array<double, 3>> normals(n, { 0, 0, 0 }); // not read when fully constrained
  const StepConstraints constraints{ constrained, normals };
  StepSettings stepSettings;
  stepSettings.CGTolerance = settings.CGTolerance;
  stepSettings.CGMaxIterations = settings.CGMaxIterations;

  Eigen::VectorXd x = scenario.X0, v = Eigen::VectorXd::Zero(3 * n);
  auto record = [&](double t, double load) {
    double kinetic = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      kinetic += 0.5 * mass[i] * v.segment<3>(3 * i).squaredNorm();
    }
    DeformationFrame frame;
    frame.Time = t;
    frame.Load = load;
    frame.Energy = model.ElasticEnergy(x) + kinetic;
    frame.X.assign(x.data(), x.data() + x.size());
    result.Frames.push_back(std::move(frame));
  };
  record(0, 0);

  const int stepsPerFrame = scenario.StepsPerFrame(mesh);
  result.StepsPerFrame = stepsPerFrame;
  const long long totalSteps = static_cast<long long>(settings.Frames - 1) * stepsPerFrame;
  const double timePerStep = settings.Duration / totalSteps;
  const bool contraction = settings.Scenario == DeformationSettings::CONTRACTION;
  long long cgIterations = 0;
  long long step = 0;
  for (; step < totalSteps; ++step)
  {
    if (progress && progress(static_cast<double>(step) / totalSteps))
    {
      error = "aborted";
      return false;
    }
    const double tNext = (step + 1) * timePerStep;
    const double loadNext = ScenarioLoad(settings.Scenario, tNext, settings.Duration);
    if (contraction)
    {
      model.SetActivation(ScenarioLoad(settings.Scenario, step * timePerStep, settings.Duration));
    }
    // The held nodes move to where the load puts them next.
    const std::function<void(Eigen::VectorXd&)> holdEnds = [&](Eigen::VectorXd& vStar) {
      for (vtkIdType i : held)
      {
        vStar.segment<3>(3 * i) = (scenario.Target(i, loadNext) - x.segment<3>(3 * i)) / dt;
      }
    };
    vtkIdType limited = 0;
    cgIterations +=
      CentralDifferenceStep(model, x, v, dt, nullptr, holdEnds, constraints, stepSettings, limited);
    for (vtkIdType i : held)
    {
      x.segment<3>(3 * i) = scenario.Target(i, loadNext); // exactly, not up to rounding
    }
    if (!x.allFinite())
    {
      std::ostringstream msg;
      msg << "the simulation diverged at step " << step + 1 << " (scenario time " << tNext
          << "): " << result.Frames.size() << " of " << settings.Frames
          << " frames made; lower TimeStepFraction or raise StepsPerFrame or Damping";
      result.Warning = msg.str();
      break;
    }
    if ((step + 1) % stepsPerFrame == 0)
    {
      if (contraction)
      {
        model.SetActivation(loadNext);
      }
      record(tNext, loadNext);
    }
  }
  result.Steps = step;
  result.MeanCGIterations = step > 0 ? static_cast<double>(cgIterations) / step : 0;
  result.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}
}
