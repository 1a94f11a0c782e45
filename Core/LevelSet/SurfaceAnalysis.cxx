// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/SurfaceAnalysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_map>

namespace crystalmesh
{
namespace
{
uint64_t EdgeKey(uint32_t a, uint32_t b)
{
  return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
}

// Union-find over point ids, for parts and hole loops.
struct Components
{
  std::vector<uint32_t> Parent;
  explicit Components(size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0u);
  }
  uint32_t Find(uint32_t x)
  {
    while (this->Parent[x] != x)
    {
      x = this->Parent[x] = this->Parent[this->Parent[x]];
    }
    return x;
  }
  void Join(uint32_t a, uint32_t b) { this->Parent[this->Find(a)] = this->Find(b); }
};

// The uses of an undirected edge: how many polygons, and the first two with
// whether each runs it from its smaller point to its larger.
struct EdgeUses
{
  int Count = 0;
  uint32_t Polygon[2] = { 0, 0 };
  bool Forward[2] = { false, false };
  void Add(uint32_t polygon, bool forward)
  {
    if (this->Count < 2)
    {
      this->Polygon[this->Count] = polygon;
      this->Forward[this->Count] = forward;
    }
    ++this->Count;
  }
};

// Every polygon of `mesh` as a list of corners (triangles, then quads).
template <typename F>
void ForEachPolygon(const DistanceMesh& mesh, F&& f)
{
  uint32_t index = 0;
  for (const auto& t : mesh.Triangles)
  {
    f(index++, t.data(), 3);
  }
  for (const auto& q : mesh.Quads)
  {
    f(index++, q.data(), 4);
  }
}

std::unordered_map<uint64_t, EdgeUses> EdgeMap(const DistanceMesh& mesh)
{
  std::unordered_map<uint64_t, EdgeUses> edges;
  edges.reserve(2 * (mesh.Triangles.size() + mesh.Quads.size()));
  ForEachPolygon(mesh, [&](uint32_t p, const uint32_t* c, int n) {
    for (int k = 0; k < n; ++k)
    {
      const uint32_t a = c[k], b = c[(k + 1) % n];
      if (a != b)
      {
        edges[EdgeKey(a, b)].Add(p, a < b);
      }
    }
  });
  return edges;
}

// For each point, a point within `tolerance` of it that stands for both
// (itself if none): points on open edges only, each given to the first such
// representative found in index order, so clusters never chain beyond the
// tolerance.
std::vector<uint32_t> CrackPoints(
  const DistanceMesh& mesh, const std::unordered_map<uint64_t, EdgeUses>& edges, double tolerance)
{
  std::vector<uint32_t> rep(mesh.Points.size());
  std::iota(rep.begin(), rep.end(), 0u);
  std::vector<char> open(mesh.Points.size(), 0);
  for (const auto& e : edges)
  {
    if (e.second.Count == 1)
    {
      open[e.first >> 32] = open[e.first & 0xffffffffu] = 1;
    }
  }
  auto cell = [tolerance](double x) { return static_cast<int64_t>(std::floor(x / tolerance)); };
  auto key = [](int64_t i, int64_t j, int64_t k) {
    return (static_cast<uint64_t>(i) * 73856093u) ^ (static_cast<uint64_t>(j) * 19349663u) ^
      (static_cast<uint64_t>(k) * 83492791u);
  };
  std::unordered_multimap<uint64_t, uint32_t> grid;
  for (uint32_t p = 0; p < mesh.Points.size(); ++p)
  {
    if (!open[p])
    {
      continue;
    }
    const auto& x = mesh.Points[p];
    const int64_t c[3] = { cell(x[0]), cell(x[1]), cell(x[2]) };
    bool found = false;
    for (int64_t di = -1; di <= 1 && !found; ++di)
      for (int64_t dj = -1; dj <= 1 && !found; ++dj)
        for (int64_t dk = -1; dk <= 1 && !found; ++dk)
        {
          auto range = grid.equal_range(key(c[0] + di, c[1] + dj, c[2] + dk));
          for (auto it = range.first; it != range.second && !found; ++it)
          {
            const auto& y = mesh.Points[it->second];
            const double d[3] = { double(x[0]) - y[0], double(x[1]) - y[1], double(x[2]) - y[2] };
            if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= tolerance * tolerance)
            {
              rep[p] = it->second;
              found = true;
            }
          }
        }
    if (!found)
    {
      grid.emplace(key(c[0], c[1], c[2]), p);
    }
  }
  return rep;
}

