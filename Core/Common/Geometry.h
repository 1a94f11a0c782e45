// SPDX-License-Identifier: BSD-3-Clause
// The one geometry header: vectors on double[3], the tables of a tetrahedron's
// corners, edges and faces (one numbering for the whole project), and volumes.
#ifndef crystalmesh_Geometry_h
#define crystalmesh_Geometry_h

#include <array>
#include <cmath>

namespace crystalmesh
{
/** A point or vector in space. */
using Point = std::array<double, 3>;

/**
 * How many steps of `step` cover `length`: ceil(length / step), except that
 * a quotient within 1e-9 (relative) above a whole number counts as that
 * number. A length divided by (length / n) comes out a hair above n at some
 * scales and not at others, and a step more would move the whole grid: the
 * same shape scaled must get the same grid.
 */
inline double StepsToCover(double length, double step)
{
  const double q = length / step;
  return std::ceil(q - 1e-9 * std::abs(q));
}

/**
 * Whether `x` is above (Exceeds) or below (FallsShort) a positive `limit` by
 * more than rounding (1e-9 relative). A distance that equals its limit in
 * exact arithmetic is common (a chamfered distance is a whole number of
 * voxels, and so is a lattice edge) and comes out a hair either side at
 * another scale: with the margin it is on one side at every scale.
 */
inline bool Exceeds(double x, double limit)
{
  return x > limit * (1 + 1e-9);
}
inline bool FallsShort(double x, double limit)
{
  return x < limit * (1 - 1e-9);
}

/**
 * A tetrahedron's six edges (corner pairs). Edge e and edge OppositeEdge[e]
 * share no corner.
 */
inline constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
inline constexpr int OppositeEdge[6] = { 5, 4, 3, 2, 1, 0 };
/** The three edges at each corner. */
inline constexpr int CornerEdges[4][3] = { { 0, 1, 2 }, { 0, 3, 4 }, { 1, 3, 5 }, { 2, 4, 5 } };

/**
 * Face k of a tet is the one opposite corner k. TetFaces[k] lists its corners
 * so that the normal (c1 - c0) x (c2 - c0) points out of a positively
 * oriented tet; OtherCorners[k] lists the same corners in increasing order;
 * FaceEdges[k] are its three edges.
 */
inline constexpr int TetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
inline constexpr int OtherCorners[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
inline constexpr int FaceEdges[4][3] = { { 3, 4, 5 }, { 1, 2, 5 }, { 0, 2, 4 }, { 0, 1, 3 } };

inline void Sub(const double* a, const double* b, double* c)
{
  c[0] = a[0] - b[0];
  c[1] = a[1] - b[1];
  c[2] = a[2] - b[2];
}

inline double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline void Cross(const double* a, const double* b, double* c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

inline double Norm(const double* a)
{
  return std::sqrt(Dot(a, a));
}

/** The squared distance between two points. */
inline double Distance2(const double* a, const double* b)
{
  double d[3];
  Sub(a, b, d);
  return Dot(d, d);
}

/** Six times the signed volume of tet p0 p1 p2 p3: ((p1 - p0) x (p2 - p0)) . (p3 - p0). */
inline double Volume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  double a[3], b[3], c[3], n[3];
  Sub(p1, p0, a);
  Sub(p2, p0, b);
  Sub(p3, p0, c);
  Cross(a, b, n);
  return Dot(n, c);
}

/** Radians to degrees (the factor VTK's vtkMath uses, so angles match its filters'). */
inline double Degrees(double radians)
{
  return radians * 57.29577951308232;
}
}

#endif
