// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/Mend.h"

#include "Common/TetQuality.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

// A local change: tets that go, tets that come, and the node a collapse
// removes (or -1).
struct Change
{
  std::vector<vtkIdType> Removed;
  std::vector<Tet> Added;
  vtkIdType RemovedNode = -1;
  double Quality = -Infinity; // worst metric of the tets around it afterwards
};

// Change queries on a mesh whose adjacency is valid for every node that no
// collapse of this round has touched (the caller's locks ensure it).
class Mender
{
public:
  Mender(CompressionMesh& mesh, const QualityMetric& metric, const ShapeDistance& distance,
    double maxDeviation)
    : Mesh(mesh)
    , Metric(metric)
    , Distance(distance)
    , MaxDeviation(maxDeviation)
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
    if (boundaryA && (!boundaryB || !this->FaceHolds(a, b) || !this->KeepsShape(a, b)))
    {
      return -Infinity;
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
    if (std::abs(volumeAfter - volumeBefore) <= 1e-9 * volumeBefore && after > before)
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

  // The 3-2 flip of the edge ab of tet c, if three tets close around it.
  Change FlipEdge(vtkIdType c, vtkIdType a, vtkIdType b) const
  {
    Change change;
    std::vector<vtkIdType> ring, others;
    for (const vtkIdType* n = this->Mesh.NodeTets.Begin(a); n != this->Mesh.NodeTets.End(a); ++n)
    {
      if (Has(this->Mesh.Tets[*n], b))
      {
        ring.push_back(*n);
        for (vtkIdType v : this->Mesh.Tets[*n])
        {
          if (v != a && v != b)
          {
            others.push_back(v);
          }
        }
      }
    }
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    if (ring.size() != 3 || others.size() != 3 || !Has(this->Mesh.Tets[c], a))
    {
      return change; // not a closed ring of three: a boundary edge or more tets
    }
    const vtkIdType p = others[0], q = others[1], r = others[2];
    // The new face pqr must not exist already.
    for (const vtkIdType* n = this->Mesh.NodeTets.Begin(p); n != this->Mesh.NodeTets.End(p); ++n)
    {
      const Tet& u = this->Mesh.Tets[*n];
      if (Has(u, q) && Has(u, r))
      {
        return change;
      }
    }
    change.Removed = ring;
    change.Added = { { p, q, r, a }, { p, q, r, b } };
    this->Score(change);
    return change;
  }

  // Collapse of a onto b as a change.
  Change Collapse(vtkIdType a, vtkIdType b) const
  {
    Change change;
    const double before = this->WorstAround(a, b);
    const double after = this->Evaluate(a, b, change);
    if (after > before)
    {
      change.RemovedNode = a;
      change.Quality = after;
    }
    return change;
  }

private:
  CompressionMesh& Mesh;
  const QualityMetric& Metric;
  const ShapeDistance& Distance;
  double MaxDeviation;
};

// The boundary's worst deviation from the shape now (or `tolerance`): no
// collapse may make a triangle stray farther.
double WorstDeviation(const CompressionMesh& mesh, const ShapeDistance& distance, double tolerance)
{
  vtkSMPThreadLocal<double> deviation(tolerance);
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Faces.size()), [&](vtkIdType b, vtkIdType e) {
    double& worst = deviation.Local();
    for (vtkIdType f = b; f < e; ++f)
    {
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

// The best change for bad tet c: its 12 directed edge collapses, its 4 face
// 2-3 flips and its 6 edge 3-2 flips.
Change BestChange(const Mender& mender, const CompressionMesh& mesh, vtkIdType c)
{
  const Tet t = mesh.Tets[c];
  Change best;
  auto consider = [&best](Change change) {
    if (change.Quality > best.Quality)
    {
      best = std::move(change);
    }
  };
  for (vtkIdType a : t)
  {
    for (vtkIdType b : t)
    {
      if (a != b)
      {
        consider(mender.Collapse(a, b));
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    consider(mender.FlipFace(c, k));
  }
  for (const auto& e : TetEdges)
  {
    consider(mender.FlipEdge(c, t[e[0]], t[e[1]]));
  }
  return best;
}

// The mesh without the dead tets and the nodes no tet uses any more, with
// the added tets; InputNode and InputTet follow.
void Rebuild(CompressionMesh& mesh, const std::vector<char>& dead, const std::vector<Tet>& added,
  const std::vector<vtkIdType>& addedInput)
{
  std::vector<Tet> tets;
  std::vector<vtkIdType> inputTet;
  for (size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    if (!dead[c])
    {
      tets.push_back(mesh.Tets[c]);
      inputTet.push_back(mesh.InputTet[c]);
    }
  }
  tets.insert(tets.end(), added.begin(), added.end());
  inputTet.insert(inputTet.end(), addedInput.begin(), addedInput.end());
  std::vector<vtkIdType> newId(mesh.NumberOfNodes(), -1);
  for (const Tet& u : tets)
  {
    for (vtkIdType v : u)
    {
      newId[v] = 0;
    }
  }
  std::vector<Point> points;
  std::vector<vtkIdType> inputNode;
  for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
  {
    if (newId[i] == 0)
    {
      newId[i] = static_cast<vtkIdType>(points.size());
      points.push_back(mesh.X[i]);
      inputNode.push_back(mesh.InputNode[i]);
    }
  }
  for (Tet& u : tets)
  {
    for (vtkIdType& v : u)
    {
      v = newId[v];
    }
  }
  std::string error;
  mesh.Build(std::move(points), tets, error); // every tet was checked positive
  mesh.InputNode = std::move(inputNode);
  mesh.InputTet = std::move(inputTet);
}
}

//------------------------------------------------------------------------------
std::vector<vtkIdType> BadTets(const CompressionMesh& mesh, double maxAspect)
{
  const vtkIdType numTets = static_cast<vtkIdType>(mesh.Tets.size());
  std::vector<double> aspect(numTets);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      const auto& t = mesh.Tets[c];
      aspect[c] = ComputeTetQuality(mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data(),
        mesh.X[t[3]].data()).AspectRatio;
    }
  });
  std::vector<vtkIdType> bad;
  for (vtkIdType c = 0; c < numTets; ++c)
  {
    if (aspect[c] > maxAspect)
    {
      bad.push_back(c);
    }
  }
  std::sort(bad.begin(), bad.end(), [&aspect](vtkIdType x, vtkIdType y) {
    return aspect[x] != aspect[y] ? aspect[x] > aspect[y] : x < y;
  });
  return bad;
}

//------------------------------------------------------------------------------
MendReport MendBadTets(CompressionMesh& mesh, double maxAspect, const QualityMetric& metric,
  const ShapeDistance& distance, double tolerance)
{
  MendReport report;
  const std::vector<vtkIdType> bad = BadTets(mesh, maxAspect);
  if (bad.empty())
  {
    return report;
  }
  const Mender mender(mesh, metric, distance, WorstDeviation(mesh, distance, tolerance));

  // A change locks every node of the tets around its nodes: their adjacency
  // is stale for the rest of the round.
  std::vector<char> locked(mesh.NumberOfNodes(), 0), dead(mesh.Tets.size(), 0);
  std::vector<Tet> added;
  std::vector<vtkIdType> addedInput;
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
  for (vtkIdType c : bad)
  {
    const Tet t = mesh.Tets[c];
    if (dead[c] || !aroundFree(t[0]) || !aroundFree(t[1]) || !aroundFree(t[2]) || !aroundFree(t[3]))
    {
      continue;
    }
    const Change best = BestChange(mender, mesh, c);
    if (best.Quality == -Infinity)
    {
      continue;
    }
    for (vtkIdType r : best.Removed)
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
    for (const Tet& u : best.Added)
    {
      added.push_back(u);
      addedInput.push_back(mesh.InputTet[best.Removed[0]]);
    }
    ++(best.RemovedNode >= 0 ? report.Collapses : report.Flips);
  }
  if (report.Collapses + report.Flips > 0)
  {
    Rebuild(mesh, dead, added, addedInput);
  }
  return report;
}
}
