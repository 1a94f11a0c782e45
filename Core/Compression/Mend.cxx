// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/Mend.h"

#include "Common/TetQuality.h"
#include "LevelSet/MaterialLevelSets.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

bool Has(const Tet& t, vtkIdType v)
{
  return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
}

// How far triangle (p, q, r) strays from the shape: the largest distance at
// its centroid and edge midpoints.
double Deviation(const ShapeDistance& distance, const double* p, const double* q, const double* r)
{
  double worst = 0;
  const double* corners[3] = { p, q, r };
  for (int k = 0; k < 4; ++k)
  {
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = k == 3 ? (p[c] + q[c] + r[c]) / 3 : (corners[k][c] + corners[(k + 1) % 3][c]) / 2;
    }
    worst = std::max(worst, distance(x));
  }
  return worst;
}

// The (unnormalized) normal of triangle (p, q, r).
void Normal(const double* p, const double* q, const double* r, double n[3])
{
  double u[3], v[3];
  Sub(q, p, u);
  Sub(r, p, v);
  Cross(u, v, n);
}

// The worst of each quality figure over some tets.
struct Figures
{
  double MaxAspect = 0, MinDihedral = 180, MaxDihedral = 0;
  void Add(const TetQuality& q)
  {
    this->MaxAspect = std::max(this->MaxAspect, q.AspectRatio);
    this->MinDihedral = std::min(this->MinDihedral, q.MinDihedral);
    this->MaxDihedral = std::max(this->MaxDihedral, q.MaxDihedral);
  }
  void Add(const Figures& o)
  {
    this->MaxAspect = std::max(this->MaxAspect, o.MaxAspect);
    this->MinDihedral = std::min(this->MinDihedral, o.MinDihedral);
    this->MaxDihedral = std::max(this->MaxDihedral, o.MaxDihedral);
  }
  bool NoWorseThan(const Figures& o) const
  {
    return this->MaxAspect <= o.MaxAspect && this->MinDihedral >= o.MinDihedral &&
      this->MaxDihedral <= o.MaxDihedral;
  }
};

// In a split's added tets, the node it adds (numbered when it is taken).
constexpr vtkIdType NewNode = -2;

// A local change: tets that go, tets that come, the node a collapse
// removes (or -1), the node a split adds (where, and the node whose arrays
// it takes; -1: none) and the nodes it moves.
struct Change
{
  std::vector<vtkIdType> Removed;
  std::vector<Tet> Added;
  vtkIdType RemovedNode = -1;
  Point AddedPoint{ { 0, 0, 0 } };
  vtkIdType AddedLike = -1;
  std::vector<std::pair<vtkIdType, Point>> Moves;
  double Quality = -Infinity; // worst metric of the tets around it afterwards
};

// What one collapse's evaluation learnt: the worst quality around its
// target before any node moves (-infinity: the rules forbid it), and
// whether it keeps the shape (-1: not asked yet).
struct CollapseTrial
{
  double After = -Infinity;
  int KeepsShape = -1;
};

// Change queries on a mesh whose adjacency is valid for every node that no
// collapse of this round has touched (the caller's locks ensure it).
class Mender
{
public:
  Mender(CompressionMesh& mesh, const QualityMetric& metric, const ShapeDistance& distance,
    double maxDeviation, const Figures& leftAlone)
    : Mesh(mesh)
    , Metric(metric)
    , Distance(distance)
    , MaxDeviation(maxDeviation)
    , LeftAlone(leftAlone)
  {
  }

  double Quality(const Tet& t) const
  {
    const auto& x = this->Mesh.X;
    return TetOptimizationQuality(
      x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data(), this->Metric);
  }

  // The worst quality of the tets around a or b.
  double WorstAround(vtkIdType a, vtkIdType b) const
  {
    double worst = Infinity;
    for (vtkIdType v : { a, b })
    {
      for (const vtkIdType* c = this->Mesh.NodeTets.Begin(v); c != this->Mesh.NodeTets.End(v); ++c)
      {
        worst = std::min(worst, this->Quality(this->Mesh.Tets[*c]));
      }
    }
    return worst;
  }

  // Whether some tet around x holds y, z and w (pass -1 for fewer).
  bool TetHolds(vtkIdType x, vtkIdType y, vtkIdType z = -1, vtkIdType w = -1) const
  {
    for (const vtkIdType* c = this->Mesh.NodeTets.Begin(x); c != this->Mesh.NodeTets.End(x); ++c)
    {
      const auto& t = this->Mesh.Tets[*c];
      if (Has(t, y) && (z < 0 || Has(t, z)) && (w < 0 || Has(t, w)))
      {
        return true;
      }
    }
    return false;
  }

  // Whether some boundary triangle around x holds y (and z, unless -1).
  bool FaceHolds(vtkIdType x, vtkIdType y, vtkIdType z = -1) const
  {
    for (const vtkIdType* f = this->Mesh.NodeFaces.Begin(x); f != this->Mesh.NodeFaces.End(x); ++f)
    {
      const auto& t = this->Mesh.Faces[*f];
      auto has = [&t](vtkIdType v) { return t[0] == v || t[1] == v || t[2] == v; };
      if (has(y) && (z < 0 || has(z)))
      {
        return true;
      }
    }
    return false;
  }

