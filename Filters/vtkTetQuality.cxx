// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetQuality.h"

#include "vtkCrystalMeshDataSupport.h"

#include "Common/TetQuality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkStringArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkTetQuality);

namespace
{
struct QualityFunctor
{
  vtkUnstructuredGrid* Grid;
  vtkDoubleArray* Aspect;
  vtkDoubleArray* MinDih;
  vtkDoubleArray* MaxDih;
  vtkDoubleArray* Vol;

  struct Summary
  {
    double Min[4] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double Max[4] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
    double Sum[4] = { 0, 0, 0, 0 };
    vtkIdType FiniteAspect = 0;
    vtkIdType Inverted = 0; // signed volume <= 0
  };
  vtkSMPThreadLocal<Summary> Local;
  Summary Total;

  void Initialize() {}

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Summary& s = this->Local.Local();
    vtkPoints* points = this->Grid->GetPoints();
    vtkCellArray* cells = this->Grid->GetCells();
    vtkNew<vtkIdList> ids;
    double p[4][3];
    for (vtkIdType c = begin; c < end; ++c)
    {
      cells->GetCellAtId(c, ids);
      for (int k = 0; k < 4; ++k)
      {
        points->GetPoint(ids->GetId(k), p[k]);
      }
      const crystalmesh::TetQuality t = crystalmesh::ComputeTetQuality(p[0], p[1], p[2], p[3]);
      const double q[4] = { t.AspectRatio, t.MinDihedral, t.MaxDihedral, t.Volume };
      this->Aspect->SetValue(c, q[0]);
      this->MinDih->SetValue(c, q[1]);
      this->MaxDih->SetValue(c, q[2]);
      this->Vol->SetValue(c, q[3]);
      for (int m = 0; m < 4; ++m)
      {
        if (m == 0 && !std::isfinite(q[0]))
        {
          continue; // a degenerate tet would make the mean meaningless
        }
        s.Min[m] = std::min(s.Min[m], q[m]);
        s.Max[m] = std::max(s.Max[m], q[m]);
        s.Sum[m] += q[m];
      }
      s.FiniteAspect += std::isfinite(q[0]) ? 1 : 0;
      s.Inverted += q[3] > 0 ? 0 : 1;
    }
  }

  void Reduce()
  {
    for (const Summary& s : this->Local)
    {
      for (int m = 0; m < 4; ++m)
      {
        this->Total.Min[m] = std::min(this->Total.Min[m], s.Min[m]);
        this->Total.Max[m] = std::max(this->Total.Max[m], s.Max[m]);
        this->Total.Sum[m] += s.Sum[m];
      }
      this->Total.FiniteAspect += s.FiniteAspect;
      this->Total.Inverted += s.Inverted;
    }
  }
};

}

