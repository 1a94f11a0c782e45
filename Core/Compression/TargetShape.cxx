// SPDX-License-Identifier: BSD-3-Clause
#include "Compression/TargetShape.h"

#include "Compression/CompressionMesh.h"
#include "Compression/SurfaceProjector.h"
#include "LevelSet/LevelSetGrid.h"

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
//------------------------------------------------------------------------------
TargetShape::TargetShape(const LevelSetGrid& levelSet, const SurfaceProjector* surface)
  : Phi(levelSet)
  , Projector(surface)
{
}

//------------------------------------------------------------------------------
double TargetShape::Distance(const double x[3]) const
{
  double c[3];
  return this->Projector ? this->Projector->Closest(x, c) : std::abs(this->Phi.EvaluatePhi(x));
}

//------------------------------------------------------------------------------
void TargetShape::Land(double x[3], double slack, double tolerance) const
{
  if (this->Projector)
  {
    double c[3];
    const double d = this->Projector->Closest(x, c);
    const double keep = d > slack ? slack / d : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      x[k] = c[k] + keep * (x[k] - c[k]);
    }
    return;
  }
  const double phi = this->Phi.EvaluatePhi(x);
  if (std::abs(phi) > slack)
  {
    this->Phi.ProjectToLevel(x, std::copysign(slack, phi), tolerance, 3);
  }
}

//------------------------------------------------------------------------------
void TargetShape::MeasureFit(
  const CompressionMesh& mesh, double tolerance, CompressionReport& report) const
{
  report.MaxBoundaryDistance = 0;
  report.BoundaryNodesOff = 0;
  for (vtkIdType i = 0; i < mesh.NumberOfNodes(); ++i)
  {
    if (mesh.Boundary[i])
    {
      const double d = this->Distance(mesh.X[i].data());
      report.MaxBoundaryDistance = std::max(report.MaxBoundaryDistance, d);
      report.BoundaryNodesOff += d > tolerance ? 1 : 0;
    }
  }
}
}
