// SPDX-License-Identifier: BSD-3-Clause
#include "Lattice/RedGreen.h"

#include "Common/Geometry.h"
#include "Common/Threads.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>

namespace crystalmesh
{
namespace
{
int64_t Det(const std::array<LatticePoint, 4>& v)
{
  int64_t u[3], w[3], z[3];
  for (int a = 0; a < 3; ++a)
  {
    u[a] = v[1][a] - v[0][a];
    w[a] = v[2][a] - v[0][a];
    z[a] = v[3][a] - v[0][a];
  }
  return u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0]) +
    u[2] * (w[0] * z[1] - w[1] * z[0]);
}

int64_t Distance2(const LatticePoint& a, const LatticePoint& b)
{
  int64_t d = 0;
  for (int k = 0; k < 3; ++k)
  {
    d += static_cast<int64_t>(a[k] - b[k]) * (a[k] - b[k]);
  }
  return d;
}

LatticePoint Scaled(LatticePoint p, int32_t factor)
{
  for (auto& c : p)
  {
    c *= factor;
  }
  return p;
}

int PopCount(uint8_t m)
{
  int n = 0;
  for (; m; m &= m - 1)
  {
    ++n;
  }
  return n;
}
}

//------------------------------------------------------------------------------
void RedGreenHierarchy::Orient(std::array<LatticePoint, 4>& v)
{
  if (Det(v) < 0)
  {
    std::swap(v[2], v[3]);
  }
}

//------------------------------------------------------------------------------
void RedGreenHierarchy::RedChildren(const RedTet& t, RedTet children[8])
{
  LatticePoint m[6];
  for (int e = 0; e < 6; ++e)
  {
    m[e] = Midpoint(t.V[TetEdges[e][0]], t.V[TetEdges[e][1]]);
  }
  // Corner tets: each corner with the midpoints of its three edges.
  for (int c = 0; c < 4; ++c)
  {
    children[c].V = { t.V[c], m[CornerEdges[c][0]], m[CornerEdges[c][1]], m[CornerEdges[c][2]] };
  }
  // The octahedron of the six midpoints, split along its shortest diagonal:
  // then the eight children are the BCC tets of the lattice of half the size.
  int diagonal = 0;
  int64_t best = Distance2(m[0], m[5]);
  for (int e : { 1, 2 })
  {
    const int64_t d = Distance2(m[e], m[OppositeEdge[e]]);
    if (d < best)
    {
      best = d;
      diagonal = e;
    }
  }
  // The other two opposite pairs (f, f') and (g, g') ring the diagonal as f, g, f', g'.
  int others[2], n = 0;
  for (int e : { 0, 1, 2 })
  {
    if (e != diagonal)
    {
      others[n++] = e;
    }
  }
  const LatticePoint ring[4] = { m[others[0]], m[others[1]], m[OppositeEdge[others[0]]],
    m[OppositeEdge[others[1]]] };
  const LatticePoint p = m[diagonal], q = m[OppositeEdge[diagonal]];
  for (int r = 0; r < 4; ++r)
  {
    children[4 + r].V = { p, q, ring[r], ring[(r + 1) % 4] };
  }
  for (int c = 0; c < 8; ++c)
  {
    Orient(children[c].V);
    children[c].Level = t.Level + 1;
  }
}

//------------------------------------------------------------------------------
uint8_t RedGreenHierarchy::CloseEdgeMask(uint8_t mask)
{
  // Faces are only ever bisected or quadrisected: a face with two marked
  // edges gets its third.
  bool changed = true;
  while (changed)
  {
    changed = false;
    for (const auto& f : FaceEdges)
    {
      const int marked = ((mask >> f[0]) & 1) + ((mask >> f[1]) & 1) + ((mask >> f[2]) & 1);
      if (marked == 2)
      {
        mask |= (1 << f[0]) | (1 << f[1]) | (1 << f[2]);
        changed = true;
      }
    }
  }
  const int n = PopCount(mask);
  if (n <= 1)
  {
    return mask;
  }
  if (n == 2)
  {
    return mask; // after the face rule, two marks are opposite edges
  }
  if (n == 3)
  {
    for (const auto& f : FaceEdges)
    {
      if (mask == ((1 << f[0]) | (1 << f[1]) | (1 << f[2])))
      {
        return mask;
      }
    }
  }
  return 0x3f;
}

