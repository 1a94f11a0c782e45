// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/CompressionMesh.h"

#include "LevelSet/MaterialLevelSets.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace crystalmesh
{
//------------------------------------------------------------------------------
bool CompressionMesh::Build(
  std::vector<Point> points, std::vector<Tet> tets, std::string& error, std::vector<int> material)
{
  this->X = std::move(points);
  this->Tets = std::move(tets);
  this->Material = std::move(material);
  if (!this->Material.empty() && this->Material.size() != this->Tets.size())
  {
    error = "the materials do not match the tets (a bug: please report it)";
    return false;
  }
  const vtkIdType n = this->NumberOfNodes();
  this->InputNode.resize(n);
  std::iota(this->InputNode.begin(), this->InputNode.end(), 0);
  this->InputTet.resize(this->Tets.size());
  std::iota(this->InputTet.begin(), this->InputTet.end(), 0);
  for (auto& t : this->Tets)
  {
    for (vtkIdType v : t)
    {
      if (v < 0 || v >= n)
      {
        error = "a tet refers to a point that does not exist";
        return false;
      }
    }
    const double v6 = Volume6(this->X[t[0]].data(), this->X[t[1]].data(), this->X[t[2]].data(),
      this->X[t[3]].data());
    if (v6 == 0 || !std::isfinite(v6))
    {
      error = "the input has a degenerate (zero-volume) tet; compress the output of "
              "vtkEnvelopedNodeSelector, whose tets are all well shaped";
      return false;
    }
    if (v6 < 0)
    {
      std::swap(t[2], t[3]);
    }
  }

  this->BuildAdjacency();
  return true;
}

//------------------------------------------------------------------------------
void CompressionMesh::BuildAdjacency()
{
  const vtkIdType n = this->NumberOfNodes();
  auto fill = [n](Adjacency& adj, auto forEachPair) { FillAdjacency(adj, n, forEachPair); };
  fill(this->NodeTets, [this](auto emit) {
    for (size_t c = 0; c < this->Tets.size(); ++c)
      for (vtkIdType v : this->Tets[c])
        emit(v, static_cast<vtkIdType>(c));
  });

  // Boundary faces: those of one tet only, kept with that tet's outward
  // order, in the order of their sorted corners (as a sort of every face
  // use would give them, without holding four uses a tet). A face is shared
  // when another tet around one of its corners holds the other two.
  // Each kept face with whether it is on the outside (not an interface).
  vtkSMPThreadLocal<std::vector<std::pair<FaceUse, bool>>> found;
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Tets.size()), [&](vtkIdType b, vtkIdType e) {
    std::vector<std::pair<FaceUse, bool>>& local = found.Local();
    for (vtkIdType c = b; c < e; ++c)
    {
      const Tet& t = this->Tets[c];
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType p = t[OtherCorners[k][0]], q = t[OtherCorners[k][1]],
                        r = t[OtherCorners[k][2]];
        bool shared = false;
        vtkIdType across = -1;
        for (const vtkIdType* o = this->NodeTets.Begin(p); o != this->NodeTets.End(p) && !shared; ++o)
        {
          const Tet& u = this->Tets[*o];
          shared = *o != c && (u[0] == q || u[1] == q || u[2] == q || u[3] == q) &&
            (u[0] == r || u[1] == r || u[2] == r || u[3] == r);
          across = shared ? *o : across;
        }
        // Between two materials the face is an interface, kept once, from
        // the lower material's side.
        const bool interface = shared && !this->Material.empty() &&
          this->Material[c] < this->Material[across];
        if (!shared || interface)
        {
          std::array<uint32_t, 3> corners = { static_cast<uint32_t>(p), static_cast<uint32_t>(q),
            static_cast<uint32_t>(r) };
          std::sort(corners.begin(), corners.end());
          local.push_back({ { corners, static_cast<uint32_t>(c), k }, !shared });
        }
      }
    }
  });
  std::vector<std::pair<FaceUse, bool>> boundary;
  for (const auto& local : found)
  {
    boundary.insert(boundary.end(), local.begin(), local.end());
  }
  std::sort(boundary.begin(), boundary.end());
  this->Faces.clear();
  for (const auto& face : boundary)
  {
    const Tet& t = this->Tets[face.first.Tet];
    const int* f = TetFaces[face.first.Opposite];
    this->Faces.push_back({ t[f[0]], t[f[1]], t[f[2]] });
  }
  this->Boundary.assign(n, 0);
  for (const auto& f : this->Faces)
  {
    for (vtkIdType v : f)
    {
      this->Boundary[v] = 1;
    }
  }
  this->Regions.clear();
  this->Interface.clear();
  if (!this->Material.empty())
  {
    this->Interface.resize(boundary.size());
    for (size_t k = 0; k < boundary.size(); ++k)
    {
      this->Interface[k] = !boundary[k].second;
    }
    this->Regions.assign(n, 0);
    for (size_t c = 0; c < this->Tets.size(); ++c)
    {
      for (vtkIdType v : this->Tets[c])
      {
        this->Regions[v] |= uint64_t(1) << this->Material[c];
      }
    }
    for (size_t k = 0; k < boundary.size(); ++k)
    {
      if (!this->Interface[k])
      {
        for (vtkIdType v : this->Faces[k])
        {
          this->Regions[v] |= uint64_t(1) << OutsideRegion;
        }
      }
    }
  }

  fill(this->NodeFaces, [this](auto emit) {
    for (size_t f = 0; f < this->Faces.size(); ++f)
      for (vtkIdType v : this->Faces[f])
        emit(v, static_cast<vtkIdType>(f));
  });
  // Node-to-node: each node's neighbours are the other corners of its tets,
  // sorted, each once. Counted, then written, in parallel, row by row (no
  // list of every tet's twelve half-edges, which was the compression's
  // memory peak).
  auto neighbours = [this](vtkIdType i, std::vector<vtkIdType>& row) {
    row.clear();
    for (const vtkIdType* c = this->NodeTets.Begin(i); c != this->NodeTets.End(i); ++c)
    {
      for (vtkIdType v : this->Tets[*c])
      {
        if (v != i)
        {
          row.push_back(v);
        }
      }
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  };
  Adjacency& nodes = this->NodeNodes;
  nodes.Start.assign(n + 1, 0);
  vtkSMPThreadLocal<std::vector<vtkIdType>> rows;
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    std::vector<vtkIdType>& row = rows.Local();
    for (vtkIdType i = b; i < e; ++i)
    {
      neighbours(i, row);
      nodes.Start[i + 1] = static_cast<vtkIdType>(row.size());
    }
  });
  std::partial_sum(nodes.Start.begin(), nodes.Start.end(), nodes.Start.begin());
  nodes.Items.resize(nodes.Start[n]);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    std::vector<vtkIdType>& row = rows.Local();
    for (vtkIdType i = b; i < e; ++i)
    {
      neighbours(i, row);
      std::copy(row.begin(), row.end(), nodes.Items.begin() + nodes.Start[i]);
    }
  });
}

