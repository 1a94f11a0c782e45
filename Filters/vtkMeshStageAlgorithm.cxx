// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshStageAlgorithm.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkLevelSetSampler.h"

#include "Common/Threads.h"
#include "Settings.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

//------------------------------------------------------------------------------
vtkMeshStageAlgorithm::vtkMeshStageAlgorithm(int ports)
{
  this->SetNumberOfInputPorts(ports);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, crystalmesh::DefaultLevelSetArray);
}

//------------------------------------------------------------------------------
int vtkMeshStageAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  const char* types[3] = { "vtkUnstructuredGrid", "vtkImageData", "vtkPolyData" };
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), types[port]);
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMeshStageAlgorithm::CheckMesh(vtkUnstructuredGrid* input, std::string& error)
{
  return crystalmesh::ReadLatticeFrame(input, this->InputFrame, error);
}

//------------------------------------------------------------------------------
bool vtkMeshStageAlgorithm::ReadHierarchy(vtkUnstructuredGrid* input, vtkDataArray* indicator,
  crystalmesh::RedGreenHierarchy& hierarchy, int& deepest)
{
  std::string error;
  if (!crystalmesh::LeavesFromCells(crystalmesh::ReadLatticeCells(input, indicator),
        this->InputFrame.FinestLevel(), hierarchy, deepest, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (this->ConsumeInput)
  {
    input->Initialize();
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkMeshStageAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  std::string error = this->CheckSettings();
  if (error.empty())
  {
    this->CheckMesh(input, error);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkLevelSetSampler> sampler;
  if (!sampler->SetLevelSetFromInput(image, this->GetInputArrayToProcess(0, inputVector),
        crystalmesh::RequestedArrayName(this)))
  {
    vtkErrorMacro(<< sampler->GetLastError());
    return 0;
  }
  if (!crystalmesh::ReadMaterialLevelSets(image, this->MaterialSamplers, this->Materials, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const bool done = this->Execute(input, sampler, inputVector, output);
  this->Materials = crystalmesh::MaterialLevelSets(); // (the grids go with the samplers)
  this->MaterialSamplers.clear();
  return done ? 1 : 0;
}
