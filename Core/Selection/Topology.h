// SPDX-License-Identifier: BSD-3-Clause
// The three requirements of paper section 6 on a set of tets: a manifold
// boundary, no tet with four boundary nodes, no interior edge joining two
// boundary nodes.
#ifndef crystalmesh_Topology_h
#define crystalmesh_Topology_h

#include "CrystalMeshCoreModule.h"
#include "Common/MeshFaces.h"

#include <utility>
#include <vector>

namespace crystalmesh
{
using Edge = std::pair<vtkIdType, vtkIdType>; // smaller node first

struct CRYSTALMESHCORE_EXPORT Topology
{
  std::vector<char> Boundary; // per node
  std::vector<vtkIdType> NonManifold;
  std::vector<Edge> BadEdges; // interior edges joining two boundary nodes
  std::vector<vtkIdType> DegreeThree; // boundary nodes with three boundary neighbours
  vtkIdType FourBoundary = 0;         // tets whose four nodes are on the boundary
  bool Holds() const { return NonManifold.empty() && BadEdges.empty() && FourBoundary == 0; }
};

/** The topology of `tets` over `numberOfNodes` nodes. */
CRYSTALMESHCORE_EXPORT Topology AnalyzeTopology(vtkIdType numberOfNodes, const std::vector<Tet>& tets);
}

#endif
