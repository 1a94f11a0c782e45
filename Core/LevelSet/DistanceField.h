// SPDX-License-Identifier: BSD-3-Clause
// Polygons to a signed distance grid with OpenVDB, and the grid's box: the
// one definition of distance, sign, box and memory limit that every level-set
// source (surface, label image, .vdb file) shares.
#ifndef crystalmesh_DistanceField_h
#define crystalmesh_DistanceField_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crystalmesh
{
/** Triangles and quads over shared points: the shape a distance is measured to. */
struct DistanceMesh
{
  std::vector<std::array<double, 3>> Points; // double: a part far from the origin keeps its detail
  std::vector<std::array<uint32_t, 3>> Triangles;
  std::vector<std::array<uint32_t, 4>> Quads;
  // False: a closed, consistently oriented surface, signed by OpenVDB. True:
  // anything else (open, overlapping, misoriented), signed by the winding
  // number; RepairSurface (LevelSet/SurfaceAnalysis.h) prepares it.
  bool SignByWindingNumber = false;
};

/** A regular grid of cubic voxels: Dimensions points from Origin, x fastest. */
struct DistanceBox
{
  double Origin[3] = { 0, 0, 0 };
  double VoxelSize = 1;
  int Dimensions[3] = { 0, 0, 0 };
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  size_t NumberOfPoints() const
  {
    return static_cast<size_t>(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
  }
};

/**
 * The box for a shape with `bounds`: voxels of `voxelSize` (> 0), or
 * `voxelsAlongLongestSide` of them along the longest side, plus `padding`
 * voxels on each side, the shape centred. False with a message for a user
 * (what is wrong and a resolution that fits) when the sizes are not finite
 * and positive, or the box would exceed `memoryLimit` bytes (0 = 80% of
 * physical memory).
 */
CRYSTALMESHCORE_EXPORT bool MakeDistanceBox(const double bounds[6], double voxelSize,
  int voxelsAlongLongestSide, int padding, double memoryLimit, DistanceBox& box,
  std::string& error);

/**
 * How a distance reaches the voxels beyond its exact band. Fast sweeping
 * (OpenVDB's, first order) is the closer far away (within 6% on a sphere);
 * two chamfer passes are never low and up to 12% high there, and about ten
 * times faster (Testing/Core/TestDistanceField.cxx). The materials' level
 * sets take the chamfer: only their sign and their values near the
 * interfaces decide anything, and they are computed once per material.
 */
enum class FarField
{
  FastSweeping,
  Chamfer
};

/**
 * The signed distance to `mesh` (negative inside) at every voxel of `box`,
 * into `phi` (box.NumberOfPoints() doubles, x fastest): exact within three
 * voxels of the surface, extended to the whole box by `farField` (never
 * +-background). It is computed in voxels and scaled to world units last,
 * in double, so that the same shape at another scale gets the same
 * distances, scaled, to double rounding (and so the same mesh, scaled).
 * Self-intersecting and non-manifold closed meshes are fine. With
 * mesh.SignByWindingNumber the distance's magnitude is exact near the
 * triangles, chamfered beyond, and its sign comes from the generalized
 * winding number w:
 * negative where |w| > 1/2 (LevelSet/WindingNumber.h), so open surfaces,
 * soups and overlapping or flipped parts have an inside; false with a
 * message when nothing is inside. `progress` may abort: then this returns
 * false with `error` set.
 */
CRYSTALMESHCORE_EXPORT bool MeshToDistance(const DistanceMesh& mesh, const DistanceBox& box,
  double* phi, const Progress& progress, std::string& error,
  FarField farField = FarField::FastSweeping);
/**
 * The same into floats (the same voxel distances, rounded once to float in
 * world units): half the memory, for level sets a mesh holds several of (a
 * label image's materials), where the same mesh at another scale is not
 * asked for.
 */
CRYSTALMESHCORE_EXPORT bool MeshToDistance(const DistanceMesh& mesh, const DistanceBox& box,
  float* phi, const Progress& progress, std::string& error,
  FarField farField = FarField::FastSweeping);
}

#endif
