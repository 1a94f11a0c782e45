#include "vtkCrystalMeshCompression.h"

#include "vtkCrystalMeshMend.h"

#include "vtkLevelSetSampler.h"
#include "vtkMath.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <openvdb/math/Proximity.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// splitmix64: a per-(node, sweep) seed, so pattern directions do not depend
// on which thread runs a node.
uint64_t Mix(uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
double Uniform(uint64_t& state) // in [0, 1)
{
  state = Mix(state);
  return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
}

// The regular BCC tet's metric: the reference "good" quality.
double ReferenceQuality(const QualityMetric& metric)
{
  const double p[4][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 1, 1 }, { 1, 1, -1 } };
  const double q = TetOptimizationQuality(p[0], p[1], p[2], p[3], metric);
  return std::isfinite(q) ? q : TetOptimizationQuality(p[0], p[1], p[3], p[2], metric);
}
}

//------------------------------------------------------------------------------
double TetOptimizationQuality(const double* p0, const double* p1, const double* p2,
  const double* p3, const QualityMetric& metric)
{
  // This runs for every trial of the pattern search: edges once, no acos.
  double e01[3], e02[3], e03[3], e12[3], e13[3], e23[3];
  Sub(p1, p0, e01);
  Sub(p2, p0, e02);
  Sub(p3, p0, e03);
  Sub(p2, p1, e12);
  Sub(p3, p1, e13);
  Sub(p3, p2, e23);
  double n[4][3]; // outward face normals of a positive tet, face k opposite corner k
  Cross(e12, e13, n[0]);
  Cross(e03, e02, n[1]);
  Cross(e01, e03, n[2]);
  Cross(e02, e01, n[3]);
  const double vol6 = -Dot(n[3], e03);
  if (!(vol6 > 0))
  {
    return -Infinity;
  }
  const double longest2 = std::max({ Dot(e01, e01), Dot(e02, e02), Dot(e03, e03), Dot(e12, e12),
    Dot(e13, e13), Dot(e23, e23) });
  double inv[4], largestArea2 = 0;
  for (int f = 0; f < 4; ++f)
  {
    const double len = std::sqrt(Dot(n[f], n[f]));
    largestArea2 = std::max(largestArea2, len);
    inv[f] = 1.0 / len;
  }
  // The smallest cosine between outward normals is the smallest dihedral
  // angle's, the largest cosine the largest dihedral angle's.
  double cosMax = 1, cosMin = -1;
  for (int f = 0; f < 4; ++f)
  {
    for (int g = f + 1; g < 4; ++g)
    {
      const double c = Dot(n[f], n[g]) * inv[f] * inv[g];
      cosMax = std::min(cosMax, c);
      cosMin = std::max(cosMin, c);
    }
  }
  const double aOverL = vol6 / (largestArea2 * std::sqrt(longest2));
  if (metric.AspectWithBounds)
  {
    // a/L, with a steep penalty past the dihedral bounds.
    return aOverL - 4 * std::max(0.0, cosMin - metric.NormalCosHigh) -
      4 * std::max(0.0, metric.NormalCosLow - cosMax);
  }
  return aOverL + metric.AngleWeight * cosMax - metric.CapWeight * cosMin;
}

//------------------------------------------------------------------------------
double TriangleOptimizationQuality(const double* p0, const double* p1, const double* p2)
{
  double e[3][3];
  Sub(p2, p1, e[0]); // opposite p0
  Sub(p0, p2, e[1]);
  Sub(p1, p0, e[2]);
  double l2[3] = { Dot(e[0], e[0]), Dot(e[1], e[1]), Dot(e[2], e[2]) };
  const int k = static_cast<int>(std::max_element(l2, l2 + 3) - l2);
  double n[3];
  Cross(e[2], e[1], n);
  const double area2 = std::sqrt(Dot(n, n));
  const double longest = std::sqrt(l2[k]);
  if (!(area2 > 0) || !(longest > 0))
  {
    return 1.0 / M_PI;
  }
  // Largest angle, opposite the longest edge.
  const double b2 = l2[(k + 1) % 3], c2 = l2[(k + 2) % 3];
  const double cosPsi = std::clamp((b2 + c2 - l2[k]) / (2 * std::sqrt(b2 * c2)), -1.0, 1.0);
  return (area2 / longest) / longest + 1.0 / std::acos(cosPsi);
}

