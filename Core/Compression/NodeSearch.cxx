// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/NodeSearch.h"

#include "LevelSet/LevelSetGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
// Several materials, near a junction: the least quality a full landing may leave, as a share
// of the lattice tet's. Chosen from 0.3, 0.4 and 0.5 on the phantoms and the
// liver (0.3 and 0.4 alike; 0.5 leaves more nodes part way, and worse tets).
constexpr double MaterialLandingFloor = 0.4;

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
}

//------------------------------------------------------------------------------
int64_t NodeSearch::LatestMove(vtkIdType i) const
{
  int64_t latest = this->Moved[i];
  for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j)
  {
    latest = std::max(latest, this->Moved[*j]);
  }
  return latest;
}

//------------------------------------------------------------------------------
NodeSearch::Star NodeSearch::MakeStar(vtkIdType i) const
{
  Star star;
  star.reserve(this->Mesh.NodeTets.End(i) - this->Mesh.NodeTets.Begin(i));
  for (const vtkIdType* c = this->Mesh.NodeTets.Begin(i); c != this->Mesh.NodeTets.End(i); ++c)
  {
    const auto& t = this->Mesh.Tets[*c];
    const int k = static_cast<int>(std::find(t.begin(), t.end(), i) - t.begin());
    star.emplace_back(this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(),
      this->Mesh.X[t[2]].data(), this->Mesh.X[t[3]].data(), k);
  }
  return star;
}

//------------------------------------------------------------------------------
double NodeSearch::TetQuality(vtkIdType i, int k, const Star* star) const
{
  if (star)
  {
    return (*star)[k].Quality(this->Mesh.X[i].data(), this->Metric);
  }
  const auto& t = this->Mesh.Tets[this->Mesh.NodeTets.Begin(i)[k]];
  return TetOptimizationQuality(this->Mesh.X[t[0]].data(), this->Mesh.X[t[1]].data(),
    this->Mesh.X[t[2]].data(), this->Mesh.X[t[3]].data(), this->Metric);
}

//------------------------------------------------------------------------------
double NodeSearch::MinTetQuality(vtkIdType i) const
{
  double q = Infinity;
  const int n = static_cast<int>(this->Mesh.NodeTets.End(i) - this->Mesh.NodeTets.Begin(i));
  for (int k = 0; k < n && q != -Infinity; ++k)
  {
    q = std::min(q, this->TetQuality(i, k, nullptr));
  }
  return q;
}

//------------------------------------------------------------------------------
double NodeSearch::MinTetQuality(vtkIdType i, std::vector<double>& scores) const
{
  const int n = static_cast<int>(this->Mesh.NodeTets.End(i) - this->Mesh.NodeTets.Begin(i));
  scores.resize(n);
  double q = Infinity;
  for (int k = 0; k < n; ++k)
  {
    scores[k] = this->TetQuality(i, k, nullptr);
    q = std::min(q, scores[k]);
    if (q == -Infinity)
    {
      scores.clear();
      break;
    }
  }
  return q;
}

//------------------------------------------------------------------------------
double NodeSearch::MinTriangleQuality(vtkIdType i) const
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

