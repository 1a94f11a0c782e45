#include "vtkCrystalMeshOpenVDB.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/math/Proximity.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <unistd.h>

namespace crystalmesh
{
namespace
{
// Half-width of the exactly computed band, in voxels.
constexpr int NarrowBandVoxels = 3;
// Within this many voxels of the surface the distance is exact (not renormalized).
constexpr float ExactBandVoxels = 2.0f;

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
double PhysicalMemoryBytes()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * pageSize : 8.0e9;
}

//------------------------------------------------------------------------------
double EffectiveMemoryLimit(double limit)
{
  return limit > 0 ? limit : 0.8 * PhysicalMemoryBytes();
}

namespace
{
// Voxels per axis (as doubles, so absurd sizes cannot overflow) and bytes.
void BoxSize(const double bounds[6], double voxelSize, int padding, double dims[3], double& bytes)
{
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    dims[a] = std::max(1.0, std::ceil(length / voxelSize)) + 1.0 + 2.0 * padding;
  }
  // VTK's float image, OpenVDB's tree and the mask fast sweeping builds.
  bytes = dims[0] * dims[1] * dims[2] * (4.0 + 8.0 + 4.0);
}
}

//------------------------------------------------------------------------------
bool MakeDistanceBox(const double bounds[6], double voxelSize, int voxelsAlongLongestSide,
  int padding, double memoryLimit, DistanceBox& box, std::string& error)
{
  std::ostringstream msg;
  double longest = 0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (!std::isfinite(longest) || !(longest > 0))
  {
    error = "the shape has empty or non-finite bounds";
    return false;
  }
  if (!std::isfinite(voxelSize) || voxelSize < 0 || (voxelSize == 0 && voxelsAlongLongestSide < 2) ||
    padding < 0)
  {
    msg << "the voxel size must be finite and positive (or 0 to give voxels along the longest "
           "side, at least 2), and the padding not negative; got voxel size "
        << voxelSize << ", " << voxelsAlongLongestSide << " voxels, padding " << padding;
    error = msg.str();
    return false;
  }
  const double h = voxelSize > 0 ? voxelSize : longest / voxelsAlongLongestSide;
  double dims[3], bytes;
  BoxSize(bounds, h, padding, dims, bytes);
  const double limit = EffectiveMemoryLimit(memoryLimit);
  const double maxAxis = 1 << 24; // OpenVDB's index space is 32-bit; keep far from it
  if (bytes > limit || std::max({ dims[0], dims[1], dims[2] }) > maxAxis)
  {
    // The finest resolution that fits, padding included.
    int fits = static_cast<int>(std::min(longest / h, maxAxis));
    double coarser = h;
    while (fits > 2)
    {
      fits = static_cast<int>(fits * 0.9);
      coarser = longest / fits;
      double d[3], b;
      BoxSize(bounds, coarser, padding, d, b);
      if (b <= limit)
      {
        break;
      }
    }
    msg << "a signed distance image of " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " voxels would need about " << bytes / 1073741824.0 << " GiB, more than the "
        << limit / 1073741824.0 << " GiB allowed; use at most " << fits
        << " voxels along the longest side (a voxel size of at least " << coarser << ")";
    error = msg.str();
    return false;
  }
  box.VoxelSize = h;
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    box.Dimensions[a] = static_cast<int>(dims[a]);
    // Centre the shape in the box.
    box.Origin[a] = bounds[2 * a] + 0.5 * length - 0.5 * (box.Dimensions[a] - 1) * h;
    box.Extent[2 * a] = 0;
    box.Extent[2 * a + 1] = box.Dimensions[a] - 1;
  }
  return true;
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
std::function<bool(double)> AlgorithmProgress(vtkAlgorithm* algorithm, double from, double to)
{
  return [algorithm, from, to](double f) {
    if (f >= 0)
    {
      algorithm->UpdateProgress(from + (to - from) * f);
    }
    return algorithm->GetAbortExecute() != 0;
  };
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
bool PolyDataToDistanceMesh(vtkPolyData* input, bool requireClosed, DistanceMesh& mesh,
  std::string& error, std::string& warning)
{
  if (!input || input->GetNumberOfPolys() == 0)
  {
    error = "the input surface has no polygons: connect a closed triangle surface "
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

  std::unordered_map<uint64_t, int> edgeUses;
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
    for (vtkIdType e = 0; e < npts; ++e)
    {
      uint64_t a = static_cast<uint64_t>(pts[e]);
      uint64_t b = static_cast<uint64_t>(pts[(e + 1) % npts]);
      ++edgeUses[a < b ? (a << 32) | b : (b << 32) | a];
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
  vtkIdType open = 0, overShared = 0;
  for (const auto& e : edgeUses)
  {
    open += e.second == 1 ? 1 : 0;
    overShared += e.second > 2 ? 1 : 0;
  }
  if (requireClosed && open > 0)
  {
    error = "the input surface is not closed: " + std::to_string(open) +
      " edges belong to only one polygon. Fill its holes first (for example vtkFillHolesFilter "
      "or MeshLab's 'Close Holes'), or give a signed distance image";
    return false;
  }
  if (overShared > 0)
  {
    warning = std::to_string(overShared) +
      " edges are shared by more than two polygons; the sign of the distance may be wrong near "
      "them";
  }
  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    mesh.Points[p] = { static_cast<float>(x[0]), static_cast<float>(x[1]),
      static_cast<float>(x[2]) };
  }
  return true;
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
    // Exact distances to the polygons within the band, then OpenVDB's
    // renormalization of the voxels that straddle the surface (fewer sign
    // flips than without it).
    // One pass gives the signed band and, per voxel, its closest polygon.
    std::vector<openvdb::Vec4I> polygons;
    polygons.reserve(triangles.size() + quads.size());
    for (const auto& t : triangles)
    {
      polygons.emplace_back(t[0], t[1], t[2], openvdb::util::INVALID_IDX);
    }
    polygons.insert(polygons.end(), quads.begin(), quads.end());
    openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec4I> adapter(
      points, polygons);
    openvdb::Int32Grid closest(0);
    grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
      interrupter, adapter, *xform, band, band, 0, &closest);
    // Renormalization moves the voxels next to the surface by up to 0.45
    // voxel (measured on the bunny), which the compressed boundary would
    // inherit: near the surface, keep its sign but take the exact distance
    // to the closest polygon.
    if (!interrupter.Interrupted && grid)
    {
      // Leaf by leaf in parallel (LeafManager::foreach is threaded).
      openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid->tree());
      leaves.foreach([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        const auto* indexLeaf = closest.tree().probeConstLeaf(leaf.origin());
        if (!indexLeaf)
        {
          return;
        }
        for (auto v = leaf.beginValueOn(); v; ++v)
        {
          const int p = indexLeaf->getValue(v.pos());
          if (p < 0 || static_cast<size_t>(p) >= polygons.size())
          {
            continue;
          }
          const openvdb::Vec3d x = v.getCoord().asVec3d();
          const openvdb::Vec4I& q = polygons[p];
          openvdb::Vec3d uvw;
          auto corner = [&](int k) { return openvdb::Vec3d(points[q[k]]); };
          double u = (openvdb::math::closestPointOnTriangleToPoint(
                        corner(0), corner(1), corner(2), x, uvw) - x).length();
          if (q[3] != openvdb::util::INVALID_IDX)
          {
            u = std::min(u, (openvdb::math::closestPointOnTriangleToPoint(
                               corner(0), corner(2), corner(3), x, uvw) - x).length());
          }
          // A renormalized value far below the exact distance marks a voxel
          // whose sign is in doubt: keep that small value there.
          if (u < ExactBandVoxels && std::abs(*v) >= 0.5f * u)
          {
            v.setValue(std::copysign(static_cast<float>(u), *v));
          }
        }
      });
    }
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
  output->SetExtent(box.Extent[0], box.Extent[1], box.Extent[2], box.Extent[3], box.Extent[4], box.Extent[5]);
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
