// SPDX-License-Identifier: BSD-3-Clause
// Unit test of SurfaceProjector (Core/Compression/SurfaceProjector.h), which lands
// boundary nodes on the input surface: its binned, culled search must find
// the same closest distance as VTK's cell locator, near the surface, inside
// it, far outside it and beside a small second component; and the same
// surface scaled by 1e-6 or moved 1e6 from the origin, the same distances
// scaled (OpenVDB's closest point takes corners within 1e-7 for one).
#include "TestHarness.h"
#include "Compression/SurfaceProjector.h"

#include <vtkCellArray.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace
{
// A bumpy sphere of (rings x sectors) quads split into triangles, centred at c.
void AddBumpySphere(std::vector<std::array<double, 3>>& points,
  std::vector<std::array<vtkIdType, 3>>& triangles, const double c[3], double radius, int rings,
  int sectors)
{
  const vtkIdType first = static_cast<vtkIdType>(points.size());
  for (int r = 0; r <= rings; ++r)
  {
    const double theta = M_PI * r / rings;
    for (int s = 0; s < sectors; ++s)
    {
      const double phi = 2 * M_PI * s / sectors;
      const double rr = radius * (1 + 0.15 * std::sin(5 * theta) * std::cos(3 * phi));
      points.push_back({ c[0] + rr * std::sin(theta) * std::cos(phi),
        c[1] + rr * std::sin(theta) * std::sin(phi), c[2] + rr * std::cos(theta) });
    }
  }
  auto id = [&](int r, int s) { return first + r * sectors + (s % sectors); };
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      triangles.push_back({ id(r, s), id(r + 1, s), id(r + 1, s + 1) });
      triangles.push_back({ id(r, s), id(r + 1, s + 1), id(r, s + 1) });
    }
  }
}
}

int main()
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<vtkIdType, 3>> triangles;
  const double big[3] = { 0, 0, 0 }, small[3] = { 2.5, 0.3, -0.2 };
  AddBumpySphere(points, triangles, big, 1.0, 60, 90);
  AddBumpySphere(points, triangles, small, 0.1, 8, 12);

  crystalmesh::SurfaceProjector projector;
  CHECK(!projector.Build(points, {}, 0.05), "no triangles: Build fails");
  CHECK(projector.Build(points, triangles, 0.05), "Build");

  // The reference: VTK's locator over the same triangles.
  vtkNew<vtkPoints> vtkpts;
  vtkpts->SetDataTypeToDouble(); // the projector keeps doubles
  for (const auto& p : points)
  {
    vtkpts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles)
  {
    polys->InsertNextCell(3, t.data());
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(vtkpts);
  surface->SetPolys(polys);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();

  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0, wrong = 0;
  double worst = 0;
  auto compare = [&](const double x[3]) {
    double c[3], ref[3], dist2;
    vtkIdType cell;
    int subId;
    vtkNew<vtkGenericCell> scratch;
    const double d = projector.Closest(x, c);
    locator->FindClosestPoint(x, ref, scratch, cell, subId, dist2);
    const double error = std::abs(d - std::sqrt(dist2));
    double e[3];
    crystalmesh::Sub(c, x, e);
    // The distance is the distance to the point returned.
    const double self = std::abs(std::sqrt(crystalmesh::Dot(e, e)) - d);
    worst = std::max({ worst, error, self });
    wrong += (error > 1e-9 || self > 1e-12) ? 1 : 0;
    ++checked;
  };
  for (int n = 0; n < 3000; ++n)
  {
    // Near the big sphere's surface (the boundary's landing case) ...
    const double dir[3] = { unit(random), unit(random), unit(random) };
    const double len = std::sqrt(crystalmesh::Dot(dir, dir)) + 1e-30;
    const double r = 1 + 0.3 * unit(random);
    const double near[3] = { r * dir[0] / len, r * dir[1] / len, r * dir[2] / len };
    compare(near);
    // ... anywhere in a box five times the shape's size ...
    const double far[3] = { 5 * unit(random), 5 * unit(random), 5 * unit(random) };
    compare(far);
    // ... and close to the small component.
    const double beside[3] = { small[0] + 0.3 * unit(random), small[1] + 0.3 * unit(random),
      small[2] + 0.3 * unit(random) };
    compare(beside);
  }
  std::cout << checked << " queries, worst difference from vtkStaticCellLocator " << worst
            << std::endl;
  CHECK(wrong == 0, wrong << " of " << checked << " closest distances differ from the locator's");

  // The same surface and queries, tiny or far away.
  for (const auto& frame : { std::array<double, 2>{ 1e-6, 0 }, std::array<double, 2>{ 1, 1e6 } })
  {
    auto moved = [&](const double x[3], double y[3]) {
      for (int k = 0; k < 3; ++k)
      {
        y[k] = x[k] * frame[0] + frame[1];
      }
    };
    std::vector<std::array<double, 3>> other(points.size());
    for (size_t i = 0; i < points.size(); ++i)
    {
      moved(points[i].data(), other[i].data());
    }
    crystalmesh::SurfaceProjector there;
    CHECK(there.Build(other, triangles, 0.05 * frame[0]), "Build, moved");
    std::mt19937 again(11);
    int off = 0;
    double worstThere = 0;
    for (int n = 0; n < 3000; ++n)
    {
      const double x[3] = { 1.5 * unit(again), 1.5 * unit(again), 1.5 * unit(again) };
      double y[3], c[3], cy[3];
      moved(x, y);
      const double d = projector.Closest(x, c), dy = there.Closest(y, cy);
      const double error = std::abs(dy / frame[0] - d);
      worstThere = std::max(worstThere, error);
      off += error > 1e-9 ? 1 : 0;
    }
    std::cout << "scaled by " << frame[0] << ", moved by " << frame[1]
              << ": worst difference, in the first frame's units, " << worstThere << std::endl;
    CHECK(off == 0, off << " of 3000 closest distances at scale " << frame[0] << " and offset "
                        << frame[1] << " differ from the first frame's");
  }
  return TEST_RESULT();
}
