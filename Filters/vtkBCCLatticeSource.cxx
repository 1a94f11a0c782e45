// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBCCLatticeSource.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkLevelSetSampler.h"

#include "Common/Threads.h"
#include "Lattice/Lattice.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkBCCLatticeSource);

vtkBCCLatticeSource::vtkBCCLatticeSource()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, crystalmesh::DefaultLevelSetArray);
}

//------------------------------------------------------------------------------
int vtkBCCLatticeSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCLatticeSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);

  vtkNew<vtkLevelSetSampler> sampler;
  if (!sampler->SetLevelSetFromInput(image, this->GetInputArrayToProcess(0, inputVector),
        crystalmesh::RequestedArrayName(this)))
  {
    vtkErrorMacro(<< sampler->GetLastError());
    return 0;
  }
  this->UpdateProgress(0.1);
  crystalmesh::LatticeFrame frame;
  std::vector<crystalmesh::EmittedTet> tets;
  std::string error;
  if (!crystalmesh::BuildBCCLattice(sampler->GetGrid(), this->Settings,
        crystalmesh::AlgorithmProgress(this, 0, 1), frame, tets, error))
  {
    if (!this->GetAbortExecute()) // an abort needs no message
    {
      vtkErrorMacro(<< error);
    }
    return 0;
  }
  crystalmesh::BuildLatticeGrid(tets, frame, &sampler->GetGrid(), output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCLatticeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellSize: " << this->Settings.CellSize << "\n";
  os << indent << "NumberOfCells: " << this->Settings.NumberOfCells << "\n";
  os << indent << "Discard: " << (this->Settings.Discard ? "On" : "Off") << "\n";
  os << indent << "MemoryLimit: " << this->Settings.MemoryLimit << "\n";
}
