// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceToSignedDistance.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"

#include "Common/Threads.h"
#include "vtkBoundingBox.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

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
  // Several surfaces, or a multiblock of them: several materials.
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceToSignedDistance::ComputeBox(vtkInformationVector* inputs,
  std::vector<vtkPolyData*>& surfaces, crystalmesh::DistanceBox& box)
{
  if (!this->OutputArrayName || !*this->OutputArrayName)
  {
    vtkErrorMacro("OutputArrayName is empty; name the signed distance array (e.g. SignedDistance)");
    return false;
  }
  std::string error;
  if (!crystalmesh::CollectSurfaces(inputs, surfaces, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  // The box covers every surface.
  vtkBoundingBox all;
  const int n = static_cast<int>(surfaces.size());
  for (int i = 0; i < n; ++i)
  {
    double b[6];
    if (!crystalmesh::PolygonBounds(surfaces[i], b))
    {
      if (n == 1)
      {
        vtkErrorMacro("the input surface has no polygons: connect a closed triangle surface "
                      "(.stl, .obj, .ply, .off, .vtp)");
      }
      else
      {
        vtkErrorMacro("surface " << i + 1 << " of " << n << " has no polygons: connect only "
                      "triangle surfaces (.stl, .obj, .ply, .off, .vtp)");
      }
      return false;
    }
    all.AddBounds(b);
  }
  double bounds[6];
  all.GetBounds(bounds);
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
  std::vector<vtkPolyData*> surfaces;
  if (!this->ComputeBox(inputVector[0], surfaces, box))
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
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();

  crystalmesh::DistanceBox box;
  std::vector<vtkPolyData*> surfaces;
  if (!this->ComputeBox(inputVector[0], surfaces, box))
  {
    return 0;
  }
  const int n = static_cast<int>(surfaces.size());
  if (n == 1)
  {
    return this->Distance(surfaces[0], box, this->OutputArrayName, output,
             0, 1, "")
      ? 1
      : 0;
  }
  // Several surfaces: one material each, labels 1..n in input order. Where
  // they overlap the later one wins: material i is inside surface i and
  // outside every later one, phi_i' = max(phi_i, -min over k > i of phi_k);
  // the body is their union, min phi_i.
  std::vector<vtkSmartPointer<vtkDoubleArray>> phis(n);
  for (int i = 0; i < n; ++i)
  {
    vtkNew<vtkImageData> one;
    const std::string name = crystalmesh::MaterialArrayName(i + 1);
    if (!this->Distance(surfaces[i], box, name.c_str(), one,
          0.95 * i / n, 0.95 * (i + 1) / n, "surface " + std::to_string(i + 1) + ": "))
    {
      output->Initialize();
      return 0;
    }
    if (i == 0)
    {
      output->CopyStructure(one);
    }
    phis[i] = vtkDoubleArray::SafeDownCast(one->GetPointData()->GetArray(name.c_str()));
  }
  const vtkIdType points = output->GetNumberOfPoints();
  auto body = crystalmesh::NewArray<vtkDoubleArray>(this->OutputArrayName, points);
  vtkSMPTools::For(0, points, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType v = b; v < e; ++v)
    {
      double later = std::numeric_limits<double>::max(); // min phi of the surfaces after i
      for (int i = n - 1; i >= 0; --i)
      {
        double* phi = phis[i]->GetPointer(0);
        const double own = phi[v];
        phi[v] = std::max(own, -later);
        later = std::min(later, own);
      }
      body->SetValue(v, later);
    }
  });
  std::vector<int> labels;
  std::vector<vtkDataArray*> kept;
  for (int i = 0; i < n; ++i)
  {
    const double* phi = phis[i]->GetPointer(0);
    if (*std::min_element(phi, phi + points) >= 0)
    {
      vtkWarningMacro("surface " << i + 1 << " lies inside later surfaces everywhere: they win "
                      "where surfaces overlap, so it is no material of the mesh; give it after them");
      continue;
    }
    labels.push_back(i + 1);
    kept.push_back(phis[i]);
  }
  output->GetPointData()->SetScalars(body);
  crystalmesh::AddMaterialLevelSets(output, labels, kept);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceToSignedDistance::Distance(vtkPolyData* input, const crystalmesh::DistanceBox& box,
  const char* name, vtkImageData* output, double from, double to, const std::string& which)
{
  crystalmesh::DistanceMesh mesh;
  crystalmesh::SurfaceReport report;
  std::string error, warning;
  if (!crystalmesh::PolyDataToDistanceMesh(input, mesh, report, error, warning, this->Settings.LengthUnit))
  {
    vtkErrorMacro(<< which << error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< which << warning); // what a user should know of the surface, not an error
  }
  this->UpdateProgress(from + 0.05 * (to - from));
  if (!crystalmesh::DistanceImage(mesh, box, name, output,
        crystalmesh::AlgorithmProgress(this, from + 0.05 * (to - from), to), error))
  {
    vtkErrorMacro(<< which << error);
    output->Initialize();
    return false;
  }
  if (which.empty())
  {
    crystalmesh::AddSurfaceReport(output->GetFieldData(), report, mesh.SignByWindingNumber);
  }
  return true;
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
