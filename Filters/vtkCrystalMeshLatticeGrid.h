// Private to CrystalMesh::Filters: the data contract between stages, in one
// place. Every stage that outputs lattice tets builds its vtkUnstructuredGrid
// here, and every stage that reads one takes its lattice frame from here.
#ifndef vtkCrystalMeshLatticeGrid_h
#define vtkCrystalMeshLatticeGrid_h

#include "vtkCrystalMeshRedGreen.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkFieldData;
class vtkLevelSetSampler;
class vtkUnstructuredGrid;

namespace crystalmesh
{
// Position = Origin + Unit * LatticeCoordinates; CoarseCellSize is H, the
// edge of the level-0 cubes, so H / Unit = 2^(finest level + 1).
struct LatticeFrame
{
  double Origin[3] = { 0, 0, 0 };
  double Unit = 1;
  double CoarseCellSize = 2;
  /** The finest level the unit expresses: log2(H / Unit) - 1. */
  int FinestLevel() const;
};

/** The first cell of `grid` that is not a VTK_TETRA, or -1 when all are. */
vtkIdType FirstNonTet(vtkUnstructuredGrid* grid);

/** The corners of every cell of a tet-only grid (callers check FirstNonTet). */
std::vector<std::array<vtkIdType, 4>> TetsOf(vtkUnstructuredGrid* grid);

/** Add a one-value double field array (a figure for ParaView's Information panel). */
void AddFieldValue(vtkFieldData* data, const char* name, double value);

/** The positions of every point of `grid`. */
std::vector<std::array<double, 3>> PointsOf(vtkUnstructuredGrid* grid);

/** The array name `algorithm`'s input array 0 asks for, or null when none is set. */
const char* RequestedArrayName(vtkAlgorithm* algorithm);

/**
 * Fill `out` with `tets`: points numbered in increasing lattice-key order,
 * VTK_TETRA cells, point arrays LatticeCoordinates and SignedDistance (from
 * `sampler`), cell arrays RefinementLevel, RedGreen, GreenParent, the quality
 * arrays, and the frame as field data (LatticeOrigin, LatticeUnit,
 * CoarseCellSize).
 */
void BuildLatticeGrid(const std::vector<EmittedTet>& tets, const LatticeFrame& frame,
  const vtkLevelSetSampler* sampler, vtkUnstructuredGrid* out);

/**
 * Read the frame of a stage's output; false with a message for a user when
 * the mesh is not all tets, lacks the data contract's arrays, or its points
 * have left their lattice positions.
 */
bool ReadLatticeFrame(vtkUnstructuredGrid* mesh, LatticeFrame& frame, std::string& error);

/**
 * The red leaves of a stage's output: its red tets, and the red parent of
 * each green family (the family's nodes that are no midpoint of two others).
 * `indicator` (optional) gives each leaf a value (a family's largest).
 * `deepest` is the deepest RefinementLevel found. Leaves keep the mesh's
 * coordinates, and `hierarchy.MaxLevel` is the frame's finest level.
 */
bool LeavesFromGrid(vtkUnstructuredGrid* mesh, const LatticeFrame& frame, vtkDataArray* indicator,
  RedGreenHierarchy& hierarchy, int& deepest, std::string& error);
}

#endif
