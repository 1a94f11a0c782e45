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

  /**
   * The same mesh as Build(points, tets, ...) would give, after a local
   * change of this one (Compression/Mend.h): `tets` holds this mesh's tets
   * not marked in `dead`, in order, then the added ones, all in the new
   * numbering `newNode` gives (old node to new, -1 for a removed one; an
   * index from the old node count on is an added node). Only the faces
   * and neighbours of the changed nodes are found again; the rest of the
   * tables is renumbered in place (a mend round changes a few hundred tets
   * of a million). InputNode and InputTet are left to the caller.
   */
  void Change(std::vector<Point> points, std::vector<Tet> tets, std::vector<int> material,
    const std::vector<char>& dead, const std::vector<vtkIdType>& newNode);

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
  // A boundary or interface face found by FindFaces: its corners sorted
  // (the order of Faces), as wound outward, and whether it is on the outside.
  struct FoundFace
  {
    std::array<uint32_t, 3> Sorted;
    std::array<vtkIdType, 3> Face;
    bool Outside;
    bool operator<(const FoundFace& o) const { return this->Sorted < o.Sorted; }
  };
  // The boundary and interface faces of the tets in `cells` (every tet when
  // null) that have a corner marked in `changed` (any when null), from
  // NodeTets.
  std::vector<FoundFace> FindFaces(
    const std::vector<vtkIdType>* cells, const std::vector<char>* changed) const;
  // Faces, Interface, Boundary, Regions and NodeFaces from `faces`, sorted.
  void SetFaces(const std::vector<FoundFace>& faces);
  // One node's neighbours from NodeTets: the other corners of its tets,
  // sorted, each once.
  void Neighbours(vtkIdType i, std::vector<vtkIdType>& row) const;
};
}

#endif
