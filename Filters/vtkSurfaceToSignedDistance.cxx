#include "vtkSurfaceToSignedDistance.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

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
int vtkSurfaceToSignedDistance::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The extent depends on the input's bounds, known only in RequestData; the
  // output is produced whole.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkSurfaceToSignedDistance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  inputVector[0]->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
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

  if (!(this->VoxelSize >= 0) || (this->VoxelSize == 0 && this->Dimension < 2) ||
    this->Padding < 0)
  {
    vtkErrorMacro("VoxelSize must be positive (or 0 to use Dimension), Dimension at least 2 and "
                  "Padding not negative; got VoxelSize "
      << this->VoxelSize << ", Dimension " << this->Dimension << ", Padding " << this->Padding);
    return 0;
  }
  if (!this->OutputArrayName || !*this->OutputArrayName)
  {
    vtkErrorMacro("OutputArrayName is empty; name the signed distance array (e.g. SignedDistance)");
    return 0;
  }
  if (!input || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("the input surface has no polygons: connect a closed triangle surface "
                  "(.stl, .obj, .ply, .off, .vtp)");
    return 0;
  }

  // Merge coincident points so that closedness is judged on the shape, not on
  // how the file stored it (STL repeats every vertex).
  vtkNew<vtkPolyData> polys;
  polys->SetPoints(input->GetPoints());
  polys->SetPolys(input->GetPolys());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(polys);
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->Update();
  vtkPolyData* surface = clean->GetOutput();
  this->UpdateProgress(0.05);

  // Closed means every edge is shared by exactly two polygon sides.
  crystalmesh::DistanceMesh mesh;
  std::unordered_map<uint64_t, int> edgeUses;
  auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  vtkIdType degenerate = 0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    if (npts < 3)
    {
      ++degenerate;
      continue;
    }
    for (vtkIdType e = 0; e < npts; ++e)
    {
      uint64_t a = static_cast<uint64_t>(pts[e]);
      uint64_t b = static_cast<uint64_t>(pts[(e + 1) % npts]);
      if (a > b)
      {
        std::swap(a, b);
      }
      ++edgeUses[(a << 32) | b];
    }
    if (npts == 4)
    {
      mesh.Quads.push_back({ static_cast<uint32_t>(pts[0]), static_cast<uint32_t>(pts[1]),
        static_cast<uint32_t>(pts[2]), static_cast<uint32_t>(pts[3]) });
    }
    else
    {
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        mesh.Triangles.push_back({ static_cast<uint32_t>(pts[0]), static_cast<uint32_t>(pts[k]),
          static_cast<uint32_t>(pts[k + 1]) });
      }
    }
  }
  vtkIdType open = 0, overShared = 0;
  for (const auto& e : edgeUses)
  {
    open += e.second == 1 ? 1 : 0;
    overShared += e.second > 2 ? 1 : 0;
  }
  if (mesh.Triangles.empty() && mesh.Quads.empty())
  {
    vtkErrorMacro("the input surface has no usable polygons (" << degenerate
                                                               << " degenerate ones)");
    return 0;
  }
  if (open > 0)
  {
    vtkErrorMacro("the input surface is not closed: "
      << open << " edges belong to only one polygon. Fill its holes first (for example "
      << "vtkFillHolesFilter or MeshLab's 'Close Holes'), or give a signed distance image");
    return 0;
  }
  if (overShared > 0)
  {
    vtkWarningMacro(<< overShared << " edges are shared by more than two polygons; the sign of "
                    << "the distance may be wrong near them");
  }

  double bounds[6];
  surface->GetBounds(bounds);
  crystalmesh::DistanceBox box =
    crystalmesh::MakeDistanceBox(bounds, this->VoxelSize, this->Dimension, this->Padding);
  const double limit =
    this->MemoryLimit > 0 ? this->MemoryLimit : 0.8 * crystalmesh::PhysicalMemoryBytes();
  const double need = crystalmesh::EstimateDistanceBytes(box);
  if (need > limit)
  {
    const double shrink = std::cbrt(limit / need);
    const int longest = std::max({ box.Dimensions[0], box.Dimensions[1], box.Dimensions[2] });
    vtkErrorMacro("a signed distance image of " << box.Dimensions[0] << " x " << box.Dimensions[1]
      << " x " << box.Dimensions[2] << " voxels would need about " << need / 1073741824.0
      << " GiB, more than the " << limit / 1073741824.0 << " GiB allowed; use at most about "
      << static_cast<int>(longest * shrink * 0.9) << " voxels along the longest side "
      << "(a larger VoxelSize or a smaller Dimension)");
    return 0;
  }

  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    mesh.Points[p] = { static_cast<float>(x[0]), static_cast<float>(x[1]),
      static_cast<float>(x[2]) };
  }

  std::string error;
  auto progress = [this](double f) {
    if (f >= 0)
    {
      this->UpdateProgress(0.05 + 0.95 * f);
    }
    return this->GetAbortExecute() != 0;
  };
  if (!crystalmesh::MeshToDistanceImage(mesh, box, this->OutputArrayName, output, progress, error))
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
