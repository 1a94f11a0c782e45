// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshLevelSetSupport.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLevelSetSampler.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <numeric>
#include <vector>

namespace crystalmesh
{
//------------------------------------------------------------------------------
void UpdateInputData(vtkAlgorithm* algorithm)
{
  for (int c = 0; c < algorithm->GetNumberOfInputConnections(0); ++c)
  {
    if (vtkAlgorithm* upstream = algorithm->GetInputAlgorithm(0, c))
    {
      upstream->Update(algorithm->GetInputConnection(0, c)->GetIndex());
    }
  }
}

//------------------------------------------------------------------------------
void PublishBox(vtkInformation* outInfo, const DistanceBox& box, int dataType)
{
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), box.Extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), box.Origin, 3);
  const double spacing[3] = { box.VoxelSize, box.VoxelSize, box.VoxelSize };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, dataType, 1);
}

//------------------------------------------------------------------------------
bool DistanceImage(const DistanceMesh& mesh, const DistanceBox& box, const char* arrayName,
  vtkImageData* output, const Progress& progress, std::string& error, FarField farField,
  int dataType)
{
  const vtkIdType n = static_cast<vtkIdType>(box.NumberOfPoints());
  vtkSmartPointer<vtkDataArray> phi;
  if (dataType == VTK_FLOAT)
  {
    auto floats = NewArray<vtkFloatArray>(arrayName, n);
    if (!MeshToDistance(mesh, box, floats->GetPointer(0), progress, error, farField))
    {
      return false;
    }
    phi = floats;
  }
  else
  {
    auto doubles = NewArray<vtkDoubleArray>(arrayName, n);
    if (!MeshToDistance(mesh, box, doubles->GetPointer(0), progress, error, farField))
    {
      return false;
    }
    phi = doubles;
  }
  output->SetOrigin(box.Origin);
  output->SetSpacing(box.VoxelSize, box.VoxelSize, box.VoxelSize);
  output->SetExtent(box.Extent[0], box.Extent[1], box.Extent[2], box.Extent[3], box.Extent[4], box.Extent[5]);
  output->GetPointData()->AddArray(phi);
  output->GetPointData()->SetActiveScalars(arrayName);
  return true;
}

//------------------------------------------------------------------------------
void AddSurfaceReport(vtkFieldData* fd, const SurfaceReport& report, bool winding)
{
  AddFieldInt(fd, "SurfaceWindingNumber", winding ? 1 : 0);
  AddFieldCount(fd, "SurfaceHoles", static_cast<vtkIdType>(report.Holes));
  AddFieldValue(fd, "SurfaceHoleLength", report.HoleLength);
  AddFieldCount(fd, "SurfaceParts", static_cast<vtkIdType>(report.Parts));
  AddFieldCount(fd, "SurfaceMisorientedEdges", static_cast<vtkIdType>(report.MisorientedEdges));
  AddFieldCount(fd, "SurfaceFlippedTriangles", static_cast<vtkIdType>(report.FlippedTriangles));
  AddFieldCount(fd, "SurfaceDroppedTriangles", static_cast<vtkIdType>(report.DroppedTriangles));
  AddFieldValue(fd, "SurfaceWeldTolerance", report.WeldTolerance);
  AddFieldCount(fd, "SurfaceCrackEdges", static_cast<vtkIdType>(report.CrackEdges));
  AddFieldValue(fd, "SurfaceCrackTolerance", report.CrackTolerance);
}

