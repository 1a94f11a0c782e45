// Private to CrystalMesh::Filters: what every compression method of
// vtkBoundaryCompressor shares (the tet mesh with its boundary and
// adjacency, the quality metric, the level-set projection), and the
// optimization method of paper section 8.
#ifndef vtkCrystalMeshCompression_h
#define vtkCrystalMeshCompression_h

#include "CrystalMeshFiltersModule.h" // exported for the unit tests
#include "vtkType.h"

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

class vtkLevelSetSampler;

namespace crystalmesh
{
/**
 * Face k of a tet is opposite corner k, its corners ordered so that the
 * normal points out of a positive tet (as in vtkTetQuality); the six edges.
 */
inline constexpr int TetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
inline constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

/** Small vector helpers on double[3]. */
inline void Sub(const double* a, const double* b, double* c)
{
  c[0] = a[0] - b[0];
  c[1] = a[1] - b[1];
  c[2] = a[2] - b[2];
}
inline double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void Cross(const double* a, const double* b, double* c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
/** Six times the signed volume of tet p0 p1 p2 p3. */
inline double Volume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  double a[3], b[3], c[3], n[3];
  Sub(p1, p0, a);
  Sub(p2, p0, b);
  Sub(p3, p0, c);
  Cross(a, b, n);
  return Dot(n, c);
}

/** Compressed sparse rows: the items of row i are Items[Start[i] .. Start[i+1]). */
struct Adjacency
{
  std::vector<vtkIdType> Start;
  std::vector<vtkIdType> Items;
  vtkIdType Size(vtkIdType i) const { return this->Start[i + 1] - this->Start[i]; }
  const vtkIdType* Begin(vtkIdType i) const { return this->Items.data() + this->Start[i]; }
  const vtkIdType* End(vtkIdType i) const { return this->Items.data() + this->Start[i + 1]; }
};

/**
 * A tet mesh being compressed: positions, tets oriented to positive volume,
 * the boundary triangles oriented outward, and node-to-tet, node-to-triangle
 * and node-to-node adjacency.
 */
struct CRYSTALMESHFILTERS_EXPORT CompressionMesh
{
  std::vector<std::array<double, 3>> X;
  std::vector<std::array<vtkIdType, 4>> Tets;
  std::vector<std::array<vtkIdType, 3>> Faces;
  std::vector<char> Boundary;
  Adjacency NodeTets, NodeFaces, NodeNodes;
  // The input's index of each node and tet: the identity, until edge
  // collapses (vtkCrystalMeshMend.h) remove some.
  std::vector<vtkIdType> InputNode, InputTet;

  /**
   * Build from points and tets (any consistent orientation), with identity
   * InputNode and InputTet. False with a message when a tet is degenerate or
   * the orientations disagree.
   */
  bool Build(std::vector<std::array<double, 3>> points,
    const std::vector<std::array<vtkIdType, 4>>& tets, std::string& error);

  vtkIdType NumberOfNodes() const { return static_cast<vtkIdType>(this->X.size()); }

  /** Area-weighted mean outward normal of the boundary triangles at node i (unit). */
  void BoundaryNormal(vtkIdType i, double n[3]) const;

  /**
   * Groups of nodes for Gauss-Seidel sweeps that can run in parallel: the
   * boundary first, then each ring of interior neighbours inward; within a
   * ring, greedy colours, so no two nodes of a group share a tet.
   */
  std::vector<std::vector<vtkIdType>> SweepGroups() const;
};

/**
 * What the pattern search maximizes per tet. By default the paper's
 * a/L + AngleWeight cos(theta_M) (a smallest altitude, L longest edge,
 * theta_M largest angle between face normals, so small dihedral angles
 * score low), minus CapWeight x the cosine of the smallest angle between
 * face normals (large dihedral angles score low; the paper's metric has
 * CapWeight 0). With AspectWithBounds: a/L alone, steeply penalized beyond
 * MinDihedral..MaxDihedral degrees (the polish sweeps' metric).
 */
struct QualityMetric
{
  double AngleWeight = 0.25;
  double CapWeight = 0.25;
  bool AspectWithBounds = false;
  // The dihedral bounds (degrees) as cosines between outward normals, whose
  // angles are 180 degrees minus the dihedral ones.
  double NormalCosLow = -std::cos(20 * M_PI / 180);
  double NormalCosHigh = -std::cos(133 * M_PI / 180);

