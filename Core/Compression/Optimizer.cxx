// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/Optimizer.h"

#include "Compression/Mend.h"
#include "Common/Threads.h"
#include "Compression/NodeSearch.h"
#include "LevelSet/LevelSetGrid.h"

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

double Worst(const std::vector<double>& qualities)
{
  return qualities.empty() ? Infinity : *std::min_element(qualities.begin(), qualities.end());
}

// Visit every node of a sweep's group (`visit` returns whether it counts),
// on all threads; with several processes (Division()), each visits its
// share, then every process takes all the group's positions and stamps. A
// node's visit writes only its own position and stamps and reads only its
// neighbours', none of them in the group, so the order does not matter and
// every process ends the group as one process would. A small group (the
// rings deep inside, the few nodes a polish searches) is visited whole by
// every process: the exchange would cost more than the visits. Returns the
// count of all processes.
template <typename Visit>
vtkIdType ForGroup(const std::vector<vtkIdType>& group, const NodeSearch& search, Visit&& visit)
{
  const ProcessDivision& division = Division();
  constexpr size_t SmallestShare = 64; // nodes a process takes at least
  const size_t n = group.size();
  const bool divided = division.Size > 1 && n >= SmallestShare * division.Size;
  const size_t begin = divided ? division.Begin(n) : 0, end = divided ? division.End(n) : n;
  vtkSMPThreadLocal<vtkIdType> count(0);
  vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), [&](vtkIdType b, vtkIdType e) {
    vtkIdType& c = count.Local();
    for (vtkIdType k = b; k < e; ++k)
    {
      c += visit(group[k]) ? 1 : 0;
    }
  });
  vtkIdType total = 0;
  for (vtkIdType c : count)
  {
    total += c;
  }
  if (!divided)
  {
    return total;
  }
  // Per node x, y, z and its two stamps (exact as doubles), then the count.
  constexpr int Values = 5;
  std::vector<double> mine;
  mine.reserve(Values * (end - begin) + 1);
  for (size_t k = begin; k < end; ++k)
  {
    const vtkIdType i = group[k];
    mine.insert(mine.end(), search.Mesh.X[i].begin(), search.Mesh.X[i].end());
    mine.push_back(static_cast<double>(search.Moved[i]));
    mine.push_back(static_cast<double>(search.Settled[i]));
  }
  mine.push_back(static_cast<double>(total));
  std::vector<vtkIdType> counts(division.Size);
  for (int r = 0; r < division.Size; ++r)
  {
    counts[r] = static_cast<vtkIdType>(Values * (division.Begin(n, r + 1) - division.Begin(n, r)) + 1);
  }
  std::vector<double> all;
  division.AllGather(mine, all, counts);
  total = 0;
  size_t at = 0;
  for (int r = 0; r < division.Size; ++r)
  {
    for (size_t k = division.Begin(n, r); k < division.Begin(n, r + 1); ++k, at += Values)
    {
      const vtkIdType i = group[k];
      search.Mesh.X[i] = { all[at], all[at + 1], all[at + 2] };
      search.Moved[i] = static_cast<int64_t>(all[at + 3]);
      search.Settled[i] = static_cast<int64_t>(all[at + 4]);
    }
    total += static_cast<vtkIdType>(all[at++]);
  }
  return total;
}

// One run's sweeps, in the order the paper gives them.
struct Sweeps
{
  // `compressionSweeps`: how many sweeps come before the polish (0 when
  // another method compressed the mesh), for the progress fractions.
  Sweeps(CompressionMesh& mesh, const TargetShape& shape, const OptimizationSettings& settings,
    double fitTolerance, const Progress& progress, int compressionSweeps)
    : Mesh(mesh)
    , Shape(shape)
    , Settings(settings)
    , Slack(fitTolerance)
    , Report(progress)
    , Metric(QualityMetric::Weighted(settings.AngleWeight, settings.CapWeight))
    , PolishMetric(QualityMetric::ShapeQuality())
    , Tolerance(1e-3 * shape.LevelSet().GetVoxelSize())
    , Compression(compressionSweeps)
  {
  }

