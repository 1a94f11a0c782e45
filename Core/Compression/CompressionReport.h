// SPDX-License-Identifier: BSD-3-Clause
// What a compression run reports, whichever method ran.
#ifndef crystalmesh_CompressionReport_h
#define crystalmesh_CompressionReport_h

#include "vtkType.h"

namespace crystalmesh
{
struct CompressionReport
{
  int Sweeps = 0;                   // optimization sweeps, or physics steps
  double MeanOptimizedFraction = 0; // nodes pattern-searched per sweep / nodes
  double MaxBoundaryDistance = 0;   // max distance from a boundary node to the shape
  vtkIdType BoundaryNodesOff = 0;   // boundary nodes still beyond the fit tolerance
  double WorstQuality = 0;          // min tet metric afterwards
  vtkIdType CollapsedEdges = 0;     // edges collapsed by the mend
  vtkIdType SplitEdges = 0;         // edges the mend split at a new node
  vtkIdType Flips = 0;              // and 2-3 flips and edge removals
  // How far the relax let the boundary stand off a level set's zero, by
  // design (world units; 0: no relax ran).
  double RelaxBand = 0;
};

/** What the physics-based methods report besides. */
struct PhysicsReport
{
  int Steps = 0;
  int ForceSteps = 0;
  double TimeStep = 0;
  double MeanCGIterations = 0;
  vtkIdType LimitedAltitudes = 0; // summed over steps
  bool Fitted = false;            // stopped because the boundary fits (else the step limit)
};
}

#endif