  /** The polish metric: a/L within minDihedral..maxDihedral degrees. */
  static QualityMetric AspectWithin(double minDihedral, double maxDihedral)
  {
    QualityMetric m;
    m.AspectWithBounds = true;
    m.NormalCosLow = -std::cos(minDihedral * M_PI / 180);
    m.NormalCosHigh = -std::cos(maxDihedral * M_PI / 180);
    return m;
  }
};

/** The metric of a tet; -infinity if it is not positive. */
double TetOptimizationQuality(const double* p0, const double* p1, const double* p2,
  const double* p3, const QualityMetric& metric = QualityMetric());

/** a_t/L_t + 1/psi_M of a triangle (psi_M its largest angle, radians). */
double TriangleOptimizationQuality(const double* p0, const double* p1, const double* p2);

/**
 * Move x along grad phi until phi(x) = target (Newton steps on the level
 * set; at most `iterations`, stopping within `tolerance`).
 */
void ProjectToLevel(
  const vtkLevelSetSampler* sampler, double x[3], double target, double tolerance, int iterations);

/**
 * Closest points on a triangle surface, for fitting the boundary to the
 * surface a level set was made from (the level set alone is only as exact as
 * its voxels). Const queries are thread-safe.
 */
class SurfaceProjector
{
public:
  /** Bin the triangles into cubes of about `binSize`; false if there are none. */
  bool Build(const std::vector<std::array<double, 3>>& points,
    const std::vector<std::array<vtkIdType, 3>>& triangles, double binSize);
  bool Empty() const { return this->Triangles.empty(); }
  /** The closest point c on the surface to x; returns the distance. */
  double Closest(const double x[3], double c[3]) const;

private:
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  // Each triangle's bounding sphere (centre, radius): a query skips the
  // triangles that cannot be closer than its best so far without the exact
  // point-triangle test, which dominated the boundary's landing.
  std::vector<std::array<double, 4>> Spheres;
  double Origin[3] = { 0, 0, 0 };
  double Bin = 1;
  int Dims[3] = { 0, 0, 0 };
  std::vector<vtkIdType> Start, Items; // triangles of each bin
};

struct OptimizationSettings
{
  int PartialSweeps = 5;          // boundary moved PartialFraction of phi each
  double PartialFraction = 1.0 / 3.0;
  int FullSweeps = 8;             // boundary moved the full phi each
  int PolishSweeps = 4;           // then the worst tets' nodes, searched harder
  int PatternDirectionsInterior = 7;
  int PatternDirectionsBoundary = 5;
  double InitialStepFraction = 0.05; // of the smallest distance to an opposite face
  int Strikes = 4;
  int MaxMovesPerNode = 30;
  double SkipFraction = 0.5;
  QualityMetric Metric;            // the sweeps' metric
  QualityMetric PolishMetric = QualityMetric::AspectWithin(20, 133); // the polish sweeps'
  double SoftMinSharpness = 20;    // p of the soft minimum over a node's tets (0: plain minimum)
  bool Laplacian = true;           // try the neighbours' centroid before the pattern
  double MendAspect = 4.0;         // then collapse edges and flip faces of tets above this aspect ratio (0: never)
  int MendRounds = 4;              // rounds of those, each followed by polish sweeps
  double FitTolerance = 0;         // |phi| the boundary must reach (world units)
};

struct CompressionReport
{
  int Sweeps = 0;
  double MeanOptimizedFraction = 0;  // nodes pattern-searched per sweep / nodes
  double MaxBoundaryDistance = 0;    // max |phi| (or surface distance) at boundary nodes
  vtkIdType BoundaryNodesOff = 0;    // boundary nodes still beyond FitTolerance
  double WorstQuality = 0;           // min tet metric afterwards
  vtkIdType CollapsedEdges = 0;      // edges collapsed after the polish
  vtkIdType Flips = 0;               // and 2-3 or 3-2 flips
};

/**
 * How far the boundary nodes are from the shape: the surface's closest
 * point when `surface` is given, else |phi|. Fills the report's
 * MaxBoundaryDistance and BoundaryNodesOff (those beyond `tolerance`).
 */
void MeasureBoundaryFit(const CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, double tolerance, CompressionReport& report);

/**
 * Paper section 8: boundary nodes move along the mesh normal by a fraction of
 * phi, each move followed by a pattern-search sweep of the nodes. Never
 * inverts a tet. `progress` gets the fraction done and returns true to abort.
 * Deterministic for any thread count (groups are independent sets). With a
 * `surface` (may be null), the full moves and the boundary's tangential
 * moves land on its closest point instead of the level set's zero.
 */
bool OptimizeCompression(CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, const OptimizationSettings& settings, const std::function<bool(double)>& progress,
  CompressionReport& report, std::string& error);
}

#endif
