// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/DistanceField.h"

#include "Common/Memory.h"

#include "vtkSMPTools.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

namespace crystalmesh
{
namespace
{
// Half-width of the exactly computed band, in voxels.
constexpr int NarrowBandVoxels = 3;
// Within this many voxels of the surface the distance is exact (not renormalized).
constexpr float ExactBandVoxels = 2.0f;

// Lets OpenVDB report progress and ask whether the user aborted.
struct Interrupter
{
  const Progress* Report;
  double From, To; // the part of the whole conversion this step covers
  bool Interrupted = false;
  void start(const char* = nullptr) {}
  void end() {}
  bool wasInterrupted(int percent = -1)
  {
    if (!this->Interrupted && *this->Report)
    {
      this->Interrupted =
        (*this->Report)(percent >= 0 ? From + (To - From) * percent / 100.0 : -1.0);
    }
    return this->Interrupted;
  }
};

// Voxels per axis (as doubles, so absurd sizes cannot overflow) and bytes.
void BoxSize(const double bounds[6], double voxelSize, int padding, double dims[3], double& bytes)
{
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    dims[a] = std::max(1.0, std::ceil(length / voxelSize)) + 1.0 + 2.0 * padding;
  }
  // The float image, OpenVDB's tree and the mask fast sweeping builds.
  bytes = dims[0] * dims[1] * dims[2] * (4.0 + 8.0 + 4.0);
}

// The polygons in the box's index space (voxel (i, j, k) of the grid is
// voxel (i, j, k) of the box, so no transform rounding can shift it), with
// triangles as quads whose fourth corner is invalid.
struct IndexSpaceMesh
{
  std::vector<openvdb::Vec3s> Points;
  std::vector<openvdb::Vec4I> Polygons;

  IndexSpaceMesh(const DistanceMesh& mesh, const DistanceBox& box)
    : Points(mesh.Points.size())
  {
    for (size_t p = 0; p < mesh.Points.size(); ++p)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Points[p][a] = static_cast<float>((mesh.Points[p][a] - box.Origin[a]) / box.VoxelSize);
      }
    }
    this->Polygons.reserve(mesh.Triangles.size() + mesh.Quads.size());
    for (const auto& t : mesh.Triangles)
    {
      this->Polygons.emplace_back(t[0], t[1], t[2], openvdb::util::INVALID_IDX);
    }
    for (const auto& q : mesh.Quads)
    {
      this->Polygons.emplace_back(q[0], q[1], q[2], q[3]);
    }
  }

  // The exact distance from x to polygon p.
  double Distance(size_t p, const openvdb::Vec3d& x) const
  {
    const openvdb::Vec4I& q = this->Polygons[p];
    openvdb::Vec3d uvw;
    auto corner = [&](int k) { return openvdb::Vec3d(this->Points[q[k]]); };
    double u =
      (openvdb::math::closestPointOnTriangleToPoint(corner(0), corner(1), corner(2), x, uvw) - x)
        .length();
    if (q[3] != openvdb::util::INVALID_IDX)
    {
      u = std::min(u,
        (openvdb::math::closestPointOnTriangleToPoint(corner(0), corner(2), corner(3), x, uvw) - x)
          .length());
    }
    return u;
  }
};

// Exact distances in a narrow band around the surface (OpenVDB's flood fill
// gives the sign). OpenVDB renormalizes the voxels that straddle the surface
// (fewer sign flips than without it), but that moves them by up to 0.45
// voxel (measured on the bunny), which the compressed boundary would inherit:
// near the surface, keep the sign but take the exact distance to the closest
// polygon.
openvdb::FloatGrid::Ptr ExactBand(
  const IndexSpaceMesh& mesh, const openvdb::math::Transform& xform, Interrupter& interrupter)
{
  const float band = static_cast<float>(NarrowBandVoxels);
  openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec4I> adapter(
    mesh.Points, mesh.Polygons);
  openvdb::Int32Grid closest(0); // per voxel, its closest polygon
  openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
    interrupter, adapter, xform, band, band, 0, &closest);
  if (interrupter.Interrupted || !grid)
  {
    return grid;
  }
  // Leaf by leaf in parallel (LeafManager::foreach is threaded).
  openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid->tree());
  leaves.foreach([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
    const auto* indexLeaf = closest.tree().probeConstLeaf(leaf.origin());
    if (!indexLeaf)
    {
      return;
    }
    for (auto v = leaf.beginValueOn(); v; ++v)
    {
      const int p = indexLeaf->getValue(v.pos());
      if (p < 0 || static_cast<size_t>(p) >= mesh.Polygons.size())
      {
        continue;
      }
      const double u = mesh.Distance(static_cast<size_t>(p), v.getCoord().asVec3d());
      // A renormalized value far below the exact distance marks a voxel
      // whose sign is in doubt: keep that small value there.
      if (u < ExactBandVoxels && std::abs(*v) >= 0.5f * u)
      {
        v.setValue(std::copysign(static_cast<float>(u), *v));
      }
    }
  });
  return grid;
}

