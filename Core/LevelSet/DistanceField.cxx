// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/DistanceField.h"

#include "Common/Geometry.h"
#include "Common/Memory.h"
#include "LevelSet/WindingNumber.h"

#include "vtkSMPTools.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <limits>
#include <mutex>
#include <sstream>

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
  const Progress* Report;
  double From, To; // the part of the whole conversion this step covers
  bool Interrupted = false;
  void start(const char* = nullptr) {}
  void end() {}
  bool wasInterrupted(int percent = -1)
  {
    if (!this->Interrupted && *this->Report)
    {
      this->Interrupted =
        (*this->Report)(percent >= 0 ? From + (To - From) * percent / 100.0 : -1.0);
    }
    return this->Interrupted;
  }
};

// Voxels per axis (as doubles, so absurd sizes cannot overflow) and bytes.
void BoxSize(const double bounds[6], double voxelSize, int padding, double dims[3], double& bytes)
{
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    dims[a] = std::max(1.0, StepsToCover(length, voxelSize)) + 1.0 + 2.0 * padding;
  }
  // The double image, OpenVDB's tree and the float mask or scratch distances.
  bytes = dims[0] * dims[1] * dims[2] * (8.0 + 8.0 + 4.0);
}

// The polygons in the box's index space (voxel (i, j, k) of the grid is
// voxel (i, j, k) of the box, so no transform rounding can shift it), with
// triangles as quads whose fourth corner is invalid.
struct IndexSpaceMesh
{
  std::vector<openvdb::Vec3s> Points;
  std::vector<openvdb::Vec4I> Polygons;

  IndexSpaceMesh(const DistanceMesh& mesh, const DistanceBox& box)
    : Points(mesh.Points.size())
  {
    for (size_t p = 0; p < mesh.Points.size(); ++p)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Points[p][a] = static_cast<float>((mesh.Points[p][a] - box.Origin[a]) / box.VoxelSize);
      }
    }
    this->Polygons.reserve(mesh.Triangles.size() + mesh.Quads.size());
    for (const auto& t : mesh.Triangles)
    {
      this->Polygons.emplace_back(t[0], t[1], t[2], openvdb::util::INVALID_IDX);
    }
    for (const auto& q : mesh.Quads)
    {
      this->Polygons.emplace_back(q[0], q[1], q[2], q[3]);
    }
  }

  // The exact distance from x to polygon p.
  double Distance(size_t p, const openvdb::Vec3d& x) const
  {
    const openvdb::Vec4I& q = this->Polygons[p];
    openvdb::Vec3d uvw;
    auto corner = [&](int k) { return openvdb::Vec3d(this->Points[q[k]]); };
    double u =
      (openvdb::math::closestPointOnTriangleToPoint(corner(0), corner(1), corner(2), x, uvw) - x)
        .length();
    if (q[3] != openvdb::util::INVALID_IDX)
    {
      u = std::min(u,
        (openvdb::math::closestPointOnTriangleToPoint(corner(0), corner(2), corner(3), x, uvw) - x)
          .length());
    }
    return u;
  }
};

// Exact distances in a narrow band around the surface (OpenVDB's flood fill
// gives the sign). OpenVDB renormalizes the voxels that straddle the surface
// (fewer sign flips than without it), but that moves them by up to 0.45
// voxel (measured on the bunny), which the compressed boundary would inherit:
// near the surface, keep the sign but take the exact distance to the closest
// polygon.
openvdb::FloatGrid::Ptr ExactBand(const IndexSpaceMesh& mesh, const openvdb::math::Transform& xform,
  Interrupter& interrupter, bool alwaysExact)
{
  const float band = static_cast<float>(NarrowBandVoxels);
  openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec4I> adapter(
    mesh.Points, mesh.Polygons);
  openvdb::Int32Grid closest(0); // per voxel, its closest polygon
  openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
    interrupter, adapter, xform, band, band, 0, &closest);
  if (interrupter.Interrupted || !grid)
  {
    return grid;
  }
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
      if (p < 0 || static_cast<size_t>(p) >= mesh.Polygons.size())
      {
        continue;
      }
      const double u = mesh.Distance(static_cast<size_t>(p), v.getCoord().asVec3d());
      // A renormalized value far below the exact distance marks a voxel
      // whose sign is in doubt: keep that small value there.
      if (alwaysExact || (u < ExactBandVoxels && std::abs(*v) >= 0.5f * u))
      {
        v.setValue(std::copysign(static_cast<float>(u), *v));
      }
    }
  });
  return grid;
}