//------------------------------------------------------------------------------
void ProjectToLevel(
  const vtkLevelSetSampler* sampler, double x[3], double target, double tolerance, int iterations)
{
  for (int it = 0; it < iterations; ++it)
  {
    const double p = sampler->EvaluatePhi(x) - target;
    if (std::abs(p) <= tolerance)
    {
      return;
    }
    double g[3];
    sampler->EvaluateGradient(x, g);
    const double g2 = Dot(g, g);
    if (!(g2 > 1e-12))
    {
      return;
    }
    for (int c = 0; c < 3; ++c)
    {
      x[c] -= p * g[c] / g2;
    }
  }
}

//------------------------------------------------------------------------------
bool CompressionMesh::Build(std::vector<std::array<double, 3>> points,
  const std::vector<std::array<vtkIdType, 4>>& tets, std::string& error)
{
  this->X = std::move(points);
  this->Tets = tets;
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

  // Boundary faces: those of one tet only, kept with that tet's outward order.
  struct FaceRef
  {
    std::array<vtkIdType, 3> Key;
    std::array<vtkIdType, 3> Oriented;
  };
  std::vector<FaceRef> faces;
  faces.reserve(4 * this->Tets.size());
  for (const auto& t : this->Tets)
  {
    for (const auto& f : TetFaces)
    {
      FaceRef r;
      r.Oriented = { t[f[0]], t[f[1]], t[f[2]] };
      r.Key = r.Oriented;
      std::sort(r.Key.begin(), r.Key.end());
      faces.push_back(r);
    }
  }
  vtkSMPTools::Sort(faces.begin(), faces.end(),
    [](const FaceRef& a, const FaceRef& b) { return a.Key < b.Key; });
  this->Faces.clear();
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].Key == faces[i].Key)
    {
      ++j;
    }
    if (j - i == 1)
    {
      this->Faces.push_back(faces[i].Oriented);
    }
    i = j;
  }
  this->Boundary.assign(n, 0);
  for (const auto& f : this->Faces)
  {
    for (vtkIdType v : f)
    {
      this->Boundary[v] = 1;
    }
  }

  auto fill = [n](Adjacency& adj, auto forEachPair) {
    adj.Start.assign(n + 1, 0);
    forEachPair([&](vtkIdType node, vtkIdType) { ++adj.Start[node + 1]; });
    std::partial_sum(adj.Start.begin(), adj.Start.end(), adj.Start.begin());
    adj.Items.resize(adj.Start[n]);
    std::vector<vtkIdType> cursor(adj.Start.begin(), adj.Start.end() - 1);
    forEachPair([&](vtkIdType node, vtkIdType item) { adj.Items[cursor[node]++] = item; });
  };
  fill(this->NodeTets, [this](auto emit) {
    for (size_t c = 0; c < this->Tets.size(); ++c)
      for (vtkIdType v : this->Tets[c])
        emit(v, static_cast<vtkIdType>(c));
  });
  fill(this->NodeFaces, [this](auto emit) {
    for (size_t f = 0; f < this->Faces.size(); ++f)
      for (vtkIdType v : this->Faces[f])
        emit(v, static_cast<vtkIdType>(f));
  });
  fill(this->NodeNodes, [this](auto emit) {
    for (const auto& t : this->Tets)
      for (const auto& e : TetEdges)
      {
        emit(t[e[0]], t[e[1]]);
        emit(t[e[1]], t[e[0]]);
      }
  });
  // Each edge was listed once per tet around it: keep it once.
  Adjacency unique;
  unique.Start.assign(n + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::vector<vtkIdType> row(this->NodeNodes.Begin(i), this->NodeNodes.End(i));
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    unique.Items.insert(unique.Items.end(), row.begin(), row.end());
    unique.Start[i + 1] = static_cast<vtkIdType>(unique.Items.size());
  }
  this->NodeNodes = std::move(unique);
  return true;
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

//------------------------------------------------------------------------------
namespace
{
// One sweep's work on the nodes of a group (an independent set): each node
// is moved by only one thread, and no other node of the group shares a tet
// with it, so writing X[i] in place is race-free and order-independent.
struct Optimizer
{
  CompressionMesh& Mesh;
  const vtkLevelSetSampler* Sampler;
  const SurfaceProjector* Surface; // null: fit the level set's zero
  const OptimizationSettings& Settings;
  QualityMetric Metric; // what the search maximizes
  double Tolerance;     // level-set projection accuracy
  // When each node last moved and was last searched to a standstill, in
  // group steps: a node none of whose neighbours moved since is skipped.
  // Each stamp is written only by its node's thread.
  mutable std::vector<int64_t> Moved, Settled;
  int64_t Clock = 0;

