// SPDX-License-Identifier: BSD-3-Clause
// The red-green hierarchy on the BCC lattice (paper section 4): the one
// implementation the refinement and the selection's bisections share.
//
// A mesh is held as its red leaves: every red tet that has not been split
// 1:8. A leaf whose edges carry midpoints of finer neighbours is emitted as a
// green family (figure 2's three patterns); otherwise as itself. All corners
// are integer lattice coordinates in units of H / 2^(MaxLevel+1), so node
// identity and T-junctions are exact integer questions.
#ifndef crystalmesh_RedGreen_h
#define crystalmesh_RedGreen_h

#include "CrystalMeshCoreModule.h"

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_set>
#include <vector>

namespace crystalmesh
{
using LatticePoint = std::array<int32_t, 3>;

struct RedTet
{
  std::array<LatticePoint, 4> V;
  int Level = 0;
  // The refinement criteria said no for this leaf; they are not asked again.
  bool Settled = false;
  // A user's per-cell refinement indicator carried from the input mesh
  // (children do not inherit it); NaN when there is none.
  float Indicator = std::numeric_limits<float>::quiet_NaN();
};

// One output tetrahedron: corners, level, green flag and family.
struct EmittedTet
{
  std::array<LatticePoint, 4> V;
  int Level;
  bool Green;
  int64_t Family; // index of the red parent among the leaves, -1 for red tets
  int64_t Leaf;   // index of the leaf it comes from (itself, or its red parent)
};

class CRYSTALMESHCORE_EXPORT RedGreenHierarchy
{
public:
  std::vector<RedTet> Leaves;
  int MaxLevel = 0; // the finest level the coordinates can express
  // Edge midpoints that must be nodes whatever the leaves say (the
  // selector's bisections); grading and closure treat them as vertices.
  std::unordered_set<uint64_t> Forced;

  // A key packs a point's three coordinates, KeyBits each.
  static constexpr int KeyBits = 21;
  static uint64_t Key(const LatticePoint& p)
  {
    return static_cast<uint64_t>(p[0]) | (static_cast<uint64_t>(p[1]) << KeyBits) |
      (static_cast<uint64_t>(p[2]) << (2 * KeyBits));
  }
  static LatticePoint Unkey(uint64_t k)
  {
    const uint64_t m = (uint64_t(1) << KeyBits) - 1;
    return { static_cast<int32_t>(k & m), static_cast<int32_t>((k >> KeyBits) & m),
      static_cast<int32_t>(k >> (2 * KeyBits)) };
  }
  /** The largest coordinate of any leaf corner (keys need it below 2^KeyBits). */
  int32_t LargestCoordinate() const;
  static LatticePoint Midpoint(const LatticePoint& a, const LatticePoint& b)
  {
    return { (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2 };
  }
  /** Swap two corners if needed so that the tet is positively oriented. */
  static void Orient(std::array<LatticePoint, 4>& v);

  /** The eight red children (1:8, shortest interior diagonal). */
  static void RedChildren(const RedTet& t, RedTet children[8]);

  /** Complete a mask of marked edges to one of figure 2's patterns, or 0x3f (red). */
  static uint8_t CloseEdgeMask(uint8_t mask);

  /** Green children of `t` for a closed, non-red mask; returns how many (2 or 4). */
  static int GreenChildren(const RedTet& t, uint8_t mask, std::array<LatticePoint, 4> out[4]);

  /** Multiply every coordinate by 2^levels and raise MaxLevel accordingly. */
  void RefineUnits(int levels);

  /** Split the leaves whose flag is set into their red children. */
  void SplitLeaves(const std::vector<char>& split);

  /**
   * Keep the mesh 1-irregular: split every leaf that has a vertex of another
   * leaf two or more levels finer on its boundary (beyond its edge
   * midpoints); `extra` adds points that will be vertices too (midpoints
   * the green closure introduced). Returns the number of leaves split.
   */
  size_t Grade(const std::unordered_set<uint64_t>* extra = nullptr);

  /**
   * Green closure: mark each leaf's edges that carry a vertex, complete the
   * marks to a pattern (adding midpoints), and split red the leaves whose
   * marks fit no pattern, until nothing changes. Returns the leaves split;
   * `masks` holds each leaf's final edge mask.
   */
  size_t Close(std::vector<uint8_t>& masks);

  /**
   * Run `wantsSplit` (criteria) on unsettled leaves below MaxLevel, grading
   * and closure to their common fixed point, so the result does not depend on
   * the order or on how many runs led to it. `progress(f)` returns true to abort.
   */
  bool Refine(const std::function<bool(const RedTet&)>& wantsSplit,
    const std::function<bool(double)>& progress, std::vector<uint8_t>& masks);

  /** Sort leaves canonically (by their sorted corner keys). */
  void Canonicalize();

  /** The conforming tets: red leaves and green families, in leaf order. */
  std::vector<EmittedTet> Emit(const std::vector<uint8_t>& masks) const;

  /** Keys of every leaf corner. */
  std::unordered_set<uint64_t> Vertices() const;
};
}

#endif
