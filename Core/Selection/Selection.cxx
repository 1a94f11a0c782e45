// SPDX-License-Identifier: BSD-3-Clause
#include "Selection/Selection.h"

#include "Common/Geometry.h"
#include "Lattice/LatticeMesh.h"
#include "LevelSet/LevelSetGrid.h"
#include "LevelSet/MaterialLevelSets.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <unordered_set>

namespace crystalmesh
{
namespace
{
Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

// The selection's state between passes: the hierarchy's tets as a mesh, phi
// at its nodes, and the nodes the repair has enveloped (by lattice key).
struct Selector
{
  RedGreenHierarchy& Hierarchy;
  LatticeFrame& Frame;
  const LevelSetGrid& LevelSet;
  const SelectionSettings& Settings;
  const MaterialLevelSets* Materials;
  std::vector<uint8_t> Masks;
  std::vector<EmittedTet> Emitted;
  std::vector<Tet> Tets;
  std::vector<uint64_t> Keys;
  std::vector<double> Phi;
  std::unordered_set<uint64_t> Added;
  // The kept tets of the last pass, their index in Emitted, and their topology.
  std::vector<Tet> Kept;
  std::vector<size_t> KeptFrom;
  Topology Last;
  // With several materials, each kept tet's (KeptMaterial) and the partition's report.
  std::vector<int> KeptMaterial;
  MaterialPartitionReport MaterialReport;

  // The conforming tets of the hierarchy, numbered, with phi at their nodes.
  // The pass's meshes go before the hierarchy changes: a pass holds one, not two.
  void ReleasePass()
  {
    std::vector<EmittedTet>().swap(this->Emitted);
    std::vector<Tet>().swap(this->Tets);
    std::vector<Tet>().swap(this->Kept);
    std::vector<size_t>().swap(this->KeptFrom);
    std::vector<double>().swap(this->Phi);
  }

  void Rebuild()
  {
    this->ReleasePass();
    this->Hierarchy.Canonicalize();
    this->Hierarchy.Close(this->Masks);
    this->Emit();
  }

  // The pass's mesh from the hierarchy and the closure's masks as they are.
  void Emit()
  {
    this->Emitted = this->Hierarchy.Emit(this->Masks);
    LatticeMesh mesh(this->Emitted);
    this->Phi = mesh.SamplePhi(this->Frame, this->LevelSet);
    this->Tets = std::move(mesh.Tets);
    this->Keys = std::move(mesh.Keys);
  }

  // Whether one more bisection fits the lattice keys: each doubles the
  // integer coordinates.
  bool CanBisect() const
  {
    return this->Hierarchy.LargestCoordinate() < (1 << (RedGreenHierarchy::KeyBits - 1));
  }

  // What a pass's selection and partition follow from: the hierarchy (with
  // its frame), the closure's masks and the nodes the repair enveloped.
  // Replay makes them again, in the same order (closure can leave the
  // leaves out of canonical order, so it must not rebuild).
  struct Saved
  {
    RedGreenHierarchy Hierarchy;
    LatticeFrame Frame;
    std::vector<uint8_t> Masks;
    std::unordered_set<uint64_t> Added;
  };
  std::unique_ptr<Saved> Save() const
  {
    return std::unique_ptr<Saved>(
      new Saved{ this->Hierarchy, this->Frame, this->Masks, this->Added });
  }
  void Replay(Saved& saved)
  {
    this->ReleasePass();
    this->Hierarchy = std::move(saved.Hierarchy);
    this->Frame = saved.Frame;
    this->Masks = std::move(saved.Masks);
    this->Added = std::move(saved.Added);
    this->Emit();
    this->Select();
    this->Last = AnalyzeTopology(static_cast<vtkIdType>(this->Keys.size()), this->Kept);
    this->Partition(this->Settings.MaxIterations);
  }

