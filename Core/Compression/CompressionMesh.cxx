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

  this->SetFaces(this->FindFaces(nullptr, nullptr));
  // Node-to-node: counted, then written, in parallel, row by row (no list
  // of every tet's twelve half-edges, which was the compression's memory
  // peak).
  Adjacency& nodes = this->NodeNodes;
  nodes.Start.assign(n + 1, 0);
  vtkSMPThreadLocal<std::vector<vtkIdType>> rows;
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    std::vector<vtkIdType>& row = rows.Local();
    for (vtkIdType i = b; i < e; ++i)
    {
      this->Neighbours(i, row);
      nodes.Start[i + 1] = static_cast<vtkIdType>(row.size());
    }
  });
  std::partial_sum(nodes.Start.begin(), nodes.Start.end(), nodes.Start.begin());
  nodes.Items.resize(nodes.Start[n]);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    std::vector<vtkIdType>& row = rows.Local();
    for (vtkIdType i = b; i < e; ++i)
    {
      this->Neighbours(i, row);
      std::copy(row.begin(), row.end(), nodes.Items.begin() + nodes.Start[i]);
    }
  });
}

//------------------------------------------------------------------------------
void CompressionMesh::Neighbours(vtkIdType i, std::vector<vtkIdType>& row) const
{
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
}

