// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCrystallineMesher
 * @brief   The whole pipeline in one filter: a shape in, a compressed tet mesh out.
 *
 * Input port 0: a level set (vtkImageData, signed distance negative inside,
 * chosen with SetInputArrayToProcess), a label image, a surface (vtkPolyData,
 * turned into a level set by vtkSurfaceToSignedDistance with Voxels voxels
 * along its longest side) or a multiblock of surfaces (one material each,
 * as vtkSurfaceToSignedDistance makes them). Input port 1 (optional): the surface a level set
 * was made from, so that compression fits it exactly (a surface on port 0 is
 * used for this by itself).
 *
 * Runs vtkBCCLatticeSource, vtkRedGreenRefiner (when Levels > 0),
 * vtkEnvelopedNodeSelector and vtkBoundaryCompressor, up to LastStage. The
 * output is the last stage's, with field data recording each stage:
 * `StageNames`, `StageSeconds`, `StageTets`, `StagePoints`,
 * `StageMaxAspectRatio`, `StageMinDihedralAngle`, `StageMaxDihedralAngle`.
 * Output port 1: the mesh's quality at a glance, a vtkTable of Figure and
 * Value rows (vtkTetQuality::SummaryTable). Progress runs across all stages; GetProgressText() names the current one
 * and GetStageProgress() is its own fraction. Errors of a stage come out as
 * this filter's, prefixed with the stage name. The defaults are
 * crystalmesh::MesherSettings (Core/Settings.h), which holds each stage's.
 *
 * Asked for piece p of N (pvbatch or pvserver under MPI, or UpdatePiece), it
 * reads its whole input, meshes the whole shape and outputs piece p of it
 * (crystalmesh::ExtractPiece: the tets of one block of a recursive bisection,
 * with point and cell `GlobalIds`, `vtkGhostType` marking the points
 * another piece owns, and the ghost levels asked for as ghost cells), so
 * that the pieces together are the serial mesh, bit
 * for bit. When the N pieces are asked of N processes (VTK's global
 * controller), the processes divide the compression's sweeps
 * (crystalmesh::ProcessDivision); every other stage runs whole on each: see
 * Documentation/parallel.md for what is divided and what is not yet.
 */
#ifndef vtkCrystallineMesher_h
#define vtkCrystallineMesher_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include "Settings.h" // for MesherSettings

#include <algorithm> // for std::copy

