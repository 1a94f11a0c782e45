// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRedGreenRefiner.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkLevelSetSampler.h"

#include "Lattice/Refinement.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkRedGreenRefiner);

vtkRedGreenRefiner::vtkRedGreenRefiner() = default;

vtkRedGreenRefiner::~vtkRedGreenRefiner()
{
  this->SetIndicatorArrayName(nullptr);
}

//------------------------------------------------------------------------------
std::string vtkRedGreenRefiner::CheckSettings()
{
  return crystalmesh::CheckRefinementSettings(this->Settings);
}

//------------------------------------------------------------------------------
bool vtkRedGreenRefiner::Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
  vtkInformationVector** inputVector, vtkUnstructuredGrid* output)
{
  // The level set must cover the mesh, give or take the lattice's margin.
  double meshBounds[6], imageBounds[6];
  input->GetBounds(meshBounds);
  vtkImageData::GetData(inputVector[1])->GetBounds(imageBounds);
  const double H = this->InputFrame.CoarseCellSize;
  for (int a = 0; a < 3; ++a)
  {
    if (meshBounds[2 * a] < imageBounds[2 * a] - 2 * H ||
      meshBounds[2 * a + 1] > imageBounds[2 * a + 1] + 2 * H)
    {
      vtkErrorMacro("the level set does not cover the mesh: along axis "
        << a << " the mesh spans " << meshBounds[2 * a] << " to " << meshBounds[2 * a + 1]
        << " but the level set " << imageBounds[2 * a] << " to " << imageBounds[2 * a + 1]
        << ". Use the level set the lattice was built from");
      return false;
    }
  }
  this->UpdateProgress(0.05);

  // The red leaves of the input: its red tets, and the red parent of each green family.
  const bool indicated = this->IndicatorArrayName && *this->IndicatorArrayName;
  vtkDataArray* indicator =
    indicated ? input->GetCellData()->GetArray(this->IndicatorArrayName) : nullptr;
  if (indicated && !indicator)
  {
    vtkErrorMacro("the input mesh has no cell array named '" << this->IndicatorArrayName
                                                             << "' to refine by (IndicatorArrayName)");
    return false;
  }
  crystalmesh::RedGreenHierarchy hierarchy;
  int deepest = 0;
  if (!this->ReadHierarchy(input, indicator, hierarchy, deepest))
  {
    return false;
  }
  crystalmesh::LatticeFrame frame = this->InputFrame;
  std::string error;
  std::vector<uint8_t> masks;
  if (!crystalmesh::RefineHierarchy(hierarchy, deepest, frame, levelSet->GetGrid(), this->Settings,
        crystalmesh::AlgorithmProgress(this, 0, 1), masks, error,
        this->Materials.Empty() ? nullptr : &this->Materials))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->UpdateProgress(0.85);
  crystalmesh::BuildLatticeGrid(hierarchy.Emit(masks), frame, &levelSet->GetGrid(), output);
  this->UpdateProgress(1.0);
  return true;
}

//------------------------------------------------------------------------------
void vtkRedGreenRefiner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxLevel: " << this->Settings.MaxLevel << "\n";
  os << indent << "RefineInterface: " << (this->Settings.RefineInterface ? "On" : "Off") << "\n";
  os << indent << "RefineCurvature: " << (this->Settings.RefineCurvature ? "On" : "Off") << "\n";
  os << indent << "CurvatureFactor: " << this->Settings.CurvatureFactor << "\n";
  os << indent << "IndicatorArrayName: "
     << (this->IndicatorArrayName ? this->IndicatorArrayName : "(none)") << "\n";
  os << indent << "IndicatorThreshold: " << this->Settings.IndicatorThreshold << "\n";
  os << indent << "MemoryLimit: " << this->Settings.MemoryLimit << "\n";
}