//------------------------------------------------------------------------------
std::vector<CompressionMesh::FoundFace> CompressionMesh::FindFaces(
  const std::vector<vtkIdType>* cells, const std::vector<char>* changed) const
{
  // Boundary faces: those of one tet only, kept with that tet's outward
  // order, in the order of their sorted corners (as a sort of every face
  // use would give them, without holding four uses a tet). A face is shared
  // when another tet around one of its corners holds the other two.
  const vtkIdType count =
    static_cast<vtkIdType>(cells ? cells->size() : this->Tets.size());
  vtkSMPThreadLocal<std::vector<FoundFace>> found;
  vtkSMPTools::For(0, count, [&](vtkIdType b, vtkIdType e) {
    std::vector<FoundFace>& local = found.Local();
    for (vtkIdType at = b; at < e; ++at)
    {
      const vtkIdType c = cells ? (*cells)[at] : at;
      const Tet& t = this->Tets[c];
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType p = t[OtherCorners[k][0]], q = t[OtherCorners[k][1]],
                        r = t[OtherCorners[k][2]];
        if (changed && !(*changed)[p] && !(*changed)[q] && !(*changed)[r])
        {
          continue;
        }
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
          FoundFace face;
          face.Sorted = { static_cast<uint32_t>(p), static_cast<uint32_t>(q),
            static_cast<uint32_t>(r) };
          std::sort(face.Sorted.begin(), face.Sorted.end());
          const int* f = TetFaces[k];
          face.Face = { t[f[0]], t[f[1]], t[f[2]] };
          face.Outside = !shared;
          local.push_back(face);
        }
      }
    }
  });
  std::vector<FoundFace> faces;
  for (const auto& local : found)
  {
    faces.insert(faces.end(), local.begin(), local.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

//------------------------------------------------------------------------------
void CompressionMesh::SetFaces(const std::vector<FoundFace>& faces)
{
  const vtkIdType n = this->NumberOfNodes();
  this->Faces.clear();
  this->Faces.reserve(faces.size());
  for (const auto& face : faces)
  {
    this->Faces.push_back(face.Face);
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
    this->Interface.resize(faces.size());
    for (size_t k = 0; k < faces.size(); ++k)
    {
      this->Interface[k] = !faces[k].Outside;
    }
    this->Regions.assign(n, 0);
    for (size_t c = 0; c < this->Tets.size(); ++c)
    {
      for (vtkIdType v : this->Tets[c])
      {
        this->Regions[v] |= uint64_t(1) << this->Material[c];
      }
    }
    for (size_t k = 0; k < faces.size(); ++k)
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
  FillAdjacency(this->NodeFaces, n, [this](auto emit) {
    for (size_t f = 0; f < this->Faces.size(); ++f)
      for (vtkIdType v : this->Faces[f])
        emit(v, static_cast<vtkIdType>(f));
  });
}

//------------------------------------------------------------------------------
void CompressionMesh::Change(std::vector<Point> points, std::vector<Tet> tets,
  std::vector<int> material, const std::vector<char>& dead, const std::vector<vtkIdType>& newNode)
{
  const vtkIdType oldNodes = this->NumberOfNodes(), n = static_cast<vtkIdType>(points.size());
  // The changed nodes, in the new numbering: those of the removed and the
  // added tets. Only their tets, faces and neighbours can differ.
  std::vector<char> changed(n, 0);
  for (size_t c = 0; c < this->Tets.size(); ++c)
  {
    for (vtkIdType v : this->Tets[c])
    {
      if (dead[c] && newNode[v] >= 0)
      {
        changed[newNode[v]] = 1;
      }
    }
  }
  const vtkIdType kept = static_cast<vtkIdType>(std::count(dead.begin(), dead.end(), 0));
  for (size_t c = kept; c < tets.size(); ++c)
  {
    for (vtkIdType v : tets[c])
    {
      changed[v] = 1;
    }
  }
  // (The old tets go first: the tables are rewritten in place, so the
  // change costs no second copy of the mesh.)
  std::vector<Tet>().swap(this->Tets);
  // Build orients every tet; the kept tets keep their corners.
  for (size_t c = kept; c < tets.size(); ++c)
  {
    Tet& t = tets[c];
    if (Volume6(points[t[0]].data(), points[t[1]].data(), points[t[2]].data(),
          points[t[3]].data()) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  std::vector<vtkIdType> oldNode(n, -1);
  for (vtkIdType i = 0; i < oldNodes; ++i)
  {
    if (newNode[i] >= 0)
    {
      oldNode[newNode[i]] = i;
    }
  }
  // The faces with no changed corner: the same tets hold them as before.
  std::vector<FoundFace> faces;
  faces.reserve(this->Faces.size());
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    FoundFace face;
    bool same = true;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType w = newNode[this->Faces[f][k]];
      same = same && w >= 0 && !changed[w];
      face.Face[k] = w;
    }
    if (same)
    {
      face.Sorted = { static_cast<uint32_t>(face.Face[0]), static_cast<uint32_t>(face.Face[1]),
        static_cast<uint32_t>(face.Face[2]) };
      std::sort(face.Sorted.begin(), face.Sorted.end());
      face.Outside = this->OnOutside(f);
      faces.push_back(face);
    }
  }
  this->NodeFaces = Adjacency();
  this->X = std::move(points);
  this->Tets = std::move(tets);
  this->Material = std::move(material);

  // Node to tet: the old row's kept tets, renumbered (in order still), then
  // the added ones (numbered after every kept tet).
  {
    std::vector<vtkIdType> newTet(dead.size());
    vtkIdType next = 0;
    for (size_t c = 0; c < dead.size(); ++c)
    {
      newTet[c] = dead[c] ? -1 : next++;
    }
    Adjacency addedAt;
    FillAdjacency(addedAt, n, [&](auto emit) {
      for (size_t c = kept; c < this->Tets.size(); ++c)
        for (vtkIdType v : this->Tets[c])
          emit(v, static_cast<vtkIdType>(c));
    });
    RewriteRows(
      this->NodeTets, oldNode, [&newTet](vtkIdType c) { return newTet[c]; },
      [&addedAt](vtkIdType w) { return std::make_pair(addedAt.Begin(w), addedAt.End(w)); });
  }

  // The faces with a changed corner, matched again around the tets at the
  // changed nodes.
  std::vector<vtkIdType> cells;
  for (vtkIdType w = 0; w < n; ++w)
  {
    if (changed[w])
    {
      cells.insert(cells.end(), this->NodeTets.Begin(w), this->NodeTets.End(w));
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const std::vector<FoundFace> around = this->FindFaces(&cells, &changed);
  const size_t carried = faces.size();
  faces.insert(faces.end(), around.begin(), around.end());
  std::inplace_merge(faces.begin(), faces.begin() + carried, faces.end());
  this->SetFaces(faces);

  // Node to node: an unchanged node's old neighbours, renumbered (all kept,
  // and in order still); a changed node's found again.
  Adjacency fresh;
  FillAdjacency(fresh, n, [&](auto emit) {
    std::vector<vtkIdType> row;
    for (vtkIdType w = 0; w < n; ++w)
    {
      if (changed[w])
      {
        this->Neighbours(w, row);
        for (vtkIdType v : row)
          emit(w, v);
      }
    }
  });
  for (vtkIdType w = 0; w < n; ++w)
  {
    oldNode[w] = changed[w] ? -1 : oldNode[w];
  }
  RewriteRows(
    this->NodeNodes, oldNode, [&newNode](vtkIdType j) { return newNode[j]; },
    [&fresh](vtkIdType w) { return std::make_pair(fresh.Begin(w), fresh.End(w)); });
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
