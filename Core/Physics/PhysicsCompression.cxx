// SPDX-License-Identifier: BSD-3-Clause
#include "Physics/PhysicsCompression.h"

#include "Compression/SurfaceProjector.h"
#include "LevelSet/LevelSetGrid.h"
#include "Physics/DeformableModel.h"
#include "Physics/Integrator.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>

namespace crystalmesh
{
namespace
{
// Where each boundary node must go. Force phase (paper): along the mesh
// normal n, by phi. Velocity phase: along the direction u to the shape (to
// the surface's closest point c when the surface is given, else down the
// gradient of phi), by the distance to the plane through c normal to u; c and
// u are refreshed every few steps, the plane in between. Several materials:
// a node on the outer surface goes so onto the union's; a node on an
// interface or a junction, in both phases, towards where TargetShape::Land
// puts it, by how far that is.
struct BoundaryTargets
{
  const CompressionMesh& Mesh;
  const TargetShape& Shape;
  double FinestEdge;
  std::vector<vtkIdType> Nodes; // the boundary nodes
  std::vector<double> Distance; // per boundary node: how far to move
  // Per node: the mesh normal, and the direction towards the shape (the
  // velocity phase's constrained direction).
  std::vector<std::array<double, 3>> Normals, Directions;
  std::vector<std::array<double, 3>> Closest; // per boundary node
  std::vector<double> Traction;               // per boundary node: the force phase's stiffness
  double Rms = 0, Worst = 0;                   // of the distances off the shape

  BoundaryTargets(const CompressionMesh& mesh, const TargetShape& shape, double finestEdge)
    : Mesh(mesh)
    , Shape(shape)
    , FinestEdge(finestEdge)
    , Normals(mesh.NumberOfNodes(), { 0, 0, 0 })
    , Directions(mesh.NumberOfNodes(), { 0, 0, 0 })
  {
    for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
    {
      if (mesh.Boundary[i])
      {
        this->Nodes.push_back(i);
      }
    }
    this->Distance.assign(this->Nodes.size(), 0.0);
    this->Closest.assign(this->Nodes.size(), { 0, 0, 0 });
  }

  // Node k's target in the velocity phase; returns its distance off the shape.
  double VelocityTarget(vtkIdType k, double phi, bool refresh)
  {
    const vtkIdType i = this->Nodes[k];
    const double* p = this->Mesh.X[i].data();
    const Eigen::Map<const Eigen::Vector3d> xi(p), normal(this->Normals[i].data());
    Eigen::Map<Eigen::Vector3d> u(this->Directions[i].data()), c(this->Closest[k].data());
    const SurfaceProjector* surface = this->Shape.Surface();
    if (refresh && surface)
    {
      double cc[3];
      const double d = surface->Closest(p, cc);
      c = Eigen::Map<const Eigen::Vector3d>(cc);
      if (d > 1e-9 * this->FinestEdge)
      {
        u = (c - xi) / d;
      }
      else if (u.squaredNorm() == 0)
      {
        u = -normal;
      }
    }
    else if (!surface)
    {
      double g[3];
      this->Shape.LevelSet().EvaluateGradient(p, g);
      const Eigen::Map<const Eigen::Vector3d> grad(g);
      const double norm = grad.norm();
      u = norm > 0 ? Eigen::Vector3d(-grad / norm * (phi < 0 ? -1.0 : 1.0)) : Eigen::Vector3d(-normal);
      c = xi + std::abs(phi) * u;
    }
    this->Distance[k] = (c - xi).dot(u);
    return surface && !refresh ? std::abs(this->Distance[k]) : (c - xi).norm();
  }

