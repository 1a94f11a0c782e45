// SPDX-License-Identifier: BSD-3-Clause
// crystalmesh::ComputeTetQuality against closed forms: the BCC tet (aspect
// sqrt 2, dihedral angles 60 and 90), the regular tet, a degenerate, an
// inverted one and a sliver. And the compression's metric for trials that
// move one corner (TetWithMovingCorner) against the whole computation, bit
// for bit, on random tets, good, bad and inverted.
#include "TestHarness.h"

#include "Common/TetQuality.h"
#include "Compression/QualityMetric.h"

#include <cmath>
#include <cstring>
#include <random>

namespace
{
void Compute(const double* p0, const double* p1, const double* p2, const double* p3, double& a,
  double& mn, double& mx, double& v)
{
  const crystalmesh::TetQuality q = crystalmesh::ComputeTetQuality(p0, p1, p2, p3);
  a = q.AspectRatio;
  mn = q.MinDihedral;
  mx = q.MaxDihedral;
  v = q.Volume;
}
}

int main()
{
  const double deg = 180.0 / M_PI;
  double a, mn, mx, v;

  // BCC tet: two cube centres one cube apart and two corners of their shared face.
  const double c0[3] = { 0.5, 0.5, 0.5 }, c1[3] = { 1.5, 0.5, 0.5 };
  const double q0[3] = { 1, 0, 0 }, q1[3] = { 1, 1, 0 };
  Compute(c0, c1, q0, q1, a, mn, mx, v);
  CHECK(std::abs(a - std::sqrt(2.0)) < 1e-12, "BCC aspect ratio " << a);
  CHECK(std::abs(mn - 60) < 1e-9 && std::abs(mx - 90) < 1e-9, "BCC dihedral " << mn << " " << mx);
  CHECK(std::abs(std::abs(v) - 1.0 / 12.0) < 1e-12, "BCC volume " << v);

  // Regular tet with unit edges: aspect = 1 / sqrt(2/3), dihedral acos(1/3).
  const double r0[3] = { 0, 0, 0 }, r1[3] = { 1, 0, 0 }, r2[3] = { 0.5, std::sqrt(3.0) / 2, 0 };
  const double r3[3] = { 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0) };
  Compute(r0, r1, r2, r3, a, mn, mx, v);
  CHECK(std::abs(a - 1.0 / std::sqrt(2.0 / 3.0)) < 1e-12, "regular aspect " << a);
  CHECK(std::abs(mn - std::acos(1.0 / 3.0) * deg) < 1e-9, "regular min dihedral " << mn);
  CHECK(std::abs(mx - std::acos(1.0 / 3.0) * deg) < 1e-9, "regular max dihedral " << mx);
  CHECK(v > 0 && std::abs(v - 1.0 / (6.0 * std::sqrt(2.0))) < 1e-12, "regular volume " << v);

  // Swapping two corners inverts it.
  Compute(r0, r2, r1, r3, a, mn, mx, v);
  CHECK(v < 0, "inverted tet has negative volume " << v);
  CHECK(std::abs(a - 1.0 / std::sqrt(2.0 / 3.0)) < 1e-12, "inverted aspect is unsigned " << a);

  // A flat tet.
  const double f3[3] = { 0.25, 0.25, 0 };
  Compute(r0, r1, r2, f3, a, mn, mx, v);
  CHECK(std::isinf(a) && v == 0 && mn == 0 && mx == 180, "flat tet " << a << " " << v);

  // A sliver: four nearly coplanar corners of a square.
  const double s0[3] = { 0, 0, 0 }, s1[3] = { 1, 1, 0 }, s2[3] = { 1, 0, 0.01 }, s3[3] = { 0, 1, 0.01 };
  Compute(s0, s1, s2, s3, a, mn, mx, v);
  CHECK(a > 50 && mn < 2 && mx > 178, "sliver " << a << " " << mn << " " << mx);

  // The moving corner's quality is the full computation's, bit for bit (the
  // pattern search's results must not depend on which one it uses), for
  // every corner, both metrics and positions that invert the tet too.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6);
  const double bcc[4][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 1, -1 }, { 1, 1, 1 } }; // positive
  const crystalmesh::QualityMetric metrics[2] = { crystalmesh::QualityMetric(),
    crystalmesh::QualityMetric::ShapeQuality() };
  int differ = 0, inverted = 0, trials = 0;
  for (int t = 0; t < 200; ++t)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        p[k][c] = bcc[k][c] + jitter(rng);
      }
    }
    for (int k = 0; k < 4; ++k)
    {
      const crystalmesh::TetWithMovingCorner moving(p[0], p[1], p[2], p[3], k);
      for (int trial = 0; trial < 5; ++trial)
      {
        double x[3];
        for (int c = 0; c < 3; ++c)
        {
          x[c] = p[k][c] + jitter(rng);
        }
        double q[4][3];
        std::memcpy(q, p, sizeof(q));
        std::memcpy(q[k], x, sizeof(x));
        for (const auto& metric : metrics)
        {
          const double whole = crystalmesh::TetOptimizationQuality(q[0], q[1], q[2], q[3], metric);
          const double part = moving.Quality(x, metric);
          differ += std::memcmp(&whole, &part, sizeof(double)) != 0 ? 1 : 0;
          inverted += whole == -INFINITY ? 1 : 0;
          ++trials;
        }
      }
    }
  }
  CHECK(differ == 0, "moving-corner quality differs from the whole in " << differ << " of " << trials);
  CHECK(inverted > 0 && inverted < trials / 2, "inverted trials " << inverted << " of " << trials);

  return TEST_RESULT();
}
