// Private to CrystalMesh::Filters: the one place that turns a triangle/quad
// mesh into a signed distance image with OpenVDB, and that decides the
// image's box. vtkSurfaceToSignedDistance, vtkLabelsToSignedDistance and
// vtkOpenVDBReader all go through it, so the three level-set sources share
// one definition of distance, sign, box and memory limit.
#ifndef vtkCrystalMeshOpenVDB_h
#define vtkCrystalMeshOpenVDB_h

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkImageData;
class vtkInformation;
class vtkPolyData;

namespace crystalmesh
{
struct DistanceMesh
{
  std::vector<std::array<float, 3>> Points;
  std::vector<std::array<uint32_t, 3>> Triangles;
  std::vector<std::array<uint32_t, 4>> Quads;
};

struct DistanceBox
{
  double Origin[3] = { 0, 0, 0 };
  double VoxelSize = 1;
  int Dimensions[3] = { 0, 0, 0 };
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
};

/** Physical memory of the machine in bytes. */
double PhysicalMemoryBytes();

/** `limit` if positive, else 80% of physical memory. */
double EffectiveMemoryLimit(double limit);

/**
 * The image box for a shape with `bounds`: voxels of `voxelSize` (> 0), or
 * `voxelsAlongLongestSide` of them along the longest side, plus `padding`
 * voxels on each side, the shape centred. Returns false with a message for a
 * user (what is wrong and a resolution that fits) when the sizes are not
 * finite and positive, or the box would exceed `memoryLimit` bytes (0 = 80%
 * of physical memory).
 */
bool MakeDistanceBox(const double bounds[6], double voxelSize, int voxelsAlongLongestSide,
  int padding, double memoryLimit, DistanceBox& box, std::string& error);

/**
 * Tell the pipeline the image `box` will fill (whole extent, origin,
 * spacing, one float scalar), from a level-set source's RequestInformation.
 */
void PublishBox(vtkInformation* outInfo, const DistanceBox& box);

/**
 * A progress callback for MeshToDistanceImage that maps its fraction onto
 * [from, to] of `algorithm`'s progress and reports its abort flag.
 */
std::function<bool(double)> AlgorithmProgress(vtkAlgorithm* algorithm, double from, double to);

/** Bounds of the points that `surface`'s polygons use (unused points do not count). */
bool PolygonBounds(vtkPolyData* surface, double bounds[6]);

/**
 * Copy `surface`'s polygons into `mesh` after merging coincident points;
 * with `requireClosed`, refuse (false, `error` set) a surface with an edge
 * used by only one polygon. `warning` is set for edges used by more than two.
 */
bool PolyDataToDistanceMesh(vtkPolyData* surface, bool requireClosed, DistanceMesh& mesh,
  std::string& error, std::string& warning);

/**
 * Compute the signed distance to `mesh` (negative inside) at every voxel of
 * `box` into the float point array `arrayName` of `output`: exact within
 * three voxels of the surface, extended to the whole box by fast sweeping
 * (a first-order estimate, a few percent high far away, never +-background).
 * `progress(fraction)` is called now and then; when it returns true the
 * conversion stops and this returns false with `error` set.
 * Self-intersecting and non-manifold closed meshes are fine.
 */
bool MeshToDistanceImage(const DistanceMesh& mesh, const DistanceBox& box, const char* arrayName,
  vtkImageData* output, const std::function<bool(double)>& progress, std::string& error);
}

#endif
