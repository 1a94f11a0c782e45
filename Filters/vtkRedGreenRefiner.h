// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRedGreenRefiner
 * @brief   Stage 2: adaptive red-green refinement of the BCC lattice.
 *
 * Input port 0: a tet mesh from vtkBCCLatticeSource or an earlier refiner
 * (its `LatticeCoordinates`, `RefinementLevel`, `RedGreen`, `GreenParent`
 * and lattice field data are the whole hierarchy). Input port 1: the level
 * set image (signed distance chosen with SetInputArrayToProcess on port 1).
 *
 * Red refinement splits a tet 1:8 along its shortest interior diagonal, so
 * the children are the BCC tets of the lattice of half the size. The mesh is
 * kept 1-irregular (no tet next to one two levels finer), and T-junctions are
 * closed by green families of the paper's figure 2 (one edge bisected: 2
 * children; one face quadrisected: 4; two opposite edges bisected: 4), adding
 * midpoints where a tet's marks fit none; green tets are never refined: their
 * red parent is refined instead (paper section 4).
 *
 * Criteria (combinable): RefineInterface refines tets that contain part of
 * phi = 0 (sign change at the nodes; skipped when min |phi| at a node exceeds
 * the longest edge; otherwise phi sampled at the voxel size, section 5);
 * RefineCurvature refines such tets while their longest edge exceeds
 * CurvatureFactor / (|k1| + |k2|); IndicatorArrayName refines input cells
 * whose value of that cell array exceeds IndicatorThreshold (one level per
 * run: the hook for a-posteriori error estimates). No tet goes below
 * MaxLevel levels.
 *
 * Refinement runs criteria, grading and closure to their common fixed point,
 * and orders the output canonically, so refining a 2-level mesh to 3 levels
 * gives the same mesh as refining the lattice to 3 levels at once. The
 * algorithm is crystalmesh::RefineHierarchy (Core/Lattice/Refinement.h);
 * the defaults are crystalmesh::RefinementSettings (Core/Settings.h).
 */
#ifndef vtkRedGreenRefiner_h
#define vtkRedGreenRefiner_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkMeshStageAlgorithm.h"

#include "Settings.h" // for RefinementSettings

class CRYSTALMESHFILTERS_EXPORT vtkRedGreenRefiner : public vtkMeshStageAlgorithm
{
public:
  static vtkRedGreenRefiner* New();
  vtkTypeMacro(vtkRedGreenRefiner, vtkMeshStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Number of refinement levels below the coarse lattice (default 2). */
  vtkCrystalMeshSettingMacro(MaxLevel, int, MaxLevel);
  ///@}

  ///@{
  /** Refine every tet that contains part of the zero isocontour (default on). */
  vtkCrystalMeshSettingMacro(RefineInterface, bool, RefineInterface);
  vtkBooleanMacro(RefineInterface, bool);
  ///@}

  ///@{
  /** Refine interface tets whose longest edge exceeds CurvatureFactor / (|k1|+|k2|) (default off). */
  vtkCrystalMeshSettingMacro(RefineCurvature, bool, RefineCurvature);
  vtkBooleanMacro(RefineCurvature, bool);
  vtkCrystalMeshSettingMacro(CurvatureFactor, double, CurvatureFactor);
  ///@}

  ///@{
  /** Cell array of the input whose values above IndicatorThreshold ask for refinement (empty = off). */
  vtkSetStringMacro(IndicatorArrayName);
  vtkGetStringMacro(IndicatorArrayName);
  vtkCrystalMeshSettingMacro(IndicatorThreshold, double, IndicatorThreshold);
  ///@}

  ///@{
  /** Refuse refinements whose estimated size exceeds this many bytes; 0 = 80% of physical memory. */
  vtkCrystalMeshSettingMacro(MemoryLimit, double, MemoryLimit);
  ///@}

  /** All of the above but IndicatorArrayName at once. */
  VTK_WRAPEXCLUDE void SetSettings(const crystalmesh::RefinementSettings& settings)
  {
    this->Settings = settings;
    this->Modified();
  }

protected:
  vtkRedGreenRefiner();
  ~vtkRedGreenRefiner() override;

  std::string CheckSettings() override;
  bool Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
    vtkInformationVector** inputVector, vtkUnstructuredGrid* output) override;

  crystalmesh::RefinementSettings Settings;
  char* IndicatorArrayName = nullptr;

private:
  vtkRedGreenRefiner(const vtkRedGreenRefiner&) = delete;
  void operator=(const vtkRedGreenRefiner&) = delete;
};

#endif