double TriangleArea(const DistanceMesh& mesh, const std::array<uint32_t, 3>& t)
{
  const auto& a = mesh.Points[t[0]];
  const auto& b = mesh.Points[t[1]];
  const auto& c = mesh.Points[t[2]];
  const double u[3] = { double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2] };
  const double v[3] = { double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}
}

//------------------------------------------------------------------------------
std::string SurfaceReport::Summary() const
{
  std::ostringstream s;
  if (this->OpenEdges)
  {
    s << "the surface is open: " << this->Holes << (this->Holes == 1 ? " hole" : " holes") << " ("
      << this->OpenEdges << " open edges, boundary length " << this->HoleLength << ")";
  }
  else
  {
    s << "the surface is closed";
  }
  s << "; " << this->Parts << (this->Parts == 1 ? " part" : " parts");
  if (this->MisorientedEdges || this->FlippedTriangles)
  {
    s << "; orientation inconsistent at " << this->MisorientedEdges << " edges ("
      << this->FlippedTriangles << " triangles turned to agree with their part)";
  }
  if (this->NonManifoldEdges)
  {
    s << "; " << this->NonManifoldEdges << " edges shared by three or more polygons";
  }
  if (this->CrackEdges)
  {
    s << "; " << this->CrackEdges << " cracks (open edges within " << this->CrackTolerance
      << " of another's) bridged to orient the parts";
  }
  if (this->DroppedTriangles)
  {
    s << "; " << this->DroppedTriangles << " degenerate or repeated triangles dropped";
  }
  s << "; points welded when " << (this->WeldTolerance > 0 ? "closer than " : "equal");
  if (this->WeldTolerance > 0)
  {
    s << this->WeldTolerance;
  }
  s << ". Inside and outside come from the generalized winding number (inside where it is "
       "above 1/2), so holes are spanned and overlapping parts unite";
  return s.str();
}

//------------------------------------------------------------------------------
void AnalyzeSurface(const DistanceMesh& mesh, SurfaceReport& report)
{
  report.Polygons = mesh.Triangles.size() + mesh.Quads.size();
  Components parts(mesh.Points.size()), loops(mesh.Points.size());
  ForEachPolygon(mesh, [&](uint32_t, const uint32_t* c, int n) {
    for (int k = 1; k < n; ++k)
    {
      parts.Join(c[0], c[k]);
    }
  });
  std::set<uint32_t> partRoots, loopRoots;
  ForEachPolygon(mesh, [&](uint32_t, const uint32_t* c, int) { partRoots.insert(parts.Find(c[0])); });
  report.Parts = partRoots.size();
  report.OpenEdges = report.NonManifoldEdges = report.MisorientedEdges = 0;
  report.HoleLength = 0;
  const auto edges = EdgeMap(mesh);
  for (const auto& e : edges)
  {
    const uint32_t a = static_cast<uint32_t>(e.first >> 32), b = static_cast<uint32_t>(e.first);
    if (e.second.Count == 1)
    {
      ++report.OpenEdges;
      loops.Join(a, b);
      const auto& p = mesh.Points[a];
      const auto& q = mesh.Points[b];
      report.HoleLength += std::sqrt(double(p[0] - q[0]) * (p[0] - q[0]) +
        double(p[1] - q[1]) * (p[1] - q[1]) + double(p[2] - q[2]) * (p[2] - q[2]));
    }
    else if (e.second.Count > 2)
    {
      ++report.NonManifoldEdges;
    }
    else if (e.second.Forward[0] == e.second.Forward[1])
    {
      ++report.MisorientedEdges;
    }
  }
  for (const auto& e : edges)
  {
    if (e.second.Count == 1)
    {
      loopRoots.insert(loops.Find(static_cast<uint32_t>(e.first >> 32)));
    }
  }
  report.Holes = loopRoots.size();
}

