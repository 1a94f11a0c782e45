#include "vtkBCCLatticeSource.h"

#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLevelSetSampler.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkBCCLatticeSource);

vtkBCCLatticeSource::vtkBCCLatticeSource()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SignedDistance");
}

//------------------------------------------------------------------------------
int vtkBCCLatticeSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
double vtkBCCLatticeSource::EstimateBytes(double nx, double ny, double nz)
{
  // 12 tets per cube; a tet costs connectivity, offsets, type, four quality
  // doubles and three small arrays; nodes cost point, coordinates and phi.
  const double cubes = nx * ny * nz;
  const double nodes = 2.0 * cubes + 3.0 * (nx * ny + ny * nz + nz * nx);
  return cubes * 12.0 * (4 * 8 + 8 + 1 + 4 * 8 + 1 + 1 + 8 + 16) + nodes * (24 + 12 + 4 + 16);
}

//------------------------------------------------------------------------------
std::string vtkBCCLatticeSource::PlanLattice(const double bounds[6], double cellSize,
  int numberOfCells, double memoryLimit, int cubes[3], double& cubeSize)
{
  std::ostringstream msg;
  if (!std::isfinite(cellSize) || cellSize < 0 || (cellSize == 0 && numberOfCells < 1))
  {
    msg << "CellSize (--cell-size) must be finite and positive, or 0 to use NumberOfCells "
           "(--cells), which must then be at least 1; got CellSize "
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
      n[a] = std::ceil((bounds[2 * a + 1] - bounds[2 * a]) / H) + 2; // one cube of margin each side
    }
    return EstimateBytes(n[0], n[1], n[2]);
  };
  const double H = cellSize > 0 ? cellSize : longest / numberOfCells;
  double n[3];
  const double need = count(H, n);
  const double limit = crystalmesh::EffectiveMemoryLimit(memoryLimit);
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
        << " cells along the longest side (a smaller NumberOfCells / --cells, or a cell size of "
           "at least "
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
using Tet = std::array<vtkIdType, 4>;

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
  void Coordinates(vtkIdType id, int c[3]) const
  {
    const vtkIdType corners = this->NumberOfCorners();
    if (id < corners)
    {
      c[0] = 2 * static_cast<int>(id % (N[0] + 1));
      c[1] = 2 * static_cast<int>((id / (N[0] + 1)) % (N[1] + 1));
      c[2] = 2 * static_cast<int>(id / (static_cast<vtkIdType>(N[0] + 1) * (N[1] + 1)));
    }
    else
    {
      id -= corners;
      c[0] = 2 * static_cast<int>(id % N[0]) + 1;
      c[1] = 2 * static_cast<int>((id / N[0]) % N[1]) + 1;
      c[2] = 2 * static_cast<int>(id / (static_cast<vtkIdType>(N[0]) * N[1])) + 1;
    }
  }
};

long long Orientation(const int a[3], const int b[3], const int c[3], const int d[3])
{
  const long long u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const long long v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const long long w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}
}

//------------------------------------------------------------------------------
int vtkBCCLatticeSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);

  vtkNew<vtkLevelSetSampler> sampler;
  if (!sampler->SetLevelSetFromInput(image, this->GetInputArrayToProcess(0, inputVector),
        crystalmesh::RequestedArrayName(this)))
  {
    vtkErrorMacro(<< sampler->GetLastError());
    return 0;
  }
  this->UpdateProgress(0.1);

  // Lattice box: the inside region's bounds grown by one cube on every side.
  double inside[6];
  sampler->GetInsideBounds(inside);
  NodeIndex index;
  double H = 0;
  const std::string refusal = PlanLattice(
    inside, this->CellSize, this->NumberOfCells, this->MemoryLimit, index.N, H);
  if (!refusal.empty())
  {
    vtkErrorMacro(<< refusal);
    return 0;
  }
  double origin[3];
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = 0.5 * (inside[2 * a] + inside[2 * a + 1]) - 0.5 * index.N[a] * H;
  }

  // Phi at every node of the box.
  const double unit = 0.5 * H;
  const vtkIdType numNodes = index.NumberOfNodes();
  std::vector<float> phi(numNodes);
  vtkSMPTools::For(0, numNodes, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType id = b; id < e; ++id)
    {
      int c[3];
      index.Coordinates(id, c);
      const double x[3] = { origin[0] + unit * c[0], origin[1] + unit * c[1],
        origin[2] + unit * c[2] };
      phi[id] = static_cast<float>(sampler->EvaluatePhi(x));
    }
  });
  this->UpdateProgress(0.3);
  if (this->GetAbortExecute())
  {
    return 0;
  }

  // Each pair of face-adjacent cube centres and the four corners of their
  // shared face make four tets; pairs along x, then y, then z, so the order
  // is deterministic whatever the thread count.
  std::vector<std::vector<Tet>> perSlab(index.N[2]);
  const double discardAbove = H; // the longest edge of a BCC tet
  vtkSMPTools::For(0, index.N[2], [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType kk = k0; kk < k1; ++kk)
    {
      const int k = static_cast<int>(kk);
      std::vector<Tet>& tets = perSlab[k];
      for (int j = 0; j < index.N[1]; ++j)
      {
        for (int i = 0; i < index.N[0]; ++i)
        {
          const int c[3] = { i, j, k };
          for (int axis = 0; axis < 3; ++axis)
          {
            int n[3] = { i, j, k };
            ++n[axis];
            if (n[axis] >= index.N[axis])
            {
              continue;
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
              Tet t = { c0, c1, corner[r], corner[(r + 1) % 4] };
              if (this->Discard && phi[t[0]] > discardAbove && phi[t[1]] > discardAbove &&
                phi[t[2]] > discardAbove && phi[t[3]] > discardAbove)
              {
                continue;
              }
              int p[4][3];
              for (int m = 0; m < 4; ++m)
              {
                index.Coordinates(t[m], p[m]);
              }
              if (Orientation(p[0], p[1], p[2], p[3]) < 0)
              {
                std::swap(t[2], t[3]);
              }
              tets.push_back(t);
            }
          }
        }
      }
    }
  });
  this->UpdateProgress(0.6);
  if (this->GetAbortExecute())
  {
    return 0;
  }

  std::vector<crystalmesh::EmittedTet> emitted;
  for (const auto& slab : perSlab)
  {
    for (const Tet& t : slab)
    {
      crystalmesh::EmittedTet e{ {}, 0, false, -1, -1 };
      for (int m = 0; m < 4; ++m)
      {
        index.Coordinates(t[m], e.V[m].data());
      }
      emitted.push_back(e);
    }
  }
  if (emitted.empty())
  {
    vtkErrorMacro("every lattice tet lies outside the shape; the level set has no inside region "
                  "the lattice can cover");
    return 0;
  }
  crystalmesh::LatticeFrame frame;
  std::copy(origin, origin + 3, frame.Origin);
  frame.Unit = unit;
  frame.CoarseCellSize = H;
  crystalmesh::BuildLatticeGrid(emitted, frame, sampler, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCLatticeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellSize: " << this->CellSize << "\n";
  os << indent << "NumberOfCells: " << this->NumberOfCells << "\n";
  os << indent << "Discard: " << (this->Discard ? "On" : "Off") << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
}
