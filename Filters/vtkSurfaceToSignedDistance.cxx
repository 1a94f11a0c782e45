#include "vtkSurfaceToSignedDistance.h"

#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshSMP.h"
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
  this->SetOutputArrayName("SignedDistance");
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
  if (!crystalmesh::MakeDistanceBox(bounds, this->VoxelSize, this->Dimension, this->Padding,
        this->MemoryLimit, box, error))
  {
    vtkErrorMacro(<< error << " (VoxelSize " << this->VoxelSize << ", Dimension "
                  << this->Dimension << ", Padding " << this->Padding << ")");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSurfaceToSignedDistance::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The image's extent follows the surface's bounds, so the surface must be
  // up to date before the pipeline can be told the extent.
  if (vtkAlgorithm* upstream = this->GetInputAlgorithm(0, 0))
  {
    upstream->Update(this->GetInputConnection(0, 0)->GetIndex());
  }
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
  std::string error, warning;
  if (!crystalmesh::PolyDataToDistanceMesh(input, true, mesh, error, warning))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  this->UpdateProgress(0.05);

  if (!crystalmesh::MeshToDistanceImage(mesh, box, this->OutputArrayName, output,
        crystalmesh::AlgorithmProgress(this, 0.05, 1), error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSurfaceToSignedDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Dimension: " << this->Dimension << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
}