//------------------------------------------------------------------------------
bool vtkTetQuality::AddQualityArrays(vtkUnstructuredGrid* grid)
{
  const vtkIdType n = grid->GetNumberOfCells();
  if (crystalmesh::FirstNonTet(grid) >= 0)
  {
    return false;
  }
  using crystalmesh::NewArray;
  auto aspect = NewArray<vtkDoubleArray>("AspectRatio", n);
  auto minDih = NewArray<vtkDoubleArray>("MinDihedralAngle", n);
  auto maxDih = NewArray<vtkDoubleArray>("MaxDihedralAngle", n);
  auto vol = NewArray<vtkDoubleArray>("Volume", n);

  QualityFunctor functor{ grid, aspect, minDih, maxDih, vol, {}, {} };
  if (n > 0)
  {
    vtkSMPTools::For(0, n, functor);
  }

  grid->GetCellData()->AddArray(aspect);
  grid->GetCellData()->AddArray(minDih);
  grid->GetCellData()->AddArray(maxDih);
  grid->GetCellData()->AddArray(vol);

  const char* names[4] = { "AspectRatioStats", "MinDihedralAngleStats", "MaxDihedralAngleStats",
    "VolumeStats" };
  for (int m = 0; m < 4; ++m)
  {
    vtkNew<vtkDoubleArray> stats;
    stats->SetName(names[m]);
    stats->SetNumberOfComponents(3);
    stats->SetComponentName(0, "Min");
    stats->SetComponentName(1, "Max");
    stats->SetComponentName(2, "Mean");
    const vtkIdType count = m == 0 ? functor.Total.FiniteAspect : n;
    double t[3] = { 0, 0, 0 };
    if (count > 0)
    {
      t[0] = functor.Total.Min[m];
      t[1] = functor.Total.Max[m];
      t[2] = functor.Total.Sum[m] / static_cast<double>(count);
    }
    stats->InsertNextTuple(t);
    grid->GetFieldData()->AddArray(stats);
  }

  // The same figures as single values with plain names, for ParaView's
  // Information panel (it shows field data, one range per component).
  vtkFieldData* fd = grid->GetFieldData();
  auto addCount = [fd](const char* name, vtkIdType value) { crystalmesh::AddFieldCount(fd, name, value); };
  auto addValue = [fd](const char* name, double value) { crystalmesh::AddFieldValue(fd, name, value); };
  const bool any = n > 0;
  addCount("MeshTets", n);
  addCount("MeshPoints", grid->GetNumberOfPoints());
  addCount("MeshInvertedTets", functor.Total.Inverted);
  addValue("MeshMinDihedralAngle", any ? functor.Total.Min[1] : 0.0);
  addValue("MeshMaxDihedralAngle", any ? functor.Total.Max[2] : 0.0);
  addValue("MeshMaxAspectRatio", functor.Total.FiniteAspect > 0 ? functor.Total.Max[0] : 0.0);
  addValue("MeshMeanAspectRatio",
    functor.Total.FiniteAspect > 0
      ? functor.Total.Sum[0] / static_cast<double>(functor.Total.FiniteAspect)
      : 0.0);
  return true;
}

//------------------------------------------------------------------------------
void vtkTetQuality::SummaryTable(vtkFieldData* fd, vtkTable* table)
{
  vtkNew<vtkStringArray> figures;
  figures->SetName("Figure");
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  auto row = [&](const char* figure, const char* array, int component = 0) {
    if (vtkDataArray* a = vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray(array)))
    {
      figures->InsertNextValue(figure);
      values->InsertNextValue(a->GetComponent(0, component));
    }
  };
  row("Tets", "MeshTets");
  row("Points", "MeshPoints");
  row("Inverted tets", "MeshInvertedTets");
  row("Min dihedral angle (degrees)", "MeshMinDihedralAngle");
  row("Max dihedral angle (degrees)", "MeshMaxDihedralAngle");
  row("Max aspect ratio", "MeshMaxAspectRatio");
  row("Mean aspect ratio", "MeshMeanAspectRatio");
  vtkDataArray* distance = vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray("BoundaryDistanceMax"));
  vtkDataArray* edge = vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray("FinestEdge"));
  if (distance && edge && edge->GetComponent(0, 0) > 0)
  {
    figures->InsertNextValue("Boundary fit (finest edges)");
    values->InsertNextValue(distance->GetComponent(0, 0) / edge->GetComponent(0, 0));
  }
  if (vtkDataArray* seconds = vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray("StageSeconds")))
  {
    double total = 0;
    for (vtkIdType i = 0; i < seconds->GetNumberOfTuples(); ++i)
    {
      total += seconds->GetComponent(i, 0);
    }
    figures->InsertNextValue("Seconds");
    values->InsertNextValue(total);
  }
  table->Initialize();
  table->AddColumn(figures);
  table->AddColumn(values);
}

//------------------------------------------------------------------------------
bool vtkTetQuality::MakeDisplayScalarsActive(vtkUnstructuredGrid* grid)
{
  // Several materials: the materials first; else the quality.
  const char* name = grid->GetCellData()->GetArray("Material") ? "Material" : "AspectRatio";
  if (!grid->GetCellData()->GetArray(name))
  {
    return false;
  }
  grid->GetCellData()->SetActiveScalars(name);
  grid->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  return true;
}

//------------------------------------------------------------------------------
void vtkTetQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
