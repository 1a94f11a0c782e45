// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDeformationSimulation
 * @brief   Simulate a tet mesh under large deformation (paper section 10, figure 11).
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
 * MaterialParameters gives tissues by label, read from the cell array
 * MaterialArrayName (the mesher's `Material`): "2 stiffness=10
 * activation=0; 3 stiffness=0.1 activation=0" makes label 2 a tendon and
 * 3 a soft fat; other labels stay muscle (crystalmesh::Tissue).
 *
 * Scenarios (nodes within EndFraction x the length of each end along the
 * axis are the ends, held fixed in all three components):
 * - CONTRACTION: isometric contraction, both ends fixed, activation
 *   sin^2(pi t / Duration) (0 -> 1 -> 0);
 * - COMPRESSION: one end fixed, the other moved along the axis to
 *   CompressionStrain x the length (a smooth ramp over Duration);
 * - TWIST: one end fixed, the other rotated about the axis to TwistAngle.
 *
 * The solve is the physics compression's integrator (Core/Physics/Integrator.h:
 * central differences at TimeStepFraction of the stable step, implicit
 * damping by conjugate gradients): a damped, nearly quasi-static loading in
 * pseudo-time, StepsPerFrame steps between frames (more is closer to static).
 * Time on the outputs is the scenario time 0..Duration. The simulation is
 * crystalmesh::SimulateDeformation (Core/Physics/DeformationSimulation.h);
 * the defaults are crystalmesh::DeformationSettings (Core/Settings.h).
 *
 * Output port 0: a temporal vtkUnstructuredGrid, NumberOfFrames time steps;
 * each frame has the input's cells and arrays, the deformed points, the
 * point array `Displacement`, the cell array `FibreDirection` (rest) and the
 * vtkTetQuality arrays. Output port 1: a vtkTable, one row per frame: Time,
 * MaxAspectRatio, MinDihedralAngle, MaxDihedralAngle, InvertedTets,
 * RelativeMaxAspectChange (max aspect / frame 0's - 1, figure 11), Load
 * (activation or load, 0..1) and Energy. Output port 2: figure 11's series
 * for a line chart, on one scale: Time, MaxAspectChangePercent,
 * MinDihedralAngle and MaxDihedralAngle. The simulation runs once and is
 * cached: changing the time only picks another frame. An inverted tet does
 * not stop it (its volume term is clamped): it is counted in the table.
 */
#ifndef vtkDeformationSimulation_h
#define vtkDeformationSimulation_h

#include "CrystalMeshSimulationModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include "Settings.h" // for DeformationSettings

#include <memory>
#include <string>
#include <vector>

class vtkTable;

class CRYSTALMESHSIMULATION_EXPORT vtkDeformationSimulation : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkDeformationSimulation* New();
  vtkTypeMacro(vtkDeformationSimulation, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenarios
  {
    CONTRACTION = crystalmesh::DeformationSettings::CONTRACTION,
    COMPRESSION = crystalmesh::DeformationSettings::COMPRESSION,
    TWIST = crystalmesh::DeformationSettings::TWIST
  };

  ///@{
  /** The scenario (default CONTRACTION). */
  vtkCrystalMeshClampedSettingMacro(Scenario, int, Scenario, CONTRACTION, TWIST);
  void SetScenarioToContraction() { this->SetScenario(CONTRACTION); }
  void SetScenarioToCompression() { this->SetScenario(COMPRESSION); }
  void SetScenarioToTwist() { this->SetScenario(TWIST); }
  static const char* GetScenarioName(int scenario);
  ///@}

  ///@{
  /** Scenario time of the last frame (default 1) and frames including the rest state (default 21). */
  vtkCrystalMeshClampedSettingMacro(Duration, double, Duration, 1e-12, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(NumberOfFrames, int, Frames, 2, 100000);
  /**
   * Integrator steps between frames (default 40): at least; COMPRESSION and
   * TWIST take more when the moved end would otherwise travel more than 5%
   * of the shortest edge in a step (the output's field `StepsPerFrame` says
   * how many were taken).
   */
  vtkCrystalMeshClampedSettingMacro(StepsPerFrame, int, StepsPerFrame, 1, 1000000);
  ///@}

  ///@{
  /** COMPRESSION: strain along the axis at the end (default 0.2); TWIST: angle in degrees (default 90). */
  vtkCrystalMeshClampedSettingMacro(CompressionStrain, double, Strain, -0.99, 0.99);
  vtkCrystalMeshSettingMacro(TwistAngle, double, Angle);
  /** Held nodes: within this fraction of the length from each end along the axis (default 0.1). */
  vtkCrystalMeshClampedSettingMacro(EndFraction, double, EndFraction, 0.001, 0.49);
  ///@}

  ///@{
  /**
   * The fibre direction array (cell or point vectors; the default "None",
   * ParaView's no-array entry, and empty mean the principal axis) and the tendon marker cell array (default `Tendon`;
   * absent: no tendon).
   */
  vtkSetStringMacro(FibreArrayName);
  vtkGetStringMacro(FibreArrayName);
  vtkSetStringMacro(TendonArrayName);
  vtkGetStringMacro(TendonArrayName);
  ///@}

  ///@{
  /**
   * Tissues by material label: entries separated by ';', each a label and
   * `stiffness=S` (C1, C2, C3 times S, default 1) and `activation=A` (the
   * active stress times A, 0..1, default 1), e.g. "2 stiffness=10
   * activation=0" for a tendon. Empty (default): every cell is muscle (or
   * tendon by TendonArrayName). The labels are those of the cell array
   * MaterialArrayName (default `Material`); a listed label must be one of
   * them. Applied after the tendon marker, so a listed label wins.
   */
  vtkSetStringMacro(MaterialParameters);
  vtkGetStringMacro(MaterialParameters);
  vtkSetStringMacro(MaterialArrayName);
  vtkGetStringMacro(MaterialArrayName);
  ///@}

  ///@{
  /** Material (defaults: C1 1000, C2 0, K 1e5, C3 50, C4 10, sigma_max 1e4 Pa, optimal stretch 1, 1000 kg/m^3). */
  vtkCrystalMeshClampedSettingMacro(MatrixC1, double, Material.C1, 0, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(MatrixC2, double, Material.C2, 0, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(BulkModulus, double, Material.BulkModulus, 1e-12, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(FibreC3, double, Material.FibreC3, 0, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(FibreC4, double, Material.FibreC4, 0, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(MaxActiveStress, double, Material.MaxActiveStress, 0, VTK_DOUBLE_MAX);
  vtkCrystalMeshClampedSettingMacro(OptimalFibreStretch, double, Material.OptimalStretch, 0.01, 100);
  vtkCrystalMeshClampedSettingMacro(TendonStiffness, double, Material.TendonStiffness, 1e-6, 1e6);
  vtkCrystalMeshClampedSettingMacro(Density, double, Material.Density, 1e-12, VTK_DOUBLE_MAX);
  /** Damping x the shear-wave crossing time (default 1). */
  vtkCrystalMeshClampedSettingMacro(Damping, double, Material.Damping, 0, 1000);
  /** Of the stable explicit step (default 0.5). */
  vtkCrystalMeshClampedSettingMacro(TimeStepFraction, double, TimeStepFraction, 0.01, 1.0);
  ///@}

  /** The quality table (port 1) of the last run. */
  vtkTable* GetTable();

protected:
  vtkDeformationSimulation();
  ~vtkDeformationSimulation() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  crystalmesh::DeformationSettings Settings;
  char* FibreArrayName = nullptr;
  // FibreArrayName names an array (not empty, not "None").
  bool UsesFibreArray() const;
  char* TendonArrayName = nullptr;
  char* MaterialParameters = nullptr;
  char* MaterialArrayName = nullptr;

private:
  vtkDeformationSimulation(const vtkDeformationSimulation&) = delete;
  void operator=(const vtkDeformationSimulation&) = delete;

  // Each cell's tissue from the tendon marker and MaterialParameters
  // (empty: all muscle); false with `error` for a bad table.
  bool Tissues(vtkUnstructuredGrid* input, std::vector<crystalmesh::Tissue>& tissues,
    std::string& error) const;
  // Run the simulation on `input` into Run; false after an error.
  bool Simulate(vtkUnstructuredGrid* input);
  // The frame of the run for `time` (the first when not `timed`).
  void OutputFrame(double time, bool timed, vtkUnstructuredGrid* output);

  struct Cache;
  std::unique_ptr<Cache> Run;
};

#endif
