// SPDX-License-Identifier: BSD-3-Clause
// A float level-set grid of an OpenVDB file, as the shape it describes.
#ifndef crystalmesh_VDBFile_h
#define crystalmesh_VDBFile_h

#include "CrystalMeshCoreModule.h"
#include "LevelSet/DistanceField.h"

#include <string>

namespace crystalmesh
{
struct VDBLevelSet
{
  std::string GridName;
  /** The grid's band grown by the padding, in the grid's own voxels. */
  DistanceBox Box;
  /** The grid's zero isosurface (world coordinates); empty when only the box was read. */
  DistanceMesh Surface;
  /** Set when the grid is not marked as a level set (its zero isosurface is used all the same). */
  std::string Warning;
};

/** True when `fileName` opens as an OpenVDB file. */
CRYSTALMESHCORE_EXPORT bool CanReadVDBFile(const std::string& fileName);

/**
 * Read the float grid `gridName` (empty: the first float grid) of
 * `fileName`: its box (the band's bounds plus `padding` voxels) and, unless
 * `boxOnly`, its zero isosurface. A narrow-band grid holds +-background
 * outside its band, not a distance: the distance to this surface is. False
 * with a message for a user when the file or grid cannot be read, the grid's
 * transform is not a uniform scale, it has no active voxels or no zero
 * crossing.
 */
CRYSTALMESHCORE_EXPORT bool ReadVDBLevelSet(const std::string& fileName,
  const std::string& gridName, int padding, bool boxOnly, VDBLevelSet& levelSet,
  std::string& error);
}

#endif
