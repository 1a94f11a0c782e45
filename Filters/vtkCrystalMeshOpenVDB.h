// Private to CrystalMesh::Filters: the one place that turns a triangle/quad
// mesh into a signed distance image with OpenVDB. vtkSurfaceToSignedDistance,
// vtkLabelsToSignedDistance and vtkOpenVDBReader all go through it, so the
// three level-set sources share one definition of distance, sign and box.
#ifndef vtkCrystalMeshOpenVDB_h
#define vtkCrystalMeshOpenVDB_h

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkImageData;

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
};

/**
 * The image box for a shape with `bounds`: either `voxelSize` (> 0) or
 * `voxelsAlongLongestSide` voxels along the longest side, plus `padding`
 * voxels on each side.
 */
DistanceBox MakeDistanceBox(const double bounds[6], double voxelSize, int voxelsAlongLongestSide,
  int padding);

/** Bytes the conversion needs for `box`, a pessimistic estimate. */
double EstimateDistanceBytes(const DistanceBox& box);

/** Physical memory of the machine in bytes. */
double PhysicalMemoryBytes();

/**
 * Compute the signed distance to `mesh` (negative inside) at every voxel of
 * `box`, true distances in the whole box, not only a narrow band, into the
 * point array `arrayName` of `output`. `progress(fraction)` is called now and
 * then; when it returns true the conversion stops and this returns false with
 * `error` set. Self-intersecting and non-manifold closed meshes are fine.
 */
bool MeshToDistanceImage(const DistanceMesh& mesh, const DistanceBox& box, const char* arrayName,
  vtkImageData* output, const std::function<bool(double)>& progress, std::string& error);
}

#endif
