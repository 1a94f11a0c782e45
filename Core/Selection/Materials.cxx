// SPDX-License-Identifier: BSD-3-Clause
#include "Selection/Materials.h"

#include "Common/Adjacency.h"
#include "Common/Threads.h"
#include "LevelSet/MaterialLevelSets.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <map>
#include <limits>

namespace crystalmesh
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// Tet t's longest edge, as an index into TetEdges (the first of equals).
int LongestEdge(const std::vector<Point>& points, const Tet& t)
{
  int longest = 0;
  double best = -1;
  for (int k = 0; k < 6; ++k)
  {
    const double l = Distance2(points[t[TetEdges[k][0]]].data(), points[t[TetEdges[k][1]]].data());
    if (l > best)
    {
      best = l;
      longest = k;
    }
  }
  return longest;
}

// The partition's state: phi of every material at every node, the node
// graph, and which material (if any) envelopes each node.
struct Partition
{
  vtkIdType N = 0;
  int M = 0;
  const std::vector<Tet>& Tets;
  std::vector<double> Phi;            // Phi[m * N + v]
  std::vector<int> Label;             // the winner at each node
  Adjacency Neighbours;               // each node's neighbours
  std::vector<int> Owner;             // enveloping material, or -1
  std::vector<char> OnBody;           // on the body's (the union's) boundary
  MaterialPartitionReport& Report;

  Partition(const std::vector<Tet>& tets, MaterialPartitionReport& report)
    : Tets(tets)
    , Report(report)
  {
  }

  double PhiOf(int m, vtkIdType v) const { return this->Phi[m * this->N + v]; }

  // How deep v is in material m: how much smaller its phi is than the best
  // other material's (positive inside m).
  double Depth(vtkIdType v, int m) const
  {
    double other = Infinity;
    for (int k = 0; k < this->M; ++k)
    {
      if (k != m)
      {
        other = std::min(other, this->PhiOf(k, v));
      }
    }
    return this->M > 1 ? other - this->PhiOf(m, v) : -this->PhiOf(m, v);
  }

