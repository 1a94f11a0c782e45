// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshStageAlgorithm
 * @brief   The start-up the mesh stages share: a tet mesh on port 0, its level set on port 1.
 *
 * vtkRedGreenRefiner, vtkEnvelopedNodeSelector and vtkBoundaryCompressor
 * take the previous stage's tets on input port 0 and the level set image on
 * input port 1 (the signed distance chosen with SetInputArrayToProcess on
 * port 1, default "SignedDistance"). RequestData selects the threads, checks
 * the settings, the mesh (by default, that it carries the lattice's data
 * contract, whose frame it reads) and the level set, each with a message
 * that says what is wrong and what to do, and only then calls the stage's
 * Execute().
 */
#ifndef vtkMeshStageAlgorithm_h
#define vtkMeshStageAlgorithm_h

#include "CrystalMeshFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include "Lattice/Lattice.h"  // for LatticeFrame
#include "Lattice/RedGreen.h" // for RedGreenHierarchy
#include "LevelSet/MaterialLevelSets.h" // for MaterialLevelSets
#include "vtkSmartPointer.h"            // for MaterialSamplers

#include <string>
#include <vector>

class vtkLevelSetSampler;

class CRYSTALMESHFILTERS_EXPORT vtkMeshStageAlgorithm : public vtkUnstructuredGridAlgorithm
{
public:
  vtkTypeMacro(vtkMeshStageAlgorithm, vtkUnstructuredGridAlgorithm);

  /** Connect the level set (port 1). */
  void SetLevelSetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /**
   * Off by default. On, the refinement and the selection empty their input
   * mesh once they have read its red-green hierarchy, which is all they
   * need of it, so a big mesh is not held twice while they run. Only for a
   * pipeline that owns that mesh and has no more use for it, as
   * vtkCrystallineMesher does.
   */
  vtkSetMacro(ConsumeInput, bool);
  vtkGetMacro(ConsumeInput, bool);
  vtkBooleanMacro(ConsumeInput, bool);
  ///@}

protected:
  /** `ports`: 2, or 3 for an optional vtkPolyData on port 2. */
  explicit vtkMeshStageAlgorithm(int ports = 2);
  ~vtkMeshStageAlgorithm() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** What is wrong with the stage's settings, in property names; empty when nothing is. */
  virtual std::string CheckSettings() { return std::string(); }
  /**
   * Check the mesh on port 0; false with `error` set. By default it must be
   * a lattice stage's output, whose frame goes to InputFrame.
   */
  virtual bool CheckMesh(vtkUnstructuredGrid* input, std::string& error);
  /** The stage's work on checked inputs; false after a vtkErrorMacro. */
  virtual bool Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
    vtkInformationVector** inputVector, vtkUnstructuredGrid* output) = 0;

  /**
   * The red-green hierarchy of a lattice stage's output: its red tets and the
   * red parent of each green family, with `indicator` (a cell array, or null)
   * per leaf; `deepest` is the deepest level found. False after a vtkErrorMacro.
   * With ConsumeInput on, `input` is emptied once read.
   */
  bool ReadHierarchy(vtkUnstructuredGrid* input, vtkDataArray* indicator,
    crystalmesh::RedGreenHierarchy& hierarchy, int& deepest);

  /**
   * The level set's materials, when it has several (Documentation/materials.md),
   * for Execute; empty otherwise. The samplers own the grids.
   */
  crystalmesh::MaterialLevelSets Materials;
  std::vector<vtkSmartPointer<vtkLevelSetSampler>> MaterialSamplers;
  /** The input's lattice frame (set by the default CheckMesh). */
  crystalmesh::LatticeFrame InputFrame;
  bool ConsumeInput = false;

private:
  vtkMeshStageAlgorithm(const vtkMeshStageAlgorithm&) = delete;
  void operator=(const vtkMeshStageAlgorithm&) = delete;
};

#endif
