#include "vtkTetQuality.h"

#include "vtkCrystalMeshLatticeGrid.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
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
// Face k is opposite vertex k.
constexpr int TetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
// Edge (i, j) lies on the two faces opposite the other two vertices.
constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr int EdgeOther[6][2] = { { 2, 3 }, { 1, 3 }, { 1, 2 }, { 0, 3 }, { 0, 2 }, { 0, 1 } };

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
      double q[4];
      vtkTetQuality::ComputeTetQuality(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3]);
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

void Cross(const double a[3], const double b[3], double c[3])
{
  vtkMath::Cross(a, b, c);
}
}

//------------------------------------------------------------------------------
void vtkTetQuality::ComputeTetQuality(const double p0[3], const double p1[3], const double p2[3],
  const double p3[3], double& aspectRatio, double& minDihedral, double& maxDihedral,
  double& volume)
{
  const double* p[4] = { p0, p1, p2, p3 };
  double longest = 0.0;
  for (const auto& e : TetEdges)
  {
    longest = std::max(longest, std::sqrt(vtkMath::Distance2BetweenPoints(p[e[0]], p[e[1]])));
  }
  double a[3], b[3], c[3], n[3];
  for (int i = 0; i < 3; ++i)
  {
    a[i] = p1[i] - p0[i];
    b[i] = p2[i] - p0[i];
    c[i] = p3[i] - p0[i];
  }
  Cross(a, b, n);
  const double vol6 = vtkMath::Dot(n, c);
  volume = vol6 / 6.0;

  // Outward normals of the four faces (length = twice the face area).
  double normals[4][3];
  double minAltitude = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 4; ++f)
  {
    const double* u = p[TetFaces[f][0]];
    const double* v = p[TetFaces[f][1]];
    const double* w = p[TetFaces[f][2]];
    double e1[3], e2[3], toOpposite[3];
    for (int i = 0; i < 3; ++i)
    {
      e1[i] = v[i] - u[i];
      e2[i] = w[i] - u[i];
      toOpposite[i] = p[f][i] - u[i];
    }
    Cross(e1, e2, normals[f]);
    if (vtkMath::Dot(normals[f], toOpposite) > 0)
    {
      for (double& x : normals[f])
      {
        x = -x;
      }
    }
    const double area2 = vtkMath::Norm(normals[f]);
    if (area2 > 0)
    {
      minAltitude = std::min(minAltitude, std::abs(vol6) / area2);
    }
    else
    {
      minAltitude = 0;
    }
  }
  aspectRatio = minAltitude > 0 ? longest / minAltitude : std::numeric_limits<double>::infinity();

  minDihedral = 180.0;
  maxDihedral = 0.0;
  if (vol6 == 0.0)
  {
    minDihedral = 0.0;
    maxDihedral = 180.0;
    return;
  }
  for (const auto& o : EdgeOther)
  {
    const double* nk = normals[o[0]];
    const double* nl = normals[o[1]];
    const double denom = vtkMath::Norm(nk) * vtkMath::Norm(nl);
    const double cosAngle = denom > 0 ? -vtkMath::Dot(nk, nl) / denom : 1.0;
    const double angle = vtkMath::DegreesFromRadians(std::acos(std::clamp(cosAngle, -1.0, 1.0)));
    minDihedral = std::min(minDihedral, angle);
    maxDihedral = std::max(maxDihedral, angle);
  }
}

//------------------------------------------------------------------------------
bool vtkTetQuality::AddQualityArrays(vtkUnstructuredGrid* grid)
{
  const vtkIdType n = grid->GetNumberOfCells();
  if (crystalmesh::FirstNonTet(grid) >= 0)
  {
    return false;
  }
  auto makeArray = [n](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(n);
    return a;
  };
  auto aspect = makeArray("AspectRatio");
  auto minDih = makeArray("MinDihedralAngle");
  auto maxDih = makeArray("MaxDihedralAngle");
  auto vol = makeArray("Volume");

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
  auto addCount = [grid](const char* name, vtkIdType value) {
    vtkNew<vtkIdTypeArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    grid->GetFieldData()->AddArray(a);
  };
  auto addValue = [grid](const char* name, double value) {
    crystalmesh::AddFieldValue(grid->GetFieldData(), name, value);
  };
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
bool vtkTetQuality::MakeAspectRatioActive(vtkUnstructuredGrid* grid)
{
  if (!grid->GetCellData()->GetArray("AspectRatio"))
  {
    return false;
  }
  grid->GetCellData()->SetActiveScalars("AspectRatio");
  grid->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  return true;
}

//------------------------------------------------------------------------------
void vtkTetQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
