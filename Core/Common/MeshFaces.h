// SPDX-License-Identifier: BSD-3-Clause
// The faces of a tet mesh, matched: the one place that finds which faces two
// tets share and which lie on the boundary (used by the selection, the
// compression mesh and the solver writers).
#ifndef crystalmesh_MeshFaces_h
#define crystalmesh_MeshFaces_h

#include "CrystalMeshCoreModule.h"

#include "Common/Geometry.h"

#include "vtkType.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crystalmesh
{
using Tet = std::array<vtkIdType, 4>;

/**
 * One tet's use of a face: the face opposite corner Opposite of tet Tet. In
 * 32 bits (20 bytes, not 40: a mesh holds four per tet while it matches its
 * faces), so nodes and tets must number below 2^32.
 */
struct FaceUse
{
  std::array<uint32_t, 3> Corners; // sorted
  uint32_t Tet;
  int32_t Opposite;
  bool operator<(const FaceUse& o) const
  {
    return this->Corners != o.Corners ? this->Corners < o.Corners
      : this->Tet != o.Tet            ? this->Tet < o.Tet
                                      : this->Opposite < o.Opposite;
  }
};

/**
 * Every face of every tet, sorted by corners, then tet, then opposite corner,
 * so the uses of one face are adjacent and the order does not depend on the
 * thread count. A conforming mesh's boundary faces are used once, its
 * interior faces twice.
 */
CRYSTALMESHCORE_EXPORT std::vector<FaceUse> SortedFaceUses(const std::vector<Tet>& tets);

/**
 * A face by its sorted corners alone, in 32 bits: 12 bytes against a
 * FaceUse's 20, for the analyses that need no tet (the selection's, which
 * holds four per tet at its peak). Nodes must number below 2^32.
 */
struct FaceCorners
{
  std::array<uint32_t, 3> Corners; // sorted
  bool operator<(const FaceCorners& o) const { return this->Corners < o.Corners; }
};

/** Every face of every tet, sorted, as SortedFaceUses gives them but without their tets. */
CRYSTALMESHCORE_EXPORT std::vector<FaceCorners> SortedFaceCorners(const std::vector<Tet>& tets);

/**
 * Calls visit(first, count) for each distinct face of sorted `uses` (FaceUse
 * or FaceCorners): uses[first .. first + count).
 */
template <typename Use, typename Visit>
void ForEachFace(const std::vector<Use>& uses, Visit visit)
{
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].Corners == uses[i].Corners)
    {
      ++j;
    }
    visit(i, j - i);
    i = j;
  }
}

/**
 * A triangle on the mesh boundary: a face of exactly one tet, wound so that
 * (n1 - n0) x (n2 - n0) points out of the mesh, away from the tet's fourth node.
 */
struct BoundaryFace
{
  std::array<vtkIdType, 3> Nodes;
  vtkIdType Tet;
  int Opposite; // the local index (0..3) in Tet of the node the face does not hold
};

/**
 * The boundary faces of `tets` (corners index `points`), sorted by tet and
 * then by Opposite. False, with a message for a user in `error`, when a tet
 * refers to a missing point or repeats a node, or a face is shared by more
 * than two tets (not a conforming tet mesh, so no boundary a solver could use).
 */
CRYSTALMESHCORE_EXPORT bool FindBoundaryFaces(const std::vector<Tet>& tets,
  const std::vector<Point>& points, std::vector<BoundaryFace>& faces, std::string& error);

/** Fill face.Nodes from its Tet and Opposite, wound away from the fourth node. */
CRYSTALMESHCORE_EXPORT void WindOutward(
  const std::vector<Tet>& tets, const std::vector<Point>& points, BoundaryFace& face);

/**
 * The faces between tets of different materials (`material`: one value per
 * tet) of a conforming mesh, each as a face of the tet of the lower value,
 * wound out of it; sorted by tet, then Opposite. `across` gets the
 * material of the other tet of each.
 */
CRYSTALMESHCORE_EXPORT std::vector<BoundaryFace> FindInterfaceFaces(const std::vector<Tet>& tets,
  const std::vector<Point>& points, const std::vector<int>& material, std::vector<int>& across);

/** 1 for every point that is a corner of a boundary face, 0 for the others. */
CRYSTALMESHCORE_EXPORT std::vector<char> BoundaryNodeFlags(
  vtkIdType numberOfPoints, const std::vector<BoundaryFace>& faces);
}

#endif
