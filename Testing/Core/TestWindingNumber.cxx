// SPDX-License-Identifier: BSD-3-Clause
// The winding number: 1 inside and 0 outside a closed outward sphere, -1
// inside a flipped one, 2 where two overlap; close to 1/2 across the hole
// of a sphere cut below z = -0.5; and the tree of dipoles agrees with the
// exact sum at random points near and far (to 1e-2 at the default
// accuracy, 4e-3 measured, and closer when it is raised).
#include "LevelSet/WindingNumber.h"

#include "TestHarness.h"
#include "TestMeshes.h"

#include <cmath>
#include <random>

using crystalmesh_test::Sphere;
using Points = crystalmesh_test::SurfacePoints;
using Triangles = crystalmesh_test::SurfaceTriangles;

int main()
{
  const double origin[3] = { 0, 0, 0 }, shifted[3] = { 0.8, 0, 0 };
  {
    Points p;
    Triangles t;
    Sphere(origin, 1.0, false, -2, p, t);
    crystalmesh::WindingNumber w(p, t);
    const double inside[3] = { 0.1, 0.2, -0.3 }, outside[3] = { 1.5, 0.2, 0 };
    CHECK(std::abs(w.Evaluate(inside) - 1) < 5e-3, "1 inside a closed sphere: " << w.Evaluate(inside));
    CHECK(std::abs(w.Evaluate(outside)) < 5e-3, "0 outside it: " << w.Evaluate(outside));
  }
  {
    Points p;
    Triangles t;
    Sphere(origin, 1.0, true, -2, p, t);
    crystalmesh::WindingNumber w(p, t);
    const double inside[3] = { 0.1, 0.2, -0.3 };
    CHECK(std::abs(w.Evaluate(inside) + 1) < 5e-3, "-1 inside a flipped sphere: " << w.Evaluate(inside));
  }
  {
    Points p;
    Triangles t;
    Sphere(origin, 1.0, false, -2, p, t);
    Sphere(shifted, 1.0, false, -2, p, t);
    crystalmesh::WindingNumber w(p, t);
    const double both[3] = { 0.4, 0, 0 }, one[3] = { -0.6, 0, 0 };
    CHECK(std::abs(w.Evaluate(both) - 2) < 2e-2, "2 where two spheres overlap: " << w.Evaluate(both));
    CHECK(std::abs(w.Evaluate(one) - 1) < 2e-2, "1 in one of them: " << w.Evaluate(one));
  }
  {
    // Open below z = -0.5: the hole's disc (z = -0.5) is spanned near
    // w = 1/2; above it is inside, far below outside.
    Points p;
    Triangles t;
    Sphere(origin, 1.0, false, -0.5, p, t);
    crystalmesh::WindingNumber w(p, t);
    const double middle[3] = { 0, 0, 0.2 }, hole[3] = { 0, 0, -0.5 }, below[3] = { 0, 0, -3 };
    CHECK(w.Evaluate(middle) > 0.75, "inside an open sphere: " << w.Evaluate(middle));
    CHECK(std::abs(w.Evaluate(hole) - 0.5) < 0.1, "about 1/2 in its hole: " << w.Evaluate(hole));
    CHECK(w.Evaluate(below) < 0.1, "outside, below the hole: " << w.Evaluate(below));
  }
  {
    // The tree against the exact sum, at random points in and around two
    // overlapping spheres with a hole.
    Points p;
    Triangles t;
    Sphere(origin, 1.0, false, -0.3, p, t);
    Sphere(shifted, 0.7, true, -2, p, t);
    crystalmesh::WindingNumber fast(p, t), finer(p, t, 4.0);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    double worst = 0, worstFiner = 0;
    for (int i = 0; i < 3000; ++i)
    {
      const double x[3] = { u(random), u(random), u(random) };
      const double exact = fast.Exact(x);
      worst = std::max(worst, std::abs(fast.Evaluate(x) - exact));
      worstFiner = std::max(worstFiner, std::abs(finer.Evaluate(x) - exact));
    }
    std::cout << "tree against exact: worst " << worst << " (accuracy 2), " << worstFiner
              << " (accuracy 4), " << t.size() << " triangles" << std::endl;
    CHECK(worst < 1e-2, "the tree agrees with the exact sum: " << worst);
    CHECK(worstFiner < worst, "a higher accuracy is closer: " << worstFiner << " vs " << worst);
  }
  return TEST_RESULT();
}
