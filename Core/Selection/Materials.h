// SPDX-License-Identifier: BSD-3-Clause
// Stage 3 for several materials (issue 11): the selected body's tets shared
// out among the materials so that each material's sub-mesh keeps the paper's
// three requirements (section 6) on its own boundary, interfaces included.
#ifndef crystalmesh_Materials_h
#define crystalmesh_Materials_h

#include "CrystalMeshCoreModule.h"
#include "Common/Geometry.h"
#include "Common/MeshFaces.h"
#include "Selection/Topology.h"

#include <vector>

namespace crystalmesh
{
struct MaterialLevelSets;

struct MaterialPartitionReport
{
  int Rounds = 0;
  size_t NodesEnveloped = 0; // nodes enveloped for tets that had none
  size_t Moves = 0;          // the repair's changes of material
  /**
   * Edges whose two ends were enveloped by different materials before the
   * nearer end was released: where the lattice straddles an interface with
   * one long edge (the selection bisects them).
   */
  std::vector<Edge> Conflicts;
  /**
   * The faults left, by the patch rule (Documentation/materials.md): a
   * material's boundary is made of patches, one per neighbour across it (a
   * material or the outside); a tet with four nodes on one patch of its
   * material's boundary, an interior edge of a material with both ends on
   * one patch, a node where a material's boundary is not manifold.
   */
  size_t FourOnOnePatch = 0;
  size_t NonManifoldNodes = 0;
  /**
   * Tet faces with their three nodes on one junction curve (three regions
   * or more in common, the outside counting as one) and tet edges with both
   * ends on one junction point (four or more), counted once per tet.
   */
  size_t JunctionFaults = 0;
  /** Interior edges of a material joining two nodes of one patch of its boundary. */
  size_t InteriorEdgesOnOnePatch = 0;
  std::vector<Edge> FaultEdges; // the bad edges, and the longest edge of each tet on one patch or junction
  /** Each material's sub-mesh's topology by the literal rule, every boundary node alike. */
  std::vector<Topology> PerMaterial;
  /**
   * What the selection bisects: the fault edges and each material's
   * non-manifold nodes, and the conflicts if `conflicts`.
   */
  Topology Problems(bool conflicts) const;
  bool Holds() const
  {
    return this->FourOnOnePatch == 0 && this->NonManifoldNodes == 0 && this->JunctionFaults == 0 &&
      this->FaultEdges.empty();
  }
};

/**
 * The material (an index into `materials`) of each of `tets`, which cover
 * the body (the union) with the selection's topology. As the paper's
 * selection envelopes nodes sufficiently inside the shape, a node is
 * enveloped by the material that wins there when every incident edge
 * reaching another material's node is at least `envelopeFraction` on its own
 * side of their interface (linear interpolation of phi_a - phi_b); a tet
 * takes the material of its enveloped nodes, so every tet has a node inside
 * its material and no tet has four nodes on its material's boundary. Two
 * neighbours enveloped by different materials would put one tet in both:
 * the one nearer the interface is released. A tet left with no enveloped
 * node envelopes its deepest node that no other material holds. Then a
 * repair, for at most `maxRounds` passes, gives a tet, the tets around a
 * node or those around an edge another material where that lowers the
 * faults near them by the patch rule and the junction rule
 * (Documentation/materials.md): first only moves that keep each tet's nodes
 * within an edge of its new material by phi, then any, for what those left;
 * of equal moves the one that moves tets least into another material's
 * ground. (A choice by faults alone carried the three-ball phantom's
 * junction three lattice spacings away.) The faults left are counted in `report`,
 * with FaultEdges for the selection to bisect before it partitions again;
 * `report.PerMaterial` has each material's topology by the literal rule.
 */
CRYSTALMESHCORE_EXPORT std::vector<int> PartitionMaterials(const std::vector<Point>& points,
  const std::vector<Tet>& tets, const MaterialLevelSets& materials, double envelopeFraction,
  int maxRounds, MaterialPartitionReport& report);

/** The tets of material m, on the same node numbering. */
CRYSTALMESHCORE_EXPORT std::vector<Tet> MaterialTets(
  const std::vector<Tet>& tets, const std::vector<int>& material, int m);
}

#endif
