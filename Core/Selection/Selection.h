// SPDX-License-Identifier: BSD-3-Clause
// Stage 3: the tets around enveloped nodes, repaired until the topology
// survives large deformation (paper section 6).
#ifndef crystalmesh_Selection_h
#define crystalmesh_Selection_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Lattice/Lattice.h"
#include "Lattice/RedGreen.h"
#include "Selection/Materials.h"
#include "Selection/Topology.h"
#include "Settings.h"

#include <string>
#include <vector>

namespace crystalmesh
{
class LevelSetGrid;
struct MaterialLevelSets;

struct SelectionReport
{
  int Passes = 0;
  size_t EdgesBisected = 0;
  size_t NodesAdded = 0;
  /** The kept tets' topology, nodes numbered as LatticeMesh numbers them. */
  Topology Final;
  /** With several materials: each kept tet's material, and how the partition went. */
  std::vector<int> Material;
  MaterialPartitionReport Materials;
};

/**
 * Keep every tet incident on an enveloped node: phi < 0 and each incident
 * edge at least EnvelopeFraction inside the zero isocontour (linear
 * interpolation of phi along the edge), so no kept tet has four boundary
 * nodes. Where the lattice under-resolves the shape, for BisectionPasses
 * passes the interior edges joining boundary nodes and every edge at a
 * non-manifold node are bisected through `hierarchy` (a green family's edge
 * by refining its red parent), and the selection is made again; then the
 * remaining non-manifold nodes and the deeper end of each bad interior edge
 * are enveloped (AddProblemNodes), and, as an option, boundary nodes of
 * degree three (AddDegreeThreeNodes), until the three requirements hold or
 * MaxIterations passes have run. `frame` follows the hierarchy's refinement.
 * False with `error` only when no node is enveloped or on abort; whether the
 * topology holds is in `report.Final`.
 *
 * With `materials` (several, `levelSet` their union), the kept tets are then
 * shared out among them (PartitionMaterials, Selection/Materials.h); the
 * edges that straddle an interface, then each material's bad edges and
 * non-manifold nodes, are bisected the same way and the selection made
 * again, until no fault is left or MaxIterations such passes have run. Each
 * kept tet's material is in `report.Material`.
 */
CRYSTALMESHCORE_EXPORT bool SelectEnvelopedTets(RedGreenHierarchy& hierarchy, LatticeFrame& frame,
  const LevelSetGrid& levelSet, const SelectionSettings& settings, const Progress& progress,
  std::vector<EmittedTet>& kept, SelectionReport& report, std::string& error,
  const MaterialLevelSets* materials = nullptr);
}

#endif