  // Whether the boundary triangles around a, with a moved to b, neither
  // fold nor stray from the shape farther than MaxDeviation (the worst
  // boundary triangle's at the round's start, so also theirs): a collapse
  // must not cut across a crease or corner that the boundary follows.
  bool KeepsShape(vtkIdType a, vtkIdType b) const
  {
    const auto& x = this->Mesh.X;
    for (const vtkIdType* f = this->Mesh.NodeFaces.Begin(a); f != this->Mesh.NodeFaces.End(a); ++f)
    {
      const auto& t = this->Mesh.Faces[*f];
      if (t[0] == b || t[1] == b || t[2] == b)
      {
        continue; // it goes
      }
      const double* q[3];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = x[t[k] == a ? b : t[k]].data();
      }
      double before[3], after[3];
      Normal(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), before);
      Normal(q[0], q[1], q[2], after);
      if (Dot(before, after) <= 0 || Deviation(this->Distance, q[0], q[1], q[2]) > this->MaxDeviation)
      {
        return false; // folds over, or strays
      }
    }
    return true;
  }

  // The link condition of collapsing a onto b, with the boundary closed by a
  // virtual node: the mesh and its boundary stay manifold.
  bool LinkCondition(vtkIdType a, vtkIdType b) const
  {
    const CompressionMesh& m = this->Mesh;
    // Link condition, nodes: every common neighbour of a and b shares a tet
    // with both (the virtual node is common only across a boundary edge,
    // which the rule above already asks for).
    const vtkIdType* nb = m.NodeNodes.Begin(b);
    for (const vtkIdType* x = m.NodeNodes.Begin(a); x != m.NodeNodes.End(a); ++x)
    {
      if (*x != b && std::binary_search(nb, m.NodeNodes.End(b), *x) && !this->TetHolds(a, b, *x))
      {
        return false;
      }
    }
    // Link condition, edges and triangles: for each tet (a, x, y, z) without
    // b, a triangle xyz also around b would duplicate a tet, and an edge xy
    // also around b must share a tet with a and b.
    for (const vtkIdType* c = m.NodeTets.Begin(a); c != m.NodeTets.End(a); ++c)
    {
      const auto& t = m.Tets[*c];
      if (Has(t, b))
      {
        continue;
      }
      vtkIdType o[3];
      int k = 0;
      for (vtkIdType v : t)
      {
        if (v != a)
        {
          o[k++] = v;
        }
      }
      if (this->TetHolds(b, o[0], o[1], o[2]))
      {
        return false;
      }
      for (int e = 0; e < 3; ++e)
      {
        const vtkIdType x = o[e], y = o[(e + 1) % 3];
        if (this->TetHolds(b, x, y) && !this->TetHolds(a, b, x, y))
        {
          return false;
        }
      }
    }
    // The same through the virtual node: boundary triangles (a, x, y) and
    // (b, x, y) would fold the boundary; boundary edges ax and bx must close
    // a boundary triangle abx.
    for (const vtkIdType* f = m.NodeFaces.Begin(a); f != m.NodeFaces.End(a); ++f)
    {
      const auto& t = m.Faces[*f];
      vtkIdType o[2];
      int k = 0;
      bool withB = false;
      for (vtkIdType v : t)
      {
        withB |= v == b;
        if (v != a && k < 2)
        {
          o[k++] = v;
        }
      }
      if (withB)
      {
        continue;
      }
      if (this->FaceHolds(b, o[0], o[1]))
      {
        return false;
      }
      for (vtkIdType x : o)
      {
        if (this->FaceHolds(b, x) && !this->FaceHolds(a, b, x))
        {
          return false;
        }
      }
    }
    return true;
  }

  // The worst quality around b once a collapses onto it, or -infinity when
  // the collapse is not allowed (see the header for the rules); `change`
  // gets the tets around a as Removed and those that remain, with a
  // replaced by b, as Added.
  double Evaluate(vtkIdType a, vtkIdType b, Change& change) const
  {
    const CompressionMesh& m = this->Mesh;
    const bool boundaryA = m.Boundary[a], boundaryB = m.Boundary[b];
    if (boundaryA && (!boundaryB || !this->FaceHolds(a, b)))
    {
      return -Infinity; // (KeepsShape, which is costly, is the caller's last test)
    }
    if (!this->LinkCondition(a, b))
    {
      return -Infinity;
    }
    // An interior a brings its edges to b: none may join b to a boundary node
    // through the interior.
    if (!boundaryA && boundaryB)
    {
      const vtkIdType* nb = m.NodeNodes.Begin(b);
      for (const vtkIdType* x = m.NodeNodes.Begin(a); x != m.NodeNodes.End(a); ++x)
      {
        if (*x != b && m.Boundary[*x] && !std::binary_search(nb, m.NodeNodes.End(b), *x))
        {
          return -Infinity;
        }
      }
    }
    // The tets that remain: positive, not all boundary nodes, and their worst.
    double worst = Infinity;
    for (const vtkIdType* c = m.NodeTets.Begin(a); c != m.NodeTets.End(a); ++c)
    {
      Tet t = m.Tets[*c];
      change.Removed.push_back(*c);
      if (Has(t, b))
      {
        continue;
      }
      std::replace(t.begin(), t.end(), a, b);
      change.Added.push_back(t);
      if (!boundaryA && m.Boundary[t[0]] && m.Boundary[t[1]] && m.Boundary[t[2]] &&
        m.Boundary[t[3]])
      {
        return -Infinity; // a new tet with four boundary nodes (an old one may stay one)
      }
      worst = std::min(worst, this->Quality(t)); // -infinity if not positive
    }
    for (const vtkIdType* c = m.NodeTets.Begin(b); c != m.NodeTets.End(b); ++c)
    {
      if (!Has(m.Tets[*c], a))
      {
        worst = std::min(worst, this->Quality(m.Tets[*c]));
      }
    }
    return worst;
  }

  double Volume6(const Tet& t) const
  {
    const auto& x = this->Mesh.X;
    return crystalmesh::Volume6(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data());
  }

  // Orient the added tets positive, and check that they fill exactly the
  // removed ones (equal volume: the flip's region is convex), that none has
  // four boundary nodes, and score them.
  void Score(Change& change) const
  {
    const auto& boundary = this->Mesh.Boundary;
    double before = Infinity, volumeBefore = 0, volumeAfter = 0;
    for (vtkIdType c : change.Removed)
    {
      before = std::min(before, this->Quality(this->Mesh.Tets[c]));
      volumeBefore += this->Volume6(this->Mesh.Tets[c]);
    }
    double after = Infinity;
    for (Tet& t : change.Added)
    {
      if (this->Volume6(t) < 0)
      {
        std::swap(t[2], t[3]);
      }
      if (boundary[t[0]] && boundary[t[1]] && boundary[t[2]] && boundary[t[3]])
      {
        return;
      }
      volumeAfter += this->Volume6(t);
      after = std::min(after, this->Quality(t)); // -infinity if flat
    }
    if (std::abs(volumeAfter - volumeBefore) <= 1e-9 * volumeBefore && Better(after, before))
    {
      change.Quality = after;
    }
  }

  // The 2-3 flip of face k of tet c (the face opposite its corner k).
  Change FlipFace(vtkIdType c, int k) const
  {
    Change change;
    const Tet& t = this->Mesh.Tets[c];
    const vtkIdType a = t[TetFaces[k][0]], b = t[TetFaces[k][1]], f = t[TetFaces[k][2]], d = t[k];
    vtkIdType other = -1;
    for (const vtkIdType* n = this->Mesh.NodeTets.Begin(a); n != this->Mesh.NodeTets.End(a); ++n)
    {
      const Tet& u = this->Mesh.Tets[*n];
      if (*n != c && Has(u, b) && Has(u, f))
      {
        other = *n;
      }
    }
    if (other < 0)
    {
      return change; // a boundary face
    }
    vtkIdType e = -1;
    for (vtkIdType v : this->Mesh.Tets[other])
    {
      if (v != a && v != b && v != f)
      {
        e = v;
      }
    }
    const auto& nodes = this->Mesh.NodeNodes;
    if ((this->Mesh.Boundary[d] && this->Mesh.Boundary[e]) ||
      std::binary_search(nodes.Begin(d), nodes.End(d), e))
    {
      return change; // de would join boundary nodes inside, or exists
    }
    change.Removed = { c, other };
    change.Added = { { a, b, d, e }, { b, f, d, e }, { f, a, d, e } };
    this->Score(change);
    return change;
  }

  // Edge removal (Shewchuk's): the tets around edge ab go, and the best
  // triangulation of the ring of nodes around it (by the worst metric,
  // found by dynamic programming), each triangle joined to a and to b,
  // takes their place. An interior edge has a closed ring (three tets: the
  // 3-2 flip; four: the 4-4 flip); a boundary edge an open one, whose two
  // ends' new edge takes ab's place on the boundary: a flip of the boundary
  // triangulation, allowed only where the new boundary triangles neither
  // fold nor stray from the shape (as for a collapse).
  Change RemoveEdge(vtkIdType a, vtkIdType b) const
  {
    constexpr int MaxRing = 7;
    Change change;
    const CompressionMesh& m = this->Mesh;
    std::vector<vtkIdType> fan;
    std::vector<std::array<vtkIdType, 2>> pairs;
    for (const vtkIdType* n = m.NodeTets.Begin(a); n != m.NodeTets.End(a); ++n)
    {
      const Tet& u = m.Tets[*n];
      if (Has(u, b))
      {
        fan.push_back(*n);
        std::array<vtkIdType, 2> pq{ -1, -1 };
        int k = 0;
        for (vtkIdType v : u)
        {
          if (v != a && v != b)
          {
            pq[k++] = v;
          }
        }
        pairs.push_back(pq);
        if (fan.size() > MaxRing)
        {
          return change;
        }
      }
    }
    // Chain the pairs into the ring; an open ring starts at a node of one pair.
    vtkIdType start = pairs.empty() ? -1 : pairs[0][0];
    int ends = 0;
    for (const auto& pq : pairs)
    {
      for (vtkIdType v : pq)
      {
        int uses = 0;
        for (const auto& other : pairs)
        {
          uses += (other[0] == v) + (other[1] == v);
        }
        if (uses == 1)
        {
          start = v;
          ++ends;
        }
        else if (uses != 2)
        {
          return change;
        }
      }
    }
    const bool open = ends > 0;
    if (pairs.size() < (open ? 2u : 3u) || (open && ends != 2))
    {
      return change;
    }
    std::vector<vtkIdType> ring{ start };
    std::vector<char> used(pairs.size(), 0);
    for (size_t step = 0; step < pairs.size(); ++step)
    {
      bool found = false;
      for (size_t k = 0; k < pairs.size() && !found; ++k)
      {
        if (!used[k] && (pairs[k][0] == ring.back() || pairs[k][1] == ring.back()))
        {
          used[k] = 1;
          found = true;
          ring.push_back(pairs[k][0] == ring.back() ? pairs[k][1] : pairs[k][0]);
        }
      }
      if (!found)
      {
        return change;
      }
    }
    if (!open)
    {
      if (ring.back() != ring.front())
      {
        return change;
      }
      ring.pop_back();
    }
    const int size = static_cast<int>(ring.size());
    const auto& boundary = m.Boundary;
    if (open &&
      (!boundary[a] || !boundary[b] || m.NodeFaces.Size(a) < 5 || m.NodeFaces.Size(b) < 5))
    {
      return change; // a and b keep at least four boundary triangles each
    }
    // A new edge (not a side of the ring's polygon) must not exist already
    // nor, inside, join two boundary nodes; an open ring's closing edge is
    // the new boundary edge.
    auto edgeAllowed = [&](int i, int j) {
      const vtkIdType p = ring[i], q = ring[j];
      if (std::binary_search(m.NodeNodes.Begin(p), m.NodeNodes.End(p), q))
      {
        return false;
      }
      const bool closing = open && i == 0 && j == size - 1;
      return closing || !(boundary[p] && boundary[q]);
    };
    auto isSide = [&](int i, int j) { return j == i + 1 || (!open && i == 0 && j == size - 1); };
    double bestQuality = -Infinity;
    std::vector<Tet> bestTets;
    for (const int sigma : { 1, -1 })
    {
      // The two tets of triangle (i, k, j), positive when sigma is the
      // ring's orientation about ab; -infinity if either is not, has four
      // boundary nodes, or adds a forbidden edge.
      auto pairQuality = [&](int i, int k, int j, Tet* out) {
        for (const auto& e : { std::array<int, 2>{ i, k }, std::array<int, 2>{ k, j },
               std::array<int, 2>{ i, j } })
        {
          if (!isSide(e[0], e[1]) && !edgeAllowed(e[0], e[1]))
          {
            return -Infinity;
          }
        }
        Tet ta{ a, ring[i], ring[k], ring[j] }, tb{ b, ring[i], ring[j], ring[k] };
        if (sigma < 0)
        {
          std::swap(ta[2], ta[3]);
          std::swap(tb[2], tb[3]);
        }
        double q = Infinity;
        for (const Tet& t : { ta, tb })
        {
          if (boundary[t[0]] && boundary[t[1]] && boundary[t[2]] && boundary[t[3]])
          {
            return -Infinity;
          }
          q = std::min(q, this->Quality(t));
        }
        if (out)
        {
          out[0] = ta;
          out[1] = tb;
        }
        return q;
      };
      double best[MaxRing + 1][MaxRing + 1];
      int split[MaxRing + 1][MaxRing + 1];
      for (int gap = 1; gap < size; ++gap)
      {
        for (int i = 0; i + gap < size; ++i)
        {
          const int j = i + gap;
          best[i][j] = gap == 1 ? Infinity : -Infinity;
          for (int k = i + 1; k < j; ++k)
          {
            const double q =
              std::min({ best[i][k], best[k][j], pairQuality(i, k, j, nullptr) });
            if (Better(q, best[i][j]))
            {
              best[i][j] = q;
              split[i][j] = k;
            }
          }
        }
      }
      if (!Better(best[0][size - 1], bestQuality))
      {
        continue;
      }
      bestQuality = best[0][size - 1];
      bestTets.clear();
      std::vector<std::array<int, 2>> todo{ { 0, size - 1 } };
      while (!todo.empty())
      {
        const auto [i, j] = todo.back();
        todo.pop_back();
        if (j - i < 2)
        {
          continue;
        }
        const int k = split[i][j];
        Tet two[2];
        pairQuality(i, k, j, two);
        bestTets.push_back(two[0]);
        bestTets.push_back(two[1]);
        todo.push_back({ i, k });
        todo.push_back({ k, j });
      }
    }
    if (bestQuality == -Infinity)
    {
      return change;
    }
    change.Removed = fan;
    change.Added = bestTets;
    if (!open)
    {
      this->Score(change); // equal volume: the new tets fill the old ones exactly
      return change;
    }
    // The boundary flip: the old triangles ab r0 and ab rn become a r0 rn and
    // b r0 rn, which must face the same way and keep to the shape.
    double before = Infinity;
    for (vtkIdType c : fan)
    {
      before = std::min(before, this->Quality(m.Tets[c]));
    }
    const auto& x = m.X;
    const vtkIdType r0 = ring.front(), rn = ring.back();
    double n0[3], n1[3], na[3], nb[3];
    Normal(x[a].data(), x[b].data(), x[r0].data(), n0);
    Normal(x[b].data(), x[a].data(), x[rn].data(), n1); // the same way round
    Normal(x[a].data(), x[rn].data(), x[r0].data(), na);
    Normal(x[b].data(), x[r0].data(), x[rn].data(), nb);
    if (Dot(n0, n1) < 0)
    {
      return change;
    }
    double mean[3] = { n0[0] + n1[0], n0[1] + n1[1], n0[2] + n1[2] };
    if (bestQuality <= before || Dot(na, mean) <= 0 || Dot(na, nb) <= 0 || Dot(na, n0) <= 0 ||
      Dot(na, n1) <= 0 || Dot(nb, n0) <= 0 || Dot(nb, n1) <= 0 ||
      Deviation(this->Distance, x[a].data(), x[r0].data(), x[rn].data()) > this->MaxDeviation ||
      Deviation(this->Distance, x[b].data(), x[r0].data(), x[rn].data()) > this->MaxDeviation)
    {
      return change;
    }
    change.Quality = bestQuality;
    return change;
  }

  // Adds t's interior nodes that `movable` lacks (those Settle may move).
  void AddInterior(const Tet& t, std::vector<vtkIdType>& movable) const
  {
    for (vtkIdType v : t)
    {
      if (!this->Mesh.Boundary[v] && std::find(movable.begin(), movable.end(), v) == movable.end())
      {
        movable.push_back(v);
      }
    }
  }

  // Split of edge pq, which an interior node ends, at a new interior node m:
  // each tet (p, q, x, y) around pq becomes (p, m, x, y) and (m, q, x, y).
  // Where no collapse or flip has anything to offer, as for a wide dihedral
  // angle at a boundary edge that only two tets share (along a concave
  // crease) or a tet stretched along an interior edge, the split of the edge
  // opposite the angle, or of the long edge, gives it more tets. Halves are
  // worse than the whole until the nodes around them move, so the split is
  // scored after Settle places m (from the midpoint) and moves the interior
  // nodes of the tets around pq. m is interior, so no new tet has four
  // boundary nodes and no new edge joins two.
  Change SplitEdge(vtkIdType p, vtkIdType q) const
  {
    Change change;
    const CompressionMesh& m = this->Mesh;
    if (m.Boundary[p] && m.Boundary[q])
    {
      return change;
    }
    std::vector<vtkIdType> movable{ NewNode }; // and the ring's interior nodes
    for (const vtkIdType* c = m.NodeTets.Begin(p); c != m.NodeTets.End(p); ++c)
    {
      const Tet& t = m.Tets[*c];
      if (Has(t, q))
      {
        change.Removed.push_back(*c);
        Tet near = t, far = t; // p's half and q's half, in t's order: positive when m is inside
        std::replace(near.begin(), near.end(), q, NewNode);
        std::replace(far.begin(), far.end(), p, NewNode);
        change.Added.push_back(near);
        change.Added.push_back(far);
        this->AddInterior(t, movable);
      }
    }
    const auto& x = m.X;
    Point mid;
    for (int k = 0; k < 3; ++k)
    {
      mid[k] = 0.5 * (x[p][k] + x[q][k]);
    }
    const double step = 0.25 * std::sqrt(Distance2(x[p].data(), x[q].data()));
    this->Settle(change, movable, mid, step, 0.25 * step);
    if (change.Quality > -Infinity)
    {
      change.AddedLike = m.Boundary[p] ? q : p;
    }
    return change;
  }

  // An allowed collapse, scored after Settle moves the interior nodes of
  // the tets that remain: where the plain collapse leaves tets no better
  // than the bad one (on the dragon, a tet on a long thin boundary triangle
  // whose short edge it collapses), the collapse with its neighbours moved
  // may not.
  void SettleCollapse(Change& change, vtkIdType onto) const
  {
    std::vector<vtkIdType> movable;
    for (const Tet& t : change.Added)
    {
      this->AddInterior(t, movable);
    }
    this->Settle(change, movable, Point{ { 0, 0, 0 } }, 0,
      0.25 * std::sqrt(Distance2(this->Mesh.X[change.RemovedNode].data(), this->Mesh.X[onto].data())));
  }

  // Scores a change whose nodes `movable` (the split's NewNode first, from
  // `start`, by steps from `newStep`; the others, interior nodes of the
  // tets it adds, from where they are, by steps from `step`) a pattern
  // search places, for the worst metric of every tet they are in: its Quality,
  // the moves and the new node's place are set only if that raises the
  // worst metric of the tets it replaces or moves, and makes none of the
  // three figures of these tets worse than both their own and those of the
  // tets the round leaves alone (LeftAlone). The shape quality weighs
  // aspect against dihedral angles, and the moves have the room to trade
  // one for the other: a split, on the bunny at --cells 8 --levels 3, took
  // the max aspect ratio from 3.20 to 3.59 when nothing held its figures.
  // Held to their own figures alone, a split on the dragon that took a tet
  // from 125.0 to 116.7 degrees was refused for making a min dihedral angle
  // of 36.5 degrees 36.0.
  void Settle(Change& change, const std::vector<vtkIdType>& movable, const Point& start,
    double newStep, double step) const
  {
    const CompressionMesh& m = this->Mesh;
    const auto& x = m.X;
    // The tets the moves change: the added ones, then the others around the
    // movable nodes; per movable node, the tets it is in.
    std::vector<Tet> tets = change.Added;
    double before = Infinity;
    for (vtkIdType c : change.Removed)
    {
      before = std::min(before, this->Quality(m.Tets[c]));
    }
    std::vector<vtkIdType> seen;
    const size_t first = !movable.empty() && movable[0] == NewNode ? 1 : 0;
    for (size_t k = first; k < movable.size(); ++k)
    {
      const vtkIdType v = movable[k];
      for (const vtkIdType* c = m.NodeTets.Begin(v); c != m.NodeTets.End(v); ++c)
      {
        if (std::find(change.Removed.begin(), change.Removed.end(), *c) == change.Removed.end() &&
          std::find(seen.begin(), seen.end(), *c) == seen.end())
        {
          seen.push_back(*c);
          tets.push_back(m.Tets[*c]);
          before = std::min(before, this->Quality(m.Tets[*c]));
        }
      }
    }
    std::vector<Point> at(movable.size());
    for (size_t k = 0; k < movable.size(); ++k)
    {
      at[k] = k < first ? start : x[movable[k]];
    }
    std::vector<std::vector<size_t>> around(movable.size());
    for (size_t c = 0; c < tets.size(); ++c)
    {
      for (size_t k = 0; k < movable.size(); ++k)
      {
        if (Has(tets[c], movable[k]))
        {
          around[k].push_back(c);
        }
      }
    }
    auto position = [&](vtkIdType v) -> const double* {
      for (size_t k = 0; k < movable.size(); ++k)
      {
        if (movable[k] == v)
        {
          return at[k].data();
        }
      }
      return x[v].data();
    };
    // Node k's tets with k's corner free (the others stay put while k
    // moves), and the worst of them at k's place, given up on as soon as one
    // is at or below `floor`. The tets go worst first (at k's last winning
    // place), after the one that last gave up: they give up soonest.
    std::vector<TetWithMovingCorner> moving;
    std::vector<size_t> order;
    std::vector<double> scores;
    auto worst = [&](size_t k, double floor) {
      double w = Infinity;
      for (size_t j = 0; j < order.size(); ++j)
      {
        scores[order[j]] = moving[order[j]].Quality(at[k].data(), this->Metric);
        w = std::min(w, scores[order[j]]);
        if (w <= floor)
        {
          std::rotate(order.begin(), order.begin() + j, order.begin() + j + 1);
          return w;
        }
      }
      SortWorstFirst(order, scores.data()); // a win (or the first score)
      return w;
    };
    for (int pass = 0; pass < 2; ++pass)
    {
      for (size_t k = 0; k < movable.size(); ++k)
      {
        moving.clear();
        for (size_t c : around[k])
        {
          const Tet& t = tets[c];
          moving.emplace_back(position(t[0]), position(t[1]), position(t[2]), position(t[3]),
            static_cast<int>(std::find(t.begin(), t.end(), movable[k]) - t.begin()));
        }
        order.resize(moving.size());
        scores.resize(moving.size());
        std::iota(order.begin(), order.end(), 0);
        double best = worst(k, -Infinity);
        double h = k < first && pass == 0 ? newStep : step;
        for (int level = 0; level < 5; ++level, h *= 0.5)
        {
          for (int moves = 0, improved = 1; improved && moves < 4; ++moves)
          {
            improved = 0;
            for (int d = 0; d < 6; ++d)
            {
              const Point old = at[k];
              at[k][d / 2] += d % 2 ? -h : h;
              const double w = worst(k, best);
              if (Better(w, best))
              {
                best = w;
                improved = 1;
              }
              else
              {
                at[k] = old;
              }
            }
          }
        }
      }
    }
    double after = Infinity;
    for (const Tet& t : tets)
    {
      after = std::min(after, TetOptimizationQuality(
                                position(t[0]), position(t[1]), position(t[2]), position(t[3]), this->Metric));
    }
    if (!Better(after, before))
    {
      return; // (most searches: the figures below are not needed then)
    }
    Figures was, is;
    for (size_t c = 0; c < tets.size(); ++c)
    {
      const Tet& t = tets[c];
      is.Add(ComputeTetQuality(position(t[0]), position(t[1]), position(t[2]), position(t[3])));
      if (c >= change.Added.size())
      {
        was.Add(ComputeTetQuality(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data()));
      }
    }
    for (vtkIdType c : change.Removed)
    {
      const Tet& t = m.Tets[c];
      was.Add(ComputeTetQuality(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data()));
    }
    was.Add(this->LeftAlone);
    if (is.NoWorseThan(was))
    {
      change.Quality = after;
      if (first)
      {
        change.AddedPoint = at[0];
      }
      for (size_t k = first; k < movable.size(); ++k)
      {
        change.Moves.emplace_back(movable[k], at[k]);
      }
    }
  }

  // Whether a change keeps every material as it is. With several materials
  // it may only replace tets of one material: then the region they fill
  // keeps its outer faces, so every interface stays as it is (a flip across
  // an interface face would move it, and a change of tets of two materials
  // would hand tets from one to the other), and a new edge joins no two
  // interface nodes through a material (the rules above take interface
  // nodes as boundary nodes). A collapse also may not take an interface
  // node off its interface, and no new tet may lie flat on a junction.
  bool KeepsMaterials(const Change& change) const
  {
    const CompressionMesh& m = this->Mesh;
    if (m.Material.empty() || change.Removed.empty())
    {
      return true;
    }
    const int material = m.Material[change.Removed[0]];
    for (vtkIdType r : change.Removed)
    {
      if (m.Material[r] != material)
      {
        return false;
      }
    }
    const uint64_t own = (uint64_t(1) << material) | (uint64_t(1) << OutsideRegion);
    if (change.RemovedNode >= 0 && (m.Regions[change.RemovedNode] & ~own))
    {
      return false;
    }
    // The selection's junction rule (Documentation/materials.md): no new tet
    // flat on a junction, which compression would crush. (A split's new
    // node is inside the material.)
    for (const Tet& t : change.Added)
    {
      uint64_t regions[4];
      for (int k = 0; k < 4; ++k)
      {
        regions[k] = t[k] == NewNode ? uint64_t(1) << material : m.Regions[t[k]];
      }
      if (JunctionFaults(regions) > 0)
      {
        return false;
      }
    }
    return true;
  }

  // Collapse of a onto b as a change, if it is better than `floor` too (the
  // shape test, which is costly, is left out otherwise). `trial` keeps what
  // it learnt for the split round's settled collapse.
  Change Collapse(vtkIdType a, vtkIdType b, double floor, CollapseTrial& trial) const
  {
    Change change;
    const double before = this->WorstAround(a, b);
    trial.After = this->Evaluate(a, b, change);
    if (Better(trial.After, before) && Better(trial.After, floor) && this->Shapely(a, b, trial))
    {
      change.RemovedNode = a;
      change.Quality = trial.After;
    }
    return change;
  }

  // Whether collapsing a onto b keeps the shape (KeepsShape, asked once).
  bool Shapely(vtkIdType a, vtkIdType b, CollapseTrial& trial) const
  {
    if (!this->Mesh.Boundary[a])
    {
      return true;
    }
    if (trial.KeepsShape < 0)
    {
      trial.KeepsShape = this->KeepsShape(a, b);
    }
    return trial.KeepsShape == 1;
  }

