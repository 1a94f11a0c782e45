// SPDX-License-Identifier: BSD-3-Clause
// Stage 3: the tets around enveloped nodes, repaired until the topology
// survives large deformation (paper section 6).
#ifndef crystalmesh_Selection_h
#define crystalmesh_Selection_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Lattice/Lattice.h"
#include "Lattice/RedGreen.h"
#include "Selection/Topology.h"
#include "Settings.h"

#include <string>
#include <vector>

namespace crystalmesh
{
class LevelSetGrid;

struct SelectionReport
{
  int Passes = 0;
  size_t EdgesBisected = 0;
  size_t NodesAdded = 0;
  /** The kept tets' topology, nodes numbered as LatticeMesh numbers them. */
  Topology Final;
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
 */
CRYSTALMESHCORE_EXPORT bool SelectEnvelopedTets(RedGreenHierarchy& hierarchy, LatticeFrame& frame,
  const LevelSetGrid& levelSet, const SelectionSettings& settings, const Progress& progress,
  std::vector<EmittedTet>& kept, SelectionReport& report, std::string& error);
}

#endif
