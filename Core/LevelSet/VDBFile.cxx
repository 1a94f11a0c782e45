// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/VDBFile.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>

namespace crystalmesh
{
namespace
{
// The chosen float grid: only its metadata when `metadataOnly` and the file
// records its bounding box; null with `error` set otherwise.
openvdb::GridBase::Ptr OpenGrid(const std::string& fileName, const std::string& gridName,
  bool metadataOnly, std::string& error)
{
  openvdb::initialize();
  openvdb::GridBase::Ptr grid;
  try
  {
    openvdb::io::File file(fileName);
    file.open(false);
    openvdb::GridPtrVecPtr grids = file.readAllGridMetadata();
    std::string names, chosen;
    for (const auto& g : *grids)
    {
      names += (names.empty() ? "" : ", ") + g->getName() + " (" + g->valueType() + ")";
      if (chosen.empty() && g->isType<openvdb::FloatGrid>() &&
        (gridName.empty() || g->getName() == gridName))
      {
        chosen = g->getName();
        grid = g;
      }
    }
    if (!grid)
    {
      error = "'" + fileName + "' has no float grid" +
        (gridName.empty() ? std::string() : " named " + gridName) +
        "; its grids are: " + (names.empty() ? std::string("(none)") : names);
      return nullptr;
    }
    // Without the bounding-box metadata the tree is needed to find the box.
    if (!metadataOnly || !grid->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN))
    {
      grid = file.readGrid(chosen);
    }
    file.close();
  }
  catch (const std::exception& e)
  {
    error = "cannot read '" + fileName + "' as an OpenVDB file: " + e.what();
    return nullptr;
  }
  return grid;
}

// The grid's box: the band's world bounds plus `padding` voxels.
bool GridBox(const openvdb::GridBase& grid, int padding, DistanceBox& box, std::string& error)
{
  const openvdb::Vec3d voxel = grid.voxelSize();
  if (!grid.transform().isLinear() || std::abs(voxel[0] - voxel[1]) > 1e-9 * voxel[0] ||
    std::abs(voxel[0] - voxel[2]) > 1e-9 * voxel[0])
  {
    error = "grid '" + grid.getName() +
      "' has a non-uniform or non-linear transform; resample it to cubic voxels first";
    return false;
  }
  openvdb::CoordBBox active;
  auto bboxMin = grid.getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
  auto bboxMax = grid.getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
  if (bboxMin && bboxMax)
  {
    active = openvdb::CoordBBox(openvdb::Coord(bboxMin->value()), openvdb::Coord(bboxMax->value()));
  }
  else
  {
    active = grid.evalActiveVoxelBoundingBox();
  }
  if (active.empty())
  {
    error = "grid '" + grid.getName() + "' has no active voxels: nothing to read";
    return false;
  }
  const openvdb::Vec3d lo = grid.indexToWorld(active.min().asVec3d());
  const openvdb::Vec3d hi = grid.indexToWorld(active.max().asVec3d());
  const double bounds[6] = { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] };
  return MakeDistanceBox(bounds, voxel[0], 0, padding, 0, box, error);
}

// The zero isosurface of a float grid, in world coordinates.
bool ZeroIsosurface(const openvdb::FloatGrid& grid, DistanceMesh& mesh, std::string& error)
{
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  try
  {
    openvdb::tools::volumeToMesh(grid, points, triangles, quads, 0.0, 0.0, false);
  }
  catch (const std::exception& e)
  {
    error = std::string("OpenVDB could not extract the zero isosurface: ") + e.what();
    return false;
  }
  if (points.empty())
  {
    error = "grid '" + grid.getName() +
      "' has no zero crossing (no surface); a level set must be negative inside and positive outside";
    return false;
  }
  mesh.Points.reserve(points.size());
  for (const auto& p : points)
  {
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  for (const auto& t : triangles)
  {
    mesh.Triangles.push_back({ t[0], t[1], t[2] });
  }
  for (const auto& q : quads)
  {
    mesh.Quads.push_back({ q[0], q[1], q[2], q[3] });
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool CanReadVDBFile(const std::string& fileName)
{
  openvdb::initialize();
  try
  {
    openvdb::io::File file(fileName);
    file.open(false);
    file.close();
    return true;
  }
  catch (const std::exception&)
  {
    return false;
  }
}

//------------------------------------------------------------------------------
bool ReadVDBLevelSet(const std::string& fileName, const std::string& gridName, int padding,
  bool boxOnly, VDBLevelSet& levelSet, std::string& error)
{
  levelSet = VDBLevelSet();
  openvdb::GridBase::Ptr grid = OpenGrid(fileName, gridName, boxOnly, error);
  if (!grid || !GridBox(*grid, padding, levelSet.Box, error))
  {
    return false;
  }
  levelSet.GridName = grid->getName();
  if (boxOnly)
  {
    return true;
  }
  if (grid->getGridClass() != openvdb::GRID_LEVEL_SET)
  {
    levelSet.Warning = "grid '" + grid->getName() +
      "' is not marked as a level set; its zero isosurface is taken as the shape all the same";
  }
  return ZeroIsosurface(*openvdb::gridPtrCast<openvdb::FloatGrid>(grid), levelSet.Surface, error);
}
}