private:
  CompressionMesh& Mesh;
  const QualityMetric& Metric;
  const ShapeDistance& Distance;
  double MaxDeviation;
  Figures LeftAlone;
};

}

//------------------------------------------------------------------------------
double WorstDeviation(const CompressionMesh& mesh, const ShapeDistance& distance, double tolerance)
{
  vtkSMPThreadLocal<double> deviation(tolerance);
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Faces.size()), [&](vtkIdType b, vtkIdType e) {
    double& worst = deviation.Local();
    for (vtkIdType f = b; f < e; ++f)
    {
      if (!mesh.OnOutside(f))
      {
        continue; // an interface: no change may touch it (nor is the shape its distance)
      }
      const auto& t = mesh.Faces[f];
      worst = std::max(worst,
        Deviation(distance, mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data()));
    }
  });
  double worstDeviation = tolerance;
  for (double d : deviation)
  {
    worstDeviation = std::max(worstDeviation, d);
  }
  return worstDeviation;
}

namespace
{

// The best change for bad tet c: its 12 directed edge collapses, its 4 face
// 2-3 flips and the removals of its 6 edges; failing those, with `split`, a split.
Change BestChange(const Mender& mender, const CompressionMesh& mesh, vtkIdType c, bool split)
{
  const Tet t = mesh.Tets[c];
  Change best;
  auto consider = [&best, &mender](Change change) {
    if (Better(change.Quality, best.Quality) && mender.KeepsMaterials(change))
    {
      best = std::move(change);
    }
  };
  CollapseTrial trials[4][4];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (i != j)
      {
        consider(mender.Collapse(t[i], t[j], best.Quality, trials[i][j]));
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    consider(mender.FlipFace(c, k));
  }
  for (const auto& e : TetEdges)
  {
    consider(mender.RemoveEdge(t[e[0]], t[e[1]]));
  }
  // Splits, which add tets and move nodes, only where nothing else helps,
  // and (they cost many quality evaluations) only of the edge opposite the
  // widest dihedral angle and of the longest edge.
  if (!split || best.Quality > -Infinity)
  {
    return best;
  }
  const auto& x = mesh.X;
  int widest = 0, longest = 0;
  double widestCos = Infinity, longestSquared = -1;
  for (int e = 0; e < 6; ++e)
  {
    const vtkIdType i = t[TetEdges[e][0]], j = t[TetEdges[e][1]];
    const vtkIdType k = t[TetEdges[OppositeEdge[e]][0]], l = t[TetEdges[OppositeEdge[e]][1]];
    double ij[3], ik[3], il[3], nk[3], nl[3];
    Sub(x[j].data(), x[i].data(), ij);
    Sub(x[k].data(), x[i].data(), ik);
    Sub(x[l].data(), x[i].data(), il);
    Cross(ij, ik, nk);
    Cross(ij, il, nl);
    const double cosine = Dot(nk, nl) / std::sqrt(Dot(nk, nk) * Dot(nl, nl)); // the dihedral angle's at ij
    if (cosine < widestCos)
    {
      widestCos = cosine;
      widest = OppositeEdge[e];
    }
    if (Dot(ij, ij) > longestSquared)
    {
      longestSquared = Dot(ij, ij);
      longest = e;
    }
  }
  // Of the collapses the rules allow, the one that leaves the best tets is
  // settled (one search, not twelve: the others start from worse).
  int from = -1, onto = -1;
  double collapseAfter = -Infinity;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (trials[i][j].After > collapseAfter && mender.Shapely(t[i], t[j], trials[i][j]))
      {
        collapseAfter = trials[i][j].After;
        from = i;
        onto = j;
      }
    }
  }
  if (from >= 0)
  {
    Change collapse;
    mender.Evaluate(t[from], t[onto], collapse);
    collapse.RemovedNode = t[from];
    mender.SettleCollapse(collapse, t[onto]);
    consider(std::move(collapse));
  }
  consider(mender.SplitEdge(t[TetEdges[widest][0]], t[TetEdges[widest][1]]));
  if (longest != widest)
  {
    consider(mender.SplitEdge(t[TetEdges[longest][0]], t[TetEdges[longest][1]]));
  }
  return best;
}

