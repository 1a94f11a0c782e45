// SPDX-License-Identifier: BSD-3-Clause
#include "Lattice/LatticeMesh.h"

#include "Common/Threads.h"
#include "LevelSet/LevelSetGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace crystalmesh
{
//------------------------------------------------------------------------------
LatticeMesh::LatticeMesh(const std::vector<EmittedTet>& tets)
{
  // Every corner's key, sorted and made unique in place, then looked up
  // again from the tets' corners: one list of four keys a tet, not two, and
  // none kept beyond the nodes' own (the selection's memory peak).
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  this->Keys.resize(4 * tets.size());
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        this->Keys[4 * t + k] = RedGreenHierarchy::Key(tets[t].V[k]);
      }
    }
  });
  ParallelSort(this->Keys.begin(), this->Keys.end());
  this->Keys.erase(std::unique(this->Keys.begin(), this->Keys.end()), this->Keys.end());
  this->Keys.shrink_to_fit();
  this->Tets.resize(tets.size());
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        const auto it = std::lower_bound(
          this->Keys.begin(), this->Keys.end(), RedGreenHierarchy::Key(tets[t].V[k]));
        this->Tets[t][k] = static_cast<vtkIdType>(it - this->Keys.begin());
      }
    }
  });
}

//------------------------------------------------------------------------------
std::vector<double> LatticeMesh::SamplePhi(const LatticeFrame& frame, const LevelSetGrid& levelSet) const
{
  std::vector<double> phi(this->Keys.size());
  vtkSMPTools::For(0, this->NumberOfNodes(), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType p = b; p < e; ++p)
    {
      double x[3];
      frame.Position(this->Node(p), x);
      phi[p] = levelSet.EvaluatePhi(x);
    }
  });
  return phi;
}

namespace
{
// The red parent of a green family: the family's nodes that are no midpoint
// of two others (four of them, or the family is broken).
bool RedParent(std::vector<LatticePoint> nodes, RedTet& parent)
{
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::set<LatticePoint> midpoints;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    for (size_t j = i + 1; j < nodes.size(); ++j)
    {
      const LatticePoint sum = { nodes[i][0] + nodes[j][0], nodes[i][1] + nodes[j][1],
        nodes[i][2] + nodes[j][2] };
      if (sum[0] % 2 == 0 && sum[1] % 2 == 0 && sum[2] % 2 == 0)
      {
        midpoints.insert({ sum[0] / 2, sum[1] / 2, sum[2] / 2 });
      }
    }
  }
  int n = 0;
  for (const auto& p : nodes)
  {
    if (!midpoints.count(p) && n < 4)
    {
      parent.V[n++] = p;
    }
  }
  if (n != 4)
  {
    return false;
  }
  RedGreenHierarchy::Orient(parent.V);
  return true;
}
}

//------------------------------------------------------------------------------
bool LeavesFromCells(const LatticeCells& cells, int finestLevel, RedGreenHierarchy& hierarchy,
  int& deepest, std::string& error)
{
  hierarchy.MaxLevel = finestLevel;
  deepest = 0;
  const bool indicator = !cells.Indicator.empty();
  std::map<vtkIdType, std::vector<size_t>> families;
  for (size_t c = 0; c < cells.Tets.size(); ++c)
  {
    deepest = std::max(deepest, cells.Level[c]);
    if (cells.Green[c])
    {
      families[cells.Family[c]].push_back(c);
      continue;
    }
    RedTet t;
    for (int k = 0; k < 4; ++k)
    {
      t.V[k] = cells.Nodes[cells.Tets[c][k]];
    }
    t.Level = cells.Level[c];
    if (indicator)
    {
      t.Indicator = cells.Indicator[c];
    }
    hierarchy.Leaves.push_back(t);
  }
  for (const auto& f : families)
  {
    std::vector<LatticePoint> nodes;
    float value = std::numeric_limits<float>::quiet_NaN();
    for (size_t c : f.second)
    {
      for (vtkIdType p : cells.Tets[c])
      {
        nodes.push_back(cells.Nodes[p]);
      }
      if (indicator)
      {
        value = std::isnan(value) ? cells.Indicator[c] : std::max(value, cells.Indicator[c]);
      }
    }
    RedTet parent;
    if (!RedParent(nodes, parent))
    {
      error = "green family " + std::to_string(f.first) +
        " does not outline a red parent (a family with missing siblings cannot be refined again)";
      return false;
    }
    parent.Level = cells.Level[f.second[0]];
    parent.Indicator = value;
    hierarchy.Leaves.push_back(parent);
  }
  return true;
}
}
