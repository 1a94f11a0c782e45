// SPDX-License-Identifier: BSD-3-Clause
// A tet mesh as a deformable body (paper section 7): the base the
// mass-spring and finite-element models, and the deformation simulation's
// muscle, share: lumped masses, forces gathered per node, the stable time step.
#ifndef crystalmesh_DeformableModel_h
#define crystalmesh_DeformableModel_h

#include "CrystalMeshCoreModule.h"
#include "Compression/CompressionMesh.h"
#include "Settings.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <memory>
#include <vector>

namespace crystalmesh
{
/** Node i's three coordinates in a 3n vector. */
inline Eigen::Map<const Eigen::Vector3d> NodeVector(const double* x, vtkIdType i)
{
  return Eigen::Map<const Eigen::Vector3d>(x + 3 * i);
}

/**
 * A tet mesh as a deformable body: lumped masses, elastic forces (explicit)
 * and damping forces that are linear and symmetric negative semi-definite in
 * the velocities (implicit). Positions, velocities and forces are 3n vectors.
 * Forces are computed per tet (and per edge) in parallel and gathered per
 * node, so the result does not depend on the thread count.
 */
class CRYSTALMESHCORE_EXPORT DeformableModel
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
 * material; the deformation simulation's muscle (Physics/Muscle.h) another.
 */
class CRYSTALMESHCORE_EXPORT HyperelasticModel : public DeformableModel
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
CRYSTALMESHCORE_EXPORT void AltitudeFoot(const double* const p[4], int k, double w[3], double n[3], double& h);
}

#endif
