// SPDX-License-Identifier: BSD-3-Clause
// The shape the boundary is compressed onto: the surface a level set was made
// from when there is one (exact), else the level set's zero isocontour (as
// exact as its voxels). One definition of "distance to the shape" and of
// "landing on it" for every compression method and the mend.
#ifndef crystalmesh_TargetShape_h
#define crystalmesh_TargetShape_h

#include "CrystalMeshCoreModule.h"
#include "Compression/CompressionReport.h"
#include "LevelSet/MaterialLevelSets.h"

#include "vtkType.h"

#include <cstdint>
#include <vector>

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

  /**
   * Several materials (Documentation/materials.md): `levelSet` is their
   * union, and a boundary node's shape is set by the regions that meet at
   * it (`regions`, per node: bit m for material m, bit Outside for the
   * outside), as CompressionMesh::Regions holds them. A node between the
   * outside and one material lands on the union's zero as with one
   * material; between materials a and b on phi_a = phi_b; where three or
   * more regions meet, on their junction curve or point.
   */
  void SetMaterials(const MaterialLevelSets* materials, const std::vector<uint64_t>* regions);
  bool HasMaterials() const { return this->Materials != nullptr; }
  static constexpr int Outside = OutsideRegion;

  /** Whether node i's shape is the union's surface (always with one material). */
  bool OnOuterSurface(vtkIdType i) const
  {
    int a, b;
    return !this->Materials || (this->Pair(i, a, b) <= 2 && a < 0);
  }
  /** Whether three or more regions meet at node i (Land puts it on their junction). */
  bool OnJunction(vtkIdType i) const
  {
    int a, b;
    return this->Materials && this->Pair(i, a, b) > 2;
  }

  /**
   * Node i's level: phi with one material, the union's phi or
   * (phi_a - phi_b) / 2 on a surface between two regions, 0 at a junction.
   */
  double Level(vtkIdType i, const double x[3]) const;
  /** Move node i's x to its level `target` (Newton steps, as LevelSetGrid::ProjectToLevel). */
  void ProjectToLevel(vtkIdType i, double x[3], double target, double tolerance, int iterations) const;
  /** Land (below) for node i; at a junction onto the junction, with no slack. */
  void Land(vtkIdType i, double x[3], double slack, double tolerance) const;
  /** Distance (below) from node i's x to its shape. */
  double Distance(vtkIdType i, const double x[3]) const;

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
  // Node i's regions as the materials of a surface between two (a < b), or
  // -1 and -1 when the node is on the union's surface alone, or at a junction
  // (returns the number of regions).
  int Pair(vtkIdType i, int& a, int& b) const;
  double PairPhi(int a, int b, const double x[3], double gradient[3]) const;
  void ProjectJunction(vtkIdType i, double x[3], double tolerance) const;

  const LevelSetGrid& Phi;
  const SurfaceProjector* Projector;
  const MaterialLevelSets* Materials = nullptr;
  const std::vector<uint64_t>* Regions = nullptr;
};
}

#endif