// out[v] = f(the grid's value at voxel v, out[v]) for every voxel of the
// box, in parallel over z slabs (each with its own accessor).
template <typename T, typename F>
void MapGridOverBox(const openvdb::FloatGrid& grid, const DistanceBox& box, T* out, F f)
{
  const int nx = box.Dimensions[0], ny = box.Dimensions[1];
  vtkSMPTools::For(0, box.Dimensions[2], [&](vtkIdType k0, vtkIdType k1) {
    openvdb::FloatGrid::ConstAccessor acc = grid.getConstAccessor();
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        T* row = out + (static_cast<vtkIdType>(k) * ny + j) * nx;
        for (int i = 0; i < nx; ++i)
        {
          row[i] = f(acc.getValue(openvdb::Coord(i, j, static_cast<int>(k))), row[i]);
        }
      }
    }
  });
}

// Copy the grid's values (voxels) over the whole box in world units. The
// scaling is the last step and in double, so that a shape scaled by any
// factor gets exactly its distances scaled (floats in world units round
// differently at each scale, and the meshes then part).
template <typename T>
void CopyOut(const openvdb::FloatGrid& grid, const DistanceBox& box, T* out)
{
  const double h = box.VoxelSize;
  MapGridOverBox(grid, box, out, [h](float value, T) { return static_cast<T>(h * value); });
}

// Distances in voxels to world units, as CopyOut, negated where
// `negate(voxel)` (the inside, when the sign is not in the voxels yet).
template <typename T, typename Negate>
void ToWorld(const std::vector<float>& voxels, const DistanceBox& box, T* phi, Negate negate)
{
  const double h = box.VoxelSize;
  vtkSMPTools::For(0, static_cast<vtkIdType>(voxels.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      phi[i] = static_cast<T>(negate(i) ? -h * voxels[i] : h * voxels[i]);
    }
  });
}

// Inside (-1) or outside (+1) for every voxel of the box, x fastest, from
// the winding number: inside where |w| > 1/2 (the absolute value makes a
// flipped part a body, and an inward shell inside an outward one a hollow).
// w is smooth away from the triangles, so it is evaluated at the corners of
// blocks of Block voxels and a block no triangle's bounds come near, whose
// corners agree with a margin, takes their side; others split in eight,
// down to single voxels.
class WindingSigns
{
public:
  static constexpr int Block = 8;
  static constexpr double Margin = 0.1; // corners this far from 1/2 may fill a block
  static constexpr double CloseToHalf = 0.05, CloseAccuracy = 8.0;
  // Inside is |w| above 1/2 by more than the tree's error: one open triangle
  // or sheet has |w| up to exactly 1/2 beside it, and must not come out inside.
  static constexpr float Threshold = 0.5f + 1e-3f;

  WindingSigns(const DistanceMesh& mesh, const DistanceBox& box)
    : Box(box)
    , Winding(IndexSpace(mesh.Points, box), mesh.Triangles)
    , Near(box.NumberOfPoints(), 0)
    , Values(box.NumberOfPoints(), 0.0f)
  {
    // Voxels within a voxel of a triangle's bounds: w may jump there.
    const int* d = box.Dimensions;
    for (const auto& t : mesh.Triangles)
    {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
      {
        double l = HUGE_VAL, h = -HUGE_VAL;
        for (int k = 0; k < 3; ++k)
        {
          const double x = (mesh.Points[t[k]][a] - box.Origin[a]) / box.VoxelSize;
          l = std::min(l, x);
          h = std::max(h, x);
        }
        lo[a] = std::max(0, static_cast<int>(std::floor(l)) - 1);
        hi[a] = std::min(d[a] - 1, static_cast<int>(std::ceil(h)) + 1);
      }
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          std::fill_n(&this->Near[this->Index(lo[0], j, k)], hi[0] - lo[0] + 1, 1);
        }
      }
    }
  }

  // Fills Values; false when `progress` aborted.
  bool Run(const Progress& progress, double from, double to)
  {
    const int* d = this->Box.Dimensions;
    const int blocks[3] = { (d[0] + Block - 1) / Block, (d[1] + Block - 1) / Block,
      (d[2] + Block - 1) / Block };
    std::atomic<int> done(0);
    std::atomic<bool> aborted(false);
    vtkSMPTools::For(0, static_cast<vtkIdType>(blocks[2]), [&](vtkIdType k0, vtkIdType k1) {
      for (vtkIdType bk = k0; bk < k1 && !aborted; ++bk)
      {
        for (int bj = 0; bj < blocks[1]; ++bj)
        {
          for (int bi = 0; bi < blocks[0]; ++bi)
          {
            const int lo[3] = { bi * Block, bj * Block, static_cast<int>(bk) * Block };
            const int hi[3] = { std::min(lo[0] + Block, d[0]), std::min(lo[1] + Block, d[1]),
              std::min(lo[2] + Block, d[2]) };
            this->Fill(lo, hi);
          }
        }
        const int n = ++done;
        if (progress && vtkSMPTools::GetSingleThread() &&
          progress(from + (to - from) * n / blocks[2]))
        {
          aborted = true;
        }
      }
    });
    return !aborted;
  }

  /** |w| per voxel where it was evaluated; 1 or 0 inside blocks that took their corners' side. */
  const std::vector<float>& GetValues() const { return this->Values; }
  bool Inside(size_t voxel) const { return this->Values[voxel] > Threshold; }
  size_t Index(int i, int j, int k) const
  {
    return (static_cast<size_t>(k) * this->Box.Dimensions[1] + j) * this->Box.Dimensions[0] + i;
  }

