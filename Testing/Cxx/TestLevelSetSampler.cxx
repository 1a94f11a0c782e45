// SPDX-License-Identifier: BSD-3-Clause
// vtkLevelSetSampler on analytic level sets: phi within one voxel, principal
// curvatures of a sphere (1/r) and of a torus on its outer and inner equator.
#include "TestHarness.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLevelSetSampler.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <functional>

namespace
{
vtkSmartPointer<vtkImageData> Sample(int n, double half, const std::function<double(const double*)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const double h = 2 * half / (n - 1);
  image->SetDimensions(n, n, n);
  image->SetOrigin(-half, -half, -half);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> phi;
  phi->SetName("SignedDistance");
  phi->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType id = 0; id < phi->GetNumberOfTuples(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    phi->SetValue(id, static_cast<float>(f(x)));
  }
  image->GetPointData()->AddArray(phi);
  return image;
}
}

int main()
{
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(7);

  // ---- Sphere of radius r ----
  const double r = 0.6;
  auto sphere = Sample(81, 1.0, [r](const double* x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - r; });
  vtkNew<vtkLevelSetSampler> s;
  CHECK(s->SetLevelSet(sphere, sphere->GetPointData()->GetArray("SignedDistance")), s->GetLastError());
  const double h = s->GetVoxelSize();
  double worstPhi = 0, worstK = 0, worstOutside = 0;
  for (int i = 0; i < 4000; ++i)
  {
    double x[3];
    bool inside = true;
    for (double& c : x)
    {
      c = rng->GetNextRangeValue(-1.3, 1.3);
      inside = inside && std::abs(c) <= 1.0;
    }
    const double exact = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - r;
    const double got = s->EvaluatePhi(x);
    if (inside)
    {
      worstPhi = std::max(worstPhi, std::abs(got - exact));
    }
    else
    {
      // Beyond the image phi is extended by the distance to the box: positive
      // and never below the true distance (the triangle inequality).
      worstOutside = std::max(worstOutside, exact - got);
      CHECK(got > 0, "phi outside the image is not positive: " << got);
    }
  }
  CHECK(worstPhi < h, "sphere phi off by " << worstPhi / h << " voxels");
  CHECK(worstOutside < 0.01 * h, "phi outside the image underestimates by " << worstOutside / h << " voxels");
  for (int i = 0; i < 500; ++i)
  {
    // A random point of the surface.
    double d[3] = { rng->GetNextRangeValue(-1, 1), rng->GetNextRangeValue(-1, 1), rng->GetNextRangeValue(-1, 1) };
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len < 1e-3)
    {
      continue;
    }
    double x[3] = { r * d[0] / len, r * d[1] / len, r * d[2] / len };
    double k[2];
    s->EvaluatePrincipalCurvatures(x, k);
    for (double kk : k)
    {
      worstK = std::max(worstK, std::abs(kk * r - 1));
    }
    double g[3];
    s->EvaluateGradient(x, g);
    const double dot = (g[0] * x[0] + g[1] * x[1] + g[2] * x[2]) / r;
    CHECK(std::abs(dot - 1) < 0.02, "sphere normal off: grad . n = " << dot);
  }
  CHECK(worstK < 0.05, "sphere curvature relative error " << worstK);
  std::cout << "sphere: phi error " << worstPhi / h << " voxels, curvature error " << 100 * worstK << "%\n";

  // ---- Torus: major radius R about z, minor radius a ----
  const double R = 0.6, a = 0.25;
  auto torusPhi = [R, a](const double* x) {
    const double q = std::sqrt(x[0] * x[0] + x[1] * x[1]) - R;
    return std::sqrt(q * q + x[2] * x[2]) - a;
  };
  auto torus = Sample(101, 1.0, torusPhi);
  vtkNew<vtkLevelSetSampler> t;
  CHECK(t->SetLevelSet(torus, torus->GetPointData()->GetArray("SignedDistance")), t->GetLastError());
  double worstTorusPhi = 0;
  for (int i = 0; i < 2000; ++i)
  {
    double x[3];
    for (double& c : x)
    {
      c = rng->GetNextRangeValue(-1, 1);
    }
    worstTorusPhi = std::max(worstTorusPhi, std::abs(t->EvaluatePhi(x) - torusPhi(x)));
  }
  CHECK(worstTorusPhi < t->GetVoxelSize(), "torus phi off by " << worstTorusPhi / t->GetVoxelSize() << " voxels");
  double worstOuter = 0, worstInner = 0;
  for (int i = 0; i < 36; ++i)
  {
    const double angle = 2 * M_PI * i / 36;
    const double c = std::cos(angle), sn = std::sin(angle);
    double outer[3] = { (R + a) * c, (R + a) * sn, 0 };
    double inner[3] = { (R - a) * c, (R - a) * sn, 0 };
    double k[2];
    t->EvaluatePrincipalCurvatures(outer, k);
    worstOuter = std::max({ worstOuter, std::abs(k[0] * a - 1), std::abs(k[1] * (R + a) - 1) });
    t->EvaluatePrincipalCurvatures(inner, k);
    worstInner = std::max({ worstInner, std::abs(k[0] * a - 1), std::abs(-k[1] * (R - a) - 1) });
  }
  CHECK(worstOuter < 0.05, "torus outer equator curvature error " << worstOuter);
  CHECK(worstInner < 0.05, "torus inner equator curvature error " << worstInner);
  std::cout << "torus: phi error " << worstTorusPhi / t->GetVoxelSize() << " voxels, outer "
            << 100 * worstOuter << "%, inner " << 100 * worstInner << "%\n";

  // ---- Refusals ----
  auto positive = Sample(9, 1.0, [](const double*) { return 1.0; });
  CHECK(!t->SetLevelSet(positive, positive->GetPointData()->GetArray("SignedDistance")), "no zero crossing accepted");
  CHECK(std::string(t->GetLastError()).find("zero crossing") != std::string::npos, t->GetLastError());
  CHECK(!vtkLevelSetSampler::Validate(sphere, "Nope").empty(), "missing array accepted");
  return TEST_RESULT();
}