  // Partial then full sweeps: the boundary groups move, then every group is
  // searched, from the boundary inward and back. False when aborted.
  bool Compress(CompressionReport& report, std::string& error);
  // PolishSweeps on the nodes of the tets below PolishQuality and their
  // neighbours, searched with twice the directions and moves, boundary
  // kept on the shape.
  bool Polish(NodeSearch& polish, const std::vector<std::vector<vtkIdType>>& groups);
  // Rounds of collapses, flips and edge removals, each followed by
  // PolishSweeps around the new tets; progress goes from `from` to `to`.
  bool Mend(CompressionReport& report, double from, double to);
  // Whether the relax applies: the shape is a level set's zero, not a
  // surface, and has one material.
  bool Relaxes(double band) const;
  // Where tets are still bad (features finer than the lattice: sharp
  // concave creases, slits), their boundary nodes may stand off the shape
  // by up to `band` if that is what it takes to improve them (see
  // Relaxes); progress reaches `to`.
  bool Relax(double band, double to);
  // The mend, then the relax; where the relax applies, both again while
  // that raises the worst shape quality, for up to MendRounds in all.
  bool MendAndRelax(CompressionReport& report, double band);
  // Polish, mend and relax, then the fit and the worst quality reported.
  bool Finish(NodeSearch& polish, const std::vector<std::vector<vtkIdType>>& groups,
    double finestEdge, CompressionReport& report, std::string& error);
  // One sweep of `search` (with twice the directions and moves) over the
  // marked nodes and their neighbours whose worst tet is below `threshold`,
  // group by group, in the order of sweep p. The first sweep (p = 0) searches
  // them regardless, as they settled for another metric; later sweeps skip
  // those that settled since and whose neighbourhood has not moved.
  void SearchAround(NodeSearch& search, const std::vector<char>& mark,
    const std::vector<std::vector<vtkIdType>>& groups, int p, int sweep,
    double threshold = std::numeric_limits<double>::infinity()) const;
  // A search for the shape quality that has seen no sweep yet (every node
  // unsettled), as the mend's and the relax's polish start.
  NodeSearch FreshSearch(const OptimizationSettings* settings = nullptr) const;
  // (With several processes, all stop when one is aborted.)
  bool Aborted(double fraction) const
  {
    const bool aborted = this->Report && this->Report(fraction);
    return Division().Size > 1 ? Division().Any(aborted) : aborted;
  }
  // Per tet, the quality at or above which the polish, the mend and the
  // relax leave it alone (BadTets' floors): its quality in the candidate
  // mesh, or infinity once a mend change touched it (empty when StartQuality
  // is: another method compressed the mesh). Such a tet has its red-green
  // lattice shape or better, which no local change improves on: an adaptive
  // lattice's green tets are below 0.5, and searching them costs many times
  // the rest.
  std::vector<double> StartFloors() const;

  CompressionMesh& Mesh;
  const TargetShape& Shape;
  const OptimizationSettings& Settings;
  const double Slack; // how far from the shape a landed boundary node may stay
  const Progress& Report;
  const QualityMetric Metric, PolishMetric;
  const double Tolerance; // level-set projection accuracy
  const int Compression;  // sweeps before the polish
  // The compression's groups and stamps, which the first polish goes on with.
  std::vector<std::vector<vtkIdType>> Groups;
  std::vector<int64_t> Moved, Settled;
  int64_t Clock = 0;
  double Band = 0; // the relax's, once it ran
  // The candidate mesh's tet qualities, by input tet (InputTet), and the
  // nodes a mend change touched, by input node (InputNode).
  std::vector<double> StartQuality;
  std::vector<char> Mended;
};

//------------------------------------------------------------------------------
std::vector<double> Sweeps::StartFloors() const
{
  std::vector<double> floors;
  if (this->StartQuality.empty())
  {
    return floors;
  }
  floors.resize(this->Mesh.Tets.size());
  for (size_t c = 0; c < floors.size(); ++c)
  {
    const Tet& t = this->Mesh.Tets[c];
    const bool mended = this->Mended[this->Mesh.InputNode[t[0]]] ||
      this->Mended[this->Mesh.InputNode[t[1]]] || this->Mended[this->Mesh.InputNode[t[2]]] ||
      this->Mended[this->Mesh.InputNode[t[3]]];
    floors[c] = mended ? Infinity : this->StartQuality[this->Mesh.InputTet[c]];
  }
  return floors;
}