  // Keep the tets with an enveloped node: inside, every incident edge at
  // least EnvelopeFraction inside, or enveloped by the repair.
  void Select()
  {
    const size_t numPoints = this->Keys.size();
    std::vector<char> enveloped(numPoints);
    for (size_t v = 0; v < numPoints; ++v)
    {
      enveloped[v] = this->Phi[v] < 0;
    }
    const double fraction = this->Settings.EnvelopeFraction;
    for (const Tet& t : this->Tets)
    {
      for (const auto& e : TetEdges)
      {
        const vtkIdType a = t[e[0]], b = t[e[1]];
        const double pa = this->Phi[a], pb = this->Phi[b];
        if (pa < 0 && pb >= 0 && pa / (pa - pb) < fraction)
        {
          enveloped[a] = 0;
        }
        if (pb < 0 && pa >= 0 && pb / (pb - pa) < fraction)
        {
          enveloped[b] = 0;
        }
      }
    }
    for (size_t v = 0; v < numPoints; ++v)
    {
      if (this->Added.count(this->Keys[v]))
      {
        enveloped[v] = 1;
      }
    }
    this->Kept.clear();
    this->KeptFrom.clear();
    for (size_t c = 0; c < this->Tets.size(); ++c)
    {
      const Tet& t = this->Tets[c];
      if (enveloped[t[0]] || enveloped[t[1]] || enveloped[t[2]] || enveloped[t[3]])
      {
        this->Kept.push_back(t);
        this->KeptFrom.push_back(c);
      }
    }
  }

  // Bisect the bad interior edges and every kept edge at a non-manifold node
  // through the hierarchy; returns how many edges.
  size_t Bisect(const Topology& topo)
  {
    std::vector<char> badNode(this->Keys.size(), 0);
    for (vtkIdType v : topo.NonManifold)
    {
      badNode[v] = 1;
    }
    // Edge -> a kept tet holding it, for just the edges to bisect.
    const std::set<Edge> bad(topo.BadEdges.begin(), topo.BadEdges.end());
    std::map<Edge, size_t> toBisect;
    for (size_t k = 0; k < this->Kept.size(); ++k)
    {
      for (const auto& e : TetEdges)
      {
        const Edge edge = MakeEdge(this->Kept[k][e[0]], this->Kept[k][e[1]]);
        if (badNode[edge.first] || badNode[edge.second] || bad.count(edge))
        {
          toBisect.emplace(edge, k);
        }
      }
    }
    // Finer points need one more level of integer resolution.
    this->Hierarchy.RefineUnits(1);
    this->Frame.Unit *= 0.5;
    std::unordered_set<uint64_t> scaledAdded;
    for (uint64_t k : this->Added)
    {
      const auto p = RedGreenHierarchy::Unkey(k);
      scaledAdded.insert(RedGreenHierarchy::Key({ 2 * p[0], 2 * p[1], 2 * p[2] }));
    }
    this->Added.swap(scaledAdded);
    std::vector<char> split(this->Hierarchy.Leaves.size(), 0);
    for (const auto& b : toBisect)
    {
      auto p = RedGreenHierarchy::Unkey(this->Keys[b.first.first]);
      auto q = RedGreenHierarchy::Unkey(this->Keys[b.first.second]);
      for (auto* x : { &p, &q })
      {
        for (auto& c : *x)
        {
          c *= 2;
        }
      }
      const int64_t leaf = this->Emitted[this->KeptFrom[b.second]].Leaf;
      const auto& corners = this->Hierarchy.Leaves[leaf].V;
      const bool leafEdge = std::find(corners.begin(), corners.end(), p) != corners.end() &&
        std::find(corners.begin(), corners.end(), q) != corners.end();
      if (leafEdge)
      {
        this->Hierarchy.Forced.insert(RedGreenHierarchy::Key(RedGreenHierarchy::Midpoint(p, q)));
      }
      else
      {
        split[leaf] = 1; // an edge inside a green family: refine its red parent
      }
    }
    const size_t bisected = toBisect.size();
    toBisect.clear();
    this->ReleasePass();
    this->Hierarchy.SplitLeaves(split);
    this->Rebuild();
    return bisected;
  }

