// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTetQuality
 * @brief   The one quality helper every CrystalMesh stage uses.
 *
 * Adds the cell arrays `AspectRatio` (longest edge / shortest altitude; sqrt(2)
 * for a BCC tet), `MinDihedralAngle`, `MaxDihedralAngle` (degrees) and `Volume`
 * (signed: negative means inverted) to a tetrahedral vtkUnstructuredGrid, and
 * the field arrays `AspectRatioStats`, `MinDihedralAngleStats`,
 * `MaxDihedralAngleStats`, `VolumeStats` (components Min, Max, Mean), and
 * the mesh-wide figures as single values (what ParaView's Information panel
 * shows best): `MeshTets`, `MeshPoints`, `MeshInvertedTets` (signed volume
 * <= 0), `MeshMinDihedralAngle`, `MeshMaxDihedralAngle`, `MeshMaxAspectRatio`,
 * `MeshMeanAspectRatio` (both over tets of finite aspect ratio).
 *
 * The figures of one tet come from crystalmesh::ComputeTetQuality
 * (Core/Common/TetQuality.h); the loop over tets runs in vtkSMPTools with
 * Initialize/Reduce, after vtkMeshQuality.
 */
#ifndef vtkTetQuality_h
#define vtkTetQuality_h

#include "CrystalMeshFiltersModule.h"
#include "vtkObject.h"

class vtkFieldData;
class vtkTable;
class vtkUnstructuredGrid;

class CRYSTALMESHFILTERS_EXPORT vtkTetQuality : public vtkObject
{
public:
  static vtkTetQuality* New();
  vtkTypeMacro(vtkTetQuality, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Compute the quality cell arrays and the field-data summary for every cell
   * of the grid (all cells must be VTK_TETRA). Returns false, with nothing
   * added, if a cell is not a tetrahedron.
   */
  static bool AddQualityArrays(vtkUnstructuredGrid* grid);

  /**
   * Make `AspectRatio` (`Material` in a mesh of several materials) the
   * grid's active cell scalars and clear its active point scalars, so that
   * ParaView colours a shown mesh by it (it colours by the active scalars,
   * point data first). Returns false if the grid has no such cell array.
   */
  static bool MakeDisplayScalarsActive(vtkUnstructuredGrid* grid);

  /**
   * The mesh-wide figures of `fd` (AddQualityArrays' Mesh* values, and the
   * boundary fit and stage times when present) as a two-column table,
   * Figure and Value, one readable row each: what ParaView's spreadsheet
   * shows well, where its Information panel shows ranges and cut numbers.
   */
  static void SummaryTable(vtkFieldData* fd, vtkTable* table);

protected:
  vtkTetQuality() = default;
  ~vtkTetQuality() override = default;

private:
  vtkTetQuality(const vtkTetQuality&) = delete;
  void operator=(const vtkTetQuality&) = delete;
};

#endif