// The mesh without the dead tets and the nodes no tet uses any more, with
// the added tets and the added nodes (numbered from the mesh's count on,
// each taking the input node of its `like` node); InputNode, InputTet and
// Material (the added tets' in `addedMaterial`) follow. Returns each old
// node's new index (-1: removed).
std::vector<vtkIdType> Rebuild(CompressionMesh& mesh, const std::vector<char>& dead,
  const std::vector<Tet>& added, const std::vector<vtkIdType>& addedInput,
  const std::vector<Point>& addedPoints, const std::vector<vtkIdType>& addedLike,
  const std::vector<int>& addedMaterial)
{
  std::vector<Tet> tets;
  std::vector<vtkIdType> inputTet;
  std::vector<int> material; // (empty with one material)
  const size_t kept = static_cast<size_t>(std::count(dead.begin(), dead.end(), 0));
  tets.reserve(kept + added.size());
  inputTet.reserve(kept + added.size());
  material.reserve(mesh.Material.empty() ? 0 : kept + added.size());
  for (size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    if (!dead[c])
    {
      tets.push_back(mesh.Tets[c]);
      inputTet.push_back(mesh.InputTet[c]);
      if (!mesh.Material.empty())
      {
        material.push_back(mesh.Material[c]);
      }
    }
  }
  tets.insert(tets.end(), added.begin(), added.end());
  inputTet.insert(inputTet.end(), addedInput.begin(), addedInput.end());
  if (!mesh.Material.empty())
  {
    material.insert(material.end(), addedMaterial.begin(), addedMaterial.end());
  }
  // The nodes that stay, those of a kept or an added tet: every old one but
  // those whose tets all went (a collapse's) and gained none.
  const vtkIdType oldNodes = mesh.NumberOfNodes();
  std::vector<vtkIdType> newId(oldNodes + addedPoints.size(), 0);
  for (vtkIdType v = 0; v < oldNodes; ++v)
  {
    newId[v] = mesh.NodeTets.Size(v) > 0 ? 0 : -1;
  }
  for (size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    for (vtkIdType v : mesh.Tets[c])
    {
      if (dead[c] && std::all_of(mesh.NodeTets.Begin(v), mesh.NodeTets.End(v),
                       [&dead](vtkIdType u) { return dead[u] != 0; }))
      {
        newId[v] = -1;
      }
    }
  }
  for (const Tet& u : added)
  {
    for (vtkIdType v : u)
    {
      newId[v] = 0;
    }
  }
  std::vector<Point> points;
  std::vector<vtkIdType> inputNode;
  points.reserve(newId.size());
  inputNode.reserve(newId.size());
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(newId.size()); ++i)
  {
    if (newId[i] == 0)
    {
      newId[i] = static_cast<vtkIdType>(points.size());
      const bool old = i < oldNodes;
      points.push_back(old ? mesh.X[i] : addedPoints[i - oldNodes]);
      inputNode.push_back(mesh.InputNode[old ? i : addedLike[i - oldNodes]]);
    }
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(tets.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      for (vtkIdType& v : tets[c])
      {
        v = newId[v];
      }
    }
  });
  // (Every tet was checked positive; a change keeps each material's region.)
  mesh.Change(std::move(points), std::move(tets), std::move(material), dead, newId);
  mesh.InputNode = std::move(inputNode);
  mesh.InputTet = std::move(inputTet);
  return newId;
}
}