//------------------------------------------------------------------------------
// Soft minimum of the node's tet metrics: smooth where the plain minimum has
// ridges that a pattern search cannot climb.
//
// A search only asks whether a trial beats `floor` (its best so far), and
// most trials do not: the soft minimum plus `offset` is above floor only if
// the sum over the tets of exp(-p (q + offset - floor)) is below 1, and a
// trial gives up (-Infinity) as soon as the tets scored so far take that
// sum past 1 by a margin far above rounding (so no trial that would win
// gives up). The tets go in `order`, the worst at the node's last winning
// position first: they take the sum past 1 soonest. Only the order the
// tets are scored in changes; the soft minimum's own sum keeps its order,
// and so its bits.
double NodeSearch::SoftTetQuality(vtkIdType i, const Star* star, double floor, double offset,
  Order* order, const std::vector<double>* scores) const
{
  // A sum of 1 + 1e-6 puts the soft minimum ln(1 + 1e-6) / p (5e-8 at
  // p = 20) below floor: far more than its sums and logarithm round by.
  constexpr double Sure = 1 + 1e-6;
  const int n = static_cast<int>(this->Mesh.NodeTets.End(i) - this->Mesh.NodeTets.Begin(i));
  const bool ordered = order && static_cast<int>(order->size()) == n;
  const double p = this->Settings.SoftMinSharpness;
  // Every tet counts: refined meshes have nodes with more than 64 tets (up
  // to 96 in the adaptive bunny), whose tets past the 64th the search once
  // left out.
  double buffer[64];
  std::vector<double> more(n > 64 ? n : 0);
  double* qs = n > 64 ? more.data() : buffer;
  double m = Infinity, losing = 0;
  for (int j = 0; j < n; ++j)
  {
    const int k = ordered ? (*order)[j] : j;
    qs[k] = scores ? (*scores)[k] : this->TetQuality(i, k, star);
    if (qs[k] == -Infinity || qs[k] + offset <= floor)
    {
      return -Infinity;
    }
    m = std::min(m, qs[k]);
    if (p > 0 && floor > -Infinity)
    {
      losing += std::exp(-p * (qs[k] + offset - floor));
      if (losing >= Sure)
      {
        return -Infinity;
      }
    }
  }
  double soft = m;
  if (p > 0)
  {
    double sum = 0;
    for (int k = 0; k < n; ++k)
    {
      sum += std::exp(-p * (qs[k] - m));
    }
    soft = m - std::log(sum) / p;
  }
  if (order && soft + offset > floor)
  {
    // A winning trial (or the first score): its worst tets go first next.
    if (!ordered)
    {
      order->resize(n);
      std::iota(order->begin(), order->end(), 0);
    }
    SortWorstFirst(*order, qs);
  }
  return soft;
}

//------------------------------------------------------------------------------
// The node's objective at its current position; -Infinity as soon as it is
// sure to be at or below `floor` (see SoftTetQuality).
double NodeSearch::Objective(vtkIdType i, const Star* star, double floor, Order* order,
  const std::vector<double>* scores) const
{
  // The sweeps add the paper's boundary-triangle term; the shape quality's
  // searches (polish, mend, relax) leave it out, as it could trade a tet's
  // shape for its boundary triangle's.
  if (!this->Mesh.Boundary[i] || this->Metric.Shape)
  {
    return this->SoftTetQuality(i, star, floor, 0, order, scores);
  }
  // (Rounding is monotone: soft <= q implies soft + t <= q + t.)
  const double t = this->MinTriangleQuality(i);
  const double q = this->SoftTetQuality(i, star, floor, t, order, scores);
  return q == -Infinity ? q : q + t;
}

//------------------------------------------------------------------------------
// The smallest distance from node i to the opposite face of its tets.
double NodeSearch::SmallestAltitude(vtkIdType i) const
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
  if (!std::isfinite(h))
  {
    return 0;
  }
  // A node pressed (all but) onto a neighbour or an opposite face has no
  // altitude to scale its steps by, and would stay stuck there: it steps by
  // its edges' length instead.
  double edges = 0;
  int n = 0;
  for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j, ++n)
  {
    double d[3];
    Sub(this->Mesh.X[*j].data(), this->Mesh.X[i].data(), d);
    edges += std::sqrt(Dot(d, d));
  }
  const double mean = n ? edges / n : 0;
  return h < 1e-6 * mean ? 0.1 * mean : h;
}

//------------------------------------------------------------------------------
double NodeSearch::LatticeQuality() const
{
  // The BCC lattice's tet: two edges of 2, four of sqrt(3).
  const double a[3] = { 0, 0, 0 }, b[3] = { 2, 0, 0 }, c[3] = { 1, 1, 1 }, d[3] = { 1, 1, -1 };
  return std::max(TetOptimizationQuality(a, b, c, d, this->Metric), TetOptimizationQuality(a, b, d, c, this->Metric));
}

