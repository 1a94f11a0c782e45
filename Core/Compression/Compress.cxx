// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/Compress.h"

#include "Compression/Optimizer.h"
#include "Compression/TargetShape.h"
#include "LevelSet/LevelSetGrid.h"
#include "Physics/PhysicsCompression.h"

namespace crystalmesh
{
//------------------------------------------------------------------------------
namespace
{
// A node outside the level set's image has left the shape for good (a
// projection along a vanishing gradient, as thin slabs of a soup's inside
// can have): say so rather than return a broken mesh.
bool StayedInBox(const CompressionMesh& mesh, const TargetShape& shape, std::string& error)
{
  const LevelSetGrid& grid = shape.LevelSet();
  const double* o = grid.GetOrigin();
  const double* h = grid.GetSpacing();
  const int* d = grid.GetDimensions();
  for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double t = (mesh.X[i][a] - o[a]) / h[a];
      if (!(t >= -1 && t <= d[a]))
      {
        error = "the compression diverged: a boundary node left the level set's image. The "
                "shape's inside is too thin for this lattice (as overlapping open sheets make "
                "it); raise NumberOfCells or Levels, or give a closed surface";
        return false;
      }
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool Compress(CompressionMesh& mesh, const TargetShape& shape, const CompressionSettings& settings,
  double finestEdge, const Progress& progress, CompressionReport& report, PhysicsReport& physics,
  std::string& error)
{
  const double fitTolerance = settings.FitTolerance * finestEdge;
  bool done = true;
  switch (settings.Method)
  {
    case CompressionSettings::OPTIMIZATION:
      done = OptimizeCompression(
        mesh, shape, settings.Optimization, fitTolerance, finestEdge, progress, report, error);
      break;
    case CompressionSettings::MASS_SPRING:
    case CompressionSettings::FINITE_ELEMENT:
    {
      // The physics ends where forces balance, not where every tet is good:
      // the final polish takes the few bad tets it leaves (issue 12).
      const bool polish = settings.Physics.FinalPolish;
      done = PhysicsCompression(mesh, shape, settings.Physics,
               settings.Method == CompressionSettings::FINITE_ELEMENT, fitTolerance, finestEdge,
               polish ? SubProgress(progress, 0, 0.9) : progress, report, physics, error) &&
        (!polish ||
          PolishCompressedMesh(mesh, shape, settings.Optimization, fitTolerance, finestEdge,
            SubProgress(progress, 0.9, 1), report, error));
      break;
    }
    default:
      shape.MeasureFit(mesh, fitTolerance, report);
      return true;
  }
  return done && StayedInBox(mesh, shape, error);
}

//------------------------------------------------------------------------------
const char* CompressionMethodName(int method)
{
  switch (method)
  {
    case CompressionSettings::OPTIMIZATION:
      return "Optimization";
    case CompressionSettings::MASS_SPRING:
      return "MassSpring";
    case CompressionSettings::FINITE_ELEMENT:
      return "FiniteElement";
    default:
      return "None";
  }
}
}
