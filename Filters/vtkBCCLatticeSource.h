// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBCCLatticeSource
 * @brief   Stage 1: tile a level set's box with body-centred cubic tetrahedra.
 *
 * Input: a level set image (point scalar chosen with SetInputArrayToProcess,
 * default "SignedDistance", negative inside). Output: the coarse BCC lattice
 * (paper section 3) over the bounds of the region phi <= 0 grown by one cube
 * on every side, as VTK_TETRA cells, positively oriented, after the paper's
 * conservative discard (section 6): a tet is removed when phi at all four
 * nodes exceeds its longest edge, which it can only do if it lies wholly
 * outside the zero isocontour.
 *
 * The cube size is `CellSize` when positive, else the longest side of the
 * shape's bounds divided by `NumberOfCells`. The algorithm is
 * crystalmesh::BuildBCCLattice (Core/Lattice/Lattice.h); the defaults are
 * crystalmesh::LatticeSettings (Core/Settings.h).
 *
 * Arrays (the data contract every later stage reads):
 * - point `LatticeCoordinates` (3 x int): cube corners at even, cube centres
 *   at odd integers; position = LatticeOrigin + LatticeUnit * coordinates.
 * - point `SignedDistance`: phi at the node.
 * - cell `RefinementLevel` (0), `RedGreen` (0 = red), `GreenParent` (-1).
 * - cell quality arrays from vtkTetQuality.
 * - field `LatticeOrigin` (3), `LatticeUnit` (1), `CoarseCellSize` (1).
 */
#ifndef vtkBCCLatticeSource_h
#define vtkBCCLatticeSource_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include "Settings.h" // for LatticeSettings

class CRYSTALMESHFILTERS_EXPORT vtkBCCLatticeSource : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBCCLatticeSource* New();
  vtkTypeMacro(vtkBCCLatticeSource, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Coarse cube size H in world units; 0 (default) means use NumberOfCells. */
  vtkCrystalMeshSettingMacro(CellSize, double, CellSize);
  /** Cubes along the longest side of the shape's bounds (default 16). */
  vtkCrystalMeshSettingMacro(NumberOfCells, int, NumberOfCells);
  /** Apply the conservative discard (default on); off keeps the whole box. */
  vtkCrystalMeshSettingMacro(Discard, bool, Discard);
  vtkBooleanMacro(Discard, bool);
  /**
   * Refuse lattices whose memory estimate exceeds this many bytes; 0
   * (default) means 80% of the machine's physical memory.
   */
  vtkCrystalMeshSettingMacro(MemoryLimit, double, MemoryLimit);
  ///@}

  /** All of the above at once. */
  VTK_WRAPEXCLUDE void SetSettings(const crystalmesh::LatticeSettings& settings)
  {
    this->Settings = settings;
    this->Modified();
  }
  VTK_WRAPEXCLUDE const crystalmesh::LatticeSettings& GetSettings() const { return this->Settings; }

protected:
  vtkBCCLatticeSource();
  ~vtkBCCLatticeSource() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  crystalmesh::LatticeSettings Settings;

private:
  vtkBCCLatticeSource(const vtkBCCLatticeSource&) = delete;
  void operator=(const vtkBCCLatticeSource&) = delete;
};

#endif
