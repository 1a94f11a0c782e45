// SPDX-License-Identifier: BSD-3-Clause
// The deformation simulation of paper section 10: a tet mesh made of the
// muscle (Physics/Muscle.h) contracted, compressed or twisted, stepped by the
// same integrator as the physics-based compression, frame by frame.
#ifndef crystalmesh_DeformationSimulation_h
#define crystalmesh_DeformationSimulation_h

#include "CrystalMeshCoreModule.h"
#include "Common/Progress.h"
#include "Compression/CompressionMesh.h"
#include "Settings.h"

#include <array>
#include <string>
#include <vector>

namespace crystalmesh
{
/** The principal axis of the points (largest eigenvector of their covariance) and their centroid. */
CRYSTALMESHCORE_EXPORT void PrincipalAxis(const std::vector<Point>& points, double axis[3], double center[3]);

/** The load (0..1) of a scenario at time t: a smooth ramp, or the sin^2 activation of a contraction. */
CRYSTALMESHCORE_EXPORT double ScenarioLoad(int scenario, double t, double duration);

struct DeformationFrame
{
  double Time = 0;
  double Load = 0;       // the scenario's loading parameter (0..1) or activation
  double Energy = 0;     // elastic + kinetic
  std::vector<double> X; // 3n positions
};

struct DeformationResult
{
  std::vector<DeformationFrame> Frames;
  std::vector<char> Fixed; // per node: held (end A or B)
  std::array<double, 3> Axis{}, Center{};
  double Length = 0;
  double TimeStep = 0;
  long long Steps = 0;
  int StepsPerFrame = 0; // taken (at least the settings')
  double MeanCGIterations = 0;
  double Seconds = 0;
  std::string Warning; // the run stopped early (diverged): why
};

/**
 * Run a scenario on the mesh (tets positive) with the muscle material
 * (fibres per tet; empty: along the axis; a tissue per tet, may be empty:
 * all muscle).
 * Nodes within EndFraction x the length of each end along the axis are held
 * fully. Frames every StepsPerFrame steps (more when a held node would
 * travel over MaxHeldTravel shortest edges in a step). Inverted tets do not
 * stop it (their volume term is clamped); non-finite positions do (the
 * frames so far are kept and Warning says so). False with `error` for bad
 * settings or an abort.
 */
CRYSTALMESHCORE_EXPORT bool SimulateDeformation(const CompressionMesh& mesh,
  const DeformationSettings& settings, std::vector<Point> fibres, const std::vector<Tissue>& tissues,
  const Progress& progress, DeformationResult& result, std::string& error);
}

#endif