//------------------------------------------------------------------------------
int RedGreenHierarchy::GreenChildren(
  const RedTet& t, uint8_t mask, std::array<LatticePoint, 4> out[4])
{
  auto replaced = [&](int i, const LatticePoint& a, int j, const LatticePoint& b) {
    std::array<LatticePoint, 4> v = t.V;
    v[i] = a;
    if (j >= 0)
    {
      v[j] = b;
    }
    Orient(v);
    return v;
  };
  const int n = PopCount(mask);
  if (n == 1)
  {
    // One edge bisected: the plane through its midpoint and the opposite edge.
    int e = 0;
    while (!((mask >> e) & 1))
    {
      ++e;
    }
    const int i = TetEdges[e][0], j = TetEdges[e][1];
    const LatticePoint m = Midpoint(t.V[i], t.V[j]);
    out[0] = replaced(i, m, -1, m);
    out[1] = replaced(j, m, -1, m);
    return 2;
  }
  if (n == 2)
  {
    // Two opposite edges bisected: four tets around the segment joining their midpoints.
    int e = 0;
    while (!((mask >> e) & 1))
    {
      ++e;
    }
    const int i = TetEdges[e][0], j = TetEdges[e][1];
    const int k = TetEdges[OppositeEdge[e]][0], l = TetEdges[OppositeEdge[e]][1];
    const LatticePoint mij = Midpoint(t.V[i], t.V[j]), mkl = Midpoint(t.V[k], t.V[l]);
    out[0] = replaced(i, mij, k, mkl);
    out[1] = replaced(i, mij, l, mkl);
    out[2] = replaced(j, mij, k, mkl);
    out[3] = replaced(j, mij, l, mkl);
    return 4;
  }
  // One face quadrisected, each quarter joined to the opposite corner.
  int f = 0;
  while (mask != ((1 << FaceEdges[f][0]) | (1 << FaceEdges[f][1]) | (1 << FaceEdges[f][2])))
  {
    ++f;
  }
  const int i = OtherCorners[f][0], j = OtherCorners[f][1], k = OtherCorners[f][2];
  const LatticePoint mij = Midpoint(t.V[i], t.V[j]), mik = Midpoint(t.V[i], t.V[k]),
                     mjk = Midpoint(t.V[j], t.V[k]);
  out[0] = replaced(j, mij, k, mik);
  out[1] = replaced(i, mij, k, mjk);
  out[2] = replaced(i, mik, j, mjk);
  std::array<LatticePoint, 4> centre = t.V;
  centre[i] = mij;
  centre[j] = mjk;
  centre[k] = mik;
  Orient(centre);
  out[3] = centre;
  return 4;
}

//------------------------------------------------------------------------------
void RedGreenHierarchy::RefineUnits(int levels)
{
  if (levels <= 0)
  {
    return;
  }
  const int32_t factor = 1 << levels;
  for (RedTet& t : this->Leaves)
  {
    for (auto& p : t.V)
    {
      for (auto& c : p)
      {
        c *= factor;
      }
    }
  }
  std::unordered_set<uint64_t> forced;
  for (uint64_t k : this->Forced)
  {
    forced.insert(Key(Scaled(Unkey(k), factor)));
  }
  this->Forced.swap(forced);
  this->MaxLevel += levels;
}

//------------------------------------------------------------------------------
void RedGreenHierarchy::SplitLeaves(const std::vector<char>& split)
{
  std::vector<RedTet> next;
  next.reserve(this->Leaves.size() + 7 * std::count(split.begin(), split.end(), 1));
  for (size_t i = 0; i < this->Leaves.size(); ++i)
  {
    if (split[i])
    {
      RedTet children[8];
      RedChildren(this->Leaves[i], children);
      next.insert(next.end(), children, children + 8);
    }
    else
    {
      next.push_back(this->Leaves[i]);
    }
  }
  this->Leaves.swap(next);
}

//------------------------------------------------------------------------------
int32_t RedGreenHierarchy::LargestCoordinate() const
{
  int32_t largest = 0;
  for (const RedTet& t : this->Leaves)
  {
    for (const auto& p : t.V)
    {
      largest = std::max({ largest, p[0], p[1], p[2] });
    }
  }
  return largest;
}