//------------------------------------------------------------------------------
bool CollectSurfaces(
  vtkInformationVector* inputs, std::vector<vtkPolyData*>& surfaces, std::string& error)
{
  surfaces.clear();
  for (int c = 0; c < inputs->GetNumberOfInformationObjects(); ++c)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputs, c);
    if (auto surface = vtkPolyData::SafeDownCast(input))
    {
      surfaces.push_back(surface);
      continue;
    }
    auto composite = vtkCompositeDataSet::SafeDownCast(input);
    if (!composite)
    {
      error = std::string("input ") + std::to_string(c + 1) + " is a " +
        (input ? input->GetClassName() : "null object") +
        ": connect triangle surfaces (vtkPolyData), or a multiblock of them";
      return false;
    }
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    it->SkipEmptyNodesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto leaf = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (!leaf)
      {
        error = std::string("the block at flat index ") + std::to_string(it->GetCurrentFlatIndex()) +
          " of the " + composite->GetClassName() + " is a " + it->GetCurrentDataObject()->GetClassName() +
          ": every block must be a triangle surface (vtkPolyData), one material each";
        return false;
      }
      surfaces.push_back(leaf);
    }
  }
  if (surfaces.empty())
  {
    error = "no surface: connect a triangle surface (.stl, .obj, .ply, .off, .vtp), or a "
            "multiblock of them";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool PolygonBounds(vtkPolyData* surface, double bounds[6])
{
  bounds[0] = bounds[2] = bounds[4] = VTK_DOUBLE_MAX;
  bounds[1] = bounds[3] = bounds[5] = -VTK_DOUBLE_MAX;
  if (!surface || !surface->GetPolys() || surface->GetNumberOfPolys() == 0)
  {
    return false;
  }
  vtkDataArray* conn = surface->GetPolys()->GetConnectivityArray();
  vtkPoints* points = surface->GetPoints();
  if (!conn || !points)
  {
    return false;
  }
  for (vtkIdType i = 0; i < conn->GetNumberOfTuples(); ++i)
  {
    double x[3];
    points->GetPoint(static_cast<vtkIdType>(conn->GetComponent(i, 0)), x);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], x[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], x[a]);
    }
  }
  return bounds[0] <= bounds[1];
}

//------------------------------------------------------------------------------
namespace
{
// For each point, the smallest index of a point with exactly the same
// coordinates (-0 equal to 0, as vtkMergePoints with tolerance 0 has it). A
// parallel sort, where a locator's buckets would be crowded by the millions of
// points of an unwelded soup. False if a coordinate is NaN or infinite.
bool EqualPoints(vtkPoints* points, std::vector<vtkIdType>& first)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<std::array<double, 3>> x(static_cast<size_t>(n));
  std::atomic<bool> finite(true);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType p = b; p < e; ++p)
    {
      points->GetPoint(p, x[p].data());
      for (double& c : x[p])
      {
        finite = finite && std::isfinite(c);
        c += 0.0; // -0 becomes +0
      }
    }
  });
  if (!finite)
  {
    return false;
  }
  std::vector<vtkIdType> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), vtkIdType(0));
  vtkSMPTools::Sort(order.begin(), order.end(),
    [&x](vtkIdType a, vtkIdType b) { return x[a] < x[b] || (x[a] == x[b] && a < b); });
  first.resize(static_cast<size_t>(n));
  for (size_t i = 0; i < order.size(); ++i)
  {
    first[order[i]] = i > 0 && x[order[i]] == x[order[i - 1]] ? first[order[i - 1]] : order[i];
  }
  return true;
}

