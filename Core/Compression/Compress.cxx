// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/Compress.h"

#include "Compression/Optimizer.h"
#include "Physics/PhysicsCompression.h"

namespace crystalmesh
{
//------------------------------------------------------------------------------
bool Compress(CompressionMesh& mesh, const TargetShape& shape, const CompressionSettings& settings,
  double finestEdge, const Progress& progress, CompressionReport& report, PhysicsReport& physics,
  std::string& error)
{
  const double fitTolerance = settings.FitTolerance * finestEdge;
  switch (settings.Method)
  {
    case CompressionSettings::OPTIMIZATION:
      return OptimizeCompression(
        mesh, shape, settings.Optimization, fitTolerance, progress, report, error);
    case CompressionSettings::MASS_SPRING:
    case CompressionSettings::FINITE_ELEMENT:
      return PhysicsCompression(mesh, shape, settings.Physics,
        settings.Method == CompressionSettings::FINITE_ELEMENT, fitTolerance, finestEdge, progress,
        report, physics, error);
    default:
      shape.MeasureFit(mesh, fitTolerance, report);
      return true;
  }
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