//------------------------------------------------------------------------------
std::unordered_set<uint64_t> RedGreenHierarchy::Vertices() const
{
  std::unordered_set<uint64_t> keys;
  keys.reserve(this->Leaves.size());
  for (const RedTet& t : this->Leaves)
  {
    for (const auto& p : t.V)
    {
      keys.insert(Key(p));
    }
  }
  return keys;
}

//------------------------------------------------------------------------------
size_t RedGreenHierarchy::Grade(const std::unordered_set<uint64_t>* extra)
{
  size_t total = 0;
  for (;;)
  {
    std::unordered_set<uint64_t> vertices = this->Vertices();
    if (extra)
    {
      vertices.insert(extra->begin(), extra->end());
    }
    std::vector<char> split(this->Leaves.size(), 0);
    std::atomic<size_t> count(0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Leaves.size()), [&](vtkIdType b, vtkIdType e) {
      size_t local = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        const RedTet& t = this->Leaves[i];
        if (t.Level > this->MaxLevel - 2)
        {
          continue; // nothing two levels finer can exist
        }
        bool hanging = false;
        // Quarter points of the edges.
        for (int ed = 0; ed < 6 && !hanging; ++ed)
        {
          const LatticePoint& a = t.V[TetEdges[ed][0]];
          const LatticePoint& c = t.V[TetEdges[ed][1]];
          for (int q : { 1, 3 })
          {
            LatticePoint p;
            for (int k = 0; k < 3; ++k)
            {
              p[k] = a[k] + q * (c[k] - a[k]) / 4;
            }
            hanging = hanging || vertices.count(Key(p));
          }
        }
        // Points of the doubly quadrisected faces that are not on an edge.
        for (int f = 0; f < 4 && !hanging; ++f)
        {
          const LatticePoint& a = t.V[OtherCorners[f][0]];
          const LatticePoint& c = t.V[OtherCorners[f][1]];
          const LatticePoint& d = t.V[OtherCorners[f][2]];
          const int w[3][3] = { { 2, 1, 1 }, { 1, 2, 1 }, { 1, 1, 2 } };
          for (const auto& wt : w)
          {
            LatticePoint p;
            for (int k = 0; k < 3; ++k)
            {
              p[k] = (wt[0] * a[k] + wt[1] * c[k] + wt[2] * d[k]) / 4;
            }
            hanging = hanging || vertices.count(Key(p));
          }
        }
        if (hanging)
        {
          split[i] = 1;
          ++local;
        }
      }
      count += local;
    });
    if (count == 0)
    {
      return total;
    }
    total += count;
    this->SplitLeaves(split);
  }
}

//------------------------------------------------------------------------------
size_t RedGreenHierarchy::Close(std::vector<uint8_t>& masks)
{
  size_t total = 0;
  std::unordered_set<uint64_t> added(this->Forced); // midpoints the closure introduced
  if (!added.empty())
  {
    total += this->Grade(&added); // a forced midpoint may be a coarser leaf's quarter point
  }
  for (;;)
  {
    std::unordered_set<uint64_t> vertices = this->Vertices();
    vertices.insert(added.begin(), added.end());
    masks.assign(this->Leaves.size(), 0);
    std::vector<char> split(this->Leaves.size(), 0);
    std::atomic<size_t> splits(0), grown(0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Leaves.size()), [&](vtkIdType b, vtkIdType e) {
      size_t localSplits = 0, localGrown = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        const RedTet& t = this->Leaves[i];
        if (t.Level >= this->MaxLevel)
        {
          continue; // its midpoints are not lattice points: nothing finer exists
        }
        uint8_t mask = 0;
        for (int ed = 0; ed < 6; ++ed)
        {
          if (vertices.count(Key(Midpoint(t.V[TetEdges[ed][0]], t.V[TetEdges[ed][1]]))))
          {
            mask |= 1 << ed;
          }
        }
        const uint8_t closed = CloseEdgeMask(mask);
        masks[i] = closed;
        if (closed == 0x3f)
        {
          split[i] = 1;
          ++localSplits;
        }
        else if (closed != mask)
        {
          ++localGrown;
        }
      }
      splits += localSplits;
      grown += localGrown;
    });
    if (splits > 0)
    {
      total += splits;
      this->SplitLeaves(split);
      total += this->Grade(&added);
      continue;
    }
    if (grown == 0)
    {
      return total;
    }
    // Record the midpoints the patterns added; neighbours must see them.
    size_t before = added.size();
    for (size_t i = 0; i < this->Leaves.size(); ++i)
    {
      for (int ed = 0; ed < 6; ++ed)
      {
        if ((masks[i] >> ed) & 1)
        {
          const uint64_t k =
            Key(Midpoint(this->Leaves[i].V[TetEdges[ed][0]], this->Leaves[i].V[TetEdges[ed][1]]));
          if (!vertices.count(k))
          {
            added.insert(k);
          }
        }
      }
    }
    if (added.size() == before)
    {
      return total;
    }
    // A new midpoint may be a quarter point of a coarser neighbour's edge.
    total += this->Grade(&added);
  }
}

