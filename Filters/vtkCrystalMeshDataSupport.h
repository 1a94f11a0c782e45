// SPDX-License-Identifier: BSD-3-Clause
// Between VTK's data objects and Core's plain arrays: the helpers every
// CrystalMesh filter, reader, writer and the simulation share.
#ifndef vtkCrystalMeshDataSupport_h
#define vtkCrystalMeshDataSupport_h

#include "CrystalMeshFiltersModule.h"

#include "Common/Geometry.h"
#include "Common/MeshFaces.h"
#include "Common/Progress.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkFieldData;
class vtkImageData;
class vtkPoints;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace crystalmesh
{
/**
 * The records of a mesh of several materials (Documentation/materials.md):
 * the cell array `Material` (each tet's label value, from `labels` indexed by
 * `material`), the point array `InterfaceNode` (how many materials meet at
 * each node: 1 inside a material) and the field arrays `MaterialLabels`,
 * `MaterialTets` and `MaterialVolumes` (one value per material).
 */
CRYSTALMESHFILTERS_EXPORT void AddMaterialRecords(
  vtkUnstructuredGrid* mesh, const std::vector<int>& labels, const std::vector<int>& material);

/** The first cell of `grid` that is not a VTK_TETRA, or -1 when all are. */
CRYSTALMESHFILTERS_EXPORT vtkIdType FirstNonTet(vtkUnstructuredGrid* grid);

/** The corners of every cell of a tet-only grid (callers check FirstNonTet). */
CRYSTALMESHFILTERS_EXPORT std::vector<Tet> TetsOf(vtkUnstructuredGrid* grid);

/**
 * Which of `pieces` pieces each of `tets` (corners in `points`) belongs to: recursive bisection
 * of the tets' centroids along the longest side of their box, each half
 * holding as many tets as its share of the pieces (ties broken by tet id), so
 * the split depends on the mesh alone and the pieces are equal within a tet.
 */
CRYSTALMESHFILTERS_EXPORT std::vector<int> PartitionTets(
  const std::vector<Tet>& tets, const std::vector<Point>& points, int pieces);

/**
 * Piece `piece` of `pieces` of the tet mesh `whole` (Documentation/parallel.md):
 * its tets (PartitionTets) and the points they use, both in the whole mesh's
 * order, with every point and cell array and the field data. The point and
 * cell `GlobalIds` are their ids in `whole`, and `vtkGhostType` marks as
 * DUPLICATEPOINT the points a lower piece also holds, so that every point is
 * owned by exactly one piece. The pieces together are `whole`, point for point.
 * With `ghostLevels` > 0, each level adds the tets that share a point with
 * the piece so far, marked DUPLICATECELL in the cells' `vtkGhostType` (what
 * ParaView asks for, so that the faces between pieces are not drawn).
 */
CRYSTALMESHFILTERS_EXPORT void ExtractPiece(vtkUnstructuredGrid* whole, int piece, int pieces,
  int ghostLevels, vtkUnstructuredGrid* output);

/** The positions of every point of `grid`. */
CRYSTALMESHFILTERS_EXPORT std::vector<Point> PointsOf(vtkUnstructuredGrid* grid);

/** Make `tets` the cells of `grid` (VTK_TETRA, corners as given). */
CRYSTALMESHFILTERS_EXPORT void SetTetCells(vtkUnstructuredGrid* grid, const std::vector<Tet>& tets);

/** `count` new double-precision points, not yet placed (CrystalMesh keeps positions in double). */
CRYSTALMESHFILTERS_EXPORT vtkSmartPointer<vtkPoints> NewPoints(vtkIdType count);

/** A new data array named `name` with `tuples` tuples of `components` values, not yet filled. */
template <class ArrayType>
vtkSmartPointer<ArrayType> NewArray(const char* name, vtkIdType tuples, int components = 1)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

/**
 * The scale-free frame surfaces are meshed in (issue 15: the same shape at
 * any scale gives the same mesh, scaled): a point x is (x - Center) / Size,
 * rounded to a multiple of FrameStep, with Center the centre of the
 * surfaces' bounds and Size their longest side. A shape scaled by any factor
 * has, in its frame, the same coordinates bit for bit (but where rounding
 * puts one within a few units in the last place of a step's half, about
 * once in 10^8 coordinates), so every stage computes the same mesh, and
 * only the way back to world units (ToWorld) rounds differently. Rounding
 * to a step of 2^-24 of the size moves a point by at most 3e-8 of it, less
 * than a float file keeps.
 */
struct SurfaceFrame
{
  double Center[3] = { 0, 0, 0 };
  double Size = 1;     // world length of one frame unit
  bool Active = false; // false: the identity (images, and surfaces with no extent)
};
constexpr double FrameStep = 1.0 / 16777216.0; // 2^-24

/**
 * The frame of `surfaces` together: the box of their polygons' points
 * (PolygonBounds), so stray unused points do not move it. Inactive when no
 * surface has a polygon with extent. The mesher and the CLI both take their
 * frame from here, so the two see the same coordinates.
 */
CRYSTALMESHFILTERS_EXPORT SurfaceFrame FrameOfSurfaces(const std::vector<vtkPolyData*>& surfaces);

/** A shallow copy of `surface` with double points in `frame`. */
CRYSTALMESHFILTERS_EXPORT vtkSmartPointer<vtkPolyData> InFrame(vtkPolyData* surface, const SurfaceFrame& frame);

/**
 * A mesh made in `frame` back in world units: its points, its length-valued
 * arrays (point SignedDistance, cell Volume) and field figures (LatticeOrigin,
 * LatticeUnit, CoarseCellSize, FinestEdge, BoundaryDistanceMax, VolumeStats).
 * Arrays shared with other meshes are replaced, not changed in place.
 */
CRYSTALMESHFILTERS_EXPORT void ToWorld(vtkUnstructuredGrid* mesh, const SurfaceFrame& frame);

/** A level-set image made in `frame` back in world units: origin, spacing and its distance arrays. */
CRYSTALMESHFILTERS_EXPORT void ToWorld(vtkImageData* levelSet, const SurfaceFrame& frame);

/** Add a one-value field array (a figure for ParaView's Information panel): double, int, id or string. */
CRYSTALMESHFILTERS_EXPORT void AddFieldValue(vtkFieldData* data, const char* name, double value);
CRYSTALMESHFILTERS_EXPORT void AddFieldInt(vtkFieldData* data, const char* name, int value);
CRYSTALMESHFILTERS_EXPORT void AddFieldCount(vtkFieldData* data, const char* name, vtkIdType value);
CRYSTALMESHFILTERS_EXPORT void AddFieldString(vtkFieldData* data, const char* name, const char* value);

/** The names of `data`'s arrays for a message: "'a', 'b'", or "(none)". */
CRYSTALMESHFILTERS_EXPORT std::string ArrayNames(vtkFieldData* data);

/** The array name `algorithm`'s input array 0 asks for, or null when none is set. */
CRYSTALMESHFILTERS_EXPORT const char* RequestedArrayName(vtkAlgorithm* algorithm);

/**
 * The text of a VTK error or warning event (its call data) without VTK's
 * "file, line / class (address):" prefix and trailing white space.
 */
CRYSTALMESHFILTERS_EXPORT std::string MessageText(const void* callData);

/**
 * `algorithm`'s progress for Core: a fraction f is reported as from + (to -
 * from) f, and the algorithm's abort flag is returned.
 */
CRYSTALMESHFILTERS_EXPORT Progress AlgorithmProgress(vtkAlgorithm* algorithm, double from, double to);
}

#endif
