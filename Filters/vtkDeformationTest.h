/**
 * @class   vtkDeformationTest
 * @brief   Test a tet mesh under large deformation (paper section 10, figure 11).
 *
 * Input: a tetrahedral vtkUnstructuredGrid. The mesh becomes a body of a
 * nonlinear, transversely isotropic, quasi-incompressible hyperelastic
 * material after Weiss et al. 1996: a volume term (K/2)(ln J)^2, a
 * Mooney-Rivlin matrix C1 (I1~ - 3) + C2 (I2~ - 3) on the isochoric
 * invariants, and a fibre term whose fibre stress is the passive
 * C3 (exp(C4 (l - 1)) - 1) (fibre stretch l > 1) plus the active
 * activation x MaxActiveStress x fL(l / OptimalFibreStretch), fL the standard
 * force-length curve. Fibres follow the cell (or point) vector array
 * FibreArrayName, or by default the mesh's principal axis (PCA of its
 * points). Cells whose TendonArrayName value is non-zero are tendon: never
 * active, matrix and passive fibre TendonStiffness times stiffer.
 *
 * Scenarios (nodes within EndFraction x the length of each end along the
 * axis are the ends, held fixed in all three components):
 * - CONTRACTION: isometric contraction, both ends fixed, activation
 *   sin^2(pi t / Duration) (0 -> 1 -> 0);
 * - COMPRESSION: one end fixed, the other moved along the axis to
 *   CompressionStrain x the length (a smooth ramp over Duration);
 * - TWIST: one end fixed, the other rotated about the axis to TwistAngle.
 *
 * The solve is the physics compression's integrator (vtkCrystalMeshPhysics:
 * central differences at TimeStepFraction of the stable step, implicit
 * damping by conjugate gradients): a damped, nearly quasi-static loading in
 * pseudo-time, StepsPerFrame steps between frames (more is closer to static).
 * Time on the outputs is the scenario time 0..Duration.
 *
 * Output port 0: a temporal vtkUnstructuredGrid, NumberOfFrames time steps;
 * each frame has the input's cells and arrays, the deformed points, the
 * point array `Displacement`, the cell array `FibreDirection` (rest) and the
 * vtkTetQuality arrays. Output port 1: a vtkTable, one row per frame: Time,
 * MaxAspectRatio, MinDihedralAngle, MaxDihedralAngle, InvertedTets,
 * RelativeMaxAspectChange (max aspect / frame 0's - 1, figure 11), Load
 * (activation or load, 0..1) and Energy. The simulation runs once and is
 * cached: changing the time only picks another frame. An inverted tet does
 * not stop it (its volume term is clamped): it is counted in the table.
 */
#ifndef vtkDeformationTest_h
#define vtkDeformationTest_h

#include "CrystalMeshFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory>

class vtkTable;

class CRYSTALMESHFILTERS_EXPORT vtkDeformationTest : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDeformationTest* New();
  vtkTypeMacro(vtkDeformationTest, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenarios
  {
    CONTRACTION = 0,
    COMPRESSION = 1,
    TWIST = 2
  };

  ///@{
  /** The scenario (default CONTRACTION). */
  vtkSetClampMacro(Scenario, int, CONTRACTION, TWIST);
  vtkGetMacro(Scenario, int);
  void SetScenarioToContraction() { this->SetScenario(CONTRACTION); }
  void SetScenarioToCompression() { this->SetScenario(COMPRESSION); }
  void SetScenarioToTwist() { this->SetScenario(TWIST); }
  static const char* GetScenarioName(int scenario);
  ///@}

  ///@{
  /** Scenario time of the last frame (default 1) and frames including the rest state (default 21). */
  vtkSetClampMacro(Duration, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(Duration, double);
  vtkSetClampMacro(NumberOfFrames, int, 2, 100000);
  vtkGetMacro(NumberOfFrames, int);
  /**
   * Integrator steps between frames (default 40): at least; COMPRESSION and
   * TWIST take more when the moved end would otherwise travel more than 5%
   * of the shortest edge in a step (the output's field `StepsPerFrame` says
   * how many were taken).
   */
  vtkSetClampMacro(StepsPerFrame, int, 1, 1000000);
  vtkGetMacro(StepsPerFrame, int);
  ///@}

  ///@{
  /** COMPRESSION: strain along the axis at the end (default 0.2); TWIST: angle in degrees (default 90). */
  vtkSetClampMacro(CompressionStrain, double, -0.99, 0.99);
  vtkGetMacro(CompressionStrain, double);
  vtkSetMacro(TwistAngle, double);
  vtkGetMacro(TwistAngle, double);
  /** Held nodes: within this fraction of the length from each end along the axis (default 0.1). */
  vtkSetClampMacro(EndFraction, double, 0.001, 0.49);
  vtkGetMacro(EndFraction, double);
  ///@}

  ///@{
  /**
   * The fibre direction array (cell or point vectors; default none: the
   * principal axis) and the tendon marker cell array (default `Tendon`;
   * absent: no tendon).
   */
  vtkSetStringMacro(FibreArrayName);
  vtkGetStringMacro(FibreArrayName);
  vtkSetStringMacro(TendonArrayName);
  vtkGetStringMacro(TendonArrayName);
  ///@}

  ///@{
  /** Material (defaults: C1 1000, C2 0, K 1e5, C3 50, C4 10, sigma_max 1e4 Pa, optimal stretch 1, 1000 kg/m^3). */
  vtkSetClampMacro(MatrixC1, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(MatrixC1, double);
  vtkSetClampMacro(MatrixC2, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(MatrixC2, double);
  vtkSetClampMacro(BulkModulus, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(BulkModulus, double);
  vtkSetClampMacro(FibreC3, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(FibreC3, double);
  vtkSetClampMacro(FibreC4, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(FibreC4, double);
  vtkSetClampMacro(MaxActiveStress, double, 0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxActiveStress, double);
  vtkSetClampMacro(OptimalFibreStretch, double, 0.01, 100);
  vtkGetMacro(OptimalFibreStretch, double);
  vtkSetClampMacro(TendonStiffness, double, 1e-6, 1e6);
  vtkGetMacro(TendonStiffness, double);
  vtkSetClampMacro(Density, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(Density, double);
  /** Damping x the shear-wave crossing time (default 1). */
  vtkSetClampMacro(Damping, double, 0, 1000);
  vtkGetMacro(Damping, double);
  /** Of the stable explicit step (default 0.5). */
  vtkSetClampMacro(TimeStepFraction, double, 0.01, 1.0);
  vtkGetMacro(TimeStepFraction, double);
  ///@}

  /** The quality table (port 1) of the last run. */
  vtkTable* GetTable();

protected:
  vtkDeformationTest();
  ~vtkDeformationTest() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scenario = CONTRACTION;
  double Duration = 1;
  int NumberOfFrames = 21;
  int StepsPerFrame = 40;
  double CompressionStrain = 0.2;
  double TwistAngle = 90;
  double EndFraction = 0.1;
  char* FibreArrayName = nullptr;
  char* TendonArrayName = nullptr;
  double MatrixC1 = 1000;
  double MatrixC2 = 0;
  double BulkModulus = 1e5;
  double FibreC3 = 50;
  double FibreC4 = 10;
  double MaxActiveStress = 1e4;
  double OptimalFibreStretch = 1;
  double TendonStiffness = 10;
  double Density = 1000;
  double Damping = 1;
  double TimeStepFraction = 0.5;

private:
  vtkDeformationTest(const vtkDeformationTest&) = delete;
  void operator=(const vtkDeformationTest&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Run;
};

#endif
