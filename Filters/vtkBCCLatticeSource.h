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
 * shape's bounds divided by `NumberOfCells`.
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
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class CRYSTALMESHFILTERS_EXPORT vtkBCCLatticeSource : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBCCLatticeSource* New();
  vtkTypeMacro(vtkBCCLatticeSource, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Coarse cube size H in world units; 0 (default) means use NumberOfCells. */
  vtkSetMacro(CellSize, double);
  vtkGetMacro(CellSize, double);
  ///@}

  ///@{
  /** Cubes along the longest side of the shape's bounds (default 16). */
  vtkSetMacro(NumberOfCells, int);
  vtkGetMacro(NumberOfCells, int);
  ///@}

  ///@{
  /** Apply the conservative discard (default on); off keeps the whole box. */
  vtkSetMacro(Discard, bool);
  vtkGetMacro(Discard, bool);
  vtkBooleanMacro(Discard, bool);
  ///@}

  ///@{
  /**
   * Refuse lattices whose memory estimate exceeds this many bytes; 0
   * (default) means 80% of the machine's physical memory.
   */
  vtkSetMacro(MemoryLimit, double);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /** Bytes a lattice of nx x ny x nz cubes needs, before discard. */
  static double EstimateBytes(double nx, double ny, double nz);

  /**
   * Plan the lattice over a shape with `bounds`: the cube size H and the
   * cubes per axis (the bounds grown by one cube on every side). Returns an
   * empty string, or a refusal for a user when the sizes are not finite and
   * positive or the lattice would exceed `memoryLimit` bytes (0 = 80% of
   * physical memory), naming a resolution that fits.
   */
  static std::string PlanLattice(const double bounds[6], double cellSize, int numberOfCells,
    double memoryLimit, int cubes[3], double& cubeSize);

protected:
  vtkBCCLatticeSource();
  ~vtkBCCLatticeSource() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CellSize = 0.0;
  int NumberOfCells = 16;
  bool Discard = true;
  double MemoryLimit = 0.0;

private:
  vtkBCCLatticeSource(const vtkBCCLatticeSource&) = delete;
  void operator=(const vtkBCCLatticeSource&) = delete;
};

#endif
