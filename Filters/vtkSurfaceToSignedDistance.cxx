// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceToSignedDistance.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"

#include "Common/Threads.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkAlgorithmOutput.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSurfaceToSignedDistance);

vtkSurfaceToSignedDistance::vtkSurfaceToSignedDistance()
{
  this->SetOutputArrayName(crystalmesh::DefaultLevelSetArray);
}

vtkSurfaceToSignedDistance::~vtkSurfaceToSignedDistance()
{
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSurfaceToSignedDistance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceToSignedDistance::ComputeBox(vtkPolyData* input, crystalmesh::DistanceBox& box)
{
  if (!this->OutputArrayName || !*this->OutputArrayName)
  {
    vtkErrorMacro("OutputArrayName is empty; name the signed distance array (e.g. SignedDistance)");
    return false;
  }
  double bounds[6];
  if (!crystalmesh::PolygonBounds(input, bounds))
  {
    vtkErrorMacro("the input surface has no polygons: connect a closed triangle surface "
                  "(.stl, .obj, .ply, .off, .vtp)");
    return false;
  }
  std::string error;
  const crystalmesh::SurfaceLevelSetSettings& s = this->Settings;
  if (!crystalmesh::MakeDistanceBox(bounds, s.VoxelSize, s.Dimension, s.Padding, s.MemoryLimit, box, error))
  {
    vtkErrorMacro(<< error << " (VoxelSize " << s.VoxelSize << ", Dimension " << s.Dimension
                  << ", Padding " << s.Padding << ")");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSurfaceToSignedDistance::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UpdateInputData(this); // the box follows the input's data
  crystalmesh::DistanceBox box;
  if (!this->ComputeBox(vtkPolyData::GetData(inputVector[0]), box))
  {
    vtkImageData::GetData(outputVector)->Initialize(); // no stale image after an error
    return 0;
  }
  crystalmesh::PublishBox(outputVector->GetInformationObject(0), box);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSurfaceToSignedDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();

  crystalmesh::DistanceBox box;
  if (!this->ComputeBox(input, box))
  {
    return 0;
  }
  crystalmesh::DistanceMesh mesh;
  crystalmesh::SurfaceReport report;
  std::string error, warning;
  if (!crystalmesh::PolyDataToDistanceMesh(input, mesh, report, error, warning))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning); // what a user should know of the surface, not an error
  }
  this->UpdateProgress(0.05);

  if (!crystalmesh::DistanceImage(mesh, box, this->OutputArrayName, output,
        crystalmesh::AlgorithmProgress(this, 0.05, 1), error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  crystalmesh::AddSurfaceReport(output->GetFieldData(), report, mesh.SignByWindingNumber);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSurfaceToSignedDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VoxelSize: " << this->Settings.VoxelSize << "\n";
  os << indent << "Dimension: " << this->Settings.Dimension << "\n";
  os << indent << "Padding: " << this->Settings.Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "MemoryLimit: " << this->Settings.MemoryLimit << "\n";
}