//------------------------------------------------------------------------------
bool Sweeps::Compress(CompressionReport& report, std::string& error)
{
  NodeSearch opt{ this->Mesh, this->Shape, this->Settings, this->Metric, this->Tolerance,
    this->Slack, std::vector<int64_t>(this->Mesh.NumberOfNodes(), 0),
    std::vector<int64_t>(this->Mesh.NumberOfNodes(), -1) };
  opt.KeepWorst();
  this->Groups = this->Mesh.SweepGroups();
  size_t boundaryGroups = 0; // the first groups are the boundary ring
  while (boundaryGroups < this->Groups.size() && !this->Groups[boundaryGroups].empty() &&
    this->Mesh.Boundary[this->Groups[boundaryGroups][0]])
  {
    ++boundaryGroups;
  }
  const double reference = ReferenceQuality(this->Metric);
  double optimizedSum = 0;
  for (int s = 0; s < this->Compression; ++s)
  {
    // (The polish's sweeps follow in the same 0..1, see Polish.)
    if (this->Aborted(static_cast<double>(s) / (this->Compression + this->Settings.PolishSweeps)))
    {
      return false;
    }
    const double fraction = s < this->Settings.PartialSweeps ? this->Settings.PartialFraction : 1.0;
    for (size_t g = 0; g < boundaryGroups; ++g)
    {
      ++opt.Clock;
      ForGroup(this->Groups[g], opt, [&](vtkIdType i) {
        opt.MoveBoundaryNode(i, fraction);
        return false;
      });
    }
    const double worst = Worst(TetQualities(this->Mesh, this->Metric));
    if (worst == -Infinity)
    {
      error = "a tet inverted during compression (a bug: please report it with the input)";
      return false;
    }
    const double threshold = worst + this->Settings.SkipFraction * (reference - worst);
    vtkIdType optimized = 0;
    for (size_t k = 0; k < this->Groups.size(); ++k)
    {
      const auto& group = this->Groups[s % 2 == 0 ? k : this->Groups.size() - 1 - k];
      ++opt.Clock;
      optimized +=
        ForGroup(group, opt, [&](vtkIdType i) { return opt.Search(i, s, threshold, fraction >= 1); });
    }
    optimizedSum += static_cast<double>(optimized) / std::max<vtkIdType>(1, this->Mesh.NumberOfNodes());
    ++report.Sweeps;
  }
  report.MeanOptimizedFraction = report.Sweeps ? optimizedSum / report.Sweeps : 0;
  this->Moved = std::move(opt.Moved);
  this->Settled = std::move(opt.Settled);
  this->Clock = opt.Clock;
  return true;
}

//------------------------------------------------------------------------------
void Sweeps::SearchAround(NodeSearch& search, const std::vector<char>& mark,
  const std::vector<std::vector<vtkIdType>>& groups, int p, int sweep, double threshold) const
{
    std::vector<char> ring = mark;
    for (vtkIdType i = 0; i < this->Mesh.NumberOfNodes(); ++i)
    {
      if (mark[i])
      {
        for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(i); j != this->Mesh.NodeNodes.End(i); ++j)
        {
          ring[*j] = 1;
        }
      }
    }
    for (size_t k = 0; k < groups.size(); ++k)
    {
      std::vector<vtkIdType> members;
      for (vtkIdType i : groups[p % 2 == 0 ? k : groups.size() - 1 - k])
      {
        if (ring[i])
        {
          members.push_back(i);
        }
      }
      ++search.Clock;
      ForGroup(members, search, [&](vtkIdType i) {
        if (p == 0)
        {
          search.Settled[i] = -1;
        }
        search.Search(i, sweep, threshold, true, 2);
        return false;
      });
    }
}

//------------------------------------------------------------------------------
NodeSearch Sweeps::FreshSearch(const OptimizationSettings* settings) const
{
  NodeSearch search{ this->Mesh, this->Shape, settings ? *settings : this->Settings,
    this->PolishMetric, this->Tolerance,
    this->Slack, std::vector<int64_t>(this->Mesh.NumberOfNodes(), 0),
    std::vector<int64_t>(this->Mesh.NumberOfNodes(), -1) };
  search.Clock = 1;
  return search;
}

//------------------------------------------------------------------------------
bool Sweeps::Polish(
  NodeSearch& polish, const std::vector<std::vector<vtkIdType>>& groups)
{
  // Progress goes on from the sweeps'; the mend's rounds follow near 1.
  const double total = this->Compression + this->Settings.PolishSweeps;
  const double polishReference = ReferenceQuality(this->PolishMetric);
  for (int p = 0; p < this->Settings.PolishSweeps; ++p)
  {
    if (this->Aborted((this->Compression + p) / total))
    {
      return false;
    }
    // The tets below PolishQuality, or the worst quarter of the range up to
    // the lattice tet's quality.
    double threshold = this->Settings.PolishQuality;
    if (threshold <= 0)
    {
      const double worst = Worst(TetQualities(this->Mesh, this->PolishMetric));
      threshold = worst + 0.25 * (polishReference - worst);
    }
    const std::vector<double> floors = this->StartFloors();
    std::vector<char> mark(this->Mesh.NumberOfNodes(), 0);
    for (vtkIdType c : BadTets(this->Mesh, this->PolishMetric, threshold, &floors))
    {
      for (vtkIdType v : this->Mesh.Tets[c])
      {
        mark[v] = 1;
      }
    }
    this->SearchAround(polish, mark, groups, p, this->Compression + p);
  }
  return true;
}