  bool Unsettled(vtkIdType i) const
  {
    int64_t latest = this->Moved[i];
    for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j)
    {
      latest = std::max(latest, this->Moved[*j]);
    }
    return latest >= this->Settled[i];
  }

  // Put a boundary position onto the shape, or within FitTolerance of it:
  // towards the surface's closest point, or along grad phi towards phi = 0.
  // The slack lets the boundary smooth over features finer than the mesh.
  void Land(double x[3]) const
  {
    const double slack = this->Settings.FitTolerance;
    if (this->Surface)
    {
      double c[3];
      const double d = this->Surface->Closest(x, c);
      const double keep = d > slack ? slack / d : 1.0;
      for (int k = 0; k < 3; ++k)
      {
        x[k] = c[k] + keep * (x[k] - c[k]);
      }
    }
    else
    {
      const double phi = this->Sampler->EvaluatePhi(x);
      if (std::abs(phi) > slack)
      {
        ProjectToLevel(this->Sampler, x, std::copysign(slack, phi), this->Tolerance, 3);
      }
    }
  }

  double MinTetQuality(vtkIdType i) const
  {
    double q = Infinity;
    for (const vtkIdType* c = this->Mesh.NodeTets.Begin(i); c != this->Mesh.NodeTets.End(i); ++c)
    {
      const auto& t = this->Mesh.Tets[*c];
      q = std::min(q,
        TetOptimizationQuality(this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(),
          this->Mesh.X[t[2]].data(), this->Mesh.X[t[3]].data(), this->Metric));
      if (q == -Infinity)
      {
        break;
      }
    }
    return q;
  }

  double MinTriangleQuality(vtkIdType i) const
  {
    double q = Infinity;
    for (const vtkIdType* f = this->Mesh.NodeFaces.Begin(i); f != this->Mesh.NodeFaces.End(i); ++f)
    {
      const auto& t = this->Mesh.Faces[*f];
      q = std::min(q,
        TriangleOptimizationQuality(
          this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(), this->Mesh.X[t[2]].data()));
    }
    return q;
  }

  // Soft minimum of the node's tet metrics: smooth where the plain minimum
  // has ridges that a pattern search cannot climb.
  double SoftTetQuality(vtkIdType i) const
  {
    const double p = this->Settings.SoftMinSharpness;
    if (p <= 0)
    {
      return this->MinTetQuality(i);
    }
    double qs[64];
    int n = 0;
    double m = Infinity;
    for (const vtkIdType* c = this->Mesh.NodeTets.Begin(i); c != this->Mesh.NodeTets.End(i) && n < 64; ++c)
    {
      const auto& t = this->Mesh.Tets[*c];
      qs[n] = TetOptimizationQuality(this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(),
        this->Mesh.X[t[2]].data(), this->Mesh.X[t[3]].data(), this->Metric);
      if (qs[n] == -Infinity)
      {
        return -Infinity;
      }
      m = std::min(m, qs[n]);
      ++n;
    }
    double sum = 0;
    for (int k = 0; k < n; ++k)
    {
      sum += std::exp(-p * (qs[k] - m));
    }
    return m - std::log(sum) / p;
  }

  // The node's objective at its current position.
  double Objective(vtkIdType i) const
  {
    const double q = this->SoftTetQuality(i);
    if (q == -Infinity || !this->Mesh.Boundary[i])
    {
      return q;
    }
    return q + this->MinTriangleQuality(i);
  }

  // The smallest distance from node i to the opposite face of its tets.
  double SmallestAltitude(vtkIdType i) const
  {
    double h = Infinity;
    for (const vtkIdType* c = this->Mesh.NodeTets.Begin(i); c != this->Mesh.NodeTets.End(i); ++c)
    {
      const auto& t = this->Mesh.Tets[*c];
      const int k = static_cast<int>(std::find(t.begin(), t.end(), i) - t.begin());
      const double* a = this->Mesh.X[t[TetFaces[k][0]]].data();
      const double* b = this->Mesh.X[t[TetFaces[k][1]]].data();
      const double* d = this->Mesh.X[t[TetFaces[k][2]]].data();
      double e1[3], e2[3], nrm[3];
      Sub(b, a, e1);
      Sub(d, a, e2);
      Cross(e1, e2, nrm);
      const double area2 = std::sqrt(Dot(nrm, nrm));
      const double v6 = Volume6(this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(),
        this->Mesh.X[t[2]].data(), this->Mesh.X[t[3]].data());
      if (area2 > 0)
      {
        h = std::min(h, std::abs(v6) / area2);
      }
    }
    return std::isfinite(h) ? h : 0;
  }

