// SPDX-License-Identifier: BSD-3-Clause
// Between VTK's level-set images and surfaces and Core's distance fields:
// what the three level-set sources (vtkSurfaceToSignedDistance,
// vtkLabelsToSignedDistance, vtkVDBLevelSetReader) share.
#ifndef vtkCrystalMeshLevelSetSupport_h
#define vtkCrystalMeshLevelSetSupport_h

#include "CrystalMeshFiltersModule.h"

#include "LevelSet/DistanceField.h"

#include <string>

class vtkAlgorithm;
class vtkImageData;
class vtkInformation;
class vtkPolyData;

namespace crystalmesh
{
/**
 * Bring `algorithm`'s input 0 up to date from its RequestInformation: a level
 * set's box follows the input's data (a surface's bounds, a labelled
 * region), which the pipeline has not produced yet at that pass.
 */
CRYSTALMESHFILTERS_EXPORT void UpdateInputData(vtkAlgorithm* algorithm);

/**
 * Tell the pipeline the image `box` will fill (whole extent, origin,
 * spacing, one float scalar), from a level-set source's RequestInformation.
 */
CRYSTALMESHFILTERS_EXPORT void PublishBox(vtkInformation* outInfo, const DistanceBox& box);

/**
 * Fill `output` with the signed distance to `mesh` over `box`
 * (Core/LevelSet/DistanceField.h) as the float point array `arrayName`, the
 * active scalars. False with `error` on abort or an OpenVDB failure.
 */
CRYSTALMESHFILTERS_EXPORT bool DistanceImage(const DistanceMesh& mesh, const DistanceBox& box,
  const char* arrayName, vtkImageData* output, const Progress& progress, std::string& error);

/** Bounds of the points that `surface`'s polygons use (unused points do not count). */
CRYSTALMESHFILTERS_EXPORT bool PolygonBounds(vtkPolyData* surface, double bounds[6]);

/**
 * Copy `surface`'s polygons into `mesh` after merging coincident points;
 * with `requireClosed`, refuse (false, `error` set) a surface with an edge
 * used by only one polygon. `warning` is set for edges used by more than two.
 */
CRYSTALMESHFILTERS_EXPORT bool PolyDataToDistanceMesh(vtkPolyData* surface, bool requireClosed,
  DistanceMesh& mesh, std::string& error, std::string& warning);
}

#endif