//------------------------------------------------------------------------------
bool RedGreenHierarchy::Refine(const std::function<bool(const RedTet&)>& wantsSplit,
  const std::function<bool(double)>& progress, std::vector<uint8_t>& masks)
{
  for (int round = 0;; ++round)
  {
    std::vector<char> split(this->Leaves.size(), 0);
    std::atomic<size_t> count(0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Leaves.size()), [&](vtkIdType b, vtkIdType e) {
      size_t local = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        RedTet& t = this->Leaves[i];
        if (t.Settled || t.Level >= this->MaxLevel)
        {
          continue;
        }
        if (wantsSplit(t))
        {
          split[i] = 1;
          ++local;
        }
        else
        {
          t.Settled = true;
        }
      }
      count += local;
    });
    this->SplitLeaves(split);
    const size_t graded = this->Grade();
    const size_t closed = this->Close(masks);
    if (count == 0 && graded == 0 && closed == 0)
    {
      return true;
    }
    if (progress && progress(std::min(0.95, (round + 1.0) / (this->MaxLevel + 2.0))))
    {
      return false;
    }
  }
}

//------------------------------------------------------------------------------
void RedGreenHierarchy::Canonicalize()
{
  // Corners in key order (then oriented), so that a leaf's children and its
  // emitted cells do not depend on how the leaf was reached.
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Leaves.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      auto& v = this->Leaves[i].V;
      std::sort(v.begin(), v.end(),
        [](const LatticePoint& p, const LatticePoint& q) { return Key(p) < Key(q); });
      Orient(v);
    }
  });
  auto sortedKeys = [](const RedTet& t) {
    std::array<uint64_t, 4> k = { Key(t.V[0]), Key(t.V[1]), Key(t.V[2]), Key(t.V[3]) };
    std::sort(k.begin(), k.end());
    return k;
  };
  const vtkIdType n = static_cast<vtkIdType>(this->Leaves.size());
  std::vector<std::pair<std::array<uint64_t, 4>, size_t>> order(n);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      order[i] = { sortedKeys(this->Leaves[i]), static_cast<size_t>(i) };
    }
  });
  ParallelSort(order.begin(), order.end());
  std::vector<RedTet> sorted(n);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      sorted[i] = this->Leaves[order[i].second];
    }
  });
  this->Leaves.swap(sorted);
}

//------------------------------------------------------------------------------
std::vector<EmittedTet> RedGreenHierarchy::Emit(const std::vector<uint8_t>& masks) const
{
  std::vector<EmittedTet> out;
  out.reserve(this->Leaves.size() * 5 / 4);
  for (size_t i = 0; i < this->Leaves.size(); ++i)
  {
    const RedTet& t = this->Leaves[i];
    if (masks[i] == 0)
    {
      out.push_back({ t.V, t.Level, false, -1, static_cast<int64_t>(i) });
      continue;
    }
    std::array<LatticePoint, 4> children[4];
    const int n = GreenChildren(t, masks[i], children);
    for (int c = 0; c < n; ++c)
    {
      out.push_back({ children[c], t.Level, true, static_cast<int64_t>(i), static_cast<int64_t>(i) });
    }
  }
  return out;
}
}
