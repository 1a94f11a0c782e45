// SPDX-License-Identifier: BSD-3-Clause
// Every user-facing setting of CrystalMesh and its default, defined once.
//
// The filters hold these structs (their Set/Get methods read and write the
// fields), the command-line programs parse into them and print their
// defaults in --help, and the ParaView XML's default_values must agree with
// them (Testing/Python/test_settings.py pins the three together). To change
// a default, change it here and in the XML; that test says where else.
#ifndef crystalmesh_Settings_h
#define crystalmesh_Settings_h

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
/** The point array a level set's signed distance is in, unless the user names another. */
inline constexpr const char* DefaultLevelSetArray = "SignedDistance";

/** A closed surface to a signed distance image (vtkSurfaceToSignedDistance). */
struct SurfaceLevelSetSettings
{
  double VoxelSize = 0;  // in the input's units; 0: use Dimension
  int Dimension = 128;   // voxels along the longest side of the surface's bounds
  int Padding = 6;       // voxels added around the bounds on every side
  double MemoryLimit = 0; // bytes; 0: 80% of physical memory
  double LengthUnit = 1;  // world length of one unit of the input (a SurfaceFrame's Size), for reports
};

/** A label or mask image to a signed distance image (vtkLabelsToSignedDistance). */
struct LabelLevelSetSettings
{
  enum Modes
  {
    LABEL = 0,     // inside: the voxels equal to LabelValue
    THRESHOLD = 1, // inside: the voxels at least Threshold
    MATERIALS = 2  // each label but Background its own material (Documentation/materials.md)
  };
  int Mode = LABEL;
  double LabelValue = 1;
  double Background = 0; // Materials: the label that is outside
  double Threshold = 0.5;
  double SmoothingSigma = 1; // Gaussian standard deviation in input voxels (0: none)
  double VoxelSize = 0;      // 0: the input's smallest spacing
  int Padding = 6;
  double MemoryLimit = 0;
};

/** A .vdb level set read as a signed distance image (vtkVDBLevelSetReader). */
struct VDBLevelSetSettings
{
  int Padding = 6; // voxels added around the grid's band on every side
};

/** Stage 1: the coarse BCC lattice (vtkBCCLatticeSource). */
struct LatticeSettings
{
  double CellSize = 0;    // coarse cube size H in world units; 0: use NumberOfCells
  int NumberOfCells = 16; // cubes along the longest side of the shape
  bool Discard = true;    // the paper's conservative discard of tets outside the shape
  double MemoryLimit = 0; // bytes; 0: 80% of physical memory
};

/** Stage 2: red-green refinement (vtkRedGreenRefiner). */
struct RefinementSettings
{
  int MaxLevel = 2;            // levels below the coarse lattice
  bool RefineInterface = true; // every tet that contains part of phi = 0
  bool RefineCurvature = false; // interface tets longer than CurvatureFactor / (|k1| + |k2|)
  double CurvatureFactor = 1;
  double IndicatorThreshold = 0; // cells of the indicator array above this are refined
  double MemoryLimit = 0;
};

/** Stage 3: the enveloped-node selection (vtkEnvelopedNodeSelector). */
struct SelectionSettings
{
  double EnvelopeFraction = 0.25; // how far inside, per incident edge, an enveloped node lies
  int BisectionPasses = 2;        // passes that bisect bad edges before nodes are added
  bool AddProblemNodes = true;
  bool AddDegreeThreeNodes = true;
  int MaxIterations = 20;         // most selection passes
};

/** Stage 4, method Optimization (paper section 8). */
struct OptimizationSettings
{
  int PartialSweeps = 5; // boundary moved PartialFraction of phi each
  double PartialFraction = 1.0 / 3.0;
  int FullSweeps = 8;    // boundary moved the full phi each
  int PolishSweeps = 4;  // then the worst tets' nodes, searched harder for shape quality
  double SkipFraction = 0.5; // search only nodes below worst + this x (BCC quality - worst)
  double AngleWeight = 0.25; // the paper's cos(theta_M) term
  double CapWeight = 0.25;   // the term against large dihedral angles (0: the paper's metric)
  double SoftMinSharpness = 20; // p of the soft minimum over a node's tets (0: plain minimum)
  // The polish searches around the tets below PolishQuality (shape quality,
  // Compression/QualityMetric.h: 1 for the lattice's tet, 0 for a flat one;
  // 0: the worst quarter of the quality range), then the mend changes those
  // below MendQuality by edge collapses, flips and edge removals (0: no
  // mend). Both leave alone the tets still as good as in the candidate mesh.
  double PolishQuality = 0.45;
  double MendQuality = 0.5;
  // Rounds of mending, then as many that may also split edges; each is
  // followed by polish sweeps. Where the relax applies (below), also the
  // most turns of mend and relax.
  int MendRounds = 4;
  // Then, when the shape is a level set's zero (no surface to fit: a label
  // image, a .vdb, a surface signed by the winding number), the boundary
  // nodes of tets still below MendQuality may stand off it by up to this
  // many finest edges where that improves them (features finer than the
  // lattice: sharp concave creases, slits). 0: never.
  double RelaxDistance = 0.5;
  int MaxMovesPerNode = 30;
  int PatternDirectionsInterior = 7;
  int PatternDirectionsBoundary = 5;
  double InitialStepFraction = 0.05; // of the smallest distance to an opposite face
  int Strikes = 4;
  bool Laplacian = true; // try the neighbours' centroid before the pattern
};