//------------------------------------------------------------------------------
std::vector<vtkIdType> BadTets(const CompressionMesh& mesh, const QualityMetric& metric,
  double minQuality, const std::vector<double>* floors)
{
  const vtkIdType numTets = static_cast<vtkIdType>(mesh.Tets.size());
  const std::vector<double> quality = TetQualities(mesh, metric);
  std::vector<vtkIdType> bad;
  for (vtkIdType c = 0; c < numTets; ++c)
  {
    if (quality[c] < minQuality && !(floors && !floors->empty() && quality[c] >= (*floors)[c]))
    {
      bad.push_back(c);
    }
  }
  std::sort(bad.begin(), bad.end(), [&quality](vtkIdType x, vtkIdType y) {
    return quality[x] != quality[y] ? quality[x] < quality[y] : x < y;
  });
  return bad;
}

//------------------------------------------------------------------------------
MendReport MendBadTets(CompressionMesh& mesh, double minQuality, const QualityMetric& metric,
  const ShapeDistance& distance, double maxDeviation, const std::vector<char>* changed,
  const std::vector<double>* floors, bool split)
{
  MendReport report;
  std::vector<vtkIdType> bad = BadTets(mesh, metric, minQuality, floors);
  // The worst figures of the tets the round leaves alone: a change that
  // moves nodes (in the split rounds) may trade one figure for another, but
  // not beyond these.
  Figures leftAlone;
  if (split)
  {
    std::vector<char> isBad(mesh.Tets.size(), 0);
    for (vtkIdType c : bad)
    {
      isBad[c] = 1;
    }
    vtkSMPThreadLocal<Figures> localFigures;
    vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Tets.size()), [&](vtkIdType b, vtkIdType e) {
      Figures& f = localFigures.Local();
      const auto& x = mesh.X;
      for (vtkIdType c = b; c < e; ++c)
      {
        const Tet& t = mesh.Tets[c];
        if (!isBad[c])
        {
          f.Add(ComputeTetQuality(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data()));
        }
      }
    });
    for (const Figures& f : localFigures)
    {
      leftAlone.Add(f);
    }
  }
  if (changed)
  {
    // A tet none of whose nodes changed has the same best change as in the
    // last round, where it had none.
    bad.erase(std::remove_if(bad.begin(), bad.end(),
                [&](vtkIdType c) {
                  const Tet& t = mesh.Tets[c];
                  return !(*changed)[t[0]] && !(*changed)[t[1]] && !(*changed)[t[2]] &&
                    !(*changed)[t[3]];
                }),
      bad.end());
  }
  if (bad.empty())
  {
    return report;
  }
  const Mender mender(mesh, metric, distance, maxDeviation, leftAlone);
  // A change locks every node of the tets around its nodes: their adjacency
  // is stale for the rest of the round. Worst tet first.
  std::vector<char> locked(mesh.NumberOfNodes(), 0), dead(mesh.Tets.size(), 0);
  std::vector<Tet> added;
  std::vector<vtkIdType> addedInput, waiting, addedLike;
  std::vector<int> addedMaterial;
  std::vector<Point> addedPoints;
  auto aroundFree = [&](vtkIdType v) {
    for (const vtkIdType* c = mesh.NodeTets.Begin(v); c != mesh.NodeTets.End(v); ++c)
    {
      for (vtkIdType w : mesh.Tets[*c])
      {
        if (locked[w])
        {
          return false;
        }
      }
    }
    return true;
  };
  auto open = [&](vtkIdType c) {
    const Tet& t = mesh.Tets[c];
    return !dead[c] && aroundFree(t[0]) && aroundFree(t[1]) && aroundFree(t[2]) && aroundFree(t[3]);
  };
  // The bad tets' best changes are found a batch at a time, in parallel,
  // and taken in order. A tet a change has locked waits for the next round
  // and is not searched (on the adaptive bunny, three quarters of the split
  // rounds' search time went to such tets when all were). A change locks
  // all that an open tet's search reads (the nodes of the tets around its
  // nodes' neighbours, and their adjacency), so an open tet's best change is
  // the one it has at the start of the round: the batch size changes only
  // how many searches are skipped, never the mesh.
  constexpr size_t Batch = 64;
  std::vector<Change> best(Batch);
  for (size_t first = 0; first < bad.size(); first += Batch)
  {
    const size_t count = std::min(Batch, bad.size() - first);
    std::vector<char> search(count);
    for (size_t k = 0; k < count; ++k)
    {
      search[k] = open(bad[first + k]);
    }
    vtkSMPTools::For(0, static_cast<vtkIdType>(count), 1, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        best[k] = search[k] ? BestChange(mender, mesh, bad[first + k], split) : Change();
      }
    });
    for (size_t k = 0; k < count; ++k)
    {
      const vtkIdType c = bad[first + k];
      const Tet t = mesh.Tets[c];
      if (dead[c])
      {
        continue;
      }
      if (!open(c))
      {
        waiting.insert(waiting.end(), t.begin(), t.end()); // for the next round
        continue;
      }
      const Change& change = best[k];
      if (change.Quality == -Infinity)
      {
        continue;
      }
      bool free = true; // a split's moves change the tets around the nodes it moves too
      for (const auto& move : change.Moves)
      {
        free = free && aroundFree(move.first);
      }
      if (!free)
      {
        waiting.insert(waiting.end(), t.begin(), t.end());
        continue;
      }
      // (The nodes it moves are nodes of the tets it removes, so the locks
      // below cover the tets around them.)
      for (const auto& move : change.Moves)
      {
        mesh.X[move.first] = move.second;
      }
      for (vtkIdType r : change.Removed)
      {
        for (vtkIdType w : mesh.Tets[r])
        {
          for (const vtkIdType* n = mesh.NodeTets.Begin(w); n != mesh.NodeTets.End(w); ++n)
          {
            for (vtkIdType x : mesh.Tets[*n])
            {
              locked[x] = 1;
            }
          }
        }
        dead[r] = 1;
      }
      const vtkIdType addedNode = mesh.NumberOfNodes() + static_cast<vtkIdType>(addedPoints.size());
      if (change.AddedLike >= 0)
      {
        addedPoints.push_back(change.AddedPoint);
        addedLike.push_back(change.AddedLike);
      }
      for (Tet u : change.Added)
      {
        std::replace(u.begin(), u.end(), NewNode, addedNode);
        added.push_back(u);
        addedInput.push_back(mesh.InputTet[change.Removed[0]]);
        if (!mesh.Material.empty())
        {
          addedMaterial.push_back(mesh.Material[change.Removed[0]]);
        }
      }
      report.SettledCollapses += change.RemovedNode >= 0 && !change.Moves.empty();
      ++(change.RemovedNode >= 0 ? report.Collapses
                                 : change.AddedLike >= 0 ? report.Splits : report.Flips);
    }
  }
  if (report.Collapses + report.Flips + report.Splits > 0)
  {
    const std::vector<vtkIdType> newId =
      Rebuild(mesh, dead, added, addedInput, addedPoints, addedLike, addedMaterial);
    // The added tets are the last ones: their nodes are where to polish.
    std::vector<char> touched(mesh.NumberOfNodes(), 0);
    for (vtkIdType v : waiting)
    {
      if (newId[v] >= 0)
      {
        report.Waiting.push_back(newId[v]);
      }
    }
    for (size_t c = mesh.Tets.size() - added.size(); c < mesh.Tets.size(); ++c)
    {
      for (vtkIdType v : mesh.Tets[c])
      {
        touched[v] = 1;
      }
    }
    for (vtkIdType v = 0; v < mesh.NumberOfNodes(); ++v)
    {
      if (touched[v])
      {
        report.Touched.push_back(v);
      }
    }
  }
  return report;
}
}
