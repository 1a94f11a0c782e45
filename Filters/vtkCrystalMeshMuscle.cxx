#include "vtkCrystalMeshMuscle.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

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
  std::vector<std::array<double, 3>> fibres, std::vector<char> tendon)
  : HyperelasticModel(mesh, EquivalentMaterial(material), 0, 0)
  , Muscle(material)
  , Fibres(std::move(fibres))
  , Tendon(std::move(tendon))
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
  if (this->Tendon.empty() || !this->Tendon[t])
  {
    T += this->Activation * m.MaxActiveStress * ForceLength(stretch / m.OptimalStretch);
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

//------------------------------------------------------------------------------
void PrincipalAxis(const std::vector<std::array<double, 3>>& points, double axis[3], double center[3])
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
double ScenarioLoad(DeformationScenario scenario, double t, double duration)
{
  const double s = std::min(1.0, std::max(0.0, duration > 0 ? t / duration : 1.0));
  if (scenario == DeformationScenario::Contraction)
  {
    const double r = std::sin(M_PI * s);
    return r * r;
  }
  return s * s * (3 - 2 * s);
}

//------------------------------------------------------------------------------
bool SimulateDeformation(const CompressionMesh& mesh, const DeformationSettings& settings,
  std::vector<std::array<double, 3>> fibres, const std::vector<char>& tendon,
  const std::function<bool(double)>& progress, DeformationResult& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = DeformationResult();
  const MuscleMaterial& mat = settings.Material;
  std::ostringstream bad;
  if (!(mat.C1 >= 0 && mat.C2 >= 0 && mat.ShearModulus() > 0))
  {
    bad << "the matrix moduli C1, C2 must be >= 0 with C1 + C2 > 0";
  }
  else if (!(mat.BulkModulus > 0) || !(mat.Density > 0) || !(mat.Damping >= 0))
  {
    bad << "the bulk modulus and density must be > 0 and the damping >= 0";
  }
  else if (!(mat.FibreC3 >= 0) || !(mat.FibreC4 >= 0) || !(mat.MaxActiveStress >= 0) ||
    !(mat.OptimalStretch > 0) || !(mat.TendonStiffness > 0))
  {
    bad << "the fibre parameters must be >= 0 (optimal stretch and tendon stiffness > 0)";
  }
  else if (settings.Frames < 2 || settings.StepsPerFrame < 1 || !(settings.Duration > 0))
  {
    bad << "at least 2 frames, 1 step per frame and a duration > 0 are needed";
  }
  else if (!(settings.EndFraction > 0 && settings.EndFraction < 0.5))
  {
    bad << "the end fraction must be in (0, 0.5)";
  }
  else if (!(settings.TimeStepFraction > 0 && settings.TimeStepFraction <= 1))
  {
    bad << "the time step fraction must be in (0, 1]";
  }
  else if (!(settings.Strain > -1 && settings.Strain < 1) || !std::isfinite(settings.Angle))
  {
    bad << "the compression strain must be in (-1, 1) and the twist angle finite";
  }
  if (!bad.str().empty())
  {
    error = bad.str();
    return false;
  }
  const vtkIdType n = mesh.NumberOfNodes();
  const vtkIdType numTets = static_cast<vtkIdType>(mesh.Tets.size());

  // Axis, centre and the two ends.
  double axis[3], center[3];
  PrincipalAxis(mesh.X, axis, center);
  const Eigen::Vector3d given(settings.Axis[0], settings.Axis[1], settings.Axis[2]);
  if (given.norm() > 0)
  {
    Eigen::Map<Eigen::Vector3d> out(axis);
    out = given.normalized();
  }
  const Eigen::Map<const Eigen::Vector3d> a(axis), c(center);
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  std::vector<double> along(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    along[i] = (Eigen::Map<const Eigen::Vector3d>(mesh.X[i].data()) - c).dot(a);
    lo = std::min(lo, along[i]);
    hi = std::max(hi, along[i]);
  }
  const double length = hi - lo;
  // 0 free, 1 the fixed end (low), 2 the driven end (high; fixed in a contraction).
  std::vector<char> end(n, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    end[i] = along[i] <= lo + settings.EndFraction * length ? 1
      : along[i] >= hi - settings.EndFraction * length       ? 2
                                                              : 0;
  }
  if (fibres.empty())
  {
    fibres.assign(numTets, { axis[0], axis[1], axis[2] });
  }
  if (static_cast<vtkIdType>(fibres.size()) != numTets ||
    (!tendon.empty() && static_cast<vtkIdType>(tendon.size()) != numTets))
  {
    error = "one fibre direction (and tendon flag) per tet is needed";
    return false;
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

  MuscleModel model(mesh, mat, std::move(fibres), tendon);
  const auto& mass = model.Masses();
  const double dt = model.StableTimeStep(settings.TimeStepFraction);
  result.TimeStep = dt;
  result.Length = length;
  for (int k = 0; k < 3; ++k)
  {
    result.Axis[k] = axis[k];
    result.Center[k] = center[k];
  }

  Eigen::VectorXd x0(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    x0.segment<3>(3 * i) = Eigen::Map<const Eigen::Vector3d>(mesh.X[i].data());
  }
  // Where the held nodes are at scenario load s.
  const double angle = settings.Angle * M_PI / 180;
  auto target = [&](vtkIdType i, double s) -> Eigen::Vector3d {
    const Eigen::Vector3d p = x0.segment<3>(3 * i);
    if (end[i] != 2 || settings.Scenario == DeformationScenario::Contraction)
    {
      return p;
    }
    if (settings.Scenario == DeformationScenario::Compression)
    {
      return p - settings.Strain * length * s * a;
    }
    const Eigen::Vector3d foot = c + (p - c).dot(a) * a;
    return foot + Eigen::AngleAxisd(angle * s, a) * (p - foot);
  };

  std::vector<char> constrained(n, 0);
  result.Fixed.assign(n, 0);
  std::vector<vtkIdType> held;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (end[i])
    {
      constrained[i] = FullyConstrained;
      result.Fixed[i] = 1;
      held.push_back(i);
    }
  }
  const std::vector<std::array<double, 3>> normals(n, { 0, 0, 0 }); // not read when fully constrained

  Eigen::VectorXd x = x0, v = Eigen::VectorXd::Zero(3 * n);
  auto energy = [&]() {
    double kinetic = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      kinetic += 0.5 * mass[i] * v.segment<3>(3 * i).squaredNorm();
    }
    return model.ElasticEnergy(x) + kinetic;
  };
  auto record = [&](double t, double load) {
    DeformationFrame frame;
    frame.Time = t;
    frame.Load = load;
    frame.Energy = energy();
    frame.X.assign(x.data(), x.data() + x.size());
    result.Frames.push_back(std::move(frame));
  };
  record(0, 0);

  // Held nodes must not outrun the mesh: at the ramp's steepest (1.5 x its
  // mean rate) no held node travels more than MaxHeldTravel of the shortest
  // edge in a step, else the driven end sends a shock through the body
  // (a 66,000-tet bunny diverged compressed in 50 steps). More steps per
  // frame than asked for are taken when needed.
  double shortest = VTK_DOUBLE_MAX, travel = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (const vtkIdType* j = mesh.NodeNodes.Begin(i); j != mesh.NodeNodes.End(i); ++j)
    {
      shortest = std::min(shortest, (x0.segment<3>(3 * i) - x0.segment<3>(3 * *j)).norm());
    }
    if (end[i] == 2 && settings.Scenario == DeformationScenario::Compression)
    {
      travel = std::max(travel, std::abs(settings.Strain) * length);
    }
    else if (end[i] == 2 && settings.Scenario == DeformationScenario::Twist)
    {
      const Eigen::Vector3d p = x0.segment<3>(3 * i);
      const Eigen::Vector3d foot = c + (p - c).dot(a) * a;
      travel = std::max(travel, std::abs(angle) * (p - foot).norm()); // the arc
    }
  }
  int stepsPerFrame = settings.StepsPerFrame;
  if (travel > 0 && shortest < VTK_DOUBLE_MAX)
  {
    const double needed = 1.5 * travel / (DeformationSettings::MaxHeldTravel * shortest);
    const double perFrame = std::min(std::ceil(needed / (settings.Frames - 1)), 1e7); // no int overflow
    stepsPerFrame = std::max(stepsPerFrame, static_cast<int>(perFrame));
  }
  result.StepsPerFrame = stepsPerFrame;
  const long long totalSteps = static_cast<long long>(settings.Frames - 1) * stepsPerFrame;
  const double timePerStep = settings.Duration / totalSteps;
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
    if (settings.Scenario == DeformationScenario::Contraction)
    {
      model.SetActivation(ScenarioLoad(settings.Scenario, step * timePerStep, settings.Duration));
    }
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
    model.AddElasticForces(x, f);
    Eigen::VectorXd vStar = v;
    for (vtkIdType i = 0; i < n; ++i)
    {
      vStar.segment<3>(3 * i) += dt / mass[i] * f.segment<3>(3 * i);
    }
    for (vtkIdType i : held)
    {
      vStar.segment<3>(3 * i) = (target(i, loadNext) - x.segment<3>(3 * i)) / dt;
    }
    bool converged = false;
    cgIterations += SolveImplicitDamping(model, x, dt, vStar, constrained, normals, v,
      settings.CGTolerance, settings.CGMaxIterations, converged);
    x += dt * v;
    for (vtkIdType i : held)
    {
      x.segment<3>(3 * i) = target(i, loadNext); // exactly, not up to rounding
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
      if (settings.Scenario == DeformationScenario::Contraction)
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
