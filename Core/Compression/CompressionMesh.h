// SPDX-License-Identifier: BSD-3-Clause
// The tet mesh every compression method moves: positions, positively oriented
// tets, the boundary triangles, and node-to-tet, node-to-triangle and
// node-to-node adjacency.
#ifndef crystalmesh_CompressionMesh_h
#define crystalmesh_CompressionMesh_h

#include "CrystalMeshCoreModule.h"
#include "Common/Adjacency.h"
#include "Common/Geometry.h"
#include "Common/MeshFaces.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crystalmesh
{
struct CRYSTALMESHCORE_EXPORT CompressionMesh
{
  std::vector<Point> X;
  std::vector<Tet> Tets;
  std::vector<std::array<vtkIdType, 3>> Faces; // boundary triangles, wound outward
  std::vector<char> Boundary;                  // per node
  // Several materials (Documentation/materials.md): each tet's (an index),
  // and per node the regions that meet there (bit m for material m,
  // TargetShape::Outside for the outside). Faces then holds the interfaces
  // too, each once, wound outward from its lower material, and Boundary
  // marks their nodes. Empty with one material.
  std::vector<int> Material;
  std::vector<uint64_t> Regions;
  std::vector<char> Interface; // per entry of Faces: between two materials (empty with one)
  Adjacency NodeTets, NodeFaces, NodeNodes;
  // The input's index of each node and tet: the identity, until edge
  // collapses (Compression/Mend.h) remove some.
  std::vector<vtkIdType> InputNode, InputTet;

  /**
   * Build from points and tets (any consistent orientation), with identity
   * InputNode and InputTet. False with a message when a tet is degenerate or
   * the orientations disagree.
   */
  bool Build(std::vector<Point> points, std::vector<Tet> tets, std::string& error,
    std::vector<int> material = std::vector<int>());

  /** Whether boundary triangle f is on the outside (not an interface). */
  bool OnOutside(size_t f) const { return this->Interface.empty() || !this->Interface[f]; }

  vtkIdType NumberOfNodes() const { return static_cast<vtkIdType>(this->X.size()); }

  /** Area-weighted mean outward normal of the boundary triangles at node i (unit). */
  void BoundaryNormal(vtkIdType i, double n[3]) const;

  /** The shortest edge of any tet. */
  double ShortestEdge() const;

  /**
   * Groups of nodes for Gauss-Seidel sweeps that can run in parallel: the
   * boundary first, then each ring of interior neighbours inward; within a
   * ring, greedy colours, so no two nodes of a group share a tet.
   */
  std::vector<std::vector<vtkIdType>> SweepGroups() const;

  /**
   * Free the adjacency, once only the positions, the tets and InputNode and
   * InputTet are read (as when the output is written): about 50 bytes a tet.
   */
  void ReleaseAdjacency();

private:
  void BuildAdjacency();
};
}

#endif