  // Move boundary node i by `fraction` of phi along the mesh normal, halving
  // the move while it would invert a tet or push one below the quality floor.
  // The full move lands on the shape itself (closest surface point, or along
  // grad phi onto phi = 0) and is taken whenever it inverts nothing: the
  // pattern search then repairs the quality.
  void MoveBoundaryNode(vtkIdType i, double fraction) const
  {
    auto& x = this->Mesh.X[i];
    const std::array<double, 3> start = x;
    this->Moved[i] = this->Clock; // (moved or not: a neighbour may have been)
    if (fraction >= 1)
    {
      // All the way if that inverts nothing, else as far towards it as the
      // quality floor allows (a later sweep goes on from there).
      std::array<double, 3> landed = start;
      this->Land(landed.data());
      const double floor = std::min(this->MinTetQuality(i), 0.0);
      for (const double t : { 1.0, 0.5, 0.25 })
      {
        for (int c = 0; c < 3; ++c)
        {
          x[c] = start[c] + t * (landed[c] - start[c]);
        }
        const double q = this->MinTetQuality(i);
        if (q > -Infinity && (t == 1.0 || q >= floor))
        {
          return;
        }
      }
      x = start;
    }
    const double phi = this->Sampler->EvaluatePhi(start.data());
    if (std::abs(phi) <= this->Tolerance)
    {
      return;
    }
    double n[3];
    this->Mesh.BoundaryNormal(i, n);
    const double floor = std::min(this->MinTetQuality(i), 0.0);
    double amount = fraction;
    for (int attempt = 0; attempt < 5; ++attempt, amount *= 0.5)
    {
      for (int c = 0; c < 3; ++c)
      {
        x[c] = start[c] - amount * phi * n[c];
      }
      const double q = this->MinTetQuality(i);
      if (q > -Infinity && q >= floor)
      {
        return;
      }
    }
    x = start;
  }

  // A boundary node's trial position goes back onto the shape (in the full
  // sweeps) or onto its own level of phi (before them); interior nodes are free.
  void Constrain(vtkIdType i, double x[3], bool onShape, double level) const
  {
    if (!this->Mesh.Boundary[i])
    {
      return;
    }
    if (onShape)
    {
      this->Land(x);
    }
    else
    {
      ProjectToLevel(this->Sampler, x, level, this->Tolerance, 2);
    }
  }

