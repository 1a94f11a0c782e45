// Private to CrystalMesh::Filters: the physics-based compression methods of
// paper section 7. The candidate mesh is made a deformable body at rest in
// its candidate shape (mass-springs, 7.1, or linear finite elements with
// St. Venant-Kirchhoff stress, 7.2) and its boundary is driven onto the
// shape, first by forces and then by velocities, with a central-difference
// integrator whose damping step is implicit (conjugate gradients, Eigen).
#ifndef vtkCrystalMeshPhysics_h
#define vtkCrystalMeshPhysics_h

#include "CrystalMeshFiltersModule.h" // exported for the unit tests
#include "vtkCrystalMeshCompression.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace crystalmesh
{
/**
 * A value of the `constrained` vectors below: the node's velocity is
 * prescribed in all three components (1 prescribes one direction).
 */
constexpr char FullyConstrained = 2;

/** An isotropic material (SI or any consistent units). */
struct PhysicsMaterial
{
  double YoungsModulus = 1.0;
  double PoissonRatio = 0.3;
  double Density = 1.0;
  // Damping stress (FEM: alpha tr(nu) I + 2 beta nu) or spring damping
  // proportional to stiffness: Damping x the time sound takes to cross the
  // body, so 1 damps the body's slowest mode about critically.
  double Damping = 0.3;

  double Lambda() const
  {
    const double nu = this->PoissonRatio;
    return this->YoungsModulus * nu / ((1 + nu) * (1 - 2 * nu));
  }
  double Mu() const { return this->YoungsModulus / (2 * (1 + this->PoissonRatio)); }
};

/**
 * A tet mesh as a deformable body: lumped masses, elastic forces (explicit)
 * and damping forces that are linear and symmetric negative semi-definite in
 * the velocities (implicit). Positions, velocities and forces are 3n vectors.
 * Forces are computed per tet (and per edge) in parallel and gathered per
 * node, so the result does not depend on the thread count.
 */
class CRYSTALMESHFILTERS_EXPORT DeformableModel
{
public:
  virtual ~DeformableModel() = default;

  /** The material's rest state is the mesh's current positions. */
  static std::unique_ptr<DeformableModel> NewMassSpring(
    const CompressionMesh& mesh, const PhysicsMaterial& material);
  static std::unique_ptr<DeformableModel> NewFiniteElement(
    const CompressionMesh& mesh, const PhysicsMaterial& material);

  /** f += elastic forces at positions x. */
  void AddElasticForces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const;
  /**
   * The damping forces are linear in the velocities for a geometry held
   * fixed over a step: freeze it at x (caches each term's directions), then
   * f += damping forces for velocities v as often as the solver needs.
   */
  void FreezeDampingGeometry(const Eigen::VectorXd& x) const;
  void AddDampingForces(const Eigen::VectorXd& v, Eigen::VectorXd& f) const;
  /**
   * The elastic energy at x (zero at rest), whose gradient the elastic
   * forces are. An altitude spring's virtual node is the barycentric mix of
   * its face with the weights of the foot at `feetAt` (default x), held
   * fixed, as the paper's forces spread by those weights assume.
   */
  virtual double ElasticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd* feetAt = nullptr) const = 0;

  /** Lumped nodal masses: a quarter of each incident tet's mass. */
  const std::vector<double>& Masses() const { return this->Mass; }
  /** Rest altitude of tet t's node k above its opposite face. */
  double RestAltitude(vtkIdType t, int k) const { return this->Altitude0[4 * t + k]; }
  const CompressionMesh& Mesh() const { return this->M; }

  /**
   * The largest stable explicit step for the elastic forces times `fraction`:
   * 2 / omega_max, omega_max from power iterations on M^-1 K at rest.
   */
  double StableTimeStep(double fraction) const;
  /** omega_max of the last StableTimeStep call. */
  double LargestFrequency() const { return this->OmegaMax; }

  /** The time sound takes to cross the body (bounding-box diagonal / wave speed). */
  double CrossingTime() const { return this->Crossing; }

protected:
  explicit DeformableModel(const CompressionMesh& mesh, const PhysicsMaterial& material);

  // The terms of one tet (12 values: 3 per local node) and of one edge (the
  // force on its first node; the second gets the opposite): elastic at x, or
  // damping for velocities v (x is null) with the frozen geometry.
  virtual void TetTerm(vtkIdType t, const double* x, const double* v, double f[12]) const = 0;
  virtual bool HasEdgeTerms() const { return false; }
  virtual void EdgeTerm(vtkIdType, const double*, const double*, double[3]) const {}
  // Cache what the damping terms need of the geometry at x, per tet.
  virtual void FreezeTet(vtkIdType t, const double* x) const = 0;
  virtual void FreezeEdge(vtkIdType, const double*) const {}

  void Gather(const double* x, const double* v, Eigen::VectorXd& f) const;

  const CompressionMesh& M;
  PhysicsMaterial Material;
  std::vector<double> Mass;
  std::vector<double> Altitude0; // 4 per tet
  std::vector<double> Volume0;
  std::vector<std::array<vtkIdType, 2>> Edges;
  std::vector<vtkIdType> NodeEdge;   // per NodeNodes entry: its edge
  std::vector<signed char> NodeSlot; // per NodeTets entry: the node's index in the tet
  double Crossing = 1;
  mutable std::vector<double> TetBuffer, EdgeBuffer;
  mutable double OmegaMax = 0;
};