// Merge equal points so that closedness is judged on the shape, not on how
// the file stored it (STL repeats every vertex). Numbers and drops exactly as
// vtkCleanPolyData (tolerance 0, polygons only) does, so closed inputs keep
// their meshes: points in the order the polygons first use them, repeated
// consecutive corners removed, polygons left with fewer than 3 dropped.
bool WeldEqualPoints(vtkPolyData* input, DistanceMesh& mesh, std::string& error)
{
  std::vector<vtkIdType> first;
  if (!EqualPoints(input->GetPoints(), first))
  {
    error = "the input surface has points with NaN or infinite coordinates: remove or fix them";
    return false;
  }
  std::vector<vtkIdType> welded(first.size(), -1);
  std::vector<vtkIdType> corners;
  vtkIdType used = 0;
  auto iter = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    corners.clear();
    for (vtkIdType k = 0; k < npts; ++k)
    {
      vtkIdType& id = welded[first[pts[k]]];
      if (id < 0)
      {
        id = used++;
        double x[3];
        input->GetPoint(pts[k], x);
        mesh.Points.push_back({ x[0], x[1], x[2] });
      }
      if (corners.empty() || id != corners.back())
      {
        corners.push_back(id);
      }
    }
    if (corners.size() > 2 && corners.front() == corners.back())
    {
      corners.pop_back();
    }
    if (corners.size() == 4)
    {
      mesh.Quads.push_back({ static_cast<uint32_t>(corners[0]), static_cast<uint32_t>(corners[1]),
        static_cast<uint32_t>(corners[2]), static_cast<uint32_t>(corners[3]) });
    }
    else
    {
      for (size_t k = 1; k + 1 < corners.size(); ++k)
      {
        mesh.Triangles.push_back({ static_cast<uint32_t>(corners[0]),
          static_cast<uint32_t>(corners[k]), static_cast<uint32_t>(corners[k + 1]) });
      }
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool PolyDataToDistanceMesh(vtkPolyData* input, DistanceMesh& mesh, SurfaceReport& report,
  std::string& error, std::string& warning, double lengthUnit)
{
  if (!input || input->GetNumberOfPolys() == 0 || !input->GetPoints())
  {
    error = "the input surface has no polygons: connect a triangle surface "
            "(.stl, .obj, .ply, .off, .vtp)";
    return false;
  }
  if (!WeldEqualPoints(input, mesh, error))
  {
    return false;
  }
  if (mesh.Triangles.empty() && mesh.Quads.empty())
  {
    error = "the input surface has no polygons with three or more corners";
    return false;
  }
  report = SurfaceReport();
  AnalyzeSurface(mesh, report);
  if (!report.Watertight())
  {
    RepairSurface(mesh, report);
    mesh.SignByWindingNumber = true;
    report.HoleLength *= lengthUnit;
    report.WeldTolerance *= lengthUnit;
    report.CrackTolerance *= lengthUnit;
    warning = report.Summary();
  }
  else if (report.NonManifoldEdges > 0)
  {
    warning = std::to_string(report.NonManifoldEdges) +
      " edges are shared by more than two polygons; the sign of the distance may be wrong near "
      "them";
  }
  return true;
}

//------------------------------------------------------------------------------
std::string MaterialArrayName(int label)
{
  return "MaterialPhi_" + std::to_string(label);
}

//------------------------------------------------------------------------------
void AddMaterialLevelSets(
  vtkImageData* image, const std::vector<int>& labels, const std::vector<vtkDataArray*>& phis)
{
  if (labels.size() < 2)
  {
    return; // one material is the body itself
  }
  auto array = NewArray<vtkIntArray>(MaterialLabelsArray, static_cast<vtkIdType>(labels.size()));
  for (size_t m = 0; m < labels.size(); ++m)
  {
    array->SetValue(static_cast<vtkIdType>(m), labels[m]);
    phis[m]->SetName(MaterialArrayName(labels[m]).c_str());
    image->GetPointData()->AddArray(phis[m]);
  }
  image->GetFieldData()->AddArray(array);
}

//------------------------------------------------------------------------------
bool ReadMaterialLevelSets(vtkImageData* image,
  std::vector<vtkSmartPointer<vtkLevelSetSampler>>& samplers, MaterialLevelSets& materials,
  std::string& error)
{
  samplers.clear();
  materials = MaterialLevelSets();
  vtkDataArray* labels =
    image ? vtkArrayDownCast<vtkDataArray>(image->GetFieldData()->GetAbstractArray(MaterialLabelsArray))
          : nullptr;
  if (!labels || labels->GetNumberOfTuples() < 2)
  {
    return true; // one material is the body itself: the single-material pipeline
  }
  for (vtkIdType m = 0; m < labels->GetNumberOfTuples(); ++m)
  {
    const int label = static_cast<int>(labels->GetComponent(m, 0));
    const std::string name = MaterialArrayName(label);
    vtkDataArray* phi = image->GetPointData()->GetArray(name.c_str());
    auto sampler = vtkSmartPointer<vtkLevelSetSampler>::New();
    if (!phi || !sampler->SetLevelSet(image, phi))
    {
      error = "the level set lists material " + std::to_string(label) + " in " +
        MaterialLabelsArray + " but " +
        (phi ? "its array " + name + " is not a level set: " + sampler->GetLastError()
             : "has no point array " + name) +
        ". Make the level set with Labels To Signed Distance (all labels) or give one array per "
        "material";
      samplers.clear();
      materials = MaterialLevelSets();
      return false;
    }
    samplers.push_back(sampler);
    materials.Labels.push_back(label);
    materials.Phi.push_back(&sampler->GetGrid());
  }
  return true;
}
}
