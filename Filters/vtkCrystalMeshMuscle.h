// Private to CrystalMesh::Filters: the deformation test of paper section 10.
// A transversely isotropic, quasi-incompressible hyperelastic muscle after
// Weiss et al. 1996 as one more HyperelasticModel of vtkCrystalMeshPhysics.h
// (same linear tets, damping and gathering as the St. Venant-Kirchhoff
// compression), and the scenarios vtkDeformationTest runs on it with the
// compression's integrator (central differences, implicit CG damping).
#ifndef vtkCrystalMeshMuscle_h
#define vtkCrystalMeshMuscle_h

#include "vtkCrystalMeshPhysics.h"

namespace crystalmesh
{
/**
 * Strain energy W = (K/2) (ln J)^2 + C1 (I1~ - 3) + C2 (I2~ - 3) + F(l~),
 * I1~, I2~ the isochoric invariants of C = F^T F, l~ the isochoric stretch
 * along the rest fibre direction a (l~^2 = J^-2/3 a.Ca) and l~ F'(l~) = T(l~),
 * the fibre stress: passive C3 (exp(C4 (l~ - 1)) - 1) beyond l~ = 1, plus the
 * active activation x MaxActiveStress x fL(l~ / OptimalStretch), fL the
 * standard piecewise quadratic force-length curve (Blemker et al. 2005: 0
 * below 0.4 and above 1.6, 1 at 1). Stress units are the user's (defaults:
 * Pa, kg/m^3 for a soft muscle).
 */
struct MuscleMaterial
{
  double C1 = 1000;               // Mooney-Rivlin matrix
  double C2 = 0;
  double BulkModulus = 1e5;       // K: 50 x the small-strain shear modulus 2 (C1 + C2)
  double FibreC3 = 50;            // passive fibre stress scale
  double FibreC4 = 10;            // passive fibre exponent
  double MaxActiveStress = 1e4;   // sigma_max: 5 x the shear modulus
  double OptimalStretch = 1;      // fibre stretch of peak active force
  double Density = 1000;
  double Damping = 1;             // x the shear-wave crossing time (1: the slowest mode about critical)
  double TendonStiffness = 10;    // tendon cells: C1, C2, C3 x this, never active

  double ShearModulus() const { return 2 * (this->C1 + this->C2); }
};

/** The standard active force-length curve fL(l) (l normalised by the optimal length). */
CRYSTALMESHFILTERS_EXPORT double ForceLength(double l);

class CRYSTALMESHFILTERS_EXPORT MuscleModel : public HyperelasticModel
{
public:
  /**
   * fibres: a unit rest direction per tet; tendon: per tet, non-zero for
   * tendon cells (may be empty: all muscle).
   */
  MuscleModel(const CompressionMesh& mesh, const MuscleMaterial& material,
    std::vector<std::array<double, 3>> fibres, std::vector<char> tendon = {});

  /** The activation (0..1) of every muscle cell from now on. */
  void SetActivation(double a) { this->Activation = a; }
  double GetActivation() const { return this->Activation; }

  /** Fibre stress T(l~) of tet t (Cauchy, along the fibre, minus the transverse). */
  double FibreStress(vtkIdType t, double stretch) const;

  Eigen::Matrix3d SecondPiola(vtkIdType t, const Eigen::Matrix3d& F) const override;
  double EnergyDensity(vtkIdType t, const Eigen::Matrix3d& F) const override;

  const MuscleMaterial& Material() const { return this->Muscle; }

private:
  double Scale(vtkIdType t) const { return !this->Tendon.empty() && this->Tendon[t] ? this->Muscle.TendonStiffness : 1.0; }
  double FibreEnergy(vtkIdType t, double stretch) const;

  MuscleMaterial Muscle;
  std::vector<std::array<double, 3>> Fibres;
  std::vector<char> Tendon;
  double Activation = 0;
};

/** The isotropic material with the muscle's small-strain moduli (time step, crossing time). */
CRYSTALMESHFILTERS_EXPORT PhysicsMaterial EquivalentMaterial(const MuscleMaterial& material);

/** The principal axis of the points (largest eigenvector of their covariance) and their centroid. */
CRYSTALMESHFILTERS_EXPORT void PrincipalAxis(const std::vector<std::array<double, 3>>& points,
  double axis[3], double center[3]);

enum class DeformationScenario
{
  Contraction, // both ends fixed, activation 0 -> 1 -> 0
  Compression, // first end fixed, the other moved along the axis to -Strain x length
  Twist        // first end fixed, the other rotated about the axis by Angle
};

struct DeformationSettings
{
  DeformationScenario Scenario = DeformationScenario::Contraction;
  MuscleMaterial Material;
  double Duration = 1;            // scenario time of the last frame
  int Frames = 21;                // frame 0 is the rest state
  int StepsPerFrame = 40;          // at least: more if a held node would outrun the mesh
  // The most a held node may travel in a step at the load's steepest, in
  // shortest edges of the rest mesh.
  static constexpr double MaxHeldTravel = 0.05;
  double Strain = 0.2;            // compression
  double Angle = 90;              // twist, degrees
  double EndFraction = 0.1;       // end nodes: within this x the length of each end along the axis
  double TimeStepFraction = 0.5;  // of the stable explicit step
  double CGTolerance = 1e-4;
  int CGMaxIterations = 200;
  double Axis[3] = { 0, 0, 0 };   // zero: the principal axis
};

struct DeformationFrame
{
  double Time = 0;
  double Load = 0;       // scenario's loading parameter (0..1) or activation
  double Energy = 0;     // elastic + kinetic
  std::vector<double> X; // 3n positions
};

struct DeformationResult
{
  std::vector<DeformationFrame> Frames;
  std::vector<char> Fixed;           // per node: held (end A or B)
  std::array<double, 3> Axis{}, Center{};
  double Length = 0;
  double TimeStep = 0;
  long long Steps = 0;
  int StepsPerFrame = 0;             // taken (at least the settings')
  double MeanCGIterations = 0;
  double Seconds = 0;
  std::string Warning;               // the run stopped early (diverged): why
};

/** The load (0..1) of the scenario at time t: smooth ramp, or sin^2 activation. */
CRYSTALMESHFILTERS_EXPORT double ScenarioLoad(DeformationScenario scenario, double t, double duration);

/**
 * Run a scenario on the mesh (tets positive) with the muscle material
 * (fibres per tet; empty: along the axis). Frames every StepsPerFrame
 * steps. Inverted tets do not stop it (their volume term is clamped); non-
 * finite positions do (the frames so far are kept and Warning says so).
 * False with `error` for bad settings or an abort (progress returns true).
 */
CRYSTALMESHFILTERS_EXPORT bool SimulateDeformation(const CompressionMesh& mesh,
  const DeformationSettings& settings, std::vector<std::array<double, 3>> fibres,
  const std::vector<char>& tendon, const std::function<bool(double)>& progress,
  DeformationResult& result, std::string& error);
}

#endif
