// SPDX-License-Identifier: BSD-3-Clause
// A level set sampled on a regular grid (paper section 5): phi, its gradient,
// its Hessian and the principal curvatures anywhere in space.
#ifndef crystalmesh_LevelSetGrid_h
#define crystalmesh_LevelSetGrid_h

#include "CrystalMeshCoreModule.h"

#include <memory>
#include <vector>

namespace crystalmesh
{
/**
 * Phi is trilinear; gradient and Hessian are central differences at the grid
 * nodes, interpolated trilinearly, so all three are continuous. Principal
 * curvatures are the two non-normal eigenvalues of P H P / |grad phi| with
 * P = I - N N^T. Outside the grid, phi is extended by the distance to the
 * grid's box (phi(clamp(x)) + |x - clamp(x)|), which keeps far-away lattice
 * nodes positive. Negative inside. The Evaluate methods are const and safe
 * to call from several threads.
 */
class CRYSTALMESHCORE_EXPORT LevelSetGrid
{
public:
  LevelSetGrid() = default;
  // (Not copyable: Values may point into the grid's own Phi.)
  LevelSetGrid(const LevelSetGrid&) = delete;
  LevelSetGrid& operator=(const LevelSetGrid&) = delete;

  /**
   * Take phi at the nodes of a grid of `dimensions` points (at least 2 per
   * axis, x varying fastest) from `origin` with `spacing` (positive).
   */
  void Set(const int dimensions[3], const double origin[3], const double spacing[3],
    std::vector<double> phi);
  /**
   * The same, reading phi where it already is (an image's double or float
   * array) instead of a copy: `owner` keeps that memory alive as long as the
   * grid uses it. A big level set is then held once, not once more per stage.
   */
  void Set(const int dimensions[3], const double origin[3], const double spacing[3],
    const double* phi, std::shared_ptr<const void> owner);
  void Set(const int dimensions[3], const double origin[3], const double spacing[3],
    const float* phi, std::shared_ptr<const void> owner);

  double EvaluatePhi(const double x[3]) const;
  void EvaluateGradient(const double x[3], double gradient[3]) const;
  /** Row-major 3x3 Hessian. */
  void EvaluateHessian(const double x[3], double hessian[9]) const;
  /** k[0] >= k[1]; positive on convex parts of a shape (1/r on a sphere of radius r). */
  void EvaluatePrincipalCurvatures(const double x[3], double k[2]) const;

  /**
   * Move x along grad phi until phi(x) = target: Newton steps, at most
   * `iterations`, stopping within `tolerance`.
   */
  void ProjectToLevel(double x[3], double target, double tolerance, int iterations) const;

  /** The smallest grid spacing (the level set's voxel size). */
  double GetVoxelSize() const;
  /** Bounds of the region where phi <= 0, grown by one voxel. */
  void GetInsideBounds(double bounds[6]) const;
  double GetMinimumPhi() const { return this->MinPhi; }
  double GetMaximumPhi() const { return this->MaxPhi; }
  const int* GetDimensions() const { return this->Dimensions; }
  const double* GetOrigin() const { return this->Origin; }
  const double* GetSpacing() const { return this->Spacing; }

private:
  double Value(int i, int j, int k) const;
  void NodeGradient(int i, int j, int k, double g[3]) const;
  void NodeHessian(int i, int j, int k, double h[9]) const;
  // Cell index and local coordinates of a clamped point; returns |x - clamp(x)|.
  double Locate(const double x[3], int ijk[3], double t[3]) const;

  void Adopt(const int dimensions[3], const double origin[3], const double spacing[3],
    std::shared_ptr<const void> owner);

  // A surface's level set is double: a float in world units rounds
  // differently at each scale, so the same shape scaled would give another
  // mesh. Label images' (several per mesh) stay float, for their memory.
  std::vector<double> Phi;           // phi when the grid holds its own copy
  const double* Values = nullptr;    // phi, in Phi or in the owner's memory...
  const float* FloatValues = nullptr; // ...or there, as floats
  std::shared_ptr<const void> Owner; // keeps borrowed values alive
  int Dimensions[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double InsideBounds[6] = { 0, 0, 0, 0, 0, 0 };
  double MinPhi = 0;
  double MaxPhi = 0;
};
}

#endif