//------------------------------------------------------------------------------
// Two edges: a landing of node i deforms its tets, whose corners are its
// neighbours, and the mend's change of such a tet replaces the tets around
// its corners. Within that reach of a junction the mend's rules leave it
// little to change (one edge was not enough: the three balls' phantom then
// reached aspect 41.6).
bool NodeSearch::NearJunction(vtkIdType i) const
{
  if (this->Shape.OnJunction(i))
  {
    return true;
  }
  for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j)
  {
    if (this->Shape.OnJunction(*j))
    {
      return true;
    }
    for (const vtkIdType* k = this->Mesh.NodeNodes.Begin(*j); k != this->Mesh.NodeNodes.End(*j); ++k)
    {
      if (this->Shape.OnJunction(*k))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
// Move boundary node i by `fraction` of phi along the mesh normal, halving
// the move while it would invert a tet or push one below the quality floor.
// The full move lands on the shape itself (closest surface point, or along
// grad phi onto phi = 0) and is taken whenever it inverts nothing: the
// pattern search then repairs the quality, and the mend what is left. With
// several materials, near a junction (where the mend can change little) it
// is taken only above MaterialLandingFloor; below, the node goes part way,
// and a later sweep on.
void NodeSearch::MoveBoundaryNode(vtkIdType i, double fraction) const
{
  auto& x = this->Mesh.X[i];
  const Point start = x;
  this->Moved[i] = this->Clock; // (moved or not: a neighbour may have been)
  if (fraction >= 1)
  {
    // All the way if that inverts nothing, else as far towards it as the
    // quality floor allows (a later sweep goes on from there).
    Point landed = start;
    this->Shape.Land(i, landed.data(), this->Slack, this->Tolerance);
    const double now = this->MinTetQuality(i);
    const double floor = std::min(now, 0.0);
    // Near a junction the mend repairs little of what a landing crushes (it
    // collapses no interface node and changes the tets of one material
    // only): there a landing keeps every tet above a share of the lattice
    // tet's quality (or above its worst tet now, if that is lower already).
    // Elsewhere, on an interface of two regions, it lands as on one
    // material: with the floor everywhere, nodes between two materials
    // stayed up to 0.93 finest edge off their interface.
    const double full = this->Shape.HasMaterials() && this->NearJunction(i)
      ? std::min(now, MaterialLandingFloor * this->LatticeQuality())
      : -Infinity;
    for (const double t : { 1.0, 0.5, 0.25 })
    {
      for (int c = 0; c < 3; ++c)
      {
        x[c] = start[c] + t * (landed[c] - start[c]);
      }
      const double q = this->MinTetQuality(i);
      if (q > -Infinity && ((t == 1.0 && q >= full) || q >= std::max(floor, full)))
      {
        return;
      }
    }
    x = start;
  }
  const double phi = this->Shape.Level(i, start.data());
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

//------------------------------------------------------------------------------
// A boundary node's trial position goes back onto the shape (in the full
// sweeps) or onto its own level of phi (before them); interior nodes are free.
void NodeSearch::Constrain(vtkIdType i, double x[3], bool onShape, double level) const
{
  if (!this->Mesh.Boundary[i])
  {
    return;
  }
  if (!this->Band.empty())
  {
    const double phi = this->Shape.Level(i, x);
    if (std::abs(phi) > this->Band[i])
    {
      this->Shape.ProjectToLevel(i, x, std::copysign(this->Band[i], phi), this->Tolerance, 2);
    }
    return;
  }
  if (onShape)
  {
    this->Shape.Land(i, x, this->Slack, this->Tolerance);
  }
  else
  {
    this->Shape.ProjectToLevel(i, x, level, this->Tolerance, 2);
  }
}

//------------------------------------------------------------------------------
// The search directions of node i: for a boundary node equally spaced in its
// tangent plane from a random offset, for an interior one a Fibonacci spiral
// of points on the sphere under a random rotation. Returns how many.
int NodeSearch::Directions(vtkIdType i, uint64_t& seed, int scale, double dirs[32][3]) const
{
  if (this->Mesh.Boundary[i] && this->Band.empty())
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
    const int count = std::min(scale * this->Settings.PatternDirectionsBoundary, 32);
    const double offset = Uniform(seed) * 2 * M_PI;
    for (int k = 0; k < count; ++k)
    {
      const double a = offset + 2 * M_PI * k / count;
      for (int c = 0; c < 3; ++c)
      {
        dirs[k][c] = std::cos(a) * t1[c] + std::sin(a) * t2[c];
      }
    }
    return count;
  }
  const int count = std::min(scale * this->Settings.PatternDirectionsInterior, 32);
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
  return count;
}

//------------------------------------------------------------------------------
// Smart Laplacian: move node i to the centroid of its neighbours (the
// boundary neighbours, landed on the shape, for a boundary node) when that is
// better than `best`. It makes the long moves that small pattern steps would
// take many sweeps for.
bool NodeSearch::TryLaplacian(
  vtkIdType i, bool onShape, double level, double& best, const Star* star, Order* order) const
{
  const bool boundary = this->Mesh.Boundary[i] != 0;
  auto& x = this->Mesh.X[i];
  const Point from = x;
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
  if (n == 0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    x[k] = c[k] / n;
  }
  this->Constrain(i, x.data(), onShape, level);
  const double q = this->Objective(i, star, best, order);
  if (q > best)
  {
    best = q;
    return true;
  }
  x = from;
  return false;
}

//------------------------------------------------------------------------------
bool NodeSearch::Search(vtkIdType i, int sweep, double threshold, bool onShape, int scale) const
{
  const int64_t latest = this->LatestMove(i);
  if (latest < this->Settled[i])
  {
    return false; // settled, and nothing near it moved since
  }
  const bool known = !this->KnownAt.empty() && latest < this->KnownAt[i];
  if (known && this->KnownWorst[i] >= threshold)
  {
    return false;
  }
  // (The star's metrics are TetOptimizationQuality's bit for bit, so the
  // first objective reuses the threshold test's.)
  std::vector<double> scores;
  const double worst = this->MinTetQuality(i, scores);
  if (worst >= threshold)
  {
    if (!this->KnownAt.empty())
    {
      this->KnownWorst[i] = worst;
      this->KnownAt[i] = this->Clock + 1;
    }
    return false;
  }
  auto& x = this->Mesh.X[i];
  uint64_t seed = Mix(static_cast<uint64_t>(i) * 0x100000001b3ULL + static_cast<uint64_t>(sweep));
  double dirs[32][3];
  const int count = this->Directions(i, seed, scale, dirs);
  const double level = this->Mesh.Boundary[i] ? this->Shape.Level(i, x.data()) : 0;

  const Star star = this->MakeStar(i);
  Order order;
  // (MinTetQuality keeps no scores when a tet is inverted.)
  double best = this->Objective(i, &star, -Infinity, &order, scores.empty() ? nullptr : &scores);
  const bool movedByLaplacian =
    this->Settings.Laplacian && this->TryLaplacian(i, onShape, level, best, &star, &order);
  double step = this->Settings.InitialStepFraction * this->SmallestAltitude(i);
  int strikes = 0, moves = 0, next = 0;
  while (strikes < this->Settings.Strikes && moves < scale * this->Settings.MaxMovesPerNode && step > 0)
  {
    const Point from = x;
    bool improved = false;
    Point bestX = from;
    for (int k = 0; k < count && !improved; ++k)
    {
      const double* d = dirs[(next + k) % count];
      for (int c = 0; c < 3; ++c)
      {
        x[c] = from[c] + step * d[c];
      }
      this->Constrain(i, x.data(), onShape, level);
      const double q = this->Objective(i, &star, best, &order);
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
}
