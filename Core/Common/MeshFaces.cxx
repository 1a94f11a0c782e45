// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MeshFaces.h"

#include "Common/Geometry.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <sstream>

namespace crystalmesh
{
namespace
{
// A bucket sort by the smallest corner, then a sort within each bucket: the
// same order as one global sort by Use::operator< (whose first key is the
// smallest corner), in linear time and without a second copy of the uses (a
// global sort of 4 uses per tet was most of the selection's time).
// make(t, k) is tet t's use of the face opposite its corner k.
template <typename Use, typename Make>
std::vector<Use> BucketSortedFaces(const std::vector<Tet>& tets, Make make)
{
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  vtkIdType nodes = 0;
  for (const Tet& t : tets)
  {
    nodes = std::max({ nodes, t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1 });
  }
  // Counted and filled by every thread at once: a bucket's fill order is
  // its threads' race, but its sort below makes it one order (equal uses
  // are equal values).
  std::vector<std::atomic<size_t>> next(static_cast<size_t>(nodes));
  auto bucket = [&](const Tet& t, int k) {
    return std::min({ t[OtherCorners[k][0]], t[OtherCorners[k][1]], t[OtherCorners[k][2]] });
  };
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        next[bucket(tets[t], k)].fetch_add(1, std::memory_order_relaxed);
      }
    }
  });
  std::vector<size_t> start(static_cast<size_t>(nodes) + 1, 0);
  for (size_t v = 0; v < static_cast<size_t>(nodes); ++v)
  {
    start[v + 1] = start[v] + next[v].load(std::memory_order_relaxed);
    next[v].store(start[v], std::memory_order_relaxed);
  }
  std::vector<Use> uses(4 * tets.size());
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        const Use u = make(static_cast<size_t>(t), k);
        uses[next[u.Corners[0]].fetch_add(1, std::memory_order_relaxed)] = u;
      }
    }
  });
  vtkSMPTools::For(0, nodes, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType v = b; v < e; ++v)
    {
      std::sort(uses.begin() + start[v], uses.begin() + start[v + 1]);
    }
  });
  return uses;
}

// The sorted corners of tet t's face opposite corner k.
template <typename Index>
std::array<Index, 3> FaceOf(const Tet& t, int k)
{
  std::array<Index, 3> c;
  for (int i = 0; i < 3; ++i)
  {
    c[i] = static_cast<Index>(t[OtherCorners[k][i]]);
  }
  std::sort(c.begin(), c.end());
  return c;
}
}

//------------------------------------------------------------------------------
std::vector<FaceUse> SortedFaceUses(const std::vector<Tet>& tets)
{
  return BucketSortedFaces<FaceUse>(tets, [&](size_t t, int k) {
    return FaceUse{ FaceOf<uint32_t>(tets[t], k), static_cast<uint32_t>(t), k };
  });
}

//------------------------------------------------------------------------------
std::vector<FaceCorners> SortedFaceCorners(const std::vector<Tet>& tets)
{
  return BucketSortedFaces<FaceCorners>(
    tets, [&](size_t t, int k) { return FaceCorners{ FaceOf<uint32_t>(tets[t], k) }; });
}

namespace
{
// The first tet that refers to a missing point or repeats a node, as a message.
std::string BadTet(const std::vector<Tet>& tets, vtkIdType numPoints)
{
  std::ostringstream m;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    const auto& tet = tets[t];
    for (int a = 0; a < 4; ++a)
    {
      if (tet[a] < 0 || tet[a] >= numPoints)
      {
        m << "tet " << t << " refers to point " << tet[a] << ", but the mesh has " << numPoints
          << " points";
        return m.str();
      }
      for (int b = a + 1; b < 4; ++b)
      {
        if (tet[a] == tet[b])
        {
          m << "tet " << t << " uses point " << tet[a]
            << " twice: the mesh has a degenerate cell; remove it (e.g. with vtkCleanUnstructuredGrid "
               "and a threshold on Volume) before writing";
          return m.str();
        }
      }
    }
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
void WindOutward(const std::vector<Tet>& tets, const std::vector<Point>& points, BoundaryFace& face)
{
  const auto& tet = tets[face.Tet];
  for (int k = 0; k < 3; ++k)
  {
    face.Nodes[k] = tet[TetFaces[face.Opposite][k]];
  }
  // Outward from the geometry, so an inverted tet still gets an outward
  // face; a flat tet keeps the table's winding.
  double u[3], v[3], w[3], n[3];
  Sub(points[face.Nodes[1]].data(), points[face.Nodes[0]].data(), u);
  Sub(points[face.Nodes[2]].data(), points[face.Nodes[0]].data(), v);
  Sub(points[tet[face.Opposite]].data(), points[face.Nodes[0]].data(), w);
  Cross(u, v, n);
  if (Dot(n, w) > 0)
  {
    std::swap(face.Nodes[1], face.Nodes[2]);
  }
}

//------------------------------------------------------------------------------
bool FindBoundaryFaces(const std::vector<Tet>& tets, const std::vector<Point>& points,
  std::vector<BoundaryFace>& faces, std::string& error)
{
  faces.clear();
  error = BadTet(tets, static_cast<vtkIdType>(points.size()));
  if (!error.empty())
  {
    return false;
  }
  const std::vector<FaceUse> uses = SortedFaceUses(tets);
  ForEachFace(uses, [&](size_t first, size_t count) {
    if (count == 1)
    {
      faces.push_back({ {}, uses[first].Tet, uses[first].Opposite });
    }
    else if (count > 2 && error.empty())
    {
      const auto& c = uses[first].Corners;
      std::ostringstream m;
      m << "the triangle (" << c[0] << ", " << c[1] << ", " << c[2] << ") is a face of " << count
        << " tets (" << uses[first].Tet << ", " << uses[first + 1].Tet << ", "
        << uses[first + 2].Tet << (count > 3 ? ", ..." : "")
        << "): the mesh is not conforming, so it has no boundary a solver could use; write a "
           "conforming tet mesh such as vtkCrystallineMesher's output";
      error = m.str();
    }
  });
  if (!error.empty())
  {
    faces.clear();
    return false;
  }
  std::sort(faces.begin(), faces.end(), [](const BoundaryFace& a, const BoundaryFace& b) {
    return a.Tet != b.Tet ? a.Tet < b.Tet : a.Opposite < b.Opposite;
  });
  for (BoundaryFace& face : faces)
  {
    WindOutward(tets, points, face);
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<BoundaryFace> FindInterfaceFaces(const std::vector<Tet>& tets,
  const std::vector<Point>& points, const std::vector<int>& material, std::vector<int>& across)
{
  std::vector<std::pair<BoundaryFace, int>> found;
  const std::vector<FaceUse> uses = SortedFaceUses(tets);
  ForEachFace(uses, [&](size_t first, size_t count) {
    if (count == 2)
    {
      const FaceUse& a = uses[first];
      const FaceUse& b = uses[first + 1];
      if (material[a.Tet] != material[b.Tet])
      {
        const bool aLow = material[a.Tet] < material[b.Tet];
        const FaceUse& low = aLow ? a : b;
        found.push_back({ { {}, low.Tet, low.Opposite }, material[(aLow ? b : a).Tet] });
      }
    }
  });
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first.Tet != b.first.Tet ? a.first.Tet < b.first.Tet : a.first.Opposite < b.first.Opposite;
  });
  std::vector<BoundaryFace> faces;
  across.clear();
  for (auto& f : found)
  {
    WindOutward(tets, points, f.first);
    faces.push_back(f.first);
    across.push_back(f.second);
  }
  return faces;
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
