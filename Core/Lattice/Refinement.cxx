// SPDX-License-Identifier: BSD-3-Clause
#include "Lattice/Refinement.h"

#include "Common/Geometry.h"
#include "Common/Memory.h"
#include "LevelSet/LevelSetGrid.h"
#include "LevelSet/MaterialLevelSets.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crystalmesh
{
namespace
{
// The paper's section 5 interface test, plus the largest |k1| + |k2| seen
// near the interface (for the curvature criterion).
struct InterfaceProbe
{
  // The body's level set, then (several materials) each material's: a
  // material's boundary holds its interfaces, so the tets that meet any of
  // them are the tets at the outer surface or at an interface.
  std::vector<const LevelSetGrid*> Grids;
  const LatticeFrame& Frame;
  double Voxel;

  // Returns whether the tet meets phi = 0 of any grid; `curvature` gets max
  // |k1|+|k2| over the samples within a voxel of it (when asked for).
  bool Meets(const RedTet& t, double& longest, double* curvature) const
  {
    double x[4][3];
    longest = 0;
    for (int k = 0; k < 4; ++k)
    {
      this->Frame.Position(t.V[k], x[k]);
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        longest = std::max(longest, std::sqrt(Distance2(x[i], x[j])));
      }
    }
    bool meets = false;
    double kmax = 0;
    for (const LevelSetGrid* grid : this->Grids)
    {
      double k = 0;
      if (this->MeetsOne(*grid, x, longest, curvature ? &k : nullptr))
      {
        meets = true;
        kmax = std::max(kmax, k);
        if (!curvature)
        {
          break;
        }
      }
    }
    if (curvature)
    {
      *curvature = kmax;
    }
    return meets;
  }

  bool MeetsOne(const LevelSetGrid& grid, const double x[4][3], double longest, double* curvature) const
  {
    double phi[4];
    for (int k = 0; k < 4; ++k)
    {
      phi[k] = grid.EvaluatePhi(x[k]);
    }
    const double lo = *std::min_element(phi, phi + 4), hi = *std::max_element(phi, phi + 4);
    const double nearest = std::min(std::abs(lo), std::abs(hi));
    if ((lo > 0 || hi < 0) && Exceeds(nearest, longest))
    {
      return false; // no node is within an edge of the surface
    }
    const bool signChange = lo <= 0 && hi >= 0;
    if (signChange && !curvature)
    {
      return true;
    }
    return this->Sample(grid, x, longest, curvature, signChange);
  }

  // Phi sampled at the level set's voxel size over the tet with corners x.
  bool Sample(const LevelSetGrid& grid, const double x[4][3], double longest, double* curvature,
    bool meets) const
  {
    const int n = std::clamp(static_cast<int>(StepsToCover(longest, this->Voxel)), 1, 16);
    double kmax = 0;
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        for (int k = 0; i + j + k <= n; ++k)
        {
          const int l = n - i - j - k;
          double s[3];
          for (int a = 0; a < 3; ++a)
          {
            s[a] = (i * x[0][a] + j * x[1][a] + k * x[2][a] + l * x[3][a]) / n;
          }
          if (FallsShort(std::abs(grid.EvaluatePhi(s)), this->Voxel))
          {
            meets = true;
            if (!curvature)
            {
              return true;
            }
            double kk[2];
            grid.EvaluatePrincipalCurvatures(s, kk);
            kmax = std::max(kmax, std::abs(kk[0]) + std::abs(kk[1]));
          }
        }
      }
    }
    if (curvature)
    {
      *curvature = kmax;
    }
    return meets;
  }
};

