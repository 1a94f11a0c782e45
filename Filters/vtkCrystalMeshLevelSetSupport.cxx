// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshLevelSetSupport.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkCleanPolyData.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <unordered_map>

namespace crystalmesh
{
//------------------------------------------------------------------------------
void UpdateInputData(vtkAlgorithm* algorithm)
{
  if (vtkAlgorithm* upstream = algorithm->GetInputAlgorithm(0, 0))
  {
    upstream->Update(algorithm->GetInputConnection(0, 0)->GetIndex());
  }
}

//------------------------------------------------------------------------------
void PublishBox(vtkInformation* outInfo, const DistanceBox& box)
{
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), box.Extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), box.Origin, 3);
  const double spacing[3] = { box.VoxelSize, box.VoxelSize, box.VoxelSize };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
}

//------------------------------------------------------------------------------
bool DistanceImage(const DistanceMesh& mesh, const DistanceBox& box, const char* arrayName,
  vtkImageData* output, const Progress& progress, std::string& error)
{
  auto phi = NewArray<vtkFloatArray>(arrayName, static_cast<vtkIdType>(box.NumberOfPoints()));
  if (!MeshToDistance(mesh, box, phi->GetPointer(0), progress, error))
  {
    return false;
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
bool PolyDataToDistanceMesh(vtkPolyData* input, DistanceMesh& mesh, SurfaceReport& report,
  std::string& error, std::string& warning)
{
  if (!input || input->GetNumberOfPolys() == 0)
  {
    error = "the input surface has no polygons: connect a triangle surface "
            "(.stl, .obj, .ply, .off, .vtp)";
    return false;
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

  auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    if (npts < 3)
    {
      continue;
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
  if (mesh.Triangles.empty() && mesh.Quads.empty())
  {
    error = "the input surface has no polygons with three or more corners";
    return false;
  }
  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    mesh.Points[p] = { static_cast<float>(x[0]), static_cast<float>(x[1]),
      static_cast<float>(x[2]) };
  }
  report = SurfaceReport();
  AnalyzeSurface(mesh, report);
  if (!report.Watertight())
  {
    RepairSurface(mesh, report);
    mesh.SignByWindingNumber = true;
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

}
