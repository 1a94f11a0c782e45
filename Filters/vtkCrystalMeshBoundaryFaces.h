// Private to CrystalMesh::Filters: the boundary of a tet mesh, for the solver
// writers (vtkGmshMeshWriter, vtkMeditMeshWriter, vtkTetGenMeshWriter, vtkAbaqusMeshWriter).
// One definition of "boundary face" so every format carries the same set.
#ifndef vtkCrystalMeshBoundaryFaces_h
#define vtkCrystalMeshBoundaryFaces_h

#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

namespace crystalmesh
{
/**
 * A triangle on the mesh boundary: a face that belongs to exactly one tet.
 * Nodes are wound so that (n1 - n0) x (n2 - n0) points out of the mesh, that
 * is away from the tet's fourth node.
 */
struct BoundaryFace
{
  std::array<vtkIdType, 3> Nodes;
  /** The one tet the face belongs to. */
  vtkIdType Tet;
  /** The local index (0..3) in that tet of the node the face does not hold. */
  int Opposite;
};

/**
 * The boundary faces of `tets` (corners index `points`, xyz triples), sorted
 * by tet and then by Opposite. False, with a message for a user in `error`,
 * when a tet repeats a node or a face is shared by more than two tets (not a
 * conforming tet mesh, so no boundary a solver could use).
 */
bool FindBoundaryFaces(const std::vector<std::array<vtkIdType, 4>>& tets,
  const std::vector<std::array<double, 3>>& points, std::vector<BoundaryFace>& faces,
  std::string& error);

/** 1 for every point that is a corner of a boundary face, 0 for the others. */
std::vector<char> BoundaryNodeFlags(vtkIdType numberOfPoints, const std::vector<BoundaryFace>& faces);
}

#endif
