// SPDX-License-Identifier: BSD-3-Clause
// crystalmesh::ComputeTetQuality against closed forms: the BCC tet (aspect
// sqrt 2, dihedral angles 60 and 90), the regular tet, a degenerate, an
// inverted one and a sliver.
#include "TestHarness.h"

#include "Common/TetQuality.h"

#include <cmath>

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

  return TEST_RESULT();
}
