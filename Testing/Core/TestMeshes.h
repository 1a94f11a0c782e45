// SPDX-License-Identifier: BSD-3-Clause
// Small meshes the Core unit tests share.
#ifndef CrystalMeshTestMeshes_h
#define CrystalMeshTestMeshes_h

#include "Compression/CompressionMesh.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace crystalmesh_test
{
using SurfacePoints = std::vector<std::array<float, 3>>;
using SurfaceTriangles = std::vector<std::array<uint32_t, 3>>;

// A UV sphere, outward (or inward when flipped); only the upper part
// (z > cut x radius) when cut > -1, leaving a hole below. Its points are
// floats (the winding number's type) in either point type.
template <typename Points>
inline void Sphere(const double centre[3], double radius, bool flip, double cut, Points& points,
  SurfaceTriangles& triangles)
{
  const int nu = 48, nv = 24;
  const uint32_t base = static_cast<uint32_t>(points.size());
  for (int j = 0; j <= nv; ++j)
  {
    const double theta = 3.14159265358979 * j / nv;
    for (int i = 0; i < nu; ++i)
    {
      const double phi = 2 * 3.14159265358979 * i / nu;
      points.push_back({ static_cast<float>(centre[0] + radius * std::sin(theta) * std::cos(phi)),
        static_cast<float>(centre[1] + radius * std::sin(theta) * std::sin(phi)),
        static_cast<float>(centre[2] + radius * std::cos(theta)) });
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    if (std::cos(3.14159265358979 * (j + 1) / nv) < cut)
    {
      continue; // below the cut: the hole
    }
    for (int i = 0; i < nu; ++i)
    {
      const uint32_t a = base + j * nu + i, b = base + j * nu + (i + 1) % nu;
      const uint32_t c = a + nu, d = b + nu;
      // Outward: seen from outside, counter-clockwise.
      std::array<uint32_t, 3> t1{ a, c, d }, t2{ a, d, b };
      if (flip)
      {
        std::swap(t1[1], t1[2]);
        std::swap(t2[1], t2[2]);
      }
      triangles.push_back(t1);
      triangles.push_back(t2);
    }
  }
}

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