private:
  // |w| at voxel (i, j, k). Close to 1/2 the tree's error could decide the
  // side (and differently for the same shape at another scale): there it is
  // evaluated again, much closer.
  double W(int i, int j, int k) const
  {
    const double p[3] = { double(i), double(j), double(k) };
    const double w = std::abs(this->Winding.Evaluate(p));
    return std::abs(w - Threshold) < CloseToHalf ? std::abs(this->Winding.Evaluate(p, CloseAccuracy)) : w;
  }

  // The tree is built and queried in the box's index space, where the same
  // shape at any scale has the same coordinates.
  static std::vector<std::array<float, 3>> IndexSpace(
    const std::vector<std::array<double, 3>>& points, const DistanceBox& box)
  {
    std::vector<std::array<float, 3>> index(points.size());
    for (size_t p = 0; p < points.size(); ++p)
    {
      for (int a = 0; a < 3; ++a)
      {
        index[p][a] = static_cast<float>((points[p][a] - box.Origin[a]) / box.VoxelSize);
      }
    }
    return index;
  }

  // The voxels [lo, hi) (half-open per axis): one side for all when no
  // triangle comes near and the corner voxels agree, else split in eight.
  void Fill(const int lo[3], const int hi[3])
  {
    const bool single = hi[0] - lo[0] == 1 && hi[1] - lo[1] == 1 && hi[2] - lo[2] == 1;
    if (single)
    {
      this->Values[this->Index(lo[0], lo[1], lo[2])] = static_cast<float>(this->W(lo[0], lo[1], lo[2]));
      return;
    }
    if (!this->TouchesTriangles(lo, hi))
    {
      double w0 = 0;
      bool agree = true;
      for (int c = 0; c < 8 && agree; ++c)
      {
        const double w = this->W(c & 1 ? hi[0] - 1 : lo[0], c & 2 ? hi[1] - 1 : lo[1], c & 4 ? hi[2] - 1 : lo[2]);
        w0 = c == 0 ? w : w0;
        agree = std::abs(w - Threshold) > Margin && (w > Threshold) == (w0 > Threshold);
      }
      if (agree)
      {
        this->Set(lo, hi, w0 > Threshold ? 1.0f : 0.0f);
        return;
      }
    }
    const int mid[3] = { (lo[0] + hi[0] + 1) / 2, (lo[1] + hi[1] + 1) / 2, (lo[2] + hi[2] + 1) / 2 };
    for (int c = 0; c < 8; ++c)
    {
      const int a[3] = { c & 1 ? mid[0] : lo[0], c & 2 ? mid[1] : lo[1], c & 4 ? mid[2] : lo[2] };
      const int b[3] = { c & 1 ? hi[0] : mid[0], c & 2 ? hi[1] : mid[1], c & 4 ? hi[2] : mid[2] };
      if (a[0] < b[0] && a[1] < b[1] && a[2] < b[2])
      {
        this->Fill(a, b);
      }
    }
  }

  bool TouchesTriangles(const int lo[3], const int hi[3]) const
  {
    for (int z = lo[2]; z < hi[2]; ++z)
    {
      for (int y = lo[1]; y < hi[1]; ++y)
      {
        const int8_t* row = &this->Near[this->Index(lo[0], y, z)];
        if (std::find(row, row + (hi[0] - lo[0]), 1) != row + (hi[0] - lo[0]))
        {
          return true;
        }
      }
    }
    return false;
  }

  void Set(const int lo[3], const int hi[3], float value)
  {
    for (int z = lo[2]; z < hi[2]; ++z)
    {
      for (int y = lo[1]; y < hi[1]; ++y)
      {
        std::fill_n(&this->Values[this->Index(lo[0], y, z)], hi[0] - lo[0], value);
      }
    }
  }

  const DistanceBox& Box;
  const WindingNumber Winding;
  std::vector<int8_t> Near;
  std::vector<float> Values;
};