  // Pattern search (paper section 8): first improving direction wins; no
  // improvement at a step size is a strike and halves the step.
  // Returns true when the node was examined (not skipped).
  bool Search(vtkIdType i, int sweep, double threshold, bool onShape, int scale = 1) const
  {
    if (!this->Unsettled(i) || this->MinTetQuality(i) >= threshold)
    {
      return false;
    }
    const bool boundary = this->Mesh.Boundary[i] != 0;
    auto& x = this->Mesh.X[i];
    uint64_t seed = Mix(static_cast<uint64_t>(i) * 0x100000001b3ULL + static_cast<uint64_t>(sweep));

    // Directions: interior, a Fibonacci spiral of points on the sphere under
    // a per-node rotation; boundary, equally spaced in the tangent plane.
    std::array<std::array<double, 3>, 32> dirs;
    int count = 0;
    double level = 0;
    if (boundary)
    {
      double n[3], t1[3], t2[3];
      this->Mesh.BoundaryNormal(i, n);
      const double helper[3] = { std::abs(n[0]) < 0.6 ? 1.0 : 0.0, std::abs(n[0]) < 0.6 ? 0.0 : 1.0, 0 };
      Cross(n, helper, t1);
      const double l1 = std::sqrt(Dot(t1, t1));
      for (double& v : t1)
      {
        v /= l1;
      }
      Cross(n, t1, t2);
      count = std::min(scale * this->Settings.PatternDirectionsBoundary, 32);
      const double offset = Uniform(seed) * 2 * M_PI;
      for (int k = 0; k < count; ++k)
      {
        const double a = offset + 2 * M_PI * k / count;
        for (int c = 0; c < 3; ++c)
        {
          dirs[k][c] = std::cos(a) * t1[c] + std::sin(a) * t2[c];
        }
      }
      level = this->Sampler->EvaluatePhi(x.data());
    }
    else
    {
      count = std::min(scale * this->Settings.PatternDirectionsInterior, 32);
      // A random unit quaternion rotates the spiral.
      double q[4], norm = 0;
      do
      {
        norm = 0;
        for (double& v : q)
        {
          v = 2 * Uniform(seed) - 1;
          norm += v * v;
        }
      } while (norm > 1 || norm < 1e-6);
      norm = std::sqrt(norm);
      for (double& v : q)
      {
        v /= norm;
      }
      const double w = q[0], a = q[1], b = q[2], c = q[3];
      const double R[3][3] = { { 1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b) },
        { 2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a) },
        { 2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b) } };
      for (int k = 0; k < count; ++k)
      {
        const double z = 1 - (2 * k + 1.0) / count;
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        const double phi = k * M_PI * (3 - std::sqrt(5.0));
        const double d[3] = { r * std::cos(phi), r * std::sin(phi), z };
        for (int row = 0; row < 3; ++row)
        {
          dirs[k][row] = Dot(R[row], d);
        }
      }
    }

    double best = this->Objective(i);
    // Smart Laplacian first: the centroid of the neighbours (the boundary
    // neighbours, landed on the shape, for a boundary node) when it is better.
    // It makes the long moves that small pattern steps would take many sweeps for.
    bool movedByLaplacian = false;
    if (this->Settings.Laplacian)
    {
      const std::array<double, 3> from = x;
      double c[3] = { 0, 0, 0 };
      int n = 0;
      for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j)
      {
        if (!boundary || this->Mesh.Boundary[*j])
        {
          for (int k = 0; k < 3; ++k)
          {
            c[k] += this->Mesh.X[*j][k];
          }
          ++n;
        }
      }
      if (n > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          x[k] = c[k] / n;
        }
        this->Constrain(i, x.data(), onShape, level);
        const double q = this->Objective(i);
        if (q > best)
        {
          best = q;
          movedByLaplacian = true;
        }
        else
        {
          x = from;
        }
      }
    }
    double step = this->Settings.InitialStepFraction * this->SmallestAltitude(i);
    int strikes = 0, moves = 0, next = 0;
    while (strikes < this->Settings.Strikes && moves < scale * this->Settings.MaxMovesPerNode && step > 0)
    {
      const std::array<double, 3> from = x;
      bool improved = false;
      std::array<double, 3> bestX = from;
      for (int k = 0; k < count && !improved; ++k)
      {
        const auto& d = dirs[(next + k) % count];
        for (int c = 0; c < 3; ++c)
        {
          x[c] = from[c] + step * d[c];
        }
        this->Constrain(i, x.data(), onShape, level);
        const double q = this->Objective(i);
        if (q > best)
        {
          best = q;
          improved = true;
          bestX = x;
          next = (next + k) % count;
        }
      }
      if (improved)
      {
        x = bestX;
        ++moves;
      }
      else
      {
        x = from;
        ++strikes;
        step *= 0.5;
      }
    }
    if (moves > 0 || movedByLaplacian)
    {
      this->Moved[i] = this->Clock;
    }
    // Stopped by strikes: settled until a neighbour moves. Stopped by the
    // move cap: search again next sweep.
    this->Settled[i] = strikes >= this->Settings.Strikes ? this->Clock + 1 : -1;
    return true;
  }
};

// Every tet's metric, in parallel.
std::vector<double> TetQualities(const CompressionMesh& mesh, const QualityMetric& metric)
{
  std::vector<double> q(mesh.Tets.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Tets.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      const auto& t = mesh.Tets[c];
      q[c] = TetOptimizationQuality(
        mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data(), metric);
    }
  });
  return q;
}

double Worst(const std::vector<double>& qualities)
{
  return qualities.empty() ? Infinity : *std::min_element(qualities.begin(), qualities.end());
}
}

//------------------------------------------------------------------------------
void MeasureBoundaryFit(const CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, double tolerance, CompressionReport& report)
{
  report.MaxBoundaryDistance = 0;
  report.BoundaryNodesOff = 0;
  for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
  {
    if (mesh.Boundary[i])
    {
      double c[3];
      const double d = surface ? surface->Closest(mesh.X[i].data(), c)
                               : std::abs(sampler->EvaluatePhi(mesh.X[i].data()));
      report.MaxBoundaryDistance = std::max(report.MaxBoundaryDistance, d);
      report.BoundaryNodesOff += d > tolerance ? 1 : 0;
    }
  }
}

