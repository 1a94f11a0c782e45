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
 * units; the distance to the surface when port 2 is connected) and `BoundaryFits` (1 when that is within FitTolerance x FinestEdge).
 */
#ifndef vtkBoundaryCompressor_h
#define vtkBoundaryCompressor_h

#include "CrystalMeshFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class CRYSTALMESHFILTERS_EXPORT vtkBoundaryCompressor : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBoundaryCompressor* New();
  vtkTypeMacro(vtkBoundaryCompressor, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    OPTIMIZATION = 0,
    NONE = 1,          // leave the candidate mesh as it is (quality arrays only)
    MASS_SPRING = 2,   // paper 7.1
    FINITE_ELEMENT = 3 // paper 7.2
  };

  ///@{
  /** Compression method (default OPTIMIZATION). */
  vtkSetClampMacro(Method, int, OPTIMIZATION, FINITE_ELEMENT);
  vtkGetMacro(Method, int);
  void SetMethodToOptimization() { this->SetMethod(OPTIMIZATION); }
  void SetMethodToNone() { this->SetMethod(NONE); }
  void SetMethodToMassSpring() { this->SetMethod(MASS_SPRING); }
  void SetMethodToFiniteElement() { this->SetMethod(FINITE_ELEMENT); }
  /** The method's name as the output's CompressionMethod field says it. */
  static const char* GetMethodName(int method);
  ///@}

  ///@{
  /** Sweeps that move the boundary PartialFraction of phi (default 5, 1/3). */
  vtkSetClampMacro(PartialSweeps, int, 0, 1000);
  vtkGetMacro(PartialSweeps, int);
  vtkSetClampMacro(PartialFraction, double, 0.01, 1.0);
  vtkGetMacro(PartialFraction, double);
  ///@}

  ///@{
  /** Sweeps that move the boundary the full phi (default 8; at least 1). */
  vtkSetClampMacro(FullSweeps, int, 1, 1000);
  vtkGetMacro(FullSweeps, int);
  ///@}

  ///@{
  /**
   * Optimize only nodes whose worst tet is below worst + SkipFraction x
   * (BCC quality - worst); 1 optimizes every node (default 0.5).
   */
  vtkSetClampMacro(SkipFraction, double, 0.0, 1.0);
  vtkGetMacro(SkipFraction, double);
  ///@}

  ///@{
  /**
   * Weight of a term that penalizes large dihedral angles (minus the cosine
   * of the smallest angle between face normals), added to the paper's
   * metric; 0 is the paper's metric (default 0.25).
   */
  vtkSetClampMacro(CapWeight, double, 0.0, 10.0);
  vtkGetMacro(CapWeight, double);
  ///@}

  ///@{
  /**
   * Sharpness p of the soft minimum -log(sum exp(-p q)) / p that a node
   * maximizes over its tets' metrics q. The plain minimum (0, the paper's)
   * has ridges where two tets are equally bad, on which a pattern search
   * stalls; the soft minimum climbs them (default 20).
   */
  vtkSetClampMacro(SoftMinSharpness, double, 0.0, 1000.0);
  vtkGetMacro(SoftMinSharpness, double);
  ///@}

  ///@{
  /**
   * Polish sweeps after the full ones: the nodes of the worst tets and their
   * neighbours, searched with twice the directions for the largest a/L (the
   * inverse aspect ratio) while dihedral angles stay within
   * PolishDihedralRange degrees (default 4 sweeps, 20 to 133).
   */
  vtkSetClampMacro(PolishSweeps, int, 0, 100);
  vtkGetMacro(PolishSweeps, int);
  vtkSetVector2Macro(PolishDihedralRange, double);
  vtkGetVector2Macro(PolishDihedralRange, double);
  ///@}

  ///@{
  /**
   * After the polish, mend each tet whose aspect ratio is still above
   * MendAspectRatio by the best local change that raises the worst quality
   * around it: an edge collapse (where a thin or sharp part crowds two nodes
   * together), or a 2-3 or 3-2 flip (where a node is squeezed under a long
   * edge). Every change keeps the selection's rules (manifold boundary on
   * the shape, no tet with four boundary nodes, no interior edge joining two
   * boundary nodes); polish sweeps follow each of up to 4 rounds. 0 turns it
   * off (default 4). The output's `MendCollapses` and `MendFlips` fields
   * count the changes; point and cell arrays of the input follow their
   * nodes and tets.
   */
  vtkSetClampMacro(MendAspectRatio, double, 0.0, 1000.0);
  vtkGetMacro(MendAspectRatio, double);
  ///@}

  ///@{
  /** Most accepted pattern-search moves per node and sweep (default 30). */
  vtkSetClampMacro(MaxMovesPerNode, int, 1, 1000);
  vtkGetMacro(MaxMovesPerNode, int);
  ///@}

  ///@{
  /** The boundary fits when max |phi| at its nodes is within this fraction of the finest edge (default 0.05). */
  vtkSetClampMacro(FitTolerance, double, 0.0, 1.0);
  vtkGetMacro(FitTolerance, double);
  ///@}

  ///@{
  /**
   * The material of the physics-based methods (MassSpring, FiniteElement),
   * at rest in the candidate mesh's shape: Young's modulus, Poisson ratio
   * (FiniteElement's Lame coefficients come from these; the springs use the
   * wave speed sqrt(E / density)) and density (defaults 1, 0.3, 1: only
   * their ratios matter to the mesh, as time is counted in steps).
   */
  vtkSetClampMacro(YoungsModulus, double, 1e-12, 1e12);
  vtkGetMacro(YoungsModulus, double);
  vtkSetClampMacro(PoissonRatio, double, 0.0, 0.49);
  vtkGetMacro(PoissonRatio, double);
  vtkSetClampMacro(Density, double, 1e-12, 1e12);
  vtkGetMacro(Density, double);
  ///@}

  ///@{
  /**
   * Damping, proportional to stiffness, as a multiple of the time sound
   * takes to cross the body: 1 damps the slowest mode about critically
   * (default 0.3). It is integrated implicitly, so any value is stable;
   * more damping costs conjugate-gradient iterations per step.
   */
  vtkSetClampMacro(Damping, double, 0.0, 1000.0);
  vtkGetMacro(Damping, double);
  ///@}

  ///@{
  /** Time step as a fraction of the largest stable explicit one (default 0.5). */
  vtkSetClampMacro(TimeStepFraction, double, 0.01, 1.0);
  vtkGetMacro(TimeStepFraction, double);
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
  vtkSetClampMacro(ForceStiffness, double, 0.0, 100.0);
  vtkGetMacro(ForceStiffness, double);
  vtkSetClampMacro(ForceSteps, int, 0, 1000000);
  vtkGetMacro(ForceSteps, int);
  vtkSetClampMacro(VelocityRate, double, 0.001, 1.0);
  vtkGetMacro(VelocityRate, double);
  vtkSetClampMacro(MaxSteps, int, 1, 1000000);
  vtkGetMacro(MaxSteps, int);
  ///@}

  /** Connect the level set (port 1). */
  void SetLevelSetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  /** Connect the surface the level set was made from (port 2, optional). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkBoundaryCompressor();
  ~vtkBoundaryCompressor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = OPTIMIZATION;
  int PartialSweeps = 5;
  double PartialFraction = 1.0 / 3.0;
  int FullSweeps = 8;
  double SkipFraction = 0.5;
  double CapWeight = 0.25;
  double SoftMinSharpness = 20;
  int PolishSweeps = 4;
  double PolishDihedralRange[2] = { 20, 133 };
  double MendAspectRatio = 4.0;
  int MaxMovesPerNode = 30;
  double FitTolerance = 0.05;
  double YoungsModulus = 1;
  double PoissonRatio = 0.3;
  double Density = 1;
  double Damping = 0.3;
  double TimeStepFraction = 0.5;
  double ForceStiffness = 1;
  int ForceSteps = 200;
  double VelocityRate = 0.1;
  int MaxSteps = 3000;

private:
  vtkBoundaryCompressor(const vtkBoundaryCompressor&) = delete;
  void operator=(const vtkBoundaryCompressor&) = delete;
};

#endif