// |band| (voxels) at the band's voxels, the float maximum elsewhere: the
// seeds the chamfer passes extend.
void SeedFromBand(const openvdb::FloatGrid& band, const DistanceBox& box, float* d)
{
  const int nx = box.Dimensions[0], ny = box.Dimensions[1], nz = box.Dimensions[2];
  std::fill_n(d, box.NumberOfPoints(), std::numeric_limits<float>::max());
  for (auto v = band.cbeginValueOn(); v; ++v)
  {
    const openvdb::Coord c = v.getCoord();
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < nx && c[1] < ny && c[2] < nz)
    {
      d[c[0] + static_cast<size_t>(nx) * (c[1] + static_cast<size_t>(ny) * c[2])] = std::abs(*v);
    }
  }
}

// Two chamfer passes over the box's 3 x 3 x 3 neighbourhoods (weights 1,
// sqrt 2, sqrt 3 voxels) extend the unsigned distances `d` (voxels) to every voxel:
// never below the distance (a path's length), up to 12% above it far from
// the seeds, exact at them. Voxels off the
// box's faces take the offsets straight; the faces check their neighbours.
void ChamferPasses(float* d, const DistanceBox& box)
{
  const int nx = box.Dimensions[0], ny = box.Dimensions[1], nz = box.Dimensions[2];
  const float weight[4] = { 0, 1, std::sqrt(2.0f), std::sqrt(3.0f) };
  const ptrdiff_t sy = nx, sz = static_cast<ptrdiff_t>(nx) * ny;
  for (int pass = 0; pass < 2; ++pass)
  {
    const int step = pass == 0 ? 1 : -1;
    // The 13 neighbours already visited in this pass's raster order.
    int nd[13][3];
    ptrdiff_t offset[13];
    float w[13];
    int count = 0;
    for (int dk = -1; dk <= 0; ++dk)
    {
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          if (dk == 0 && (dj > 0 || (dj == 0 && di >= 0)))
          {
            continue;
          }
          nd[count][0] = step * di;
          nd[count][1] = step * dj;
          nd[count][2] = step * dk;
          offset[count] = step * (di + dj * sy + dk * sz);
          w[count] = weight[std::abs(di) + std::abs(dj) + std::abs(dk)];
          ++count;
        }
      }
    }
    for (int k = pass == 0 ? 0 : nz - 1; k >= 0 && k < nz; k += step)
    {
      for (int j = pass == 0 ? 0 : ny - 1; j >= 0 && j < ny; j += step)
      {
        const bool face = k == (pass == 0 ? 0 : nz - 1) || j == 0 || j == ny - 1;
        for (int i = pass == 0 ? 0 : nx - 1; i >= 0 && i < nx; i += step)
        {
          float* here = d + i + j * sy + k * sz;
          float best = *here;
          if (!face && i > 0 && i < nx - 1)
          {
            for (int c = 0; c < 13; ++c)
            {
              best = std::min(best, here[offset[c]] + w[c]);
            }
          }
          else
          {
            for (int c = 0; c < 13; ++c)
            {
              const int x = i + nd[c][0], y = j + nd[c][1], z = k + nd[c][2];
              if (x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz)
              {
                best = std::min(best, here[offset[c]] + w[c]);
              }
            }
          }
          *here = best;
        }
      }
    }
  }
}