//------------------------------------------------------------------------------
void RepairSurface(DistanceMesh& mesh, SurfaceReport& report)
{
  // Triangles only; degenerate and repeated ones (in either orientation) go.
  std::vector<std::array<uint32_t, 3>> all = mesh.Triangles;
  for (const auto& q : mesh.Quads)
  {
    all.push_back({ q[0], q[1], q[2] });
    all.push_back({ q[0], q[2], q[3] });
  }
  std::set<std::array<uint32_t, 3>> seen;
  std::vector<std::array<uint32_t, 3>> kept;
  kept.reserve(all.size());
  for (const auto& t : all)
  {
    std::array<uint32_t, 3> key = t;
    std::sort(key.begin(), key.end());
    if (key[0] == key[1] || key[1] == key[2] || TriangleArea(mesh, t) == 0 || !seen.insert(key).second)
    {
      continue;
    }
    kept.push_back(t);
  }
  report.DroppedTriangles = all.size() - kept.size();
  mesh.Triangles = std::move(kept);
  mesh.Quads.clear();

  // Orient each part by breadth-first search over edges of two triangles,
  // and across cracks over pairs of open edges whose ends nearly meet.
  const auto edges = EdgeMap(mesh);
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (const auto& x : mesh.Points)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], double(x[a]));
      hi[a] = std::max(hi[a], double(x[a]));
    }
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double tolerance = 1e-2 * diagonal;
  const std::vector<uint32_t> rep =
    tolerance > 0 ? CrackPoints(mesh, edges, tolerance) : std::vector<uint32_t>();
  // Pieces joined by shared edges: a crack joins two of them, never one to
  // itself (two open edges of one piece nearly meeting, as along a hole's
  // rim of short edges, are no crack; their piece orients them).
  Components pieces(mesh.Triangles.size());
  for (const auto& e : edges)
  {
    if (e.second.Count == 2)
    {
      pieces.Join(e.second.Polygon[0], e.second.Polygon[1]);
    }
  }
  std::unordered_map<uint64_t, EdgeUses> cracks; // open edges by their ends' representatives
  for (uint32_t t = 0; t < mesh.Triangles.size() && !rep.empty(); ++t)
  {
    const auto& c = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const uint32_t a = c[k], b = c[(k + 1) % 3];
      if (edges.at(EdgeKey(a, b)).Count == 1 && rep[a] != rep[b])
      {
        cracks[EdgeKey(rep[a], rep[b])].Add(t, rep[a] < rep[b]);
      }
    }
  }
  const size_t n = mesh.Triangles.size();
  std::vector<char> flip(n, 0), visited(n, 0);
  report.FlippedTriangles = 0;
  report.CrackEdges = 0;
  for (size_t seed = 0; seed < n; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    std::vector<uint32_t> part;
    std::queue<uint32_t> queue;
    queue.push(static_cast<uint32_t>(seed));
    visited[seed] = 1;
    while (!queue.empty())
    {
      const uint32_t t = queue.front();
      queue.pop();
      part.push_back(t);
      const auto& c = mesh.Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        const uint32_t a = c[k], b = c[(k + 1) % 3];
        const EdgeUses& shared = edges.at(EdgeKey(a, b));
        const bool crack = shared.Count == 1 && !rep.empty() && rep[a] != rep[b];
        // An open edge's twin across a crack, if one.
        const EdgeUses* use = crack ? &cracks.at(EdgeKey(rep[a], rep[b])) : &shared;
        if (use->Count != 2 || use->Polygon[0] == use->Polygon[1] ||
          (crack && pieces.Find(use->Polygon[0]) == pieces.Find(use->Polygon[1])))
        {
          continue;
        }
        const int self = use->Polygon[0] == t ? 0 : 1;
        const uint32_t other = use->Polygon[1 - self];
        if (visited[other])
        {
          continue;
        }
        // Agreeing neighbours run their shared edge in opposite directions.
        const bool runs = use->Forward[self] != (flip[t] != 0);
        flip[other] = (use->Forward[1 - self] == runs) ? 1 : 0;
        visited[other] = 1;
        queue.push(other);
        report.CrackEdges += crack ? 1 : 0;
      }
    }
    double turned = 0, total = 0;
    for (uint32_t t : part)
    {
      const double area = TriangleArea(mesh, mesh.Triangles[t]);
      total += area;
      turned += flip[t] ? area : 0;
    }
    const bool invert = turned > 0.5 * total; // keep the orientation most area has
    for (uint32_t t : part)
    {
      if ((flip[t] != 0) != invert)
      {
        std::swap(mesh.Triangles[t][1], mesh.Triangles[t][2]);
        ++report.FlippedTriangles;
      }
    }
  }
  report.CrackTolerance = report.CrackEdges ? tolerance : 0;
}
}