//------------------------------------------------------------------------------
bool OptimizeCompression(CompressionMesh& mesh, const vtkLevelSetSampler* sampler,
  const SurfaceProjector* surface, const OptimizationSettings& settings, const std::function<bool(double)>& progress,
  CompressionReport& report, std::string& error)
{
  report = CompressionReport();
  const double tolerance = 1e-3 * sampler->GetVoxelSize();
  Optimizer opt{ mesh, sampler, surface, settings, settings.Metric, tolerance, {}, {} };
  opt.Moved.assign(mesh.NumberOfNodes(), 0);
  opt.Settled.assign(mesh.NumberOfNodes(), -1);
  const std::vector<std::vector<vtkIdType>> groups = mesh.SweepGroups();
  size_t boundaryGroups = 0; // the first groups are the boundary ring
  while (boundaryGroups < groups.size() && !groups[boundaryGroups].empty() &&
    mesh.Boundary[groups[boundaryGroups][0]])
  {
    ++boundaryGroups;
  }
  const double reference = ReferenceQuality(settings.Metric);
  const int sweeps = settings.PartialSweeps + settings.FullSweeps;
  double optimizedSum = 0;
  for (int s = 0; s < sweeps; ++s)
  {
    if (progress && progress(static_cast<double>(s) / sweeps))
    {
      error = "compression aborted";
      return false;
    }
    const double fraction = s < settings.PartialSweeps ? settings.PartialFraction : 1.0;
    for (size_t g = 0; g < boundaryGroups; ++g)
    {
      ++opt.Clock;
      const auto& group = groups[g];
      vtkSMPTools::For(0, static_cast<vtkIdType>(group.size()), [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType k = b; k < e; ++k)
        {
          opt.MoveBoundaryNode(group[k], fraction);
        }
      });
    }
    const double worst = Worst(TetQualities(mesh, settings.Metric));
    if (worst == -Infinity)
    {
      error = "a tet inverted during compression (a bug: please report it with the input)";
      return false;
    }
    const double threshold = worst + settings.SkipFraction * (reference - worst);
    vtkIdType optimized = 0;
    for (size_t k = 0; k < groups.size(); ++k)
    {
      const auto& group = groups[s % 2 == 0 ? k : groups.size() - 1 - k];
      ++opt.Clock;
      vtkSMPThreadLocal<vtkIdType> count(0);
      vtkSMPTools::For(0, static_cast<vtkIdType>(group.size()), [&](vtkIdType b, vtkIdType e) {
        vtkIdType& n = count.Local();
        for (vtkIdType j = b; j < e; ++j)
        {
          n += opt.Search(group[j], s, threshold, fraction >= 1) ? 1 : 0;
        }
      });
      for (vtkIdType n : count)
      {
        optimized += n;
      }
    }
    optimizedSum += static_cast<double>(optimized) / std::max<vtkIdType>(1, mesh.NumberOfNodes());
    ++report.Sweeps;
  }
  report.MeanOptimizedFraction = report.Sweeps ? optimizedSum / report.Sweeps : 0;

  // Polish: the nodes of the worst tets and their neighbours, searched with
  // twice the directions and moves, boundary kept on the shape.
  const double polishReference = ReferenceQuality(settings.PolishMetric);
  // Progress advances over the first polish; the ones after the mend report
  // where it ended. False when aborted.
  const double total = sweeps + settings.PolishSweeps;
  auto polishSweeps = [&](Optimizer& polish, const std::vector<std::vector<vtkIdType>>& sweepGroups,
                        bool advance) {
    for (int p = 0; p < settings.PolishSweeps; ++p)
    {
      if (progress && progress((sweeps + (advance ? p : settings.PolishSweeps - 1)) / total))
      {
        return false;
      }
      const std::vector<double> qualities = TetQualities(mesh, settings.PolishMetric);
      const double worst = Worst(qualities);
      const double threshold = worst + 0.25 * (polishReference - worst);
      std::vector<char> mark(mesh.NumberOfNodes(), 0);
      for (size_t c = 0; c < mesh.Tets.size(); ++c)
      {
        if (qualities[c] < threshold)
        {
          for (vtkIdType v : mesh.Tets[c])
          {
            mark[v] = 1;
          }
        }
      }
      std::vector<char> ring = mark;
      for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
      {
        if (mark[i])
        {
          for (const vtkIdType* j = mesh.NodeNodes.Begin(i); j != mesh.NodeNodes.End(i); ++j)
          {
            ring[*j] = 1;
          }
        }
      }
      for (size_t k = 0; k < sweepGroups.size(); ++k)
      {
        std::vector<vtkIdType> members;
        for (vtkIdType i : sweepGroups[p % 2 == 0 ? k : sweepGroups.size() - 1 - k])
        {
          if (ring[i])
          {
            members.push_back(i);
          }
        }
        ++polish.Clock;
        vtkSMPTools::For(0, static_cast<vtkIdType>(members.size()), [&](vtkIdType b, vtkIdType e) {
          for (vtkIdType j = b; j < e; ++j)
          {
            polish.Settled[members[j]] = -1; // polish searches them regardless
            polish.Search(members[j], sweeps + p, Infinity, true, 2);
          }
        });
      }
    }
    return true;
  };
  Optimizer polish{ mesh, sampler, surface, settings, settings.PolishMetric, tolerance,
    std::move(opt.Moved), std::move(opt.Settled) };
  polish.Clock = opt.Clock;
  if (!polishSweeps(polish, groups, true))
  {
    error = "compression aborted";
    return false;
  }

  // Then collapse edges and flip faces of the tets no node position mends,
  // and polish the new neighbourhoods (vtkCrystalMeshMend.h).
  for (int r = 0; settings.MendAspect > 0 && r < settings.MendRounds; ++r)
  {
    const MendReport mended = MendBadTets(mesh, settings.MendAspect, settings.PolishMetric,
      [sampler, surface](const double* x) {
        double c[3];
        return surface ? surface->Closest(x, c) : std::abs(sampler->EvaluatePhi(x));
      },
      settings.FitTolerance);
    if (mended.Collapses + mended.Flips == 0)
    {
      break;
    }
    report.CollapsedEdges += mended.Collapses;
    report.Flips += mended.Flips;
    Optimizer again{ mesh, sampler, surface, settings, settings.PolishMetric, tolerance,
      std::vector<int64_t>(mesh.NumberOfNodes(), 0), std::vector<int64_t>(mesh.NumberOfNodes(), -1) };
    again.Clock = 1;
    if (!polishSweeps(again, mesh.SweepGroups(), false))
    {
      error = "compression aborted";
      return false;
    }
  }
  MeasureBoundaryFit(mesh, sampler, surface, settings.FitTolerance, report);
  report.WorstQuality = Worst(TetQualities(mesh, settings.Metric));
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}

