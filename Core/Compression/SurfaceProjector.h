// SPDX-License-Identifier: BSD-3-Clause
// Closest points on a triangle surface, for fitting the boundary to the
// surface a level set was made from (the level set alone is only as exact as
// its voxels).
#ifndef crystalmesh_SurfaceProjector_h
#define crystalmesh_SurfaceProjector_h

#include "CrystalMeshCoreModule.h"
#include "Common/Geometry.h"

#include "vtkType.h"

#include <array>
#include <vector>

namespace crystalmesh
{
/** Const queries are thread-safe. */
class CRYSTALMESHCORE_EXPORT SurfaceProjector
{
public:
  /** Bin the triangles into cubes of about `binSize`; false if there are none. */
  bool Build(const std::vector<Point>& points,
    const std::vector<std::array<vtkIdType, 3>>& triangles, double binSize);
  bool Empty() const { return this->Triangles.empty(); }
  /** The closest point c on the surface to x; returns the distance. */
  double Closest(const double x[3], double c[3]) const;

private:
  std::vector<Point> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  // Each triangle's bounding sphere (centre, radius): a query skips the
  // triangles that cannot be closer than its best so far without the exact
  // point-triangle test, which dominated the boundary's landing.
  std::vector<std::array<double, 4>> Spheres;
  // Triangles measured in their own frame (see the .cxx): decided once here,
  // not at every query.
  std::vector<char> OwnFrame;
  double Origin[3] = { 0, 0, 0 };
  double Bin = 1;
  int Dims[3] = { 0, 0, 0 };
  std::vector<vtkIdType> Start, Items; // triangles of each bin
};
}

#endif