/** An isotropic material (SI or any consistent units). */
struct PhysicsMaterial
{
  double YoungsModulus = 1;
  double PoissonRatio = 0.3;
  double Density = 1;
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

/** Stage 4, methods MassSpring and FiniteElement (paper section 7). */
struct PhysicsSettings
{
  PhysicsMaterial Material;
  double TimeStepFraction = 0.5; // of the stable explicit step
  double ForceStiffness = 1;     // boundary traction: this x mass x (omega_max / 2)^2 x distance
  int ForceSteps = 200;          // most steps with force boundary conditions
  double VelocityRate = 0.1;     // velocity phase: fraction of the distance closed per step
  int MaxSteps = 3000;
  double AltitudeStrainLimit = 0.5;
  double AltitudeStrainRateLimit = 0.1;
  double CGTolerance = 1e-4;
  int CGMaxIterations = 200;
  double SettleDistance = 0.01; // settled: nodes moved less than this x finest edge (rms) in 10 steps
  // Then the optimization's polish, mend and relax on the tets still below
  // its MendQuality (false: the pure physics result).
  bool FinalPolish = true;
};

/** Stage 4: compression (vtkBoundaryCompressor). */
struct CompressionSettings
{
  enum Methods
  {
    OPTIMIZATION = 0,
    NONE = 1,          // the candidate mesh as it is
    MASS_SPRING = 2,   // paper 7.1
    FINITE_ELEMENT = 3 // paper 7.2
  };
  int Method = OPTIMIZATION;
  double FitTolerance = 0.05; // how far from the shape a boundary node may stay, in finest edges
  OptimizationSettings Optimization;
  PhysicsSettings Physics;
};

/**
 * Voxels along the longest side of a surface's level set when MesherSettings
 * leaves Voxels at 0: 2 per finest lattice cube, between 64 and 384.
 */
inline int AutomaticVoxels(int numberOfCells, int levels)
{
  return static_cast<int>(std::clamp(2.0 * numberOfCells * std::pow(2.0, levels), 64.0, 384.0));
}

/** The whole pipeline in one filter (vtkCrystallineMesher) and the command line. */
struct MesherSettings
{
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
  int Voxels = 0; // level-set voxels along a surface's longest side; 0: AutomaticVoxels()
  LatticeSettings Lattice;
  int Levels = 1; // the mesher refines one level unless asked (the refiner alone: MaxLevel)
  int RefinementCriterion = INTERFACE;
  double CurvatureFactor = RefinementSettings().CurvatureFactor;
  SelectionSettings Selection;
  CompressionSettings Compression;
  int LastStage = COMPRESS;
  // Bytes the whole run may hold at its peak, the process's own memory
  // included; 0: 80% of physical memory. Every stage gets it as its own limit.
  double MemoryLimit = 0;
};

/**
 * The deformation simulation's muscle (vtkDeformationSimulation), after
 * Weiss et al. 1996. Stress units are the user's (defaults: Pa and kg/m^3 for
 * a soft muscle).
 */
struct MuscleMaterial
{
  double C1 = 1000;             // Mooney-Rivlin matrix
  double C2 = 0;
  double BulkModulus = 1e5;     // K: 50 x the small-strain shear modulus 2 (C1 + C2)
  double FibreC3 = 50;          // passive fibre stress scale
  double FibreC4 = 10;          // passive fibre exponent
  double MaxActiveStress = 1e4; // sigma_max: 5 x the shear modulus
  double OptimalStretch = 1;    // fibre stretch of peak active force
  double Density = 1000;
  double Damping = 1;           // x the shear-wave crossing time (1: the slowest mode about critical)
  double TendonStiffness = 10;  // tendon cells: C1, C2, C3 x this, never active

  double ShearModulus() const { return 2 * (this->C1 + this->C2); }
};

/**
 * One tet's tissue, relative to the muscle: Stiffness scales its matrix and
 * passive fibre moduli (C1, C2, C3; the bulk modulus stays, so every tissue
 * is as nearly incompressible), Activation its active stress (0: never
 * active, as tendon and fat). Muscle is { 1, 1 }, tendon { TendonStiffness, 0 }.
 */
struct Tissue
{
  double Stiffness = 1;
  double Activation = 1;
};

/** The deformation simulation's scenario and integrator. */
struct DeformationSettings
{
  enum Scenarios
  {
    CONTRACTION = 0, // both ends fixed, activation 0 -> 1 -> 0
    COMPRESSION = 1, // first end fixed, the other moved along the axis to -Strain x length
    TWIST = 2        // first end fixed, the other rotated about the axis by Angle
  };
  int Scenario = CONTRACTION;
  MuscleMaterial Material;
  double Duration = 1;   // scenario time of the last frame
  int Frames = 21;       // frame 0 is the rest state
  int StepsPerFrame = 40; // at least: more if a held node would outrun the mesh
  double Strain = 0.2;   // compression
  double Angle = 90;     // twist, degrees
  double EndFraction = 0.1; // end nodes: within this x the length of each end along the axis
  double TimeStepFraction = 0.5; // of the stable explicit step
  double CGTolerance = 1e-4;
  int CGMaxIterations = 200;
  double Axis[3] = { 0, 0, 0 }; // zero: the principal axis
  // The most a held node may travel in a step at the load's steepest, in
  // shortest edges of the rest mesh.
  static constexpr double MaxHeldTravel = 0.05;
};
}

#endif
