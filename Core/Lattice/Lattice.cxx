// SPDX-License-Identifier: BSD-3-Clause
#include "Lattice/Lattice.h"

#include "Common/Geometry.h"
#include "Common/Memory.h"
#include "LevelSet/LevelSetGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crystalmesh
{
//------------------------------------------------------------------------------
int LatticeFrame::FinestLevel() const
{
  return static_cast<int>(std::lround(std::log2(this->CoarseCellSize / this->Unit))) - 1;
}

//------------------------------------------------------------------------------
double EstimateLatticeBytes(double nx, double ny, double nz)
{
  // 12 tets per cube; a tet costs connectivity, offsets, type, four quality
  // doubles and three small arrays; nodes cost point, coordinates and phi.
  const double cubes = nx * ny * nz;
  const double nodes = 2.0 * cubes + 3.0 * (nx * ny + ny * nz + nz * nx);
  return cubes * 12.0 * (4 * 8 + 8 + 1 + 4 * 8 + 1 + 1 + 8 + 16) + nodes * (24 + 12 + 4 + 16);
}

//------------------------------------------------------------------------------
std::string PlanLattice(
  const double bounds[6], const LatticeSettings& settings, int cubes[3], double& cubeSize)
{
  std::ostringstream msg;
  const double cellSize = settings.CellSize;
  const int numberOfCells = settings.NumberOfCells;
  if (!std::isfinite(cellSize) || cellSize < 0 || (cellSize == 0 && numberOfCells < 1))
  {
    msg << "CellSize must be finite and positive, or 0 to use NumberOfCells, which must then be "
           "at least 1; got CellSize "
        << cellSize << " and NumberOfCells " << numberOfCells;
    return msg.str();
  }
  double longest = 0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (!std::isfinite(longest) || !(longest > 0))
  {
    return "the shape's bounds are empty or not finite";
  }
  auto count = [&](double H, double n[3]) {
    for (int a = 0; a < 3; ++a)
    {
      n[a] = StepsToCover(bounds[2 * a + 1] - bounds[2 * a], H) + 2; // one cube of margin each side
    }
    return EstimateLatticeBytes(n[0], n[1], n[2]);
  };
  const double H = cellSize > 0 ? cellSize : longest / numberOfCells;
  double n[3];
  const double need = count(H, n);
  const double limit = EffectiveMemoryLimit(settings.MemoryLimit);
  if (need > limit || std::max({ n[0], n[1], n[2] }) > (1 << 20))
  {
    // The finest number of cells along the longest side that fits.
    int fits = static_cast<int>(std::min(longest / H, 1048576.0));
    while (fits > 1)
    {
      fits = std::max(1, static_cast<int>(fits * 0.9));
      double m[3];
      if (count(longest / fits, m) <= limit)
      {
        break;
      }
    }
    msg << "a lattice of " << n[0] << " x " << n[1] << " x " << n[2] << " cubes would need about "
        << need / 1073741824.0 << " GiB, more than the " << limit / 1073741824.0
        << " GiB allowed; use at most " << fits
        << " cells along the longest side (a smaller NumberOfCells, or a CellSize of at least "
        << longest / fits << ")";
    return msg.str();
  }
  cubeSize = H;
  for (int a = 0; a < 3; ++a)
  {
    cubes[a] = static_cast<int>(n[a]);
  }
  return std::string();
}

namespace
{
using NodeTet = std::array<vtkIdType, 4>;

// Dense numbering of the lattice nodes: corners first, then centres.
struct NodeIndex
{
  int N[3]; // cubes per axis
  vtkIdType Corner(int i, int j, int k) const
  {
    return i + static_cast<vtkIdType>(N[0] + 1) * (j + static_cast<vtkIdType>(N[1] + 1) * k);
  }
  vtkIdType Centre(int i, int j, int k) const
  {
    return this->NumberOfCorners() + i + static_cast<vtkIdType>(N[0]) * (j + static_cast<vtkIdType>(N[1]) * k);
  }
  vtkIdType NumberOfCorners() const
  {
    return static_cast<vtkIdType>(N[0] + 1) * (N[1] + 1) * (N[2] + 1);
  }
  vtkIdType NumberOfNodes() const
  {
    return this->NumberOfCorners() + static_cast<vtkIdType>(N[0]) * N[1] * N[2];
  }
  // Integer lattice coordinates of a node id (corners even, centres odd).
  LatticePoint Coordinates(vtkIdType id) const
  {
    const vtkIdType corners = this->NumberOfCorners();
    if (id < corners)
    {
      return { 2 * static_cast<int32_t>(id % (N[0] + 1)),
        2 * static_cast<int32_t>((id / (N[0] + 1)) % (N[1] + 1)),
        2 * static_cast<int32_t>(id / (static_cast<vtkIdType>(N[0] + 1) * (N[1] + 1))) };
    }
    id -= corners;
    return { 2 * static_cast<int32_t>(id % N[0]) + 1, 2 * static_cast<int32_t>((id / N[0]) % N[1]) + 1,
      2 * static_cast<int32_t>(id / (static_cast<vtkIdType>(N[0]) * N[1])) + 1 };
  }
};

// The four tets between the centres of cube c and of its neighbour along
// `axis` and the corners of their shared face (none past the box), in a
// fixed order, without those the discard removes.
void TetsAcross(const NodeIndex& index, const int c[3], int axis, const std::vector<double>& phi,
  double discardAbove, bool discard, std::vector<EmittedTet>& tets)
{
  int n[3] = { c[0], c[1], c[2] };
  ++n[axis];
  if (n[axis] >= index.N[axis])
  {
    return;
  }
  const int b = (axis + 1) % 3, d = (axis + 2) % 3;
  // Corners of the shared face, in cyclic order.
  const int ring[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  vtkIdType corner[4];
  for (int r = 0; r < 4; ++r)
  {
    int q[3];
    q[axis] = c[axis] + 1;
    q[b] = c[b] + ring[r][0];
    q[d] = c[d] + ring[r][1];
    corner[r] = index.Corner(q[0], q[1], q[2]);
  }
  const vtkIdType c0 = index.Centre(c[0], c[1], c[2]);
  const vtkIdType c1 = index.Centre(n[0], n[1], n[2]);
  for (int r = 0; r < 4; ++r)
  {
    const NodeTet t = { c0, c1, corner[r], corner[(r + 1) % 4] };
    if (discard && Exceeds(phi[t[0]], discardAbove) && Exceeds(phi[t[1]], discardAbove) &&
      Exceeds(phi[t[2]], discardAbove) && Exceeds(phi[t[3]], discardAbove))
    {
      continue;
    }
    EmittedTet e{ {}, 0, false, -1, -1 };
    for (int m = 0; m < 4; ++m)
    {
      e.V[m] = index.Coordinates(t[m]);
    }
    RedGreenHierarchy::Orient(e.V);
    tets.push_back(e);
  }
}
}

//------------------------------------------------------------------------------
bool BuildBCCLattice(const LevelSetGrid& levelSet, const LatticeSettings& settings,
  const Progress& progress, LatticeFrame& frame, std::vector<EmittedTet>& tets, std::string& error)
{
  // Lattice box: the inside region's bounds grown by one cube on every side.
  double inside[6];
  levelSet.GetInsideBounds(inside);
  NodeIndex index;
  double H = 0;
  error = PlanLattice(inside, settings, index.N, H);
  if (!error.empty())
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    frame.Origin[a] = 0.5 * (inside[2 * a] + inside[2 * a + 1]) - 0.5 * index.N[a] * H;
  }
  frame.Unit = 0.5 * H;
  frame.CoarseCellSize = H;

  // Phi at every node of the box.
  std::vector<double> phi(index.NumberOfNodes());
  vtkSMPTools::For(0, index.NumberOfNodes(), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType id = b; id < e; ++id)
    {
      double x[3];
      frame.Position(index.Coordinates(id), x);
      phi[id] = levelSet.EvaluatePhi(x);
    }
  });
  if (progress && progress(0.3))
  {
    error = "lattice aborted";
    return false;
  }

  // Each pair of face-adjacent cube centres and the four corners of their
  // shared face make four tets; pairs along x, then y, then z, slab by slab,
  // so the order is deterministic whatever the thread count.
  std::vector<std::vector<EmittedTet>> perSlab(index.N[2]);
  vtkSMPTools::For(0, index.N[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < index.N[1]; ++j)
      {
        for (int i = 0; i < index.N[0]; ++i)
        {
          const int c[3] = { i, j, static_cast<int>(k) };
          for (int axis = 0; axis < 3; ++axis)
          {
            // H is the longest edge of a BCC tet.
            TetsAcross(index, c, axis, phi, H, settings.Discard, perSlab[k]);
          }
        }
      }
    }
  });
  if (progress && progress(0.6))
  {
    error = "lattice aborted";
    return false;
  }
  // Concatenate, freeing each slab once copied: peak memory stays near one copy.
  size_t total = 0;
  for (const auto& slab : perSlab)
  {
    total += slab.size();
  }
  tets.clear();
  tets.reserve(total);
  for (auto& slab : perSlab)
  {
    tets.insert(tets.end(), slab.begin(), slab.end());
    std::vector<EmittedTet>().swap(slab);
  }
  if (tets.empty())
  {
    error = "every lattice tet lies outside the shape; the level set has no inside region the "
            "lattice can cover";
    return false;
  }
  return true;
}
}
