// SPDX-License-Identifier: BSD-3-Clause
// Small meshes the Core unit tests share.
#ifndef CrystalMeshTestMeshes_h
#define CrystalMeshTestMeshes_h

#include "Compression/CompressionMesh.h"

#include <Eigen/Core>

#include <iostream>

namespace crystalmesh_test
{
/**
 * A box of nx x ny x nz unit cubes from the origin, each split into the six
 * Kuhn tets (the same split in every cube, so the mesh is conforming).
 */
inline crystalmesh::CompressionMesh KuhnBox(int nx, int ny = 1, int nz = 1)
{
  std::vector<std::array<double, 3>> points;
  auto id = [&](int i, int j, int k) { return static_cast<vtkIdType>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        points.push_back({ double(i), double(j), double(k) });
  std::vector<std::array<vtkIdType, 4>> tets;
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms)
        {
          int c[3] = { 0, 0, 0 };
          std::array<vtkIdType, 4> t;
          t[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s)
          {
            c[p[s]] = 1;
            t[s + 1] = id(i + c[0], j + c[1], k + c[2]);
          }
          tets.push_back(t);
        }
  crystalmesh::CompressionMesh mesh;
  std::string error;
  if (!mesh.Build(points, tets, error))
  {
    std::cerr << "Kuhn box: " << error << "\n";
  }
  return mesh;
}

/** The mesh's positions as one 3n vector. */
inline Eigen::VectorXd Positions(const crystalmesh::CompressionMesh& mesh)
{
  return Eigen::Map<const Eigen::VectorXd>(mesh.X[0].data(), 3 * mesh.NumberOfNodes());
}
}

#endif