// Refuse a refinement whose coordinates or estimated memory would not fit.
bool CheckSize(const RedGreenHierarchy& hierarchy, const InterfaceProbe& probe, int target,
  int deepest, const RefinementSettings& settings, std::string& error)
{
  std::ostringstream msg;
  if (hierarchy.LargestCoordinate() >= (1 << RedGreenHierarchy::KeyBits))
  {
    msg << "the lattice at " << target << " levels needs coordinates beyond 2^21; use fewer "
        << "levels or a coarser lattice";
    error = msg.str();
    return false;
  }
  // Memory: interface tets roughly quadruple per level.
  size_t interface = 0;
  for (const RedTet& t : hierarchy.Leaves)
  {
    double longest;
    interface += (t.Level < target && probe.Meets(t, longest, nullptr)) ? 1 : 0;
  }
  const double bytesPerTet = 320; // leaves, emitted tets, the grid and its arrays
  auto estimate = [&](int levelsBelow) {
    return (hierarchy.Leaves.size() + 6.0 * interface * std::pow(4.0, levelsBelow)) * bytesPerTet;
  };
  const double limit = EffectiveMemoryLimit(settings.MemoryLimit);
  const int below = std::max(0, settings.MaxLevel - deepest);
  if (settings.RefineInterface && estimate(below) > limit)
  {
    int fits = below;
    while (fits > 0 && estimate(fits) > limit)
    {
      --fits;
    }
    msg << "refining to " << settings.MaxLevel << " levels would need about "
        << estimate(below) / 1073741824.0 << " GiB, more than the " << limit / 1073741824.0
        << " GiB allowed; use at most " << deepest + fits << " levels (MaxLevel), or a coarser "
        << "lattice";
    error = msg.str();
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
std::string CheckRefinementSettings(const RefinementSettings& settings)
{
  std::ostringstream msg;
  if (settings.MaxLevel < 0 || settings.MaxLevel > 12)
  {
    msg << "MaxLevel must be between 0 and 12, got " << settings.MaxLevel;
  }
  else if (settings.RefineCurvature &&
    !(settings.CurvatureFactor > 0 && std::isfinite(settings.CurvatureFactor)))
  {
    msg << "CurvatureFactor must be positive, got " << settings.CurvatureFactor;
  }
  return msg.str();
}

//------------------------------------------------------------------------------
bool RefineHierarchy(RedGreenHierarchy& hierarchy, int deepest, LatticeFrame& frame,
  const LevelSetGrid& levelSet, const RefinementSettings& settings, const Progress& progress,
  std::vector<uint8_t>& masks, std::string& error, const MaterialLevelSets* materials)
{
  // Express every level up to the target in integer coordinates.
  const int inLevel = frame.FinestLevel();
  const int target = std::max({ settings.MaxLevel, inLevel, deepest });
  hierarchy.RefineUnits(target - inLevel);
  frame.Unit = frame.CoarseCellSize / std::exp2(target + 1);
  InterfaceProbe probe{ { &levelSet }, frame, levelSet.GetVoxelSize() };
  if (materials)
  {
    probe.Grids.insert(probe.Grids.end(), materials->Phi.begin(), materials->Phi.end());
  }
  if (!CheckSize(hierarchy, probe, target, deepest, settings, error))
  {
    return false;
  }
  if (progress)
  {
    progress(0.1);
  }

  // Refine to the fixed point of criteria, grading and green closure.
  auto wantsSplit = [&](const RedTet& t) {
    if (!std::isnan(t.Indicator) && t.Indicator > settings.IndicatorThreshold)
    {
      return true;
    }
    if (!settings.RefineInterface && !settings.RefineCurvature)
    {
      return false;
    }
    double longest, curvature = 0;
    const bool curvatureOnly = settings.RefineCurvature && !settings.RefineInterface;
    if (!probe.Meets(t, longest, curvatureOnly ? &curvature : nullptr))
    {
      return false;
    }
    return settings.RefineInterface || longest * curvature > settings.CurvatureFactor;
  };
  if (!hierarchy.Refine(wantsSplit, SubProgress(progress, 0.1, 0.8), masks))
  {
    error = "refinement aborted";
    return false;
  }
  // Indicators ask once per run: the children of an indicated tet do not inherit it.
  hierarchy.Canonicalize();
  hierarchy.Close(masks);
  return true;
}
}
