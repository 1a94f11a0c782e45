// SPDX-License-Identifier: BSD-3-Clause
// vtkVDBLevelSetReader on a narrow-band sphere written with OpenVDB: every voxel
// of the output, in the band and far outside it, is a distance (within one
// voxel), not the +-background a narrow band holds.
#include "TestHarness.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkVDBLevelSetReader.h"
#include "vtkPointData.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cmath>

int main()
{
  openvdb::initialize();
  const float radius = 1.0f, voxel = 0.05f;
  const openvdb::Vec3f centre(0.3f, -0.2f, 0.1f);
  auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, centre, voxel, 3.0f);
  grid->setName("sphere");
  openvdb::io::File("sphere.vdb").write({ grid });

  vtkNew<vtkVDBLevelSetReader> reader;
  reader->SetFileName("sphere.vdb");
  reader->SetPadding(10);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* phi = image->GetPointData()->GetArray("SignedDistance");
  CHECK(phi && phi->GetNumberOfTuples() > 0, "no SignedDistance array");
  if (phi)
  {
    CHECK(std::abs(image->GetSpacing()[0] - voxel) < 1e-6, "voxel size " << image->GetSpacing()[0]);
    // Exact in OpenVDB's 3-voxel band; beyond it fast sweeping's first-order
    // estimate (first order: it overestimates, 6% at worst on this sphere).
    double worstBand = 0, worstRelative = 0, farthest = 0;
    for (vtkIdType id = 0; id < phi->GetNumberOfTuples(); ++id)
    {
      double x[3];
      image->GetPoint(id, x);
      const double exact =
        std::sqrt(std::pow(x[0] - centre[0], 2) + std::pow(x[1] - centre[1], 2) + std::pow(x[2] - centre[2], 2)) - radius;
      const double error = std::abs(phi->GetComponent(id, 0) - exact);
      if (std::abs(exact) < 2.5 * voxel)
      {
        worstBand = std::max(worstBand, error);
      }
      else
      {
        worstRelative = std::max(worstRelative, error / std::abs(exact));
      }
      CHECK((phi->GetComponent(id, 0) < 0) == (exact < 0) || std::abs(exact) < voxel,
        "sign wrong at " << x[0] << " " << x[1] << " " << x[2]);
      farthest = std::max(farthest, std::abs(exact));
    }
    CHECK(worstBand < 0.5 * voxel, "phi in the band off by " << worstBand / voxel << " voxels");
    CHECK(worstRelative < 0.08, "phi beyond the band off by " << 100 * worstRelative << "%");
    CHECK(farthest > 8 * voxel, "the image reaches beyond the 3-voxel band (" << farthest / voxel << ")");
    std::cout << "vdb sphere: band error " << worstBand / voxel << " voxels, beyond it "
              << 100 * worstRelative << "% over " << phi->GetNumberOfTuples()
              << " voxels reaching " << farthest / voxel << " voxels from the surface\n";
  }

  // A missing grid name is an error, not an empty image.
  vtkNew<vtkVDBLevelSetReader> missing;
  missing->SetFileName("sphere.vdb");
  missing->SetGridName("nope");
  missing->Update();
  CHECK(missing->GetOutput()->GetNumberOfPoints() == 0, "grid 'nope' gave an image");
  return TEST_RESULT();
}