  // Several materials: node k's landing point, refreshed every step (an
  // interface node has no one level set to follow down); returns the
  // distance to it. The force phase pulls along the same direction (Pull
  // goes against Normals).
  double LandingTarget(vtkIdType k)
  {
    const vtkIdType i = this->Nodes[k];
    const double* p = this->Mesh.X[i].data();
    const Eigen::Map<const Eigen::Vector3d> xi(p);
    Eigen::Map<Eigen::Vector3d> u(this->Directions[i].data()), c(this->Closest[k].data()),
      normal(this->Normals[i].data());
    double y[3] = { p[0], p[1], p[2] };
    this->Shape.Land(i, y, 0, 1e-3 * this->FinestEdge);
    c = Eigen::Map<const Eigen::Vector3d>(y);
    const double d = (c - xi).norm();
    if (d > 1e-9 * this->FinestEdge)
    {
      u = (c - xi) / d;
    }
    else if (u.squaredNorm() == 0)
    {
      u = -normal;
    }
    normal = -u;
    this->Distance[k] = d;
    return d;
  }

  // Traction stiffness per boundary node: `stiffness` x its mass x
  // (omega_max / 2)^2, about the stiffness the tets around it resist with.
  void SetTraction(const DeformableModel& model, double stiffness)
  {
    this->Traction.resize(this->Nodes.size());
    for (size_t b = 0; b < this->Nodes.size(); ++b)
    {
      const double omega = 0.5 * model.LargestFrequency();
      this->Traction[b] = stiffness * model.Masses()[this->Nodes[b]] * omega * omega;
    }
  }

  // Force phase: the traction pulls each boundary node along its normal.
  void Pull(Eigen::VectorXd& f) const
  {
    for (size_t b = 0; b < this->Nodes.size(); ++b)
    {
      const vtkIdType i = this->Nodes[b];
      for (int c = 0; c < 3; ++c)
      {
        f[3 * i + c] -= this->Traction[b] * this->Distance[b] * this->Normals[i][c];
      }
    }
  }

  // Velocity phase: the velocity toward the shape closes `rate` of the distance per step.
  void Drive(Eigen::VectorXd& vStar, double rate, double dt) const
  {
    for (size_t b = 0; b < this->Nodes.size(); ++b)
    {
      const vtkIdType i = this->Nodes[b];
      const Eigen::Map<const Eigen::Vector3d> u(this->Directions[i].data());
      const double target = rate * this->Distance[b] / dt;
      vStar.segment<3>(3 * i) += (target - vStar.segment<3>(3 * i).dot(u)) * u;
    }
  }

  void Measure(bool velocityPhase, bool refresh)
  {
    const vtkIdType nb = static_cast<vtkIdType>(this->Nodes.size());
    std::vector<double> offShape(nb, 0.0);
    vtkSMPTools::For(0, nb, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        const vtkIdType i = this->Nodes[k];
        this->Mesh.BoundaryNormal(i, this->Normals[i].data());
        if (!this->Shape.OnOuterSurface(i))
        {
          offShape[k] = this->LandingTarget(k);
          continue;
        }
        const double phi = this->Shape.LevelSet().EvaluatePhi(this->Mesh.X[i].data());
        if (!velocityPhase)
        {
          this->Distance[k] = phi;
          offShape[k] = std::abs(phi);
          continue;
        }
        offShape[k] = this->VelocityTarget(k, phi, refresh);
      }
    });
    double squares = 0;
    this->Worst = 0;
    for (vtkIdType k = 0; k < nb; ++k)
    {
      this->Worst = std::max(this->Worst, offShape[k]);
      squares += offShape[k] * offShape[k];
    }
    this->Rms = std::sqrt(squares / std::max<vtkIdType>(1, nb));
  }
};

// How many tets are not positive at positions x.
vtkIdType InvertedTets(const CompressionMesh& mesh, const Eigen::Ref<const Eigen::VectorXd>& x)
{
  vtkIdType inverted = 0;
  for (const auto& t : mesh.Tets)
  {
    inverted += Volume6(x.data() + 3 * t[0], x.data() + 3 * t[1], x.data() + 3 * t[2],
                  x.data() + 3 * t[3]) <= 0;
  }
  return inverted;
}
}