  // Envelop the remaining problem nodes (and, if asked, the degree-three
  // ones); returns how many are new.
  size_t AddNodes(const Topology& topo)
  {
    const size_t before = this->Added.size();
    auto addNode = [&](vtkIdType v) { this->Added.insert(this->Keys[v]); };
    if (this->Settings.AddProblemNodes)
    {
      for (vtkIdType v : topo.NonManifold)
      {
        addNode(v);
      }
      for (const Edge& e : topo.BadEdges)
      {
        // The deeper end; on a tie (two nodes beside a flat face), the
        // first, whatever rounding (and so the scale) says.
        const double pa = this->Phi[e.first], pb = this->Phi[e.second];
        const bool tie = std::abs(pa - pb) <= 1e-12 * this->Frame.CoarseCellSize;
        addNode(tie ? std::min(e.first, e.second) : pa < pb ? e.first : e.second);
      }
    }
    if (this->Settings.AddDegreeThreeNodes)
    {
      for (vtkIdType v : topo.DegreeThree)
      {
        addNode(v);
      }
    }
    return this->Added.size() - before;
  }

  // Share the kept tets out among the materials; `rounds` of node repairs.
  void Partition(int rounds)
  {
    std::vector<Point> points(this->Keys.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(points.size()), [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType v = b; v < e; ++v)
      {
        this->Frame.Position(RedGreenHierarchy::Unkey(this->Keys[v]), points[v].data());
      }
    });
    this->KeptMaterial = PartitionMaterials(points, this->Kept, *this->Materials,
      this->Settings.EnvelopeFraction, rounds, this->MaterialReport);
  }

  // Select, bisect and add nodes until the topology holds or nothing is left
  // to try; then, with several materials, share the tets out, bisecting
  // where they straddle an interface. Counts the passes, bisected edges and
  // added nodes in `report`.
  bool Run(const Progress& progress, SelectionReport& report, std::string& error)
  {
    this->Rebuild();
    if (!this->SelectBody(progress, report, error))
    {
      return false;
    }
    // The first pass bisects where the lattice straddles an interface, the
    // next ones what the repair could not mend, until no fault is left,
    // MaxIterations passes have run or the keys have no room for another
    // bisection; then the pass with the fewest faults stays. The faults do
    // not fall steadily: on random phantoms (scripts/random_phantoms.py) they
    // went 11, 8, 9, 10, 10, 17, 4, 0 over the passes (seed 17) and 15, 9,
    // 7, 9, 7, 2, 1, 0 (seed 29), so stopping after two passes without fewer
    // faults (as to stop 44) left faults that later passes mend; and where
    // they never reach 0, the last pass need not be the best.
    std::unique_ptr<Saved> best;
    size_t fewest = std::numeric_limits<size_t>::max();
    for (int pass = 0; this->Materials; ++pass)
    {
      this->Partition(pass == 0 ? 0 : this->Settings.MaxIterations);
      const Topology problems = this->MaterialReport.Problems(pass == 0);
      const size_t faults = problems.BadEdges.size() + problems.NonManifold.size();
      const bool last = pass > 0 &&
        (faults == 0 || pass >= this->Settings.MaxIterations || !this->CanBisect());
      if (pass > 0 && faults < fewest)
      {
        fewest = faults;
        best = last ? nullptr : this->Save();
      }
      if (last)
      {
        break;
      }
      if (faults > 0)
      {
        report.EdgesBisected += this->Bisect(problems);
        if (!this->SelectBody(progress, report, error))
        {
          return false;
        }
      }
    }
    if (best)
    {
      this->Replay(*best);
    }
    return true;
  }

