// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBoundaryCompressor
 * @brief   Stage 4: compress the candidate mesh onto the zero isocontour.
 *
 * Input port 0: the candidate mesh (vtkEnvelopedNodeSelector's output).
 * Input port 1: the level set image (signed distance chosen with
 * SetInputArrayToProcess on port 1). Input port 2 (optional): the closed
 * surface the level set was made from; when connected, the boundary lands on
 * its closest points, which removes the level set's voxel error. Output: the same tets with their nodes
 * moved so that the boundary nodes lie on phi = 0, with the quality arrays of
 * vtkTetQuality recomputed and `SignedDistance` re-sampled.
 *
 * Method Optimization (paper section 8): for PartialSweeps sweeps the
 * boundary nodes move PartialFraction of phi along the mean normal of their
 * boundary triangles, then for FullSweeps sweeps the whole way (landing on
 * phi = 0). After each move every node whose tets are not well above the
 * current worst (SkipFraction) is optimized by a pattern search on
 * min a/L + cos(theta_M)/4 over its tets (plus a_t/L_t + 1/psi_M over its
 * boundary triangles for boundary nodes, which move only along the level
 * set). Nodes are swept from the boundary inward, then back; PolishSweeps
 * then work on the worst tets' neighbourhoods for the best aspect ratio. No move ever
 * inverts a tet. Sweeps run in parallel over independent node sets, so the
 * result does not depend on the number of threads.
 *
 * Methods MassSpring and FiniteElement (paper section 7): the candidate
 * mesh becomes a deformable body at rest in its own shape, made of
 * mass-springs (an edge spring per edge, four altitude springs per tet) or
 * of linear St. Venant-Kirchhoff finite elements. Its boundary is pulled onto
 * the shape by forces along the normals, then by velocities, integrated by
 * central differences with implicit damping (conjugate gradients), each
 * altitude's strain limited to 50% and its change to 10% per step. The
 * output's `CompressionStop` is `fit` when the boundary fits and the mesh
 * has settled, `step limit` when MaxSteps ran out first; `TimeStep`,
 * `ForceSteps`, `MeanCGIterations` and `LimitedAltitudes` describe the run.
 *
 * Field data added: `CompressionMethod`, `CompressionSweeps`,
 * `OptimizedNodeFraction` (mean per sweep), `FinestEdge` (the input's
 * shortest edge), `BoundaryDistanceMax` (max |phi| at a boundary node, world
 * units; the distance to the surface when port 2 is connected) and `BoundaryFits` (1 when that is within FitTolerance x FinestEdge; a warning says when it is over twice that).
 * A warning also says when a tet is left nearly flat (a dihedral angle
 * below 5 degrees), as where the selection left a fault.
 *
 * The methods are crystalmesh::Compress (Core/Compression/Compress.h); the
 * defaults are crystalmesh::CompressionSettings (Core/Settings.h).
 */
#ifndef vtkBoundaryCompressor_h
#define vtkBoundaryCompressor_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkMeshStageAlgorithm.h"

#include "Compression/CompressionReport.h" // for AddFigures
#include "Settings.h"                       // for CompressionSettings

class CRYSTALMESHFILTERS_EXPORT vtkBoundaryCompressor : public vtkMeshStageAlgorithm
{
public:
  static vtkBoundaryCompressor* New();
  vtkTypeMacro(vtkBoundaryCompressor, vtkMeshStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    OPTIMIZATION = crystalmesh::CompressionSettings::OPTIMIZATION,
    NONE = crystalmesh::CompressionSettings::NONE, // the candidate mesh as it is (quality arrays only)
    MASS_SPRING = crystalmesh::CompressionSettings::MASS_SPRING,      // paper 7.1
    FINITE_ELEMENT = crystalmesh::CompressionSettings::FINITE_ELEMENT // paper 7.2
  };

  ///@{
  /** Compression method (default OPTIMIZATION). */
  vtkCrystalMeshClampedSettingMacro(Method, int, Method, OPTIMIZATION, FINITE_ELEMENT);
  void SetMethodToOptimization() { this->SetMethod(OPTIMIZATION); }
  void SetMethodToNone() { this->SetMethod(NONE); }
  void SetMethodToMassSpring() { this->SetMethod(MASS_SPRING); }
  void SetMethodToFiniteElement() { this->SetMethod(FINITE_ELEMENT); }
  /** The method's name as the output's CompressionMethod field says it. */
  static const char* GetMethodName(int method);

  /** All the settings at once. */
  VTK_WRAPEXCLUDE void SetSettings(const crystalmesh::CompressionSettings& settings)
  {
    this->Settings = settings;
    this->Modified();
  }
  ///@}

  ///@{
  /** Sweeps that move the boundary PartialFraction of phi (default 5, 1/3). */
  vtkCrystalMeshClampedSettingMacro(PartialSweeps, int, Optimization.PartialSweeps, 0, 1000);
  vtkCrystalMeshClampedSettingMacro(PartialFraction, double, Optimization.PartialFraction, 0.01, 1.0);
  ///@}

  ///@{
  /** Sweeps that move the boundary the full phi (default 8; at least 1). */
  vtkCrystalMeshClampedSettingMacro(FullSweeps, int, Optimization.FullSweeps, 1, 1000);
  ///@}

  ///@{
  /**
   * Optimize only nodes whose worst tet is below worst + SkipFraction x
   * (BCC quality - worst); 1 optimizes every node (default 0.5).
   */
  vtkCrystalMeshClampedSettingMacro(SkipFraction, double, Optimization.SkipFraction, 0.0, 1.0);
  ///@}

  ///@{
  /**
   * Weight of a term that penalizes large dihedral angles (minus the cosine
   * of the smallest angle between face normals), added to the paper's
   * metric; 0 is the paper's metric (default 0.25).
   */
  vtkCrystalMeshClampedSettingMacro(CapWeight, double, Optimization.CapWeight, 0.0, 10.0);
  ///@}

  ///@{
  /**
   * Sharpness p of the soft minimum -log(sum exp(-p q)) / p that a node
   * maximizes over its tets' metrics q. The plain minimum (0, the paper's)
   * has ridges where two tets are equally bad, on which a pattern search
   * stalls; the soft minimum climbs them (default 20).
   */
  vtkCrystalMeshClampedSettingMacro(SoftMinSharpness, double, Optimization.SoftMinSharpness, 0.0, 1000.0);
  ///@}

  ///@{
  /**
   * Polish sweeps after the full ones: the nodes of the tets below
   * PolishQuality and their neighbours, searched with twice the directions
   * for the best shape quality, which scores short altitudes, uneven edges
   * and both dihedral extremes (1 for the lattice's tet, 0 for a flat one;
   * see Core/Compression/QualityMetric.h). Default 4 sweeps, below 0.45
   * (0: the worst quarter of the quality range). The polish and the mend
   * leave alone the tets still as good as in the candidate mesh.
   */
  vtkCrystalMeshClampedSettingMacro(PolishSweeps, int, Optimization.PolishSweeps, 0, 100);
  vtkCrystalMeshClampedSettingMacro(PolishQuality, double, Optimization.PolishQuality, 0.0, 1.0);
  ///@}

  ///@{
  /**
   * After the polish, mend each tet whose shape quality is still below
   * MendQuality by the best local change that raises the worst shape
   * quality around it: an edge collapse (where a thin or sharp part crowds
   * two nodes together), a 2-3 flip, or the removal of an edge with up to 7
   * tets (3-2 and 4-4 flips and their larger kin; on the boundary, a flip of
   * the boundary triangles that keeps to the shape). Every change keeps the
   * selection's rules (manifold boundary on the shape, no tet with four
   * boundary nodes, no interior edge joining two boundary nodes); polish
   * sweeps around the new tets follow each of up to 4 rounds. 0 turns it
   * off (default 0.5). The output's
   * `MendCollapses` and `MendFlips` fields count the changes; point and cell
   * arrays of the input follow their nodes and tets.
   */
  vtkCrystalMeshClampedSettingMacro(MendQuality, double, Optimization.MendQuality, 0.0, 1.0);
  ///@}

  ///@{
  /**
   * Then, when the shape is the level set's zero (no Surface input, or a
   * surface the winding number signed), the nodes of tets still below
   * MendQuality are searched again with the boundary free to stand off
   * the shape by up to this many finest lattice edges, where that improves
   * them: where the shape has features finer than the lattice (a sharp
   * concave crease where parts meet, a slit), a boundary pinned to it can
   * only squash its tets, and the level set is itself only as exact as its
   * voxels. A node the fit left farther off (the fit's warning says how
   * far) may keep its distance, but not go farther, so its tets improve too.
   * A Surface input is always fitted exactly. 0 keeps every boundary
   * node on the shape (default 0.5). The fit figures say how far the
   * boundary ended from the shape.
   */
  vtkCrystalMeshClampedSettingMacro(RelaxDistance, double, Optimization.RelaxDistance, 0.0, 10.0);
  ///@}

  ///@{
  /** Most accepted pattern-search moves per node and sweep (default 30). */
  vtkCrystalMeshClampedSettingMacro(MaxMovesPerNode, int, Optimization.MaxMovesPerNode, 1, 1000);
  ///@}

  ///@{
  /** The boundary fits when max |phi| at its nodes is within this fraction of the finest edge (default 0.05). */
  vtkCrystalMeshClampedSettingMacro(FitTolerance, double, FitTolerance, 0.0, 1.0);
  ///@}

  ///@{
  /**
   * The material of the physics-based methods (MassSpring, FiniteElement),
   * at rest in the candidate mesh's shape: Young's modulus, Poisson ratio
   * (FiniteElement's Lame coefficients come from these; the springs use the
   * wave speed sqrt(E / density)) and density (defaults 1, 0.3, 1: only
   * their ratios matter to the mesh, as time is counted in steps).
   */
  vtkCrystalMeshClampedSettingMacro(YoungsModulus, double, Physics.Material.YoungsModulus, 1e-12, 1e12);
  vtkCrystalMeshClampedSettingMacro(PoissonRatio, double, Physics.Material.PoissonRatio, 0.0, 0.49);
  vtkCrystalMeshClampedSettingMacro(Density, double, Physics.Material.Density, 1e-12, 1e12);
  ///@}

  ///@{
  /**
   * Damping, proportional to stiffness, as a multiple of the time sound
   * takes to cross the body: 1 damps the slowest mode about critically
   * (default 0.3). It is integrated implicitly, so any value is stable;
   * more damping costs conjugate-gradient iterations per step.
   */
  vtkCrystalMeshClampedSettingMacro(Damping, double, Physics.Material.Damping, 0.0, 1000.0);
  ///@}

  ///@{
  /** Time step as a fraction of the largest stable explicit one (default 0.5). */
  vtkCrystalMeshClampedSettingMacro(TimeStepFraction, double, Physics.TimeStepFraction, 0.01, 1.0);
  ///@}

  ///@{
  /**
   * Force boundary conditions first: each boundary node is pulled along its
   * normal by ForceStiffness x E x its boundary area x its distance / its
   * edge length, for at most ForceSteps steps (default 1, 200; fewer when
   * the boundary stops approaching). Then velocity conditions close
   * VelocityRate of the remaining distance per step (default 0.1) until the
   * boundary fits (FitTolerance) and the mesh has settled, or MaxSteps
   * (default 3000) have run; the output's `CompressionStop` says which.
   */
  vtkCrystalMeshClampedSettingMacro(ForceStiffness, double, Physics.ForceStiffness, 0.0, 100.0);
  vtkCrystalMeshClampedSettingMacro(ForceSteps, int, Physics.ForceSteps, 0, 1000000);
  vtkCrystalMeshClampedSettingMacro(VelocityRate, double, Physics.VelocityRate, 0.001, 1.0);
  vtkCrystalMeshClampedSettingMacro(MaxSteps, int, Physics.MaxSteps, 1, 1000000);
  ///@}

  ///@{
  /**
   * After MassSpring or FiniteElement, the Optimization method's polish,
   * mend and relax on the tets still below MendQuality (default on): the
   * physics stops where its forces balance, which can leave a few tets
   * worse than the optimizer's. Off keeps the pure physics result.
   */
  vtkCrystalMeshSettingMacro(FinalPolish, bool, Physics.FinalPolish);
  vtkBooleanMacro(FinalPolish, bool);
  ///@}

  /** Connect the surface the level set was made from (port 2, optional). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkBoundaryCompressor();
  ~vtkBoundaryCompressor() override = default;

  bool CheckMesh(vtkUnstructuredGrid* input, std::string& error) override;
  bool Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
    vtkInformationVector** inputVector, vtkUnstructuredGrid* output) override;

  crystalmesh::CompressionSettings Settings;

private:
  // Several materials: each tet's index in Materials; false after a vtkErrorMacro.
  bool ReadMaterials(vtkUnstructuredGrid* input, std::vector<int>& material);
  // The output's field data: the method, its figures, and warnings.
  void AddFigures(const crystalmesh::CompressionReport& report,
    const crystalmesh::PhysicsReport& physics, double finestEdge, vtkUnstructuredGrid* output);

  vtkBoundaryCompressor(const vtkBoundaryCompressor&) = delete;
  void operator=(const vtkBoundaryCompressor&) = delete;
};

#endif
