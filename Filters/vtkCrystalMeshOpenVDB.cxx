#include "vtkCrystalMeshOpenVDB.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <unistd.h>

namespace crystalmesh
{
namespace
{
// Half-width of the exactly computed band, in voxels.
constexpr int NarrowBandVoxels = 3;

// Lets OpenVDB report progress and ask whether the user aborted.
struct Interrupter
{
  const std::function<bool(double)>* Progress;
  double From, To; // the part of the whole conversion this step covers
  bool Interrupted = false;
  void start(const char* = nullptr) {}
  void end() {}
  bool wasInterrupted(int percent = -1)
  {
    if (!this->Interrupted && *this->Progress)
    {
      this->Interrupted =
        (*this->Progress)(percent >= 0 ? From + (To - From) * percent / 100.0 : -1.0);
    }
    return this->Interrupted;
  }
};
}

//------------------------------------------------------------------------------
DistanceBox MakeDistanceBox(
  const double bounds[6], double voxelSize, int voxelsAlongLongestSide, int padding)
{
  DistanceBox box;
  double longest = 0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  box.VoxelSize = voxelSize > 0 ? voxelSize : longest / std::max(1, voxelsAlongLongestSide);
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    const int inner = std::max(1, static_cast<int>(std::ceil(length / box.VoxelSize)));
    box.Dimensions[a] = inner + 1 + 2 * padding;
    // Centre the shape in the box.
    box.Origin[a] = bounds[2 * a] + 0.5 * length -
      0.5 * (box.Dimensions[a] - 1) * box.VoxelSize;
  }
  return box;
}

//------------------------------------------------------------------------------
double EstimateDistanceBytes(const DistanceBox& box)
{
  // VTK's float image, OpenVDB's dense-as-sparse tree (about 2x) and the
  // index grid OpenVDB builds next to it.
  const double voxels =
    static_cast<double>(box.Dimensions[0]) * box.Dimensions[1] * box.Dimensions[2];
  return voxels * (4.0 + 8.0 + 4.0);
}

//------------------------------------------------------------------------------
double PhysicalMemoryBytes()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * pageSize : 8.0e9;
}

//------------------------------------------------------------------------------
bool MeshToDistanceImage(const DistanceMesh& mesh, const DistanceBox& box, const char* arrayName,
  vtkImageData* output, const std::function<bool(double)>& progress, std::string& error)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });

  // Work in the box's index space: voxel (i, j, k) of the image is voxel
  // (i, j, k) of the OpenVDB grid, so no transform rounding can shift it.
  std::vector<openvdb::Vec3s> points(mesh.Points.size());
  for (size_t p = 0; p < mesh.Points.size(); ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      points[p][a] = static_cast<float>((mesh.Points[p][a] - box.Origin[a]) / box.VoxelSize);
    }
  }
  std::vector<openvdb::Vec3I> triangles(mesh.Triangles.size());
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    triangles[t] = openvdb::Vec3I(mesh.Triangles[t][0], mesh.Triangles[t][1], mesh.Triangles[t][2]);
  }
  std::vector<openvdb::Vec4I> quads(mesh.Quads.size());
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    quads[q] = openvdb::Vec4I(mesh.Quads[q][0], mesh.Quads[q][1], mesh.Quads[q][2], mesh.Quads[q][3]);
  }

  // Exact distances in a narrow band around the surface (OpenVDB's flood
  // fill gives the sign), then fast sweeping extends them to every voxel of
  // the box: true distances everywhere, never the +-background a narrow band
  // leaves outside it.
  const float band = static_cast<float>(NarrowBandVoxels);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
  Interrupter interrupter{ &progress, 0.0, 0.6 };
  openvdb::FloatGrid::Ptr grid;
  try
  {
    grid = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(
      interrupter, *xform, points, triangles, quads, band, band);
    if (!interrupter.Interrupted && grid)
    {
      openvdb::BoolGrid mask(false);
      mask.setTransform(xform);
      mask.tree().fill(openvdb::CoordBBox(openvdb::Coord(0, 0, 0),
                         openvdb::Coord(box.Dimensions[0] - 1, box.Dimensions[1] - 1,
                           box.Dimensions[2] - 1)),
        true, true);
      if (progress)
      {
        interrupter.Interrupted = progress(0.6);
      }
      if (!interrupter.Interrupted)
      {
        grid = openvdb::tools::maskSdf(*grid, mask, false, 1);
      }
    }
  }
  catch (const std::exception& e)
  {
    error = std::string("OpenVDB could not convert the surface: ") + e.what();
    return false;
  }
  if (interrupter.Interrupted || !grid)
  {
    error = "the signed distance computation was aborted";
    return false;
  }

  output->SetOrigin(box.Origin);
  output->SetSpacing(box.VoxelSize, box.VoxelSize, box.VoxelSize);
  output->SetDimensions(box.Dimensions);
  vtkNew<vtkFloatArray> phi;
  phi->SetName(arrayName);
  const vtkIdType n =
    static_cast<vtkIdType>(box.Dimensions[0]) * box.Dimensions[1] * box.Dimensions[2];
  phi->SetNumberOfTuples(n);
  float* out = phi->GetPointer(0);
  const float scale = static_cast<float>(box.VoxelSize);
  const openvdb::FloatGrid& cgrid = *grid;
  const int nx = box.Dimensions[0], ny = box.Dimensions[1];
  vtkSMPTools::For(0, box.Dimensions[2], [&](vtkIdType k0, vtkIdType k1) {
    openvdb::FloatGrid::ConstAccessor acc = cgrid.getConstAccessor();
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        float* row = out + (static_cast<vtkIdType>(k) * ny + j) * nx;
        for (int i = 0; i < nx; ++i)
        {
          row[i] = scale * acc.getValue(openvdb::Coord(i, j, static_cast<int>(k)));
        }
      }
    }
  });
  output->GetPointData()->AddArray(phi);
  output->GetPointData()->SetActiveScalars(arrayName);
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}