  // The body's selection: select, bisect and add nodes until its topology holds.
  bool SelectBody(const Progress& progress, SelectionReport& report, std::string& error)
  {
    // MaxIterations bounds each call's passes; with several materials the
    // partition's passes call again, and the count in `report` (and the
    // progress, capped) runs on.
    int bisections = 0;
    for (int pass = 0;; ++pass, ++report.Passes)
    {
      if (progress &&
        progress(std::min(0.9, 0.9 * report.Passes / this->Settings.MaxIterations)))
      {
        error = "selection aborted";
        return false;
      }
      this->Select();
      if (this->Kept.empty())
      {
        error = "no node is enveloped (inside the shape with every edge at least " +
          std::to_string(this->Settings.EnvelopeFraction) +
          " inside): the lattice is too coarse for the shape. Raise the number of cells "
          "(NumberOfCells) or the refinement levels (MaxLevel)";
        return false;
      }
      this->Last = AnalyzeTopology(static_cast<vtkIdType>(this->Keys.size()), this->Kept);
      const Topology& topo = this->Last;
      const bool degreeThree = this->Settings.AddDegreeThreeNodes && !topo.DegreeThree.empty();
      if ((topo.Holds() && !degreeThree) || pass + 1 >= this->Settings.MaxIterations)
      {
        break;
      }
      if (!topo.Holds() && bisections < this->Settings.BisectionPasses && this->CanBisect())
      {
        report.EdgesBisected += this->Bisect(topo);
        ++bisections;
        continue;
      }
      const size_t added = this->AddNodes(topo);
      report.NodesAdded += added;
      if (added == 0)
      {
        break; // nothing left to try
      }
    }
    ++report.Passes;
    return true;
  }
};
}

//------------------------------------------------------------------------------
bool SelectEnvelopedTets(RedGreenHierarchy& hierarchy, LatticeFrame& frame,
  const LevelSetGrid& levelSet, const SelectionSettings& settings, const Progress& progress,
  std::vector<EmittedTet>& kept, SelectionReport& report, std::string& error,
  const MaterialLevelSets* materials)
{
  report = SelectionReport();
  Selector s{ hierarchy, frame, levelSet, settings, materials && !materials->Empty() ? materials : nullptr,
    {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {} };
  if (!s.Run(progress, report, error))
  {
    return false;
  }
  // The kept tets, compacted in place (KeptFrom increases), not copied: this
  // was the selection's memory peak. The pass's own mesh goes first.
  std::vector<Tet>().swap(s.Tets);
  std::vector<double>().swap(s.Phi);
  for (size_t k = 0; k < s.KeptFrom.size(); ++k)
  {
    s.Emitted[k] = s.Emitted[s.KeptFrom[k]];
  }
  s.Emitted.resize(s.KeptFrom.size());
  kept.swap(s.Emitted);
  // The last pass's topology, in the kept tets' own numbering (LatticeMesh
  // numbers nodes in key order, so the kept nodes keep their order and every
  // list stays sorted).
  std::vector<vtkIdType> newId(s.Keys.size(), -1);
  for (const Tet& t : s.Kept)
  {
    for (vtkIdType v : t)
    {
      newId[v] = 0;
    }
  }
  vtkIdType used = 0;
  for (vtkIdType& id : newId)
  {
    id = id == 0 ? used++ : -1;
  }
  Topology& last = s.Last;
  Topology& final = report.Final;
  final.Boundary.assign(used, 0);
  for (size_t v = 0; v < newId.size(); ++v)
  {
    if (newId[v] >= 0)
    {
      final.Boundary[newId[v]] = last.Boundary[v];
    }
  }
  for (vtkIdType v : last.NonManifold)
  {
    final.NonManifold.push_back(newId[v]);
  }
  for (const Edge& e : last.BadEdges)
  {
    final.BadEdges.emplace_back(newId[e.first], newId[e.second]);
  }
  for (vtkIdType v : last.DegreeThree)
  {
    final.DegreeThree.push_back(newId[v]);
  }
  final.FourBoundary = last.FourBoundary;
  report.Material = std::move(s.KeptMaterial);
  report.Materials = std::move(s.MaterialReport);
  return true;
}
}
