// SPDX-License-Identifier: BSD-3-Clause
// The signed distance to a closed sphere of radius 1 over a box three times
// its size, with either far field: the sign is right wherever the sphere's
// facets cannot blur it; near the surface both give the exact distance; far
// away fast sweeping stays within 8% (6.2% measured) and the chamfer never
// below the true distance (it is a path length) and at most 15% above it (12.2% measured;
// its worst direction, (2, 1, 1) voxels, is 11.5% long); and the two agree
// in sign at every voxel.
#include "LevelSet/DistanceField.h"

#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>

int main()
{
  const double origin[3] = { 0, 0, 0 };
  crystalmesh::DistanceMesh mesh;
  crystalmesh_test::Sphere(origin, 1.0, false, -2, mesh.Points, mesh.Triangles);
  const double bounds[6] = { -3, 3, -3, 3, -3, 3 };
  crystalmesh::DistanceBox box;
  std::string error;
  CHECK(crystalmesh::MakeDistanceBox(bounds, 0.05, 0, 0, 0, box, error), error);
  const size_t n = box.NumberOfPoints();
  std::vector<double> sweep(n), chamfer(n);
  CHECK(crystalmesh::MeshToDistance(mesh, box, sweep.data(), crystalmesh::Progress(), error), error);
  CHECK(crystalmesh::MeshToDistance(mesh, box, chamfer.data(), crystalmesh::Progress(), error,
          crystalmesh::FarField::Chamfer),
    error);
  // The facets lie up to r (1 - cos(pi / 24)) = 0.0086 inside the sphere.
  const double facets = 0.01, h = box.VoxelSize;
  int wrongSign = 0, disagree = 0, nearOff = 0;
  double sweepHigh = 0, chamferLow = 0, chamferHigh = 0;
  for (int k = 0; k < box.Dimensions[2]; ++k)
  {
    for (int j = 0; j < box.Dimensions[1]; ++j)
    {
      for (int i = 0; i < box.Dimensions[0]; ++i)
      {
        const size_t at = i + box.Dimensions[0] * (j + static_cast<size_t>(box.Dimensions[1]) * k);
        const double x = box.Origin[0] + i * h, y = box.Origin[1] + j * h, z = box.Origin[2] + k * h;
        const double exact = std::sqrt(x * x + y * y + z * z) - 1;
        const double s = sweep[at], c = chamfer[at];
        disagree += (s < 0) != (c < 0) ? 1 : 0;
        if (std::abs(exact) > facets)
        {
          wrongSign += ((c < 0) != (exact < 0)) ? 1 : 0;
        }
        if (std::abs(exact) < 1.5 * h)
        {
          nearOff += std::abs(c - exact) > facets || std::abs(s - exact) > facets ? 1 : 0;
        }
        else if (std::abs(exact) > 5 * h)
        {
          sweepHigh = std::max(sweepHigh, std::abs(std::abs(s) / std::abs(exact) - 1));
          chamferLow = std::max(chamferLow, std::abs(exact) - facets - std::abs(c));
          chamferHigh = std::max(chamferHigh, std::abs(c) / std::abs(exact) - 1);
        }
      }
    }
  }
  CHECK(wrongSign == 0, wrongSign << " voxels with the wrong sign");
  CHECK(disagree == 0, disagree << " voxels where the far fields disagree in sign");
  CHECK(nearOff == 0, nearOff << " voxels near the surface off the exact distance");
  CHECK(sweepHigh < 0.08, "fast sweeping off by " << sweepHigh << " of the distance far away");
  CHECK(chamferLow <= 0, "the chamfer below the true distance by " << chamferLow);
  CHECK(chamferHigh < 0.15, "the chamfer high by " << chamferHigh << " of the distance far away");
  std::cout << "fast sweeping within " << sweepHigh << ", chamfer up to " << chamferHigh
            << " high of the distance far away" << std::endl;
  return TEST_RESULT();
}
