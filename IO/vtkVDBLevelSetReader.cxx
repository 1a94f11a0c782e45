// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVDBLevelSetReader.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"

#include "Common/Threads.h"
#include "LevelSet/VDBFile.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkVDBLevelSetReader);

vtkVDBLevelSetReader::vtkVDBLevelSetReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetOutputArrayName(crystalmesh::DefaultLevelSetArray);
}

vtkVDBLevelSetReader::~vtkVDBLevelSetReader()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkVDBLevelSetReader::CanReadFile(const char* fileName)
{
  return crystalmesh::CanReadVDBFile(fileName ? fileName : "") ? 1 : 0;
}

//------------------------------------------------------------------------------
bool vtkVDBLevelSetReader::Read(bool boxOnly, crystalmesh::VDBLevelSet& levelSet)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName: set the .vdb file to read");
    return false;
  }
  std::string error;
  if (!crystalmesh::ReadVDBLevelSet(this->FileName, this->GridName ? this->GridName : "",
        this->Settings.Padding, boxOnly, levelSet, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkVDBLevelSetReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  crystalmesh::VDBLevelSet levelSet;
  if (!this->Read(true, levelSet))
  {
    vtkImageData::GetData(outputVector)->Initialize(); // no stale image after an error
    return 0;
  }
  crystalmesh::PublishBox(outputVector->GetInformationObject(0), levelSet.Box);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVDBLevelSetReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  crystalmesh::VDBLevelSet levelSet;
  if (!this->Read(false, levelSet))
  {
    return 0;
  }
  if (!levelSet.Warning.empty())
  {
    vtkWarningMacro(<< levelSet.Warning);
  }
  this->UpdateProgress(0.1);
  std::string error;
  if (!crystalmesh::DistanceImage(levelSet.Surface, levelSet.Box, this->OutputArrayName, output,
        crystalmesh::AlgorithmProgress(this, 0.1, 1), error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkVDBLevelSetReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(first float grid)") << "\n";
  os << indent << "Padding: " << this->Settings.Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
}
