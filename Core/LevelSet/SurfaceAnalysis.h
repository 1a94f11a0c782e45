// SPDX-License-Identifier: BSD-3-Clause
// What a user's surface is (closed or holed, how many parts, consistently
// oriented or not), and its repair for the winding number: the one place
// that decides whether a surface takes OpenVDB's closed-surface sign or the
// winding number's.
#ifndef crystalmesh_SurfaceAnalysis_h
#define crystalmesh_SurfaceAnalysis_h

#include "CrystalMeshCoreModule.h"
#include "LevelSet/DistanceField.h"

#include <string>

namespace crystalmesh
{
/** What AnalyzeSurface and RepairSurface found. */
struct SurfaceReport
{
  size_t Polygons = 0;
  size_t OpenEdges = 0;        // edges of one polygon
  size_t Holes = 0;            // loops of open edges
  double HoleLength = 0;       // their total length
  size_t NonManifoldEdges = 0; // edges of three or more polygons
  size_t MisorientedEdges = 0; // edges two polygons run the same way
  size_t Parts = 0;            // pieces joined by shared points
  size_t FlippedTriangles = 0; // turned by RepairSurface to agree with their part
  size_t DroppedTriangles = 0; // degenerate or repeated, dropped by RepairSurface
  double WeldTolerance = 0;    // points this close were merged before (0: equal ones)
  size_t CrackEdges = 0;       // pairs of open edges RepairSurface oriented across a crack
  double CrackTolerance = 0;   // how close such an edge's ends are to its twin's

  /**
   * One closed, consistently oriented part: OpenVDB's sign is right, and is
   * used. Several parts take the winding number, whose orientation says
   * what nesting means (an inward shell inside an outward one is a cavity).
   */
  bool Watertight() const
  {
    return this->OpenEdges == 0 && this->MisorientedEdges == 0 && this->Parts == 1;
  }
  /** One line for a user: what was found, for the warning and the CLI. */
  std::string Summary() const;
};

/** Count open, non-manifold and misoriented edges, holes and parts. */
CRYSTALMESHCORE_EXPORT void AnalyzeSurface(const DistanceMesh& mesh, SurfaceReport& report);

/**
 * Make `mesh` ready for the winding number: quads split into triangles,
 * degenerate and repeated triangles dropped, and each part's triangles
 * turned to agree with their neighbours across edges of two triangles (the
 * orientation most of the part's area already has wins). Across a crack,
 * as in an unwelded soup whose copies of a point differ slightly, an open
 * edge whose ends lie within a hundredth of the surface's diagonal of
 * another piece's open edge's counts as shared, for the orientation only
 * (no point moves). Fills the counts of `report` it changes.
 */
CRYSTALMESHCORE_EXPORT void RepairSurface(DistanceMesh& mesh, SurfaceReport& report);
}

#endif
