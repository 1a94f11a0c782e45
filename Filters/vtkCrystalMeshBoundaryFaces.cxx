#include "vtkCrystalMeshBoundaryFaces.h"

#include <algorithm>
#include <sstream>

namespace crystalmesh
{
namespace
{
// VTK's vtkTetra faces, listed by the local node they leave out; each is
// wound outward for a positively oriented tet.
constexpr int FaceWithout[4][3] = { { 1, 2, 3 }, { 2, 0, 3 }, { 0, 1, 3 }, { 0, 2, 1 } };

// (b - a) x (c - a) . (d - a): positive when d is on the side the face's
// normal points to.
double Side(const std::array<double, 3>& a, const std::array<double, 3>& b,
  const std::array<double, 3>& c, const std::array<double, 3>& d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return (u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] +
    (u[0] * v[1] - u[1] * v[0]) * w[2];
}

// A face as its two larger corners (the smallest is its bucket) and the
// tet-and-local-face code tet * 4 + opposite.
struct Entry
{
  vtkIdType B, C, Code;
};
}

//------------------------------------------------------------------------------
bool FindBoundaryFaces(const std::vector<std::array<vtkIdType, 4>>& tets,
  const std::vector<std::array<double, 3>>& points, std::vector<BoundaryFace>& faces,
  std::string& error)
{
  faces.clear();
  const vtkIdType numPoints = static_cast<vtkIdType>(points.size());
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  auto sortedFace = [&](vtkIdType t, int opposite) {
    std::array<vtkIdType, 3> f;
    for (int k = 0; k < 3; ++k)
    {
      f[k] = tets[t][FaceWithout[opposite][k]];
    }
    std::sort(f.begin(), f.end());
    return f;
  };
  // Bucket every face by its smallest corner (counting sort), so matching
  // faces meet in one short list.
  std::vector<vtkIdType> start(numPoints + 1, 0);
  for (vtkIdType t = 0; t < numTets; ++t)
  {
    const auto& tet = tets[t];
    for (int a = 0; a < 4; ++a)
    {
      if (tet[a] < 0 || tet[a] >= numPoints)
      {
        std::ostringstream m;
        m << "tet " << t << " refers to point " << tet[a] << ", but the mesh has " << numPoints
          << " points";
        error = m.str();
        return false;
      }
      for (int b = a + 1; b < 4; ++b)
      {
        if (tet[a] == tet[b])
        {
          std::ostringstream m;
          m << "tet " << t << " uses point " << tet[a]
            << " twice: the mesh has a degenerate cell; remove it (e.g. with vtkCleanUnstructuredGrid "
               "and a threshold on Volume) before writing";
          error = m.str();
          return false;
        }
      }
    }
    for (int opposite = 0; opposite < 4; ++opposite)
    {
      ++start[sortedFace(t, opposite)[0] + 1];
    }
  }
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    start[p + 1] += start[p];
  }
  std::vector<Entry> entries(start[numPoints]);
  std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
  for (vtkIdType t = 0; t < numTets; ++t)
  {
    for (int opposite = 0; opposite < 4; ++opposite)
    {
      const auto f = sortedFace(t, opposite);
      entries[fill[f[0]]++] = Entry{ f[1], f[2], t * 4 + opposite };
    }
  }
  std::vector<vtkIdType> boundaryCodes;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    auto first = entries.begin() + start[p];
    auto last = entries.begin() + start[p + 1];
    std::sort(first, last, [](const Entry& x, const Entry& y) {
      return x.B != y.B ? x.B < y.B : (x.C != y.C ? x.C < y.C : x.Code < y.Code);
    });
    for (auto i = first; i != last;)
    {
      auto j = i + 1;
      while (j != last && j->B == i->B && j->C == i->C)
      {
        ++j;
      }
      if (j - i == 1)
      {
        boundaryCodes.push_back(i->Code);
      }
      else if (j - i > 2)
      {
        std::ostringstream m;
        m << "the triangle (" << p << ", " << i->B << ", " << i->C << ") is a face of " << (j - i)
          << " tets (" << i->Code / 4 << ", " << (i + 1)->Code / 4 << ", " << (i + 2)->Code / 4
          << (j - i > 3 ? ", ..." : "")
          << "): the mesh is not conforming, so it has no boundary a solver could use; write a "
             "conforming tet mesh such as vtkCrystallineMesher's output";
        error = m.str();
        return false;
      }
      i = j;
    }
  }
  std::sort(boundaryCodes.begin(), boundaryCodes.end());
  faces.reserve(boundaryCodes.size());
  for (const vtkIdType code : boundaryCodes)
  {
    BoundaryFace face;
    face.Tet = code / 4;
    face.Opposite = static_cast<int>(code % 4);
    const auto& tet = tets[face.Tet];
    for (int k = 0; k < 3; ++k)
    {
      face.Nodes[k] = tet[FaceWithout[face.Opposite][k]];
    }
    // Outward from the geometry, so an inverted tet still gets an outward
    // face; a flat tet keeps VTK's winding.
    if (Side(points[face.Nodes[0]], points[face.Nodes[1]], points[face.Nodes[2]],
          points[tet[face.Opposite]]) > 0)
    {
      std::swap(face.Nodes[1], face.Nodes[2]);
    }
    faces.push_back(face);
  }
  error.clear();
  return true;
}

//------------------------------------------------------------------------------
std::vector<char> BoundaryNodeFlags(vtkIdType numberOfPoints, const std::vector<BoundaryFace>& faces)
{
  std::vector<char> flags(numberOfPoints, 0);
  for (const auto& f : faces)
  {
    for (const vtkIdType n : f.Nodes)
    {
      flags[n] = 1;
    }
  }
  return flags;
}
}
