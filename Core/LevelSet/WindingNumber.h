// SPDX-License-Identifier: BSD-3-Clause
// Inside and outside of any triangle set, closed or not: the generalized
// winding number (Jacobson, Kavan, Sorkine-Hornung 2013), made fast by a
// tree of dipoles (Barill, Dickson, Schmidt, Levin, Jacobson 2018).
#ifndef crystalmesh_WindingNumber_h
#define crystalmesh_WindingNumber_h

#include "CrystalMeshCoreModule.h"

#include <array>
#include <cstdint>
#include <vector>

namespace crystalmesh
{
/**
 * w(p) = (1/4 pi) sum of the signed solid angles of the triangles seen from
 * p: 1 inside a closed outward surface, 0 outside, and a smooth, harmonic
 * field for open, overlapping or badly oriented ones, in which w > 1/2 is a
 * robust "inside" (holes are spanned by its 1/2 isosurface).
 *
 * Evaluate() walks a bounding-volume tree: a node whose triangles lie within
 * a ball of radius r about their area-weighted centre c, seen from farther
 * than Accuracy x r, counts as one dipole, (c - p) . N / (4 pi |c - p|^3),
 * N the sum of its triangles' area vectors, plus the first- and
 * second-order Taylor terms of the kernel about c (the triangles' area
 * moments, integrated exactly); nearer nodes are opened, and leaves summed
 * exactly. TestWindingNumber measures the error (far below the jump of 1
 * across a surface). Triangles are taken as given (their corner order is their
 * orientation); degenerate ones contribute nothing.
 */
class CRYSTALMESHCORE_EXPORT WindingNumber
{
public:
  WindingNumber(const std::vector<std::array<float, 3>>& points,
    const std::vector<std::array<uint32_t, 3>>& triangles, double accuracy = 2.0);

  /** w(p) by the tree of dipoles. Thread-safe. */
  double Evaluate(const double p[3]) const { return this->Evaluate(p, this->Accuracy); }
  /** The same, opening nodes nearer than `accuracy` x their radius (slower, closer). */
  double Evaluate(const double p[3], double accuracy) const;

  /** w(p) summed over every triangle exactly: the reference for tests. */
  double Exact(const double p[3]) const;

  /** The signed solid angle of triangle abc seen from p (Van Oosterom and Strackee). */
  static double SolidAngle(const double a[3], const double b[3], const double c[3], const double p[3]);

private:
  struct Node
  {
    double Centre[3];
    double AreaVector[3]; // the sum of the triangles' area vectors
    double Moment[9];     // sum over triangles of a_i int (x - c)_j: the first-order term
    double Spread[27];    // sum of a_i int (x - c)_j (x - c)_k / area: the second-order term
    double Radius;        // the ball about Centre holding the triangles
    uint32_t First, Count; // the node's triangles, Order[First .. First + Count)
    int32_t Left = -1, Right = -1;
  };
  int32_t Build(uint32_t first, uint32_t count);
  double Leaf(const Node& node, const double p[3]) const;

  std::vector<std::array<double, 9>> Triangles; // corners, in tree order
  std::vector<Node> Nodes;
  double Accuracy;
};
}

#endif
