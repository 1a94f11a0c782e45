// SPDX-License-Identifier: BSD-3-Clause
// The shape the boundary is compressed onto: the surface a level set was made
// from when there is one (exact), else the level set's zero isocontour (as
// exact as its voxels). One definition of "distance to the shape" and of
// "landing on it" for every compression method and the mend.
#ifndef crystalmesh_TargetShape_h
#define crystalmesh_TargetShape_h

#include "CrystalMeshCoreModule.h"
#include "Compression/CompressionReport.h"

namespace crystalmesh
{
class LevelSetGrid;
class SurfaceProjector;
struct CompressionMesh;

class CRYSTALMESHCORE_EXPORT TargetShape
{
public:
  /** `surface` may be null: the level set's zero is the shape. */
  TargetShape(const LevelSetGrid& levelSet, const SurfaceProjector* surface);

  const LevelSetGrid& LevelSet() const { return this->Phi; }
  const SurfaceProjector* Surface() const { return this->Projector; }

  /** The distance from x to the shape (to the surface, else |phi|). */
  double Distance(const double x[3]) const;

  /**
   * Put x onto the shape, or within `slack` of it: towards the surface's
   * closest point, or along grad phi towards phi = 0 (Newton steps to
   * `tolerance`). The slack lets the boundary smooth over features finer
   * than the mesh.
   */
  void Land(double x[3], double slack, double tolerance) const;

  /**
   * How far the boundary nodes of `mesh` are from the shape: the report's
   * MaxBoundaryDistance and BoundaryNodesOff (those beyond `tolerance`).
   */
  void MeasureFit(const CompressionMesh& mesh, double tolerance, CompressionReport& report) const;

private:
  const LevelSetGrid& Phi;
  const SurfaceProjector* Projector;
};
}

#endif
