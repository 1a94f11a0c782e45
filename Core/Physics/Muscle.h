// SPDX-License-Identifier: BSD-3-Clause
// The deformation simulation's muscle (paper section 10): a transversely
// isotropic, quasi-incompressible hyperelastic material after Weiss et al.
// 1996, one more HyperelasticModel (the same linear tets, damping and
// gathering as the St. Venant-Kirchhoff compression).
//
// Strain energy W = (K/2) (ln J)^2 + C1 (I1~ - 3) + C2 (I2~ - 3) + F(l~),
// I1~, I2~ the isochoric invariants of C = F^T F, l~ the isochoric stretch
// along the rest fibre direction a (l~^2 = J^-2/3 a.Ca) and l~ F'(l~) = T(l~),
// the fibre stress: passive C3 (exp(C4 (l~ - 1)) - 1) beyond l~ = 1, plus the
// active activation x MaxActiveStress x fL(l~ / OptimalStretch), fL the
// standard piecewise quadratic force-length curve (Blemker et al. 2005: 0
// below 0.4 and above 1.6, 1 at 1). The parameters: MuscleMaterial (Settings.h).
#ifndef crystalmesh_Muscle_h
#define crystalmesh_Muscle_h

#include "CrystalMeshCoreModule.h"
#include "Physics/DeformableModel.h"
#include "Settings.h"

#include <array>
#include <vector>

namespace crystalmesh
{
/** The standard active force-length curve fL(l) (l normalised by the optimal length). */
CRYSTALMESHCORE_EXPORT double ForceLength(double l);

class CRYSTALMESHCORE_EXPORT MuscleModel : public HyperelasticModel
{
public:
  /**
   * fibres: a unit rest direction per tet; tissues: one per tet (may be
   * empty: all muscle).
   */
  MuscleModel(const CompressionMesh& mesh, const MuscleMaterial& material,
    std::vector<std::array<double, 3>> fibres, std::vector<Tissue> tissues = {});

  /** The activation (0..1) of every muscle cell from now on. */
  void SetActivation(double a) { this->Activation = a; }
  double GetActivation() const { return this->Activation; }

  /** Fibre stress T(l~) of tet t (Cauchy, along the fibre, minus the transverse). */
  double FibreStress(vtkIdType t, double stretch) const;

  Eigen::Matrix3d SecondPiola(vtkIdType t, const Eigen::Matrix3d& F) const override;
  double EnergyDensity(vtkIdType t, const Eigen::Matrix3d& F) const override;

  const MuscleMaterial& Material() const { return this->Muscle; }

private:
  double Scale(vtkIdType t) const { return this->Tissues.empty() ? 1.0 : this->Tissues[t].Stiffness; }
  double ActiveScale(vtkIdType t) const { return this->Tissues.empty() ? 1.0 : this->Tissues[t].Activation; }
  double FibreEnergy(vtkIdType t, double stretch) const;

  MuscleMaterial Muscle;
  std::vector<std::array<double, 3>> Fibres;
  std::vector<Tissue> Tissues;
  double Activation = 0;
};

/** The isotropic material with the muscle's small-strain moduli (time step, crossing time). */
CRYSTALMESHCORE_EXPORT PhysicsMaterial EquivalentMaterial(const MuscleMaterial& material);

}

#endif
