/**
 * @class   vtkCrystallineMesher
 * @brief   The whole pipeline in one filter: a shape in, a compressed tet mesh out.
 *
 * Input port 0: a level set (vtkImageData, signed distance negative inside,
 * chosen with SetInputArrayToProcess) or a closed surface (vtkPolyData,
 * turned into a level set by vtkSurfaceToSignedDistance with Voxels voxels
 * along its longest side). Input port 1 (optional): the surface a level set
 * was made from, so that compression fits it exactly (a surface on port 0 is
 * used for this by itself).
 *
 * Runs vtkBCCLatticeSource, vtkRedGreenRefiner (when Levels > 0),
 * vtkEnvelopedNodeSelector and vtkBoundaryCompressor, up to LastStage. The
 * output is the last stage's, with field data recording each stage:
 * `StageNames`, `StageSeconds`, `StageTets`, `StagePoints`,
 * `StageMaxAspectRatio`, `StageMinDihedralAngle`, `StageMaxDihedralAngle`.
 * Progress runs across all stages; GetProgressText() names the current one
 * and GetStageProgress() is its own fraction. Errors of a stage come out as
 * this filter's, prefixed with the stage name.
 */
#ifndef vtkCrystallineMesher_h
#define vtkCrystallineMesher_h

#include "CrystalMeshFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class CRYSTALMESHFILTERS_EXPORT vtkCrystallineMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrystallineMesher* New();
  vtkTypeMacro(vtkCrystallineMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Stages
  {
    LATTICE = 0,
    REFINE = 1,
    SELECT = 2,
    COMPRESS = 3
  };
  enum Criteria
  {
    INTERFACE = 0, // refine every tet the surface crosses, to Levels
    CURVATURE = 1  // only where the longest edge exceeds CurvatureFactor / (|k1| + |k2|)
  };

  ///@{
  /** Coarse cubes along the longest side of the shape (default 16; checked by the lattice stage). */
  vtkSetMacro(NumberOfCells, int);
  vtkGetMacro(NumberOfCells, int);
  ///@}

  ///@{
  /** Coarse cube size in world units; overrides NumberOfCells when not 0 (default 0). */
  vtkSetMacro(CellSize, double);
  vtkGetMacro(CellSize, double);
  ///@}

  ///@{
  /** Red-green refinement levels below the lattice (default 1). */
  vtkSetClampMacro(Levels, int, 0, 12);
  vtkGetMacro(Levels, int);
  ///@}

  ///@{
  /** Where to refine (default INTERFACE). */
  vtkSetClampMacro(RefinementCriterion, int, INTERFACE, CURVATURE);
  vtkGetMacro(RefinementCriterion, int);
  vtkSetMacro(CurvatureFactor, double);
  vtkGetMacro(CurvatureFactor, double);
  ///@}

  ///@{
  /** vtkEnvelopedNodeSelector's EnvelopeFraction (default 0.25). */
  vtkSetClampMacro(EnvelopeFraction, double, 0.0, 0.95);
  vtkGetMacro(EnvelopeFraction, double);
  ///@}

  ///@{
  /** vtkBoundaryCompressor's Method (default Optimization). */
  vtkSetMacro(CompressionMethod, int);
  vtkGetMacro(CompressionMethod, int);
  ///@}

  ///@{
  /**
   * vtkBoundaryCompressor's material and step limit for the physics-based
   * methods (defaults 1, 0.3, 0.3, 3000, as the compressor's).
   */
  vtkSetClampMacro(YoungsModulus, double, 1e-12, 1e12);
  vtkGetMacro(YoungsModulus, double);
  vtkSetClampMacro(PoissonRatio, double, 0.0, 0.49);
  vtkGetMacro(PoissonRatio, double);
  vtkSetClampMacro(Damping, double, 0.0, 1000.0);
  vtkGetMacro(Damping, double);
  vtkSetClampMacro(MaxSteps, int, 1, 1000000);
  vtkGetMacro(MaxSteps, int);
  ///@}

  ///@{
  /**
   * vtkBoundaryCompressor's MendAspectRatio for the Optimization method:
   * tets still above it after the polish get the best edge collapse or flip
   * (0 turns it off; default 4, as the compressor's).
   */
  vtkSetClampMacro(MendAspectRatio, double, 0.0, 1000.0);
  vtkGetMacro(MendAspectRatio, double);
  ///@}

  ///@{
  /** vtkBoundaryCompressor's sweep counts (default 5 partial, 8 full). */
  vtkSetClampMacro(PartialSweeps, int, 0, 1000);
  vtkGetMacro(PartialSweeps, int);
  vtkSetClampMacro(FullSweeps, int, 1, 1000);
  vtkGetMacro(FullSweeps, int);
  ///@}

  ///@{
  /** Level-set voxels along the longest side of a surface input; 0 = AutomaticVoxels(). */
  vtkSetClampMacro(Voxels, int, 0, 4096);
  vtkGetMacro(Voxels, int);
  ///@}

  ///@{
  /** The last stage to run (default COMPRESS). */
  vtkSetClampMacro(LastStage, int, LATTICE, COMPRESS);
  vtkGetMacro(LastStage, int);
  ///@}

  /** The fraction done of the stage now running (its name is GetProgressText()). */
  double GetStageProgress() const { return this->StageProgress; }

  /**
   * Voxels along the longest side for a surface's level set: 2 per finest
   * lattice cube, between 64 and 384 (the CLI's default too).
   */
  static int AutomaticVoxels(int numberOfCells, int levels);

  /** Connect the surface a level set was made from (port 1, optional). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkCrystallineMesher();
  ~vtkCrystallineMesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfCells = 16;
  double CellSize = 0;
  int Levels = 1;
  int RefinementCriterion = INTERFACE;
  double CurvatureFactor = 1.0;
  double EnvelopeFraction = 0.25;
  int CompressionMethod = 0;
  double YoungsModulus = 1;
  double PoissonRatio = 0.3;
  double Damping = 0.3;
  int MaxSteps = 3000;
  double MendAspectRatio = 4.0;
  int PartialSweeps = 5;
  int FullSweeps = 8;
  int Voxels = 0;
  int LastStage = COMPRESS;
  double StageProgress = 0;

private:
  vtkCrystallineMesher(const vtkCrystallineMesher&) = delete;
  void operator=(const vtkCrystallineMesher&) = delete;
};

#endif
