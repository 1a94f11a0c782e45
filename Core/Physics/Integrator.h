// SPDX-License-Identifier: BSD-3-Clause
// One time step of a deformable model (paper section 7): central differences
// for the elastic forces, implicit damping by conjugate gradients, the
// altitude strain limit. The physics-based compression and the deformation
// simulation both step with it.
#ifndef crystalmesh_Integrator_h
#define crystalmesh_Integrator_h

#include "CrystalMeshCoreModule.h"
#include "Physics/DeformableModel.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace crystalmesh
{
/**
 * A value of the `constrained` vectors below: the node's velocity is
 * prescribed in all three components (1 prescribes one direction).
 */
constexpr char FullyConstrained = 2;

/**
 * Paper section 7's velocity modification: for every altitude (a node
 * against the virtual node on its opposite face, whose velocity is the
 * barycentric mix of the face's and whose impulses go back to the face's
 * nodes by the same weights) limit the strain after a step of dt to
 * +-strainLimit of the rest altitude and the change in one step to
 * rateLimit of it. Impulses come in equal and opposite pairs, so momentum is
 * conserved. Nodes with constrained[i] (may be empty) have a prescribed
 * velocity along normals[i] and take no impulse along it (no impulse at
 * all if FullyConstrained). Returns the
 * number of altitudes changed.
 */
CRYSTALMESHCORE_EXPORT vtkIdType LimitAltitudeStrain(const DeformableModel& model, const Eigen::VectorXd& x,
  Eigen::VectorXd& v, double dt, double strainLimit, double rateLimit,
  const std::vector<char>& constrained = {}, const std::vector<std::array<double, 3>>& normals = {});

/**
 * The implicit half of a step: solve (M - dt D(x)) v = M rhsVelocity for v
 * by conjugate gradients (Eigen, matrix-free, in mass-scaled velocities so
 * the system is well conditioned), D the damping matrix (symmetric negative
 * semi-definite, so the system is symmetric positive definite). Nodes with
 * constrained[i] == 1 (may be empty) keep the normal component of
 * rhsVelocity along normals[i]; their other two components are solved for;
 * nodes with constrained[i] == FullyConstrained keep all three components of
 * rhsVelocity (their normals are not read). v is the initial guess. Returns the CG iterations; false in `converged` if
 * it did not reach `tolerance`.
 */
CRYSTALMESHCORE_EXPORT int SolveImplicitDamping(const DeformableModel& model, const Eigen::VectorXd& x, double dt,
  const Eigen::VectorXd& rhsVelocity, const std::vector<char>& constrained,
  const std::vector<std::array<double, 3>>& normals, Eigen::VectorXd& v, double tolerance,
  int maxIterations, bool& converged);

/**
 * Take the rigid part (the mean linear and angular velocity) out of v: the
 * boundary conditions fix only normal motion, so nothing else would stop the
 * body sliding or spinning along its own surface.
 */
CRYSTALMESHCORE_EXPORT void RemoveRigidMotion(const Eigen::Ref<const Eigen::VectorXd>& x,
  const std::vector<double>& mass, Eigen::VectorXd& v);

/** What a step holds: per node, nothing (0), its velocity along Directions[i] (1) or FullyConstrained. */
struct StepConstraints
{
  const std::vector<char>& Kind; // empty: no node is constrained
  const std::vector<std::array<double, 3>>& Directions;
};

struct StepSettings
{
  double CGTolerance = 1e-4;
  int CGMaxIterations = 200;
  double StrainLimit = 0;     // the altitude strain limit (0: not limited)
  double StrainRateLimit = 0; // and its change per step
};

/**
 * One step of `model` from positions x and velocities v by dt: the trial
 * velocity v* = v + dt M^-1 (elastic forces at x, plus what `addForces` adds
 * to them), whose prescribed components `prescribe` sets, then the implicit
 * damping solve (SolveImplicitDamping, `constraints` held), the altitude
 * strain limit (LimitAltitudeStrain, when StrainLimit > 0) and x += dt v.
 * Returns the conjugate-gradient iterations; `limited` gets the altitudes
 * the limit changed.
 */
CRYSTALMESHCORE_EXPORT int CentralDifferenceStep(const DeformableModel& model,
  Eigen::Ref<Eigen::VectorXd> x, Eigen::VectorXd& v, double dt,
  const std::function<void(Eigen::VectorXd& forces)>& addForces,
  const std::function<void(Eigen::VectorXd& trialVelocity)>& prescribe,
  const StepConstraints& constraints, const StepSettings& settings, vtkIdType& limited);
}

#endif