class CRYSTALMESHFILTERS_EXPORT vtkCrystallineMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrystallineMesher* New();
  vtkTypeMacro(vtkCrystallineMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Stages
  {
    LATTICE = crystalmesh::MesherSettings::LATTICE,
    REFINE = crystalmesh::MesherSettings::REFINE,
    SELECT = crystalmesh::MesherSettings::SELECT,
    COMPRESS = crystalmesh::MesherSettings::COMPRESS
  };
  enum Criteria
  {
    INTERFACE = crystalmesh::MesherSettings::INTERFACE, // refine every tet the surface crosses, to Levels
    CURVATURE = crystalmesh::MesherSettings::CURVATURE  // only where the longest edge exceeds CurvatureFactor / (|k1| + |k2|)
  };

  ///@{
  /** Coarse cubes along the longest side of the shape (default 16; checked by the lattice stage). */
  vtkCrystalMeshSettingMacro(NumberOfCells, int, Lattice.NumberOfCells);
  ///@}

  ///@{
  /** Coarse cube size in world units; overrides NumberOfCells when not 0 (default 0). */
  vtkCrystalMeshSettingMacro(CellSize, double, Lattice.CellSize);
  ///@}

  ///@{
  /** Red-green refinement levels below the lattice (default 1). */
  vtkCrystalMeshClampedSettingMacro(Levels, int, Levels, 0, 12);
  ///@}

  ///@{
  /** Where to refine (default INTERFACE). */
  vtkCrystalMeshClampedSettingMacro(RefinementCriterion, int, RefinementCriterion, INTERFACE, CURVATURE);
  vtkCrystalMeshSettingMacro(CurvatureFactor, double, CurvatureFactor);
  ///@}

  ///@{
  /** vtkEnvelopedNodeSelector's EnvelopeFraction (default 0.25). */
  vtkCrystalMeshClampedSettingMacro(EnvelopeFraction, double, Selection.EnvelopeFraction, 0.0, 0.95);
  ///@}

  ///@{
  /** vtkBoundaryCompressor's Method (default Optimization). */
  vtkCrystalMeshSettingMacro(CompressionMethod, int, Compression.Method);
  ///@}

  ///@{
  /**
   * vtkBoundaryCompressor's material and step limit for the physics-based
   * methods (defaults 1, 0.3, 0.3, 3000, as the compressor's).
   */
  vtkCrystalMeshClampedSettingMacro(YoungsModulus, double, Compression.Physics.Material.YoungsModulus, 1e-12, 1e12);
  vtkCrystalMeshClampedSettingMacro(PoissonRatio, double, Compression.Physics.Material.PoissonRatio, 0.0, 0.49);
  vtkCrystalMeshClampedSettingMacro(Damping, double, Compression.Physics.Material.Damping, 0.0, 1000.0);
  vtkCrystalMeshClampedSettingMacro(MaxSteps, int, Compression.Physics.MaxSteps, 1, 1000000);
  /** vtkBoundaryCompressor's FinalPolish after the physics-based methods (default on). */
  vtkCrystalMeshSettingMacro(FinalPolish, bool, Compression.Physics.FinalPolish);
  vtkBooleanMacro(FinalPolish, bool);
  ///@}

  ///@{
  /**
   * vtkBoundaryCompressor's MendQuality for the Optimization method: tets
   * still below this shape quality after the polish get the best edge
   * collapse, flip or edge removal (0 turns it off; default 0.5, as the
   * compressor's); its PolishQuality: the polish searches around the tets
   * below it (default 0.45).
   */
  vtkCrystalMeshClampedSettingMacro(MendQuality, double, Compression.Optimization.MendQuality, 0.0, 1.0);
  vtkCrystalMeshClampedSettingMacro(PolishQuality, double, Compression.Optimization.PolishQuality, 0.0, 1.0);
  /**
   * vtkBoundaryCompressor's RelaxDistance: how many finest edges the boundary
   * of tets still below MendQuality may stand off the shape to improve
   * them (0: never; default 0.5).
   */
  vtkCrystalMeshClampedSettingMacro(RelaxDistance, double, Compression.Optimization.RelaxDistance, 0.0, 10.0);
  ///@}

  ///@{
  /** vtkBoundaryCompressor's sweep counts (default 5 partial, 8 full). */
  vtkCrystalMeshClampedSettingMacro(PartialSweeps, int, Compression.Optimization.PartialSweeps, 0, 1000);
  vtkCrystalMeshClampedSettingMacro(FullSweeps, int, Compression.Optimization.FullSweeps, 1, 1000);
  ///@}

  ///@{
  /** Level-set voxels along the longest side of a surface input; 0 = AutomaticVoxels(). */
  vtkCrystalMeshClampedSettingMacro(Voxels, int, Voxels, 0, 4096);
  ///@}

  ///@{
  /**
   * Bytes the whole run may hold at its peak (0, the default: 80% of physical
   * memory). Every stage gets it as its own limit, and after the lattice (and
   * the refinement) the mesher refuses a mesh whose selection and compression
   * would not fit, naming the NumberOfCells or Levels that would.
   */
  vtkCrystalMeshClampedSettingMacro(MemoryLimit, double, MemoryLimit, 0.0, 1e18);
  ///@}

  ///@{
  /** The last stage to run (default COMPRESS). */
  vtkCrystalMeshClampedSettingMacro(LastStage, int, LastStage, LATTICE, COMPRESS);
  ///@}

  /** The fraction done of the stage now running (its name is GetProgressText()). */
  double GetStageProgress() const { return this->StageProgress; }

  /**
   * Voxels along the longest side for a surface's level set: 2 per finest
   * lattice cube, between 64 and 384 (the CLI's default too).
   */
  static int AutomaticVoxels(int numberOfCells, int levels);

  /**
   * For the CLI, which makes the level set itself: the inputs (level-set
   * image and surface) are in the scale-free frame with this centre and size
   * (crystalmesh::SurfaceFrame), so a CellSize is taken into it and the mesh
   * comes out in world units. A size of 0 (the default): a surface on port 0
   * is put in its own frame here, and an image is in world units.
   */
  VTK_WRAPEXCLUDE void SetInputFrame(const double center[3], double size)
  {
    std::copy(center, center + 3, this->InputFrameCenter);
    this->InputFrameSize = size;
    this->Modified();
  }

  /** Connect the surface a level set was made from (port 1, optional). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /** All the settings at once (the command line sets them so). */
  VTK_WRAPEXCLUDE void SetSettings(const crystalmesh::MesherSettings& settings)
  {
    this->Settings = settings;
    this->Modified();
  }
  VTK_WRAPEXCLUDE const crystalmesh::MesherSettings& GetSettings() const { return this->Settings; }

protected:
  vtkCrystallineMesher();
  ~vtkCrystallineMesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  crystalmesh::MesherSettings Settings;
  double StageProgress = 0;
  double InputFrameCenter[3] = { 0, 0, 0 };
  double InputFrameSize = 0;

private:
  struct Run; // one RequestData's stages, progress and records
  vtkCrystallineMesher(const vtkCrystallineMesher&) = delete;
  void operator=(const vtkCrystallineMesher&) = delete;
};

#endif