//------------------------------------------------------------------------------
void CompressionMesh::ReleaseAdjacency()
{
  for (Adjacency* adj : { &this->NodeTets, &this->NodeFaces, &this->NodeNodes })
  {
    *adj = Adjacency();
  }
}

//------------------------------------------------------------------------------
void CompressionMesh::BoundaryNormal(vtkIdType i, double n[3]) const
{
  n[0] = n[1] = n[2] = 0;
  for (const vtkIdType* f = this->NodeFaces.Begin(i); f != this->NodeFaces.End(i); ++f)
  {
    const auto& t = this->Faces[*f];
    double e1[3], e2[3], c[3];
    Sub(this->X[t[1]].data(), this->X[t[0]].data(), e1);
    Sub(this->X[t[2]].data(), this->X[t[0]].data(), e2);
    Cross(e1, e2, c);
    for (int k = 0; k < 3; ++k)
    {
      n[k] += c[k];
    }
  }
  const double len = std::sqrt(Dot(n, n));
  if (len > 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= len;
    }
  }
}

//------------------------------------------------------------------------------
double CompressionMesh::ShortestEdge() const
{
  double shortest2 = std::numeric_limits<double>::max();
  for (const auto& t : this->Tets)
  {
    for (const auto& e : TetEdges)
    {
      shortest2 = std::min(shortest2, Distance2(this->X[t[e[0]]].data(), this->X[t[e[1]]].data()));
    }
  }
  return std::sqrt(shortest2);
}

//------------------------------------------------------------------------------
std::vector<std::vector<vtkIdType>> CompressionMesh::SweepGroups() const
{
  const vtkIdType n = this->NumberOfNodes();
  // Rings by breadth-first distance from the boundary.
  std::vector<int> ring(n, -1);
  std::vector<std::vector<vtkIdType>> rings(1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (this->Boundary[i])
    {
      ring[i] = 0;
      rings[0].push_back(i);
    }
  }
  while (!rings.back().empty())
  {
    std::vector<vtkIdType> next;
    for (vtkIdType i : rings.back())
    {
      for (const vtkIdType* j = this->NodeNodes.Begin(i); j != this->NodeNodes.End(i); ++j)
      {
        if (ring[*j] < 0)
        {
          ring[*j] = static_cast<int>(rings.size());
          next.push_back(*j);
        }
      }
    }
    std::sort(next.begin(), next.end());
    rings.push_back(std::move(next));
  }
  rings.pop_back();
  // Greedy colouring within each ring.
  std::vector<int> colour(n, -1);
  std::vector<std::vector<vtkIdType>> groups;
  for (const auto& r : rings)
  {
    std::vector<std::vector<vtkIdType>> byColour;
    for (vtkIdType i : r)
    {
      std::vector<char> used;
      for (const vtkIdType* j = this->NodeNodes.Begin(i); j != this->NodeNodes.End(i); ++j)
      {
        if (ring[*j] == ring[i] && colour[*j] >= 0)
        {
          if (static_cast<size_t>(colour[*j]) >= used.size())
          {
            used.resize(colour[*j] + 1, 0);
          }
          used[colour[*j]] = 1;
        }
      }
      int c = 0;
      while (c < static_cast<int>(used.size()) && used[c])
      {
        ++c;
      }
      colour[i] = c;
      if (static_cast<size_t>(c) >= byColour.size())
      {
        byColour.resize(c + 1);
      }
      byColour[c].push_back(i);
    }
    for (auto& g : byColour)
    {
      groups.push_back(std::move(g));
    }
  }
  return groups;
}
}