//------------------------------------------------------------------------------
namespace crystalmesh
{
bool SurfaceProjector::Build(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles, double binSize)
{
  this->Points = points;
  this->Triangles = triangles;
  if (triangles.empty() || points.empty())
  {
    return false;
  }
  double lo[3] = { Infinity, Infinity, Infinity }, hi[3] = { -Infinity, -Infinity, -Infinity };
  for (const auto& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30 });
  double meanEdge = 0;
  for (const auto& t : triangles)
  {
    double d[3];
    Sub(this->Points[t[0]].data(), this->Points[t[1]].data(), d);
    meanEdge += std::sqrt(Dot(d, d));
  }
  meanEdge /= static_cast<double>(triangles.size());
  this->Spheres.resize(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    auto& s = this->Spheres[t];
    for (int k = 0; k < 3; ++k)
    {
      s[k] = (this->Points[triangles[t][0]][k] + this->Points[triangles[t][1]][k] +
               this->Points[triangles[t][2]][k]) / 3;
    }
    double r2 = 0;
    for (vtkIdType v : triangles[t])
    {
      double d[3];
      Sub(this->Points[v].data(), s.data(), d);
      r2 = std::max(r2, Dot(d, d));
    }
    // A hair larger than the true radius, so rounding never skips a closer one.
    s[3] = std::sqrt(r2) * (1 + 1e-9) + 1e-12 * extent;
  }
  // Bins of a few triangles: a query near the surface mostly ends in its own bin.
  this->Bin = std::max({ std::min(binSize, 2 * meanEdge), extent / 300, 1e-30 }); // <= ~27 M bins
  for (int k = 0; k < 3; ++k)
  {
    this->Origin[k] = lo[k];
    this->Dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / this->Bin)) + 1);
  }
  auto binRange = [this](const std::array<vtkIdType, 3>& t, int b0[3], int b1[3]) {
    for (int k = 0; k < 3; ++k)
    {
      double mn = Infinity, mx = -Infinity;
      for (vtkIdType v : t)
      {
        mn = std::min(mn, this->Points[v][k]);
        mx = std::max(mx, this->Points[v][k]);
      }
      b0[k] = std::clamp(static_cast<int>((mn - this->Origin[k]) / this->Bin), 0, this->Dims[k] - 1);
      b1[k] = std::clamp(static_cast<int>((mx - this->Origin[k]) / this->Bin), 0, this->Dims[k] - 1);
    }
  };
  const size_t bins = static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  this->Start.assign(bins + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<vtkIdType> cursor;
    if (pass == 1)
    {
      std::partial_sum(this->Start.begin(), this->Start.end(), this->Start.begin());
      this->Items.resize(this->Start[bins]);
      cursor.assign(this->Start.begin(), this->Start.end() - 1);
    }
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      int b0[3], b1[3];
      binRange(triangles[t], b0, b1);
      for (int k = b0[2]; k <= b1[2]; ++k)
        for (int j = b0[1]; j <= b1[1]; ++j)
          for (int i = b0[0]; i <= b1[0]; ++i)
          {
            const size_t b = (static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i;
            if (pass == 0)
              ++this->Start[b + 1];
            else
              this->Items[cursor[b]++] = static_cast<vtkIdType>(t);
          }
    }
  }
  return true;
}

