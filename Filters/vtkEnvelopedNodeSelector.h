// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEnvelopedNodeSelector
 * @brief   Stage 3: the topology for large deformation (paper section 6).
 *
 * Input port 0: the refined lattice (vtkRedGreenRefiner or vtkBCCLatticeSource).
 * Input port 1: the level set. Output: the candidate mesh for compression,
 * every tet incident on an "enveloped" node: phi < 0 and each incident edge at
 * least EnvelopeFraction inside the zero isocontour (linear interpolation of
 * phi along the edge). Every kept tet then has an interior node, so no tet
 * has four boundary nodes.
 *
 * Where the lattice under-resolves the shape the boundary can be
 * non-manifold, or an interior edge can join two boundary nodes. Then, for
 * BisectionPasses passes, those interior edges and every edge at a
 * non-manifold node are bisected through the red-green hierarchy (shared with
 * vtkRedGreenRefiner; green families are replaced by their red parent's
 * refinement where needed) and the selection is recomputed. After that the
 * remaining non-manifold nodes and the deeper endpoint of each bad interior
 * edge are added to the enveloped set (AddProblemNodes), and, as an option,
 * boundary nodes of surface degree three (AddDegreeThreeNodes), until all
 * three requirements hold or MaxIterations passes have run. If one still
 * fails, the mesh is output with an error saying which.
 *
 * Output arrays: those of the data contract, point `BoundaryNode` (1 on the
 * boundary), and field data `SelectionPasses`, `EdgesBisected`,
 * `NodesAdded`, `Manifold`, `NoTetWithFourBoundaryNodes`,
 * `NoInteriorEdgeJoiningBoundaryNodes` (1 = holds). The algorithm is
 * crystalmesh::SelectEnvelopedTets (Core/Selection/Selection.h); the
 * defaults are crystalmesh::SelectionSettings (Core/Settings.h).
 */
#ifndef vtkEnvelopedNodeSelector_h
#define vtkEnvelopedNodeSelector_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkMeshStageAlgorithm.h"

#include "Settings.h" // for SelectionSettings

namespace crystalmesh
{
struct SelectionReport;
}

class CRYSTALMESHFILTERS_EXPORT vtkEnvelopedNodeSelector : public vtkMeshStageAlgorithm
{
public:
  static vtkEnvelopedNodeSelector* New();
  vtkTypeMacro(vtkEnvelopedNodeSelector, vtkMeshStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** How far inside, as a fraction of each incident edge, an enveloped node must be (default 0.25). */
  vtkCrystalMeshClampedSettingMacro(EnvelopeFraction, double, EnvelopeFraction, 0.0, 0.95);
  /** Passes that bisect bad edges before nodes are added instead (default 2). */
  vtkCrystalMeshClampedSettingMacro(BisectionPasses, int, BisectionPasses, 0, 10);
  /** Add remaining non-manifold nodes and the deeper endpoint of bad interior edges (default on). */
  vtkCrystalMeshSettingMacro(AddProblemNodes, bool, AddProblemNodes);
  vtkBooleanMacro(AddProblemNodes, bool);
  /** Add boundary nodes of surface degree three (their triangles have angles over 120 degrees; default on). */
  vtkCrystalMeshSettingMacro(AddDegreeThreeNodes, bool, AddDegreeThreeNodes);
  vtkBooleanMacro(AddDegreeThreeNodes, bool);
  /** Most selection passes (default 20). */
  vtkCrystalMeshClampedSettingMacro(MaxIterations, int, MaxIterations, 1, 1000);
  ///@}

  /** All of the above at once. */
  VTK_WRAPEXCLUDE void SetSettings(const crystalmesh::SelectionSettings& settings)
  {
    this->Settings = settings;
    this->Modified();
  }

protected:
  vtkEnvelopedNodeSelector();
  ~vtkEnvelopedNodeSelector() override = default;

  bool Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
    vtkInformationVector** inputVector, vtkUnstructuredGrid* output) override;

  crystalmesh::SelectionSettings Settings;

private:
  void AddMaterials(vtkUnstructuredGrid* output, const crystalmesh::SelectionReport& report);

  vtkEnvelopedNodeSelector(const vtkEnvelopedNodeSelector&) = delete;
  void operator=(const vtkEnvelopedNodeSelector&) = delete;
};

#endif