//------------------------------------------------------------------------------
bool Sweeps::Mend(CompressionReport& report, double from, double to)
{
  if (this->Settings.MendQuality <= 0)
  {
    return true;
  }
  const ShapeDistance distance = [this](const double* x) { return this->Shape.Distance(x); };
  // How far the boundary strays from the shape now, once: no change of any
  // round may make it stray farther.
  const double maxDeviation = WorstDeviation(this->Mesh, distance, this->Slack);
  // MendRounds of collapses and flips, then as many again that may also
  // split edges: a split's search costs many times the others', and where
  // it is needed the others have nothing to offer, so it waits until they
  // are done (in the same rounds, a change nearby took its place nine times
  // in ten on the dragon).
  const int rounds = 2 * this->Settings.MendRounds;
  std::vector<char> changed; // per node, since the last round (empty: all)
  for (int r = 0; r < rounds; ++r)
  {
    if (this->Aborted(from + (to - from) * r / rounds))
    {
      return false;
    }
    const bool split = r >= this->Settings.MendRounds;
    const std::vector<double> floors = this->StartFloors();
    const bool all = r == 0 || r == this->Settings.MendRounds; // every bad tet is tried anew
    const MendReport mended = MendBadTets(this->Mesh, this->Settings.MendQuality,
      this->PolishMetric, distance, maxDeviation, all ? nullptr : &changed, &floors, split);
    if (mended.Collapses + mended.Flips + mended.Splits == 0)
    {
      if (split)
      {
        break;
      }
      r = this->Settings.MendRounds - 1; // on to the split rounds
      continue;
    }
    if (!this->Mended.empty())
    {
      for (vtkIdType v : mended.Touched)
      {
        this->Mended[this->Mesh.InputNode[v]] = 1;
      }
    }
    report.CollapsedEdges += mended.Collapses;
    report.Flips += mended.Flips;
    report.SplitEdges += mended.Splits;
    // The rest of the mesh was polished already: only the new tets' nodes
    // and those of their neighbours still in a bad tet are searched again.
    NodeSearch again = this->FreshSearch();
    std::vector<char> mark(this->Mesh.NumberOfNodes(), 0);
    for (vtkIdType v : mended.Touched)
    {
      mark[v] = 1;
    }
    const auto groups = this->Mesh.SweepGroups();
    for (int p = 0; p < this->Settings.PolishSweeps; ++p)
    {
      this->SearchAround(again, mark, groups, p, this->Compression + p, this->Settings.MendQuality);
    }
    // What the next round tries: the tets near a change or a move (a tet's
    // best change depends on the tets around its nodes), and those a change
    // kept from theirs.
    std::vector<char> moved = mark;
    for (vtkIdType v = 0; v < this->Mesh.NumberOfNodes(); ++v)
    {
      moved[v] |= again.Moved[v] > 0;
    }
    changed = moved;
    for (vtkIdType v = 0; v < this->Mesh.NumberOfNodes(); ++v)
    {
      for (const vtkIdType* j = this->Mesh.NodeNodes.Begin(v);
           moved[v] && j != this->Mesh.NodeNodes.End(v); ++j)
      {
        changed[*j] = 1;
      }
    }
    for (vtkIdType v : mended.Waiting)
    {
      changed[v] = 1;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool Sweeps::Relaxes(double band) const
{
  // A true surface is fitted exactly; a level set's zero is itself only as
  // exact as its voxels (about half a finest edge at the default resolution).
  return band > 0 && this->Settings.MendQuality > 0 && !this->Shape.Surface() &&
    this->Mesh.Material.empty();
}

//------------------------------------------------------------------------------
bool Sweeps::Relax(double band, double to)
{
  if (!this->Relaxes(band))
  {
    return true;
  }
  // First the boundary stands off by up to `band`: a node the fit left
  // farther off (a part thinner or sharper than the lattice) is pulled back
  // to the band by any move, so in effect pinned where it is. Then, from
  // there, such a node may keep its distance but not go farther, so its tets
  // improve too. That second pass raises the plain minimum of each node's
  // tets, not the soft one (free to move that far, a node could trade its
  // worst tet for the others'), so the worst tet never gets worse than the
  // first pass left it.
  this->Band = band;
  const auto groups = this->Mesh.SweepGroups();
  OptimizationSettings plain = this->Settings;
  plain.SoftMinSharpness = 0;
  for (int pass = 0; pass < 2; ++pass)
  {
    NodeSearch relax = this->FreshSearch(pass == 0 ? nullptr : &plain);
    relax.Band.assign(this->Mesh.NumberOfNodes(), band);
    for (vtkIdType i = 0; pass == 1 && i < this->Mesh.NumberOfNodes(); ++i)
    {
      if (this->Mesh.Boundary[i])
      {
        relax.Band[i] = std::max(band, std::abs(this->Shape.Level(i, this->Mesh.X[i].data())));
      }
    }
    for (int p = 0; p < this->Settings.PolishSweeps; ++p)
    {
      const std::vector<double> floors = this->StartFloors();
      const std::vector<vtkIdType> bad =
        BadTets(this->Mesh, this->PolishMetric, this->Settings.MendQuality, &floors);
      if (bad.empty())
      {
        break;
      }
      std::vector<char> mark(this->Mesh.NumberOfNodes(), 0);
      for (vtkIdType c : bad)
      {
        for (vtkIdType v : this->Mesh.Tets[c])
        {
          mark[v] = 1;
        }
      }
      this->SearchAround(relax, mark, groups, p, 1000 * (pass + 1) + p);
    }
  }
  return !this->Aborted(to);
}

//------------------------------------------------------------------------------
bool Sweeps::MendAndRelax(CompressionReport& report, double band)
{
  // The nodes the relax frees from the shape leave the mend collapses and
  // flips that the fit ruled out (a tet the boundary pinned can lose its
  // short edge), and those leave the relax room again. On a random soup
  // whose boundary the fit held up to 3.4 finest edges off (fuzz seed 146),
  // each turn raised the worst shape quality (0.05, 0.31, 0.37, 0.39 after
  // the first mend round of each) and the worst tets went from 22.2-126.0
  // degrees and aspect 4.24 to 29.9-118.9 and 3.12 in four turns. Where
  // the relax does not apply, the mend's rounds have already done what
  // they can: one turn. The turns share the last 1% of the progress, in
  // order.
  const int rounds = this->Relaxes(band) ? std::max(1, this->Settings.MendRounds) : 1;
  double worst = -Infinity;
  for (int r = 0; r < rounds; ++r)
  {
    const double from = 0.99 + 0.01 * r / rounds, to = 0.99 + 0.01 * (r + 1) / rounds;
    if (!this->Mend(report, from, from + 0.9 * (to - from)) || !this->Relax(band, to))
    {
      return false;
    }
    if (rounds > 1)
    {
      const double now = Worst(TetQualities(this->Mesh, this->PolishMetric));
      if (!Better(now, worst))
      {
        break;
      }
      worst = now;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool Sweeps::Finish(NodeSearch& polish, const std::vector<std::vector<vtkIdType>>& groups,
  double finestEdge, CompressionReport& report, std::string& error)
{
  if (!this->Polish(polish, groups) ||
    !this->MendAndRelax(report, this->Settings.RelaxDistance * finestEdge))
  {
    error = "compression aborted";
    return false;
  }
  this->Shape.MeasureFit(this->Mesh, this->Slack, report);
  report.RelaxBand = this->Band;
  report.WorstQuality = Worst(TetQualities(this->Mesh, this->Metric));
  if (this->Report)
  {
    this->Report(1.0);
  }
  return true;
}

//------------------------------------------------------------------------------
bool OptimizeCompression(CompressionMesh& mesh, const TargetShape& shape,
  const OptimizationSettings& settings, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, std::string& error)
{
  report = CompressionReport();
  Sweeps run(
    mesh, shape, settings, fitTolerance, progress, settings.PartialSweeps + settings.FullSweeps);
  run.StartQuality = TetQualities(mesh, run.PolishMetric);
  run.Mended.assign(mesh.X.size(), 0);
  if (!run.Compress(report, error))
  {
    error = error.empty() ? "compression aborted" : error;
    return false;
  }
  NodeSearch polish{ mesh, shape, settings, run.PolishMetric, run.Tolerance, fitTolerance,
    std::move(run.Moved), std::move(run.Settled) };
  polish.Clock = run.Clock;
  return run.Finish(polish, run.Groups, finestEdge, report, error);
}

//------------------------------------------------------------------------------
bool PolishCompressedMesh(CompressionMesh& mesh, const TargetShape& shape,
  const OptimizationSettings& settings, double fitTolerance, double finestEdge,
  const Progress& progress, CompressionReport& report, std::string& error)
{
  Sweeps run(mesh, shape, settings, fitTolerance, progress, 0);
  NodeSearch polish = run.FreshSearch();
  return run.Finish(polish, mesh.SweepGroups(), finestEdge, report, error);
}
}
