// SPDX-License-Identifier: BSD-3-Clause
#include "Selection/Topology.h"

#include "Common/Geometry.h"
#include "Common/Threads.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <map>

namespace crystalmesh
{
namespace
{
Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

// Whether a boundary node's link (the edges opposite it in its boundary
// triangles, as an adjacency of the link's nodes) is one cycle.
bool LinkIsCycle(std::map<vtkIdType, std::vector<vtkIdType>>& adjacency)
{
  for (const auto& a : adjacency)
  {
    if (a.second.size() != 2)
    {
      return false;
    }
  }
  // Walk from one link vertex; a single cycle visits them all.
  size_t visited = 1;
  vtkIdType previous = adjacency.begin()->first, current = adjacency.begin()->second[0];
  while (current != adjacency.begin()->first && visited <= adjacency.size())
  {
    const auto& next = adjacency[current];
    const vtkIdType step = next[0] == previous ? next[1] : next[0];
    previous = current;
    current = step;
    ++visited;
  }
  return visited == adjacency.size();
}

// Non-manifold nodes and degree-three nodes of the boundary `faces`: every
// boundary edge must bound exactly two of them and every node's link must be
// one cycle. Returns the boundary edges, sorted and unique.
std::vector<Edge> CheckBoundary(const std::vector<std::array<vtkIdType, 3>>& faces,
  std::vector<char>& nonManifold, Topology& topo)
{
  std::vector<Edge> boundaryEdges;
  std::vector<std::array<vtkIdType, 3>> links; // centre, u, w
  for (const auto& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      topo.Boundary[f[k]] = 1;
      boundaryEdges.push_back(MakeEdge(f[k], f[(k + 1) % 3]));
      links.push_back({ f[k], f[(k + 1) % 3], f[(k + 2) % 3] });
    }
  }
  ParallelSort(boundaryEdges.begin(), boundaryEdges.end());
  for (size_t i = 0; i < boundaryEdges.size();)
  {
    size_t j = i;
    while (j < boundaryEdges.size() && boundaryEdges[j] == boundaryEdges[i])
    {
      ++j;
    }
    if (j - i != 2)
    {
      nonManifold[boundaryEdges[i].first] = nonManifold[boundaryEdges[i].second] = 1;
    }
    i = j;
  }
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());
  ParallelSort(links.begin(), links.end());
  for (size_t i = 0; i < links.size();)
  {
    size_t j = i;
    std::map<vtkIdType, std::vector<vtkIdType>> adjacency;
    while (j < links.size() && links[j][0] == links[i][0])
    {
      adjacency[links[j][1]].push_back(links[j][2]);
      adjacency[links[j][2]].push_back(links[j][1]);
      ++j;
    }
    if (!LinkIsCycle(adjacency))
    {
      nonManifold[links[i][0]] = 1;
    }
    if (adjacency.size() == 3)
    {
      topo.DegreeThree.push_back(links[i][0]);
    }
    i = j;
  }
  return boundaryEdges;
}
}

//------------------------------------------------------------------------------
Topology AnalyzeTopology(vtkIdType numberOfNodes, const std::vector<Tet>& tets)
{
  Topology topo;
  topo.Boundary.assign(numberOfNodes, 0);
  // Boundary faces are used by one tet; a face of three or more is non-manifold.
  std::vector<std::array<vtkIdType, 3>> boundaryFaces;
  std::vector<char> nonManifold(numberOfNodes, 0);
  {
    // (Scoped, and corners only: four faces per tet are the biggest thing
    // the selection holds.)
    const std::vector<FaceCorners> faces = SortedFaceCorners(tets);
    ForEachFace(faces, [&](size_t first, size_t count) {
      const auto& c = faces[first].Corners;
      if (count == 1)
      {
        boundaryFaces.push_back({ c[0], c[1], c[2] });
      }
      else if (count > 2)
      {
        for (uint32_t v : c)
        {
          nonManifold[v] = 1;
        }
      }
    });
  }
  const std::vector<Edge> boundaryEdges = CheckBoundary(boundaryFaces, nonManifold, topo);
  for (vtkIdType v = 0; v < numberOfNodes; ++v)
  {
    if (nonManifold[v])
    {
      topo.NonManifold.push_back(v);
    }
  }
  // Interior edges joining two boundary nodes; tets with four boundary nodes.
  // (Each thread lists its share; sorted, the list is the same however the
  // tets were shared out.)
  struct Near
  {
    std::vector<Edge> Edges; // only those near the boundary: no reserve for all
    vtkIdType FourBoundary = 0;
  };
  vtkSMPThreadLocal<Near> near;
  vtkSMPTools::For(0, static_cast<vtkIdType>(tets.size()), [&](vtkIdType b, vtkIdType e) {
    Near& local = near.Local();
    for (vtkIdType c = b; c < e; ++c)
    {
      const Tet& t = tets[c];
      const bool all = topo.Boundary[t[0]] && topo.Boundary[t[1]] && topo.Boundary[t[2]] &&
        topo.Boundary[t[3]];
      local.FourBoundary += all ? 1 : 0;
      for (const auto& edge : TetEdges)
      {
        if (topo.Boundary[t[edge[0]]] && topo.Boundary[t[edge[1]]])
        {
          local.Edges.push_back(MakeEdge(t[edge[0]], t[edge[1]]));
        }
      }
    }
  });
  std::vector<Edge> edges;
  for (const Near& local : near)
  {
    edges.insert(edges.end(), local.Edges.begin(), local.Edges.end());
    topo.FourBoundary += local.FourBoundary;
  }
  ParallelSort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const Edge& e : edges)
  {
    if (!std::binary_search(boundaryEdges.begin(), boundaryEdges.end(), e))
    {
      topo.BadEdges.push_back(e);
    }
  }
  return topo;
}
}