//------------------------------------------------------------------------------
bool PhysicsCompression(CompressionMesh& mesh, const TargetShape& shape,
  const PhysicsSettings& settings, bool finiteElements, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, PhysicsReport& physics, std::string& error)
{
  report = CompressionReport();
  physics = PhysicsReport();
  const vtkIdType n = mesh.NumberOfNodes();
  std::unique_ptr<DeformableModel> model = finiteElements
    ? DeformableModel::NewFiniteElement(mesh, settings.Material)
    : DeformableModel::NewMassSpring(mesh, settings.Material);
  const auto& mass = model->Masses();
  const double dt = model->StableTimeStep(settings.TimeStepFraction);
  physics.TimeStep = dt;
  Eigen::Map<Eigen::VectorXd> x(mesh.X[0].data(), 3 * n);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(3 * n);

  BoundaryTargets targets(mesh, shape, finestEdge);
  targets.SetTraction(*model, settings.ForceStiffness);
  const std::function<void(Eigen::VectorXd&)> pull = [&](Eigen::VectorXd& f) { targets.Pull(f); };
  const std::function<void(Eigen::VectorXd&)> drive = [&](Eigen::VectorXd& vStar) {
    targets.Drive(vStar, settings.VelocityRate, dt);
  };
  StepSettings step;
  step.CGTolerance = settings.CGTolerance;
  step.CGMaxIterations = settings.CGMaxIterations;
  step.StrainLimit = settings.AltitudeStrainLimit;
  step.StrainRateLimit = settings.AltitudeStrainRateLimit;
  std::vector<char> constrained; // none in the force phase, the boundary in the velocity phase
  const StepConstraints constraints{ constrained, targets.Directions };
  const std::function<void(Eigen::VectorXd&)> none;

  bool forcePhase = true;
  targets.Measure(false, true);
  double lastCheck = targets.Rms;
  long long cgIterations = 0;
  Eigen::VectorXd settleFrom = x;
  int s = 0;
  for (; s < settings.MaxSteps; ++s)
  {
    if (progress && progress(static_cast<double>(s) / settings.MaxSteps))
    {
      error = "aborted";
      return false;
    }
    RemoveRigidMotion(x, mass, v);
    targets.Measure(!forcePhase, s % 5 == 0);
    if (s % 10 == 0)
    {
      // Settled: the nodes moved less than SettleDistance finest edges (rms)
      // in the last 10 steps.
      const bool settled = s > 0 &&
        (x - settleFrom).norm() / std::sqrt(static_cast<double>(n)) <= settings.SettleDistance * finestEdge;
      settleFrom = x;
      if (!forcePhase && targets.Worst <= fitTolerance && settled)
      {
        physics.Fitted = true;
        break;
      }
    }
    if (forcePhase && s > 0 && s % 20 == 0)
    {
      // Switch to velocities once the forces have done most of their work:
      // the rms distance falls less than 2% in 20 steps, or at ForceSteps.
      if ((s >= 40 && targets.Rms > 0.98 * lastCheck) || s >= settings.ForceSteps)
      {
        forcePhase = false;
        physics.ForceSteps = s;
        constrained.assign(n, 0);
        for (vtkIdType i : targets.Nodes)
        {
          constrained[i] = 1;
        }
        targets.Measure(true, true);
      }
      lastCheck = targets.Rms;
    }
    vtkIdType limited = 0;
    cgIterations += CentralDifferenceStep(*model, x, v, dt, forcePhase ? pull : none,
      forcePhase ? none : drive, constraints, step, limited);
    physics.LimitedAltitudes += limited;
    if (!x.allFinite())
    {
      error = "the physics-based compression diverged (non-finite positions): lower "
              "TimeStepFraction or raise Damping";
      return false;
    }
  }
  if (forcePhase)
  {
    physics.ForceSteps = s;
  }
  physics.Steps = s;
  physics.MeanCGIterations = s > 0 ? static_cast<double>(cgIterations) / s : 0;
  report.Sweeps = s;
  if (const vtkIdType inverted = InvertedTets(mesh, x))
  {
    std::ostringstream msg;
    msg << inverted << " tets inverted during the physics-based compression: raise Damping, "
        << "lower TimeStepFraction or ForceStiffness, or use Method Optimization";
    error = msg.str();
    return false;
  }
  shape.MeasureFit(mesh, fitTolerance, report);
  return true;
}
}