// Copy the grid's values over the whole box, scaled back to world units.
void CopyOut(const openvdb::FloatGrid& grid, const DistanceBox& box, float* out)
{
  const float scale = static_cast<float>(box.VoxelSize);
  const int nx = box.Dimensions[0], ny = box.Dimensions[1];
  vtkSMPTools::For(0, box.Dimensions[2], [&](vtkIdType k0, vtkIdType k1) {
    openvdb::FloatGrid::ConstAccessor acc = grid.getConstAccessor();
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        float* row = out + (static_cast<vtkIdType>(k) * ny + j) * nx;
        for (int i = 0; i < nx; ++i)
        {
          row[i] = scale * acc.getValue(openvdb::Coord(i, j, static_cast<int>(k)));
        }
      }
    }
  });
}
}

//------------------------------------------------------------------------------
bool MakeDistanceBox(const double bounds[6], double voxelSize, int voxelsAlongLongestSide,
  int padding, double memoryLimit, DistanceBox& box, std::string& error)
{
  std::ostringstream msg;
  double longest = 0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (!std::isfinite(longest) || !(longest > 0))
  {
    error = "the shape has empty or non-finite bounds";
    return false;
  }
  if (!std::isfinite(voxelSize) || voxelSize < 0 || (voxelSize == 0 && voxelsAlongLongestSide < 2) ||
    padding < 0)
  {
    msg << "the voxel size must be finite and positive (or 0 to give voxels along the longest "
           "side, at least 2), and the padding not negative; got voxel size "
        << voxelSize << ", " << voxelsAlongLongestSide << " voxels, padding " << padding;
    error = msg.str();
    return false;
  }
  const double h = voxelSize > 0 ? voxelSize : longest / voxelsAlongLongestSide;
  double dims[3], bytes;
  BoxSize(bounds, h, padding, dims, bytes);
  const double limit = EffectiveMemoryLimit(memoryLimit);
  const double maxAxis = 1 << 24; // OpenVDB's index space is 32-bit; keep far from it
  if (bytes > limit || std::max({ dims[0], dims[1], dims[2] }) > maxAxis)
  {
    // The finest resolution that fits, padding included.
    int fits = static_cast<int>(std::min(longest / h, maxAxis));
    double coarser = h;
    while (fits > 2)
    {
      fits = static_cast<int>(fits * 0.9);
      coarser = longest / fits;
      double d[3], b;
      BoxSize(bounds, coarser, padding, d, b);
      if (b <= limit)
      {
        break;
      }
    }
    msg << "a signed distance image of " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " voxels would need about " << bytes / 1073741824.0 << " GiB, more than the "
        << limit / 1073741824.0 << " GiB allowed; use at most " << fits
        << " voxels along the longest side (a voxel size of at least " << coarser << ")";
    error = msg.str();
    return false;
  }
  box.VoxelSize = h;
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    box.Dimensions[a] = static_cast<int>(dims[a]);
    // Centre the shape in the box.
    box.Origin[a] = bounds[2 * a] + 0.5 * length - 0.5 * (box.Dimensions[a] - 1) * h;
    box.Extent[2 * a] = 0;
    box.Extent[2 * a + 1] = box.Dimensions[a] - 1;
  }
  return true;
}

//------------------------------------------------------------------------------
bool MeshToDistance(const DistanceMesh& mesh, const DistanceBox& box, float* phi,
  const Progress& progress, std::string& error)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  const IndexSpaceMesh indexMesh(mesh, box);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
  Interrupter interrupter{ &progress, 0.0, 0.6 };
  openvdb::FloatGrid::Ptr grid;
  try
  {
    grid = ExactBand(indexMesh, *xform, interrupter);
    if (!interrupter.Interrupted && grid)
    {
      // Fast sweeping extends the band to every voxel of the box: true
      // distances everywhere, never the +-background a band leaves outside it.
      openvdb::BoolGrid mask(false);
      mask.setTransform(xform);
      mask.tree().fill(openvdb::CoordBBox(openvdb::Coord(0, 0, 0),
                         openvdb::Coord(box.Dimensions[0] - 1, box.Dimensions[1] - 1,
                           box.Dimensions[2] - 1)),
        true, true);
      if (progress)
      {
        interrupter.Interrupted = progress(0.6);
      }
      if (!interrupter.Interrupted)
      {
        grid = openvdb::tools::maskSdf(*grid, mask, false, 1);
      }
    }
  }
  catch (const std::exception& e)
  {
    error = std::string("OpenVDB could not convert the surface: ") + e.what();
    return false;
  }
  if (interrupter.Interrupted || !grid)
  {
    error = "the signed distance computation was aborted";
    return false;
  }
  CopyOut(*grid, box, phi);
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}
