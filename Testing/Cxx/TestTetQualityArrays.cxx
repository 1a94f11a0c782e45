// SPDX-License-Identifier: BSD-3-Clause
// vtkTetQuality's arrays and field-data summary on a two-tet grid (a BCC tet
// and a regular one), and its refusal of a grid that is not all tets. The
// figures of one tet are Core's (Testing/Core/TestTetQuality.cxx).
#include "TestHarness.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkTetQuality.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

int main()
{
  const double c0[3] = { 0.5, 0.5, 0.5 }, c1[3] = { 1.5, 0.5, 0.5 };
  const double q0[3] = { 1, 0, 0 }, q1[3] = { 1, 1, 0 };
  const double r0[3] = { 0, 0, 0 }, r1[3] = { 1, 0, 0 }, r2[3] = { 0.5, std::sqrt(3.0) / 2, 0 };
  const double r3[3] = { 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0) };

  // Arrays and summary on a two-tet grid.
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const double* p : { c0, c1, q0, q1, r0, r1, r2, r3 })
  {
    pts->InsertNextPoint(p);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  const vtkIdType t0[4] = { 0, 1, 2, 3 }, t1[4] = { 4, 5, 6, 7 };
  grid->InsertNextCell(VTK_TETRA, 4, t0);
  grid->InsertNextCell(VTK_TETRA, 4, t1);
  CHECK(vtkTetQuality::AddQualityArrays(grid), "AddQualityArrays on tets");
  vtkDataArray* aspect = grid->GetCellData()->GetArray("AspectRatio");
  CHECK(aspect && aspect->GetNumberOfTuples() == 2, "AspectRatio array");
  for (const char* name : { "MinDihedralAngle", "MaxDihedralAngle", "Volume" })
  {
    CHECK(grid->GetCellData()->GetArray(name), "array " << name);
  }
  vtkDataArray* stats = grid->GetFieldData()->GetArray("AspectRatioStats");
  CHECK(stats && stats->GetNumberOfComponents() == 3, "AspectRatioStats");
  if (stats)
  {
    const double lo = 1.0 / std::sqrt(2.0 / 3.0), hi = std::sqrt(2.0);
    CHECK(std::abs(stats->GetComponent(0, 0) - lo) < 1e-12, "stats min");
    CHECK(std::abs(stats->GetComponent(0, 1) - hi) < 1e-12, "stats max");
    CHECK(std::abs(stats->GetComponent(0, 2) - 0.5 * (lo + hi)) < 1e-12, "stats mean");
  }

  // A non-tet cell is refused.
  const vtkIdType tri[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
  CHECK(!vtkTetQuality::AddQualityArrays(grid), "a triangle is refused");
  return TEST_RESULT();
}