/**
 * Linear tets with a hyperelastic material: the elastic forces are
 * -V0 F S(F) Bm^T per tet (F the deformation gradient, Bm the inverse rest
 * shape, S the second Piola-Kirchhoff stress of the subclass), the damping
 * forces come from the stress alpha tr(nu) I + 2 beta nu on the Green strain
 * rate nu (paper 7.2). St. Venant-Kirchhoff (NewFiniteElement) is one such
 * material; the deformation test's muscle (vtkCrystalMeshMuscle.h) another.
 */
class CRYSTALMESHFILTERS_EXPORT HyperelasticModel : public DeformableModel
{
public:
  double ElasticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd* feetAt = nullptr) const override;

  /** Deformation gradient of tet t at positions x. */
  Eigen::Matrix3d DeformationGradient(const double* x, vtkIdType t) const
  {
    return this->Shape(x, t) * this->RestInverse[t];
  }
  /** Second Piola-Kirchhoff stress of tet t at deformation gradient F. */
  virtual Eigen::Matrix3d SecondPiola(vtkIdType t, const Eigen::Matrix3d& F) const = 0;
  /** First Piola-Kirchhoff stress F S(F). */
  Eigen::Matrix3d Stress(vtkIdType t, const Eigen::Matrix3d& F) const { return F * this->SecondPiola(t, F); }
  /** Strain energy density of tet t at F (per rest volume). */
  virtual double EnergyDensity(vtkIdType t, const Eigen::Matrix3d& F) const = 0;
  double RestVolume(vtkIdType t) const { return this->Volume0[t]; }

protected:
  /** alpha, beta: the damping stress's coefficients (stress x time). */
  HyperelasticModel(const CompressionMesh& mesh, const PhysicsMaterial& material, double alpha, double beta);
  void SetDamping(double alpha, double beta)
  {
    this->Alpha = alpha;
    this->Beta = beta;
  }
  Eigen::Matrix3d Shape(const double* x, vtkIdType t) const;
  void TetTerm(vtkIdType t, const double* x, const double* v, double f[12]) const override;
  void FreezeTet(vtkIdType t, const double* x) const override;

  double Alpha = 0, Beta = 0;
  std::vector<Eigen::Matrix3d> RestInverse;
  mutable std::vector<Eigen::Matrix3d> Frozen; // deformation gradients of the frozen geometry
};

/**
 * The foot of the altitude from node k of tet (p0..p3) on the plane of the
 * opposite face: its barycentric weights w on that face (in the order of the
 * face's nodes, the tet's others in increasing local index), the unit
 * normal n pointing from the face to the node and the altitude h.
 */
CRYSTALMESHFILTERS_EXPORT void AltitudeFoot(const double* const p[4], int k, double w[3], double n[3], double& h);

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
CRYSTALMESHFILTERS_EXPORT vtkIdType LimitAltitudeStrain(const DeformableModel& model, const Eigen::VectorXd& x,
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
CRYSTALMESHFILTERS_EXPORT int SolveImplicitDamping(const DeformableModel& model, const Eigen::VectorXd& x, double dt,
  const Eigen::VectorXd& rhsVelocity, const std::vector<char>& constrained,
  const std::vector<std::array<double, 3>>& normals, Eigen::VectorXd& v, double tolerance,
  int maxIterations, bool& converged);

/**
 * Take the rigid part (the mean linear and angular velocity) out of v: the
 * boundary conditions fix only normal motion, so nothing else would stop the
 * body sliding or spinning along its own surface.
 */
CRYSTALMESHFILTERS_EXPORT void RemoveRigidMotion(const Eigen::Ref<const Eigen::VectorXd>& x,
  const std::vector<double>& mass, Eigen::VectorXd& v);

struct PhysicsSettings
{
  bool FiniteElements = false;       // else mass-springs
  PhysicsMaterial Material;
  double TimeStepFraction = 0.5;     // of the stable explicit step
  double ForceStiffness = 1.0;       // boundary traction: this x mass x (omega_max / 2)^2 x distance
  int ForceSteps = 200;              // most steps with force boundary conditions
  double VelocityRate = 0.1;         // velocity phase: fraction of the distance closed per step
  int MaxSteps = 3000;
  double AltitudeStrainLimit = 0.5;
  double AltitudeStrainRateLimit = 0.1;
  double CGTolerance = 1e-4;
  int CGMaxIterations = 200;
  double FitTolerance = 0;           // world units
  double SettleDistance = 0.01;      // settled: nodes moved less than this x finest edge (rms) in 10 steps
  double FinestEdge = 1;
};

struct PhysicsReport
{
  int Steps = 0;
  int ForceSteps = 0;
  double TimeStep = 0;
  double MeanCGIterations = 0;
  vtkIdType LimitedAltitudes = 0; // summed over steps
  bool Fitted = false;            // stopped because the boundary fits (else the step limit)
};

/**
 * Paper section 7: compress the mesh as a deformable body. Never returns an
 * inverted tet: if one inverts, the result is an error saying what to change.
 * `report` gets the shared figures, `physics` the method's own.
 */
CRYSTALMESHFILTERS_EXPORT bool PhysicsCompression(CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, const PhysicsSettings& settings,
  const std::function<bool(double)>& progress, CompressionReport& report, PhysicsReport& physics,
  std::string& error);
}

#endif