// The signed distance of the winding path, into `phi` (world units): exact
// within the band about the triangles; where the winding number's side
// changes away from them (across a hole), the distance to where |w| = 1/2
// between the two voxels, linearly interpolated (so a voxel on that surface
// gets about 0, whichever side rounding puts it); and elsewhere the distance
// to those, by the chamfer passes. The sign is the winding number's.
template <typename T>
void WindingDistance(
  const openvdb::FloatGrid& band, const WindingSigns& signs, const DistanceBox& box, T* phi)
{
  const int nx = box.Dimensions[0], ny = box.Dimensions[1], nz = box.Dimensions[2];
  std::vector<float> distance(box.NumberOfPoints()); // voxels, unsigned until the end
  float* d = distance.data();
  SeedFromBand(band, box, d);
  const auto& w = signs.GetValues();
  const size_t stride[3] = { 1, static_cast<size_t>(nx), static_cast<size_t>(nx) * ny };
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const size_t at = signs.Index(i, j, k);
        const int index[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          const size_t next = at + stride[a];
          // A change of side with no triangle near: the hole's 1/2 isosurface.
          if (index[a] + 1 < box.Dimensions[a] && signs.Inside(at) != signs.Inside(next) && d[at] > 1 &&
            d[next] > 1)
          {
            const float t = std::clamp((WindingSigns::Threshold - w[at]) / (w[next] - w[at]), 0.0f, 1.0f);
            d[at] = std::min(d[at], t);
            d[next] = std::min(d[next], 1 - t);
          }
        }
      }
    }
  }
  ChamferPasses(d, box);
  ToWorld(distance, box, phi, [&](vtkIdType i) { return signs.Inside(static_cast<size_t>(i)); });
}

// The closed path's chamfered distance, into `phi` (world units): the band's
// distances extended by the chamfer passes, with the band's sign (OpenVDB's
// flood fill carries it to every voxel of the grid, inside the band or not).
template <typename T>
void ChamferDistance(const openvdb::FloatGrid& band, const DistanceBox& box, T* phi)
{
  std::vector<float> d(box.NumberOfPoints()); // voxels
  SeedFromBand(band, box, d.data());
  ChamferPasses(d.data(), box);
  MapGridOverBox(band, box, d.data(), [](float value, float u) { return value < 0 ? -u : u; });
  ToWorld(d, box, phi, [](vtkIdType) { return false; });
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
namespace
{
template <typename T>
bool MeshToDistanceAs(const DistanceMesh& mesh, const DistanceBox& box, T* phi,
  const Progress& progress, std::string& error, FarField farField)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  const IndexSpaceMesh indexMesh(mesh, box);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
  const bool winding = mesh.SignByWindingNumber;
  Interrupter interrupter{ &progress, 0.0, winding ? 0.2 : 0.6 };
  openvdb::FloatGrid::Ptr grid;
  try
  {
    grid = ExactBand(indexMesh, *xform, interrupter, winding);
    if (winding && !interrupter.Interrupted && grid)
    {
      WindingSigns signs(mesh, box);
      if (!signs.Run(progress, 0.2, 0.8))
      {
        error = "the signed distance computation was aborted";
        return false;
      }
      const auto& w = signs.GetValues();
      if (std::none_of(w.begin(), w.end(), [](float v) { return v > WindingSigns::Threshold; }))
      {
        error = "the surface has no inside: its winding number is below 1/2 everywhere (a single "
                "open sheet or a plane encloses nothing). Give a closed surface, a shape with a "
                "volume, or a signed distance image";
        return false;
      }
      WindingDistance(*grid, signs, box, phi);
      if (progress)
      {
        progress(1.0);
      }
      return true;
    }
    if (!interrupter.Interrupted && grid && farField == FarField::Chamfer)
    {
      ChamferDistance(*grid, box, phi);
      if (progress)
      {
        progress(1.0);
      }
      return true;
    }
    if (!interrupter.Interrupted && grid)
    {
      // Fast sweeping extends the band to every voxel of the box: true
      // distances everywhere, never the +-background a band leaves outside it.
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
  CopyOut(*grid, box, phi);
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool MeshToDistance(const DistanceMesh& mesh, const DistanceBox& box, double* phi,
  const Progress& progress, std::string& error, FarField farField)
{
  return MeshToDistanceAs(mesh, box, phi, progress, error, farField);
}

//------------------------------------------------------------------------------
bool MeshToDistance(const DistanceMesh& mesh, const DistanceBox& box, float* phi,
  const Progress& progress, std::string& error, FarField farField)
{
  return MeshToDistanceAs(mesh, box, phi, progress, error, farField);
}
}