double SurfaceProjector::Closest(const double x[3], double c[3]) const
{
  int home[3];
  for (int k = 0; k < 3; ++k)
  {
    const double f = (x[k] - this->Origin[k]) / this->Bin;
    home[k] = std::clamp(static_cast<int>(std::floor(f)), 0, this->Dims[k] - 1);
  }
  double best2 = Infinity;
  auto searchBin = [&](int i, int j, int k) {
    const size_t b = (static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i;
    for (vtkIdType n = this->Start[b]; n < this->Start[b + 1]; ++n)
    {
      const auto& s = this->Spheres[this->Items[n]];
      double e[3];
      Sub(x, s.data(), e);
      const double gap = std::sqrt(Dot(e, e)) - s[3]; // no point of the triangle is nearer
      if (gap > 0 && gap * gap >= best2)
      {
        continue;
      }
      const auto& t = this->Triangles[this->Items[n]];
      // OpenVDB's closest point on a triangle (the level set uses it too).
      openvdb::Vec3d uvw;
      const openvdb::Vec3d qv = openvdb::math::closestPointOnTriangleToPoint(
        openvdb::Vec3d(this->Points[t[0]].data()), openvdb::Vec3d(this->Points[t[1]].data()),
        openvdb::Vec3d(this->Points[t[2]].data()), openvdb::Vec3d(x), uvw);
      const double q[3] = { qv[0], qv[1], qv[2] };
      double d[3];
      Sub(q, x, d);
      const double d2 = Dot(d, d);
      if (d2 < best2)
      {
        best2 = d2;
        c[0] = q[0];
        c[1] = q[1];
        c[2] = q[2];
      }
    }
  };
  // A first candidate: the home bin, else growing rings of bins around it.
  const int maxRing = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
  for (int r = 0; r <= maxRing && best2 == Infinity; ++r)
  {
    for (int k = std::max(0, home[2] - r); k <= std::min(this->Dims[2] - 1, home[2] + r); ++k)
      for (int j = std::max(0, home[1] - r); j <= std::min(this->Dims[1] - 1, home[1] + r); ++j)
        for (int i = std::max(0, home[0] - r); i <= std::min(this->Dims[0] - 1, home[0] + r); ++i)
        {
          if (std::max({ std::abs(i - home[0]), std::abs(j - home[1]), std::abs(k - home[2]) }) == r)
          {
            searchBin(i, j, k);
          }
        }
  }
  // Then every bin the ball through that candidate reaches: a closer
  // triangle has a point in the ball, so it is listed in one of them.
  const double radius = std::sqrt(best2);
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::clamp(static_cast<int>(std::floor((x[k] - radius - this->Origin[k]) / this->Bin)),
      0, this->Dims[k] - 1);
    hi[k] = std::clamp(static_cast<int>(std::floor((x[k] + radius - this->Origin[k]) / this->Bin)),
      0, this->Dims[k] - 1);
  }
  // A bin no nearer than the best so far cannot hold a closer point.
  auto gap2 = [&](int k, int i) {
    const double a = this->Origin[k] + i * this->Bin;
    const double g = std::max({ a - x[k], x[k] - (a + this->Bin), 0.0 });
    return g * g;
  };
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        if (gap2(0, i) + gap2(1, j) + gap2(2, k) < best2)
        {
          searchBin(i, j, k); // the first bins again: cheap, and keeps this simple
        }
      }
  return std::sqrt(best2);
}
}
