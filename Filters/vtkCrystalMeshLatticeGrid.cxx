// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshLatticeGrid.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkTetQuality.h"

#include "LevelSet/LevelSetGrid.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
namespace
{
// The frame as one-tuple field arrays.
void AddFrame(const LatticeFrame& frame, vtkFieldData* fd)
{
  auto origin = NewArray<vtkDoubleArray>("LatticeOrigin", 1, 3);
  origin->SetTuple(0, frame.Origin);
  fd->AddArray(origin);
  AddFieldValue(fd, "LatticeUnit", frame.Unit);
  AddFieldValue(fd, "CoarseCellSize", frame.CoarseCellSize);
}
}

//------------------------------------------------------------------------------
void BuildLatticeGrid(const std::vector<EmittedTet>& tets, const LatticeFrame& frame,
  const LevelSetGrid* levelSet, vtkUnstructuredGrid* out)
{
  const LatticeMesh mesh(tets);
  const vtkIdType numPoints = mesh.NumberOfNodes();
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  const std::vector<double> phiValues =
    levelSet ? mesh.SamplePhi(frame, *levelSet) : std::vector<double>(numPoints, 0.0);

  auto points = NewPoints(numPoints);
  auto coords = NewArray<vtkIntArray>("LatticeCoordinates", numPoints, 3);
  auto phi = NewArray<vtkFloatArray>("SignedDistance", numPoints);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType p = b; p < e; ++p)
    {
      const LatticePoint lp = mesh.Node(p);
      const int c[3] = { lp[0], lp[1], lp[2] };
      double x[3];
      frame.Position(lp, x);
      points->SetPoint(p, x);
      coords->SetTypedTuple(p, c);
      phi->SetValue(p, static_cast<float>(phiValues[p]));
    }
  });

  auto level = NewArray<vtkIntArray>("RefinementLevel", numTets);
  auto redGreen = NewArray<vtkUnsignedCharArray>("RedGreen", numTets);
  auto family = NewArray<vtkIdTypeArray>("GreenParent", numTets);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      level->SetValue(t, tets[t].Level);
      redGreen->SetValue(t, tets[t].Green ? 1 : 0);
      family->SetValue(t, static_cast<vtkIdType>(tets[t].Family));
    }
  });

  out->Initialize();
  out->SetPoints(points);
  SetTetCells(out, mesh.Tets);
  out->GetPointData()->AddArray(coords);
  out->GetPointData()->AddArray(phi);
  out->GetPointData()->SetActiveScalars("SignedDistance");
  out->GetCellData()->AddArray(level);
  out->GetCellData()->AddArray(redGreen);
  out->GetCellData()->AddArray(family);
  AddFrame(frame, out->GetFieldData());
  vtkTetQuality::AddQualityArrays(out);
}

//------------------------------------------------------------------------------
bool ReadLatticeFrame(vtkUnstructuredGrid* mesh, LatticeFrame& frame, std::string& error)
{
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    error = "the input mesh is empty: connect the output of BCC Lattice (vtkBCCLatticeSource) "
            "or of an earlier CrystalMesh stage";
    return false;
  }
  if (const vtkIdType c = FirstNonTet(mesh); c >= 0)
  {
    error = "cell " + std::to_string(c) + " of the input mesh is not a tetrahedron";
    return false;
  }
  vtkDataArray* coords = mesh->GetPointData()->GetArray("LatticeCoordinates");
  vtkDataArray* origin = mesh->GetFieldData()->GetArray("LatticeOrigin");
  vtkDataArray* unit = mesh->GetFieldData()->GetArray("LatticeUnit");
  vtkDataArray* coarse = mesh->GetFieldData()->GetArray("CoarseCellSize");
  if (!coords || coords->GetNumberOfComponents() != 3 || !origin || !unit || !coarse)
  {
    error = "the input mesh has no lattice hierarchy (point array LatticeCoordinates and field "
            "arrays LatticeOrigin, LatticeUnit, CoarseCellSize): it must come from BCC Lattice "
            "or an earlier CrystalMesh stage, written to disk with its arrays (.vtu)";
    return false;
  }
  for (const char* name : { "RefinementLevel", "RedGreen", "GreenParent" })
  {
    if (!mesh->GetCellData()->GetArray(name))
    {
      error = std::string("the input mesh has no cell array ") + name +
        "; it must come from BCC Lattice or an earlier CrystalMesh stage";
      return false;
    }
  }
  origin->GetTuple(0, frame.Origin);
  frame.Unit = unit->GetComponent(0, 0);
  frame.CoarseCellSize = coarse->GetComponent(0, 0);
  const double ratio = frame.CoarseCellSize / frame.Unit;
  if (!(frame.Unit > 0) || !(ratio >= 2) || std::abs(std::exp2(frame.FinestLevel() + 1) - ratio) > 1e-6 * ratio)
  {
    error = "the input mesh's LatticeUnit and CoarseCellSize do not describe a BCC hierarchy";
    return false;
  }
  // Nodes must sit at their lattice positions (a compressed mesh cannot be refined).
  double worst = 0;
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType p = 0; p < n; p += std::max<vtkIdType>(1, n / 1000))
  {
    double x[3], c[3];
    mesh->GetPoint(p, x);
    coords->GetTuple(p, c);
    for (int a = 0; a < 3; ++a)
    {
      worst = std::max(worst, std::abs(frame.Origin[a] + frame.Unit * c[a] - x[a]));
    }
  }
  if (worst > 1e-6 * frame.CoarseCellSize)
  {
    error = "the input mesh's points are not at their LatticeCoordinates (moved by " +
      std::to_string(worst) + "); refine the mesh before compression, not after";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
LatticeCells ReadLatticeCells(vtkUnstructuredGrid* mesh, vtkDataArray* indicator)
{
  LatticeCells cells;
  vtkDataArray* coords = mesh->GetPointData()->GetArray("LatticeCoordinates");
  vtkDataArray* levels = mesh->GetCellData()->GetArray("RefinementLevel");
  vtkDataArray* redGreen = mesh->GetCellData()->GetArray("RedGreen");
  vtkDataArray* family = mesh->GetCellData()->GetArray("GreenParent");
  cells.Nodes.resize(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double c[3];
    coords->GetTuple(p, c);
    cells.Nodes[p] = { static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]),
      static_cast<int32_t>(c[2]) };
  }
  cells.Tets = TetsOf(mesh);
  const vtkIdType n = mesh->GetNumberOfCells();
  cells.Level.resize(n);
  cells.Green.resize(n);
  cells.Family.resize(n);
  cells.Indicator.resize(indicator ? n : 0);
  for (vtkIdType c = 0; c < n; ++c)
  {
    cells.Level[c] = static_cast<int>(levels->GetComponent(c, 0));
    cells.Green[c] = redGreen->GetComponent(c, 0) != 0;
    cells.Family[c] = static_cast<vtkIdType>(family->GetComponent(c, 0));
    if (indicator)
    {
      cells.Indicator[c] = static_cast<float>(indicator->GetComponent(c, 0));
    }
  }
  return cells;
}
}
