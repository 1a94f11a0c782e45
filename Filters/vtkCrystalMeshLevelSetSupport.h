// SPDX-License-Identifier: BSD-3-Clause
// Between VTK's level-set images and surfaces and Core's distance fields:
// what the three level-set sources (vtkSurfaceToSignedDistance,
// vtkLabelsToSignedDistance, vtkVDBLevelSetReader) share.
#ifndef vtkCrystalMeshLevelSetSupport_h
#define vtkCrystalMeshLevelSetSupport_h

#include "CrystalMeshFiltersModule.h"

#include "LevelSet/DistanceField.h"
#include "LevelSet/SurfaceAnalysis.h"

#include "LevelSet/MaterialLevelSets.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkInformationVector;
class vtkLevelSetSampler;
class vtkFieldData;
class vtkDataArray;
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
 * spacing, one scalar of `dataType`), from a level-set source's
 * RequestInformation.
 */
CRYSTALMESHFILTERS_EXPORT void PublishBox(
  vtkInformation* outInfo, const DistanceBox& box, int dataType = VTK_DOUBLE);

/**
 * Fill `output` with the signed distance to `mesh` over `box`
 * (Core/LevelSet/DistanceField.h, extended beyond its band by `farField`)
 * as the point array `arrayName` of `dataType` (VTK_DOUBLE, so that a shape
 * at another scale gets the same mesh, scaled; or VTK_FLOAT, half the
 * memory, for a label image's several level sets), the active scalars. False with
 * `error` on abort or an OpenVDB failure.
 */
CRYSTALMESHFILTERS_EXPORT bool DistanceImage(const DistanceMesh& mesh, const DistanceBox& box,
  const char* arrayName, vtkImageData* output, const Progress& progress, std::string& error,
  FarField farField = FarField::FastSweeping, int dataType = VTK_DOUBLE);

/**
 * The surfaces of every connection of `inputs`, in order: a polydata is one
 * surface, a multiblock (any composite dataset) its polydata leaves, depth
 * first in block order (how ParaView's Group Datasets lists them). False,
 * with `error`, when a connection or leaf is something else or there is no
 * surface at all.
 */
CRYSTALMESHFILTERS_EXPORT bool CollectSurfaces(
  vtkInformationVector* inputs, std::vector<vtkPolyData*>& surfaces, std::string& error);

/** Bounds of the points that `surface`'s polygons use (unused points do not count). */
CRYSTALMESHFILTERS_EXPORT bool PolygonBounds(vtkPolyData* surface, double bounds[6]);

/**
 * Copy `surface`'s polygons into `mesh` after merging coincident points, and
 * say what it is (Core/LevelSet/SurfaceAnalysis.h): a closed, consistently
 * oriented surface is kept as it is, for OpenVDB's sign; anything else
 * (holes, several overlapping parts, flipped or misoriented triangles, a
 * soup) is repaired and marked to be signed by the winding number. False,
 * with `error`, only when there are no polygons. `warning` says what was
 * found when it is not a plain closed surface. `lengthUnit` is the world
 * length of one unit of `surface` (a SurfaceFrame's Size): the report's
 * lengths are in world units.
 */
CRYSTALMESHFILTERS_EXPORT bool PolyDataToDistanceMesh(vtkPolyData* surface, DistanceMesh& mesh,
  SurfaceReport& report, std::string& error, std::string& warning, double lengthUnit = 1);

/**
 * `report` as field data of a level set (SurfaceWindingNumber 1 when the
 * winding number gave the sign, SurfaceHoles, SurfaceHoleLength,
 * SurfaceParts, SurfaceMisorientedEdges, SurfaceFlippedTriangles,
 * SurfaceDroppedTriangles, SurfaceWeldTolerance, SurfaceCrackEdges,
 * SurfaceCrackTolerance).
 */
CRYSTALMESHFILTERS_EXPORT void AddSurfaceReport(vtkFieldData* fd, const SurfaceReport& report, bool winding);

/**
 * A level set of several materials (Documentation/materials.md) carries the
 * integer field array `MaterialLabels` (each material's label value) and,
 * beside the body's signed distance, one double point array per material
 * named MaterialArrayName(label).
 */
inline constexpr const char* MaterialLabelsArray = "MaterialLabels";
CRYSTALMESHFILTERS_EXPORT std::string MaterialArrayName(int label);

/**
 * Make `image` a level set of several materials: `phis` (one per label,
 * renamed MaterialArrayName(label)) beside its body's array, and
 * MaterialLabels. Nothing with fewer than two: one material is the body.
 */
CRYSTALMESHFILTERS_EXPORT void AddMaterialLevelSets(
  vtkImageData* image, const std::vector<int>& labels, const std::vector<vtkDataArray*>& phis);

/**
 * The materials of level-set image `image`: a sampler each in `samplers`
 * (which own the grids), the grids and labels in `materials`. True with no
 * materials when the image has no MaterialLabels; false with `error` when a
 * material's array is missing or not a level set.
 */
CRYSTALMESHFILTERS_EXPORT bool ReadMaterialLevelSets(vtkImageData* image,
  std::vector<vtkSmartPointer<vtkLevelSetSampler>>& samplers, MaterialLevelSets& materials,
  std::string& error);
}

#endif