  void BuildGraph()
  {
    std::vector<Edge> edges;
    edges.reserve(6 * this->Tets.size());
    for (const Tet& t : this->Tets)
    {
      for (const auto& e : TetEdges)
      {
        const vtkIdType a = t[e[0]], b = t[e[1]];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    ParallelSort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    FillAdjacency(this->Neighbours, this->N, [&edges](auto emit) {
      for (const Edge& e : edges)
      {
        emit(e.first, e.second);
        emit(e.second, e.first);
      }
    });
  }

  // The paper's rule with phi_a - phi_b on each edge to another material's node.
  bool Enveloped(vtkIdType v, double fraction) const
  {
    if (this->OnBody[v])
    {
      return false;
    }
    const int a = this->Label[v];
    for (vtkIdType k = this->Neighbours.Start[v]; k < this->Neighbours.Start[v + 1]; ++k)
    {
      const vtkIdType w = this->Neighbours.Items[k];
      const int b = this->Label[w];
      if (b == a)
      {
        continue;
      }
      const double pv = this->PhiOf(a, v) - this->PhiOf(b, v); // <= 0: a wins at v
      const double pw = this->PhiOf(a, w) - this->PhiOf(b, w); // >= 0: b wins at w
      const double t = pw > pv ? -pv / (pw - pv) : 0.0;
      if (t < fraction)
      {
        return false;
      }
    }
    return true;
  }

  // Whether v can be enveloped by m without two materials in one tet.
  bool Compatible(vtkIdType v, int m) const
  {
    for (vtkIdType k = this->Neighbours.Start[v]; k < this->Neighbours.Start[v + 1]; ++k)
    {
      const int o = this->Owner[this->Neighbours.Items[k]];
      if (o >= 0 && o != m)
      {
        return false;
      }
    }
    return true;
  }

  // Each tet's material: that of its enveloped nodes; a tet with none
  // envelopes its deepest node no other material holds first, and failing
  // that takes the winner at its centroid.
  std::vector<int> Assign()
  {
    std::vector<int> material(this->Tets.size(), -1);
    for (size_t c = 0; c < this->Tets.size(); ++c)
    {
      const Tet& t = this->Tets[c];
      for (vtkIdType v : t)
      {
        if (this->Owner[v] >= 0)
        {
          material[c] = this->Owner[v];
          break;
        }
      }
      if (material[c] >= 0)
      {
        continue;
      }
      vtkIdType best = -1;
      double deepest = -Infinity;
      for (vtkIdType v : t)
      {
        const double d = this->Depth(v, this->Label[v]);
        if (!this->OnBody[v] && d > deepest && this->Compatible(v, this->Label[v]))
        {
          best = v;
          deepest = d;
        }
      }
      if (best >= 0)
      {
        this->Owner[best] = this->Label[best];
        ++this->Report.NodesEnveloped;
        material[c] = this->Label[best];
        continue;
      }
      // The winner at the centroid (the mean of the nodes' phi).
      double lowest = Infinity;
      for (int m = 0; m < this->M; ++m)
      {
        double sum = 0;
        for (vtkIdType v : t)
        {
          sum += this->PhiOf(m, v);
        }
        if (sum < lowest)
        {
          lowest = sum;
          material[c] = m;
        }
      }
    }
    // A tet given a material before a later tet's node was enveloped keeps
    // the rule: each takes its enveloped nodes' material.
    for (size_t c = 0; c < this->Tets.size(); ++c)
    {
      for (vtkIdType v : this->Tets[c])
      {
        if (this->Owner[v] >= 0)
        {
          material[c] = this->Owner[v];
          break;
        }
      }
    }
    return material;
  }
};

// The repair: a local search on the tets' materials. A fault, by the patch
// rule, is a tet with four nodes on one patch of its material's boundary, an
// interior edge of a material joining two nodes of one patch, a node where a
// material's boundary is not manifold, or a tet with a face on one junction
// curve or an edge on one junction point (see Junctions). A move gives a few tets another material (one tet, the
// tets around a node, or those around an edge); it is kept only when it
// lowers the number of faults near it, so the search ends.
struct Repair
{
  const std::vector<Tet>& Tets;
  std::vector<int>& Material;
  const std::vector<char>& OnBody;
  vtkIdType N;
  Adjacency NodeTets;                  // each node's tets
  int M;
  std::vector<uint64_t> Present;       // node -> its materials, as bits
  std::vector<uint64_t> Patches;       // node, material -> the patches there, as bits
  std::vector<uint64_t> Broken;        // node -> the materials not manifold there
  // A face (v, A, B) at node v, A < B, of tet Tet (Update's and Scan's).
  struct FaceAt
  {
    vtkIdType A, B, Tet;
    bool operator<(const FaceAt& o) const
    {
      return A != o.A ? A < o.A : B != o.B ? B < o.B : Tet < o.Tet;
    }
    bool SameFace(const FaceAt& o) const { return A == o.A && B == o.B; }
  };
  std::vector<FaceAt> Faces;
  std::vector<int64_t> Touched; // node -> Clock of the last kept move near it (Touch)
  int64_t Clock = 0;            // kept moves so far in this Passes
  // Faults' scratch: stamps by tet and node, so each is visited once.
  mutable std::vector<int64_t> TetMark, NodeMark, Seen;
  mutable int64_t Stamp = 0, SeenStamp = 0;
  std::vector<std::pair<vtkIdType, vtkIdType>> Link; // (Scan's)
  const Partition& Where;              // the materials' phi, for the misfit of a move
  const std::vector<Point>& Points;    // for the reach of a move
  bool Limited = false;                // only moves within reach (WithinReach)

  Repair(const Partition& partition, const std::vector<Point>& points, std::vector<int>& material)
    : Tets(partition.Tets)
    , Material(material)
    , OnBody(partition.OnBody)
    , N(partition.N)
    , M(partition.M)
    , Where(partition)
    , Points(points)
  {
    const std::vector<Tet>& tets = this->Tets;
    FillAdjacency(this->NodeTets, this->N, [&tets](auto emit) {
      for (size_t c = 0; c < tets.size(); ++c)
      {
        for (vtkIdType v : tets[c])
        {
          emit(v, static_cast<vtkIdType>(c));
        }
      }
    });
    this->TetMark.assign(this->Tets.size(), 0);
    this->NodeMark.assign(this->N, 0);
    this->Seen.assign(this->N, 0);
    this->Present.assign(this->N, 0);
    this->Patches.assign(static_cast<size_t>(this->N) * this->M, 0);
    this->Broken.assign(this->N, 0);
    for (vtkIdType v = 0; v < this->N; ++v)
    {
      this->Update(v);
    }
  }

  static uint64_t Bit(int m) { return uint64_t(1) << m; }
  static constexpr int Outside = OutsideRegion; // the patch bit of the body's boundary

  // Node v's materials; for each, the patches of its boundary at v (the
  // material, or Outside, across each boundary triangle) and whether those
  // triangles' link around v is one cycle.
  void Update(vtkIdType v)
  {
    uint64_t bits = 0;
    for (vtkIdType k = this->NodeTets.Start[v]; k < this->NodeTets.Start[v + 1]; ++k)
    {
      bits |= Bit(this->Material[this->NodeTets.Items[k]]);
    }
    this->Present[v] = bits;
    this->Broken[v] = 0;
    // The faces at v, each with its tet, sorted: the two tets of a face are
    // neighbours in the list (a repair move updates every node of the tets
    // it changes, for every trial: searching v's tets for each face's other
    // tet took a quarter of a selection's time).
    std::vector<FaceAt>& faces = this->Faces;
    faces.clear();
    for (vtkIdType k = this->NodeTets.Start[v]; k < this->NodeTets.Start[v + 1]; ++k)
    {
      const vtkIdType c = this->NodeTets.Items[k];
      vtkIdType others[3];
      int n = 0;
      for (vtkIdType u : this->Tets[c])
      {
        if (u != v)
        {
          others[n++] = u;
        }
      }
      for (int f = 0; f < 3; ++f)
      {
        const vtkIdType a = others[f], b = others[(f + 1) % 3];
        faces.push_back({ std::min(a, b), std::max(a, b), c });
      }
    }
    std::sort(faces.begin(), faces.end());
    for (int m = 0; m < this->M; ++m)
    {
      this->Patches[v * this->M + m] = (bits & Bit(m)) ? this->Scan(v, m) : 0;
    }
  }

  // Material m's patches at v from Update's faces; marks v Broken for m
  // when its boundary triangles there are not one cycle.
  uint64_t Scan(vtkIdType v, int m)
  {
    uint64_t patches = 0;
    std::vector<std::pair<vtkIdType, vtkIdType>>& link = this->Link;
    link.clear();
    const std::vector<FaceAt>& faces = this->Faces;
    for (size_t i = 0; i < faces.size(); ++i)
    {
      const FaceAt& f = faces[i];
      if (this->Material[f.Tet] != m)
      {
        continue;
      }
      int across = Outside;
      if (i > 0 && faces[i - 1].SameFace(f))
      {
        across = this->Material[faces[i - 1].Tet];
      }
      else if (i + 1 < faces.size() && faces[i + 1].SameFace(f))
      {
        across = this->Material[faces[i + 1].Tet];
      }
      if (across != m)
      {
        patches |= Bit(across);
        link.emplace_back(f.A, f.B);
      }
    }
    if (!link.empty() && !OneCycle(link))
    {
      this->Broken[v] |= Bit(m);
    }
    return patches;
  }

  // Whether the edges `link` form one cycle.
  static bool OneCycle(const std::vector<std::pair<vtkIdType, vtkIdType>>& link)
  {
    std::vector<vtkIdType> ends;
    for (const auto& e : link)
    {
      ends.push_back(e.first);
      ends.push_back(e.second);
    }
    std::sort(ends.begin(), ends.end());
    for (size_t i = 0; i < ends.size(); i += 2)
    {
      if (ends[i] != ends[i + 1] || (i + 2 < ends.size() && ends[i + 2] == ends[i]))
      {
        return false;
      }
    }
    std::vector<char> used(link.size(), 0);
    vtkIdType current = link[0].second;
    used[0] = 1;
    size_t walked = 1;
    for (bool moved = true; moved;)
    {
      moved = false;
      for (size_t e = 0; e < link.size(); ++e)
      {
        if (!used[e] && (link[e].first == current || link[e].second == current))
        {
          current = link[e].first == current ? link[e].second : link[e].first;
          used[e] = 1;
          ++walked;
          moved = true;
          break;
        }
      }
    }
    return walked == link.size();
  }

  bool NonManifold(vtkIdType v, int m) const { return (this->Broken[v] >> m) & 1; }
  uint64_t PatchesOf(vtkIdType v, int m) const { return this->Patches[v * this->M + m]; }

  // A tet all of whose nodes lie on one patch of its material's boundary
  // (compression would flatten it onto that surface).
  bool FourBoundary(vtkIdType c) const
  {
    const Tet& t = this->Tets[c];
    const int m = this->Material[c];
    return (this->PatchesOf(t[0], m) & this->PatchesOf(t[1], m) & this->PatchesOf(t[2], m) &
             this->PatchesOf(t[3], m)) != 0;
  }

  // The material of edge (u, w) when it is a bad edge of it (inside one
  // material, both ends on one patch of its boundary), else -1.
  int BadEdge(vtkIdType u, vtkIdType w) const
  {
    if (this->OnBody[u] && this->OnBody[w])
    {
      return -1; // (the body's own selection has no interior edge joining its boundary nodes)
    }
    int m = -1;
    for (vtkIdType k = this->NodeTets.Start[u]; k < this->NodeTets.Start[u + 1]; ++k)
    {
      const Tet& t = this->Tets[this->NodeTets.Items[k]];
      if (std::count(t.begin(), t.end(), w))
      {
        const int tm = this->Material[this->NodeTets.Items[k]];
        if (m >= 0 && tm != m)
        {
          return -1;
        }
        m = tm;
      }
    }
    return m >= 0 && (this->PatchesOf(u, m) & this->PatchesOf(w, m)) ? m : -1;
  }

  // Node v's regions: its materials, and Outside on the body's boundary.
  uint64_t Regions(vtkIdType v) const
  {
    return this->Present[v] | (this->OnBody[v] ? Bit(Outside) : 0);
  }


  // Tet c's faults by the junction rule (JunctionFaults).
  int Junctions(vtkIdType c) const
  {
    const Tet& t = this->Tets[c];
    const uint64_t r[4] = { this->Regions(t[0]), this->Regions(t[1]), this->Regions(t[2]),
      this->Regions(t[3]) };
    return JunctionFaults(r);
  }

  // The faults that the materials of the tets at `nodes` decide.
  int Faults(const std::vector<vtkIdType>& nodes) const
  {
    // Each tet and each edge once, by stamps rather than sorted lists (a
    // trial counts faults twice, and sorting took a third of the repair).
    const int64_t set = ++this->Stamp;
    for (vtkIdType v : nodes)
    {
      this->NodeMark[v] = set; // (the edges to count touch one of `nodes`)
    }
    int faults = 0;
    for (vtkIdType v : nodes)
    {
      for (const vtkIdType* c = this->NodeTets.Begin(v); c != this->NodeTets.End(v); ++c)
      {
        if (this->TetMark[*c] != set)
        {
          this->TetMark[*c] = set;
          faults += (this->FourBoundary(*c) ? 1 : 0) + this->Junctions(*c);
        }
      }
    }
    for (vtkIdType v : nodes)
    {
      // v's edges, each once: to nodes outside `nodes`, and to those after v.
      const int64_t seen = ++this->SeenStamp;
      for (const vtkIdType* c = this->NodeTets.Begin(v); c != this->NodeTets.End(v); ++c)
      {
        for (vtkIdType w : this->Tets[*c])
        {
          if (w == v || this->Seen[w] == seen)
          {
            continue;
          }
          this->Seen[w] = seen;
          if (this->NodeMark[w] != set || w > v)
          {
            faults += this->BadEdge(std::min(v, w), std::max(v, w)) >= 0 ? 1 : 0;
          }
        }
      }
    }
    for (vtkIdType v : nodes)
    {
      for (uint64_t bits = this->Present[v]; bits; bits &= bits - 1)
      {
        int m = 0;
        while (!((bits >> m) & 1))
        {
          ++m;
        }
        faults += this->NonManifold(v, m) ? 1 : 0;
      }
    }
    return faults;
  }

  // A group of tets a Fix may move, with what does not depend on the
  // material it tries: their nodes (sorted) and the faults there now.
  struct Group
  {
    const std::vector<vtkIdType>& Tets;
    std::vector<vtkIdType> Nodes;
    int Faults = -1; // (counted at the first trial that changes a tet)
  };

  Group MakeGroup(const std::vector<vtkIdType>& tets) const
  {
    Group g{ tets, {} };
    for (vtkIdType c : tets)
    {
      g.Nodes.insert(g.Nodes.end(), this->Tets[c].begin(), this->Tets[c].end());
    }
    std::sort(g.Nodes.begin(), g.Nodes.end());
    g.Nodes.erase(std::unique(g.Nodes.begin(), g.Nodes.end()), g.Nodes.end());
    return g;
  }

  // How much giving the group's tets material m lowers the faults
  // (negative: raises them); the change is kept only when `keep` and it
  // lowers them. A trial undone restores its nodes' state as it was.
  int TryMove(Group& group, int m, bool keep)
  {
    const std::vector<vtkIdType>& tets = group.Tets;
    std::vector<int> before;
    bool change = false;
    for (vtkIdType c : tets)
    {
      before.push_back(this->Material[c]);
      change |= this->Material[c] != m;
    }
    if (!change)
    {
      return 0;
    }
    const std::vector<vtkIdType>& nodes = group.Nodes;
    if (group.Faults < 0)
    {
      group.Faults = this->Faults(nodes);
    }
    std::vector<uint64_t> saved;
    saved.reserve(nodes.size() * (2 + this->M));
    for (vtkIdType v : nodes)
    {
      saved.push_back(this->Present[v]);
      saved.push_back(this->Broken[v]);
      saved.insert(saved.end(), this->Patches.begin() + v * this->M,
        this->Patches.begin() + (v + 1) * this->M);
    }
    for (vtkIdType c : tets)
    {
      this->Material[c] = m;
    }
    for (vtkIdType v : nodes)
    {
      this->Update(v);
    }
    const int gain = group.Faults - this->Faults(nodes);
    if (keep && gain > 0)
    {
      this->Touch(nodes);
      group.Faults -= gain;
      return gain;
    }
    for (size_t k = 0; k < tets.size(); ++k)
    {
      this->Material[tets[k]] = before[k];
    }
    auto it = saved.begin();
    for (vtkIdType v : nodes)
    {
      this->Present[v] = *it++;
      this->Broken[v] = *it++;
      std::copy(it, it + this->M, this->Patches.begin() + v * this->M);
      it += this->M;
    }
    return gain;
  }

  // How much m's phi exceeds the winner's at node v (0 where m wins).
  double Excess(vtkIdType v, int m) const
  {
    return this->Where.PhiOf(m, v) - this->Where.PhiOf(this->Where.Label[v], v);
  }

  // How far tet c would sit outside material m: its nodes' Excess summed.
  double Misfit(vtkIdType c, int m) const
  {
    double sum = 0;
    for (vtkIdType v : this->Tets[c])
    {
      sum += this->Excess(v, m);
    }
    return sum;
  }

  // How much giving `tets` material m adds to their misfit.
  double MisfitChange(const std::vector<vtkIdType>& tets, int m) const
  {
    double change = 0;
    for (vtkIdType c : tets)
    {
      change += this->Misfit(c, m) - this->Misfit(c, this->Material[c]);
    }
    return change;
  }

  // Whether giving tet c material m keeps each node of c within reach of m:
  // its Excess at most c's longest edge, so m's interface is about
  // half an edge away at most, as far as compression can carry a node. (With
  // half an edge the limited moves leave the three balls' junction unmended
  // and the free ones carry it away again, as before.)
  bool WithinReach(vtkIdType c, int m) const
  {
    const Tet& t = this->Tets[c];
    const int* e = TetEdges[LongestEdge(this->Points, t)];
    const double bound = std::sqrt(Distance2(this->Points[t[e[0]]].data(), this->Points[t[e[1]]].data()));
    for (vtkIdType v : t)
    {
      if (this->Excess(v, m) > bound)
      {
        return false;
      }
    }
    return true;
  }

  bool WithinReach(const std::vector<vtkIdType>& tets, int m) const
  {
    for (vtkIdType c : tets)
    {
      if (this->Material[c] != m && !this->WithinReach(c, m))
      {
        return false;
      }
    }
    return true;
  }

  std::vector<vtkIdType> TetsAt(vtkIdType v) const
  {
    return std::vector<vtkIdType>(this->NodeTets.Begin(v), this->NodeTets.End(v));
  }

  // The best move among: each of `groups`, and each union of two of them,
  // to each material present at `nodes`; false when none lowers the faults.
  bool Fix(std::vector<std::vector<vtkIdType>> groups, const std::vector<vtkIdType>& nodes)
  {
    uint64_t bits = 0;
    for (vtkIdType v : nodes)
    {
      bits |= this->Present[v];
    }
    const size_t singles = groups.size();
    for (size_t a = 1; a < singles; ++a)
    {
      for (size_t b = a + 1; b < singles; ++b)
      {
        std::vector<vtkIdType> both = groups[a];
        both.insert(both.end(), groups[b].begin(), groups[b].end());
        std::sort(both.begin(), both.end());
        both.erase(std::unique(both.begin(), both.end()), both.end());
        groups.push_back(std::move(both));
      }
    }
    // Of the moves that lower the faults most, the one that moves tets least
    // into another material's ground, so the interfaces stay where phi puts
    // them (a purely topological choice can carry a junction cells away).
    int bestGain = 0, bestMaterial = -1;
    double bestMisfit = Infinity;
    size_t bestGroup = 0;
    std::vector<Group> made;
    for (const auto& tets : groups)
    {
      made.push_back(this->MakeGroup(tets));
    }
    for (size_t g = 0; g < groups.size(); ++g)
    {
      for (int m = 0; m < this->M; ++m)
      {
        if (((bits >> m) & 1) && (!this->Limited || this->WithinReach(groups[g], m)))
        {
          const int gain = this->TryMove(made[g], m, false);
          const double misfit = gain > 0 && gain >= bestGain ? this->MisfitChange(groups[g], m) : Infinity;
          if (gain > bestGain || (gain == bestGain && gain > 0 && misfit < bestMisfit))
          {
            bestGain = gain;
            bestMisfit = misfit;
            bestGroup = g;
            bestMaterial = m;
          }
        }
      }
    }
    return bestMaterial >= 0 && this->TryMove(made[bestGroup], bestMaterial, true) > 0;
  }

  // Passes over the faults until one changes nothing, first with the moves
  // that keep each tet within reach of its new material, then with any (for
  // what those could not mend); returns the moves made.
  size_t Run(int passes)
  {
    size_t moves = 0;
    for (bool limited : { true, false })
    {
      this->Limited = limited;
      moves += this->Passes(passes);
    }
    return moves;
  }

  // A move kept at `nodes` (the nodes of the tets it changed) can change
  // what a Fix finds within two edges of them: mark the nodes within one
  // edge (Changed looks one edge further).
  void Touch(const std::vector<vtkIdType>& nodes)
  {
    ++this->Clock;
    for (vtkIdType v : nodes)
    {
      for (const vtkIdType* c = this->NodeTets.Begin(v); c != this->NodeTets.End(v); ++c)
      {
        for (vtkIdType w : this->Tets[*c])
        {
          this->Touched[w] = this->Clock;
        }
      }
    }
  }

  // Whether a move was kept near the fault at `nodes` since a Fix of it
  // failed at `tried` (-1: never tried). A Fix weighs moves of the tets at
  // those nodes by the faults at the nodes of those tets, which depend on
  // the tets at them in turn: two edges out. Where nothing there changed,
  // the Fix would fail again the same way, and is skipped (on a random
  // phantom whose faults the repair never mends, 14,000 Fix calls per
  // partition for 450 moves, all but a few repeats).
  template <typename Nodes>
  bool Changed(const Nodes& nodes, int64_t tried) const
  {
    if (tried < 0)
    {
      return true;
    }
    for (vtkIdType v : nodes)
    {
      for (const vtkIdType* c = this->NodeTets.Begin(v); c != this->NodeTets.End(v); ++c)
      {
        for (vtkIdType w : this->Tets[*c])
        {
          if (this->Touched[w] > tried)
          {
            return true;
          }
        }
      }
    }
    return false;
  }

  size_t Passes(int passes)
  {
    size_t moves = 0;
    // When each fault's Fix last failed (Changed), by tet, edge and node;
    // a new Limited setting tries them all again.
    this->Touched.assign(this->N, 0);
    this->Clock = 0;
    std::vector<int64_t> triedTet(this->Tets.size(), -1), triedNode(this->N, -1);
    std::map<Edge, int64_t> triedEdge;
    for (int pass = 0; pass < passes; ++pass)
    {
      size_t made = 0;
      for (size_t c = 0; c < this->Tets.size(); ++c)
      {
        if (this->FourBoundary(static_cast<vtkIdType>(c)) || this->Junctions(static_cast<vtkIdType>(c)))
        {
          const Tet& t = this->Tets[c];
          if (this->Changed(t, triedTet[c]))
          {
            std::vector<std::vector<vtkIdType>> groups{ { static_cast<vtkIdType>(c) } };
            for (vtkIdType v : t)
            {
              groups.push_back(this->TetsAt(v));
            }
            const bool fixed = this->Fix(groups, std::vector<vtkIdType>(t.begin(), t.end()));
            made += fixed ? 1 : 0;
            triedTet[c] = fixed ? -1 : this->Clock;
          }
        }
        const Tet& t = this->Tets[c];
        for (const auto& e : TetEdges)
        {
          const vtkIdType u = std::min(t[e[0]], t[e[1]]), w = std::max(t[e[0]], t[e[1]]);
          if (this->BadEdge(u, w) < 0)
          {
            continue;
          }
          const auto tried = triedEdge.find(Edge(u, w));
          if (this->Changed(std::array<vtkIdType, 2>{ { u, w } }, tried == triedEdge.end() ? -1 : tried->second))
          {
            std::vector<vtkIdType> around;
            for (vtkIdType k = this->NodeTets.Start[u]; k < this->NodeTets.Start[u + 1]; ++k)
            {
              const Tet& s = this->Tets[this->NodeTets.Items[k]];
              if (std::count(s.begin(), s.end(), w))
              {
                around.push_back(this->NodeTets.Items[k]);
              }
            }
            const bool fixed = this->Fix({ this->TetsAt(u), this->TetsAt(w), around }, { u, w });
            made += fixed ? 1 : 0;
            triedEdge[Edge(u, w)] = fixed ? -1 : this->Clock;
          }
        }
      }
      for (vtkIdType v = 0; v < this->N; ++v)
      {
        for (int m = 0; m < 64; ++m)
        {
          if (((this->Present[v] >> m) & 1) && this->NonManifold(v, m))
          {
            if (this->Changed(std::array<vtkIdType, 1>{ { v } }, triedNode[v]))
            {
              const bool fixed = this->Fix({ this->TetsAt(v) }, { v });
              made += fixed ? 1 : 0;
              triedNode[v] = fixed ? -1 : this->Clock;
            }
            break;
          }
        }
      }
      moves += made;
      if (made == 0)
      {
        break;
      }
    }
    return moves;
  }
};
}

//------------------------------------------------------------------------------
Topology MaterialPartitionReport::Problems(bool conflicts) const
{
  Topology problems;
  if (conflicts)
  {
    problems.BadEdges = this->Conflicts;
  }
  else
  {
    problems.BadEdges = this->FaultEdges;
  }
  for (const Topology& t : this->PerMaterial)
  {
    if (conflicts)
    {
      problems.BadEdges.insert(problems.BadEdges.end(), t.BadEdges.begin(), t.BadEdges.end());
    }
    problems.NonManifold.insert(problems.NonManifold.end(), t.NonManifold.begin(), t.NonManifold.end());
  }
  std::sort(problems.BadEdges.begin(), problems.BadEdges.end());
  problems.BadEdges.erase(std::unique(problems.BadEdges.begin(), problems.BadEdges.end()), problems.BadEdges.end());
  std::sort(problems.NonManifold.begin(), problems.NonManifold.end());
  problems.NonManifold.erase(
    std::unique(problems.NonManifold.begin(), problems.NonManifold.end()), problems.NonManifold.end());
  return problems;
}

//------------------------------------------------------------------------------
std::vector<Tet> MaterialTets(const std::vector<Tet>& tets, const std::vector<int>& material, int m)
{
  std::vector<Tet> mine;
  for (size_t c = 0; c < tets.size(); ++c)
  {
    if (material[c] == m)
    {
      mine.push_back(tets[c]);
    }
  }
  return mine;
}

//------------------------------------------------------------------------------
std::vector<int> PartitionMaterials(const std::vector<Point>& points, const std::vector<Tet>& tets,
  const MaterialLevelSets& materials, double envelopeFraction, int maxRounds,
  MaterialPartitionReport& report)
{
  report = MaterialPartitionReport();
  Partition p(tets, report);
  p.N = static_cast<vtkIdType>(points.size());
  p.M = static_cast<int>(materials.Size());
  p.Phi.resize(static_cast<size_t>(p.M) * p.N);
  vtkSMPTools::For(0, p.N, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType v = b; v < e; ++v)
    {
      for (int m = 0; m < p.M; ++m)
      {
        p.Phi[m * p.N + v] = materials.Phi[m]->EvaluatePhi(points[v].data());
      }
    }
  });
  p.Label.resize(p.N);
  for (vtkIdType v = 0; v < p.N; ++v)
  {
    int best = 0;
    for (int m = 1; m < p.M; ++m)
    {
      best = p.PhiOf(m, v) < p.PhiOf(best, v) ? m : best;
    }
    p.Label[v] = best;
  }
  p.OnBody = AnalyzeTopology(p.N, tets).Boundary;
  p.BuildGraph();

  // The enveloped nodes; of two neighbours in different materials the one
  // nearer their interface is released (node order breaks ties).
  p.Owner.assign(p.N, -1);
  for (vtkIdType v = 0; v < p.N; ++v)
  {
    p.Owner[v] = p.Enveloped(v, envelopeFraction) ? p.Label[v] : -1;
  }
  for (vtkIdType v = 0; v < p.N; ++v)
  {
    for (vtkIdType k = p.Neighbours.Start[v]; k < p.Neighbours.Start[v + 1] && p.Owner[v] >= 0; ++k)
    {
      const vtkIdType w = p.Neighbours.Items[k];
      if (p.Owner[w] >= 0 && p.Owner[w] != p.Owner[v])
      {
        report.Conflicts.emplace_back(std::min(v, w), std::max(v, w));
        const double dv = p.Depth(v, p.Owner[v]), dw = p.Depth(w, p.Owner[w]);
        (dv < dw || (dv == dw && v > w) ? p.Owner[v] : p.Owner[w]) = -1;
      }
    }
  }

  std::vector<int> material = p.Assign();
  Repair repair(p, points, material);
  report.Moves = maxRounds > 0 ? repair.Run(maxRounds) : 0;
  report.Rounds = maxRounds;
  report.PerMaterial.assign(p.M, Topology());
  for (int m = 0; m < p.M; ++m)
  {
    report.PerMaterial[m] = AnalyzeTopology(p.N, MaterialTets(tets, material, m));
  }
  // The faults left, by the patch rule.
  std::vector<Edge> badEdges; // each bad edge once, where tets share it
  for (size_t c = 0; c < tets.size(); ++c)
  {
    const Tet& t = tets[c];
    const bool four = repair.FourBoundary(static_cast<vtkIdType>(c));
    const int junctions = repair.Junctions(static_cast<vtkIdType>(c));
    report.FourOnOnePatch += four ? 1 : 0;
    report.JunctionFaults += junctions;
    if (four || junctions)
    {
      // A tet on one patch or one junction may have no bad edge: bisect its
      // longest.
      const int longest = LongestEdge(points, t);
      const vtkIdType u = t[TetEdges[longest][0]], w = t[TetEdges[longest][1]];
      report.FaultEdges.emplace_back(std::min(u, w), std::max(u, w));
    }
    for (const auto& e : TetEdges)
    {
      const vtkIdType u = std::min(t[e[0]], t[e[1]]), w = std::max(t[e[0]], t[e[1]]);
      if (repair.BadEdge(u, w) >= 0)
      {
        report.FaultEdges.emplace_back(u, w);
        badEdges.emplace_back(u, w);
      }
    }
  }
  for (std::vector<Edge>* edges : { &report.FaultEdges, &badEdges })
  {
    std::sort(edges->begin(), edges->end());
    edges->erase(std::unique(edges->begin(), edges->end()), edges->end());
  }
  report.InteriorEdgesOnOnePatch = badEdges.size();
  for (vtkIdType v = 0; v < p.N; ++v)
  {
    for (int m = 0; m < p.M; ++m)
    {
      report.NonManifoldNodes += repair.NonManifold(v, m) ? 1 : 0;
    }
  }
  return material;
}
}
