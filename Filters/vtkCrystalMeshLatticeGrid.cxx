#include "vtkCrystalMeshLatticeGrid.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkLevelSetSampler.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkTetQuality.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <cmath>

namespace crystalmesh
{
//------------------------------------------------------------------------------
int LatticeFrame::FinestLevel() const
{
  return static_cast<int>(std::lround(std::log2(this->CoarseCellSize / this->Unit))) - 1;
}

//------------------------------------------------------------------------------
vtkIdType FirstNonTet(vtkUnstructuredGrid* grid)
{
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      return c;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void AddFieldValue(vtkFieldData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 3>> PointsOf(vtkUnstructuredGrid* grid)
{
  std::vector<std::array<double, 3>> points(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    grid->GetPoint(i, points[i].data());
  }
  return points;
}

//------------------------------------------------------------------------------
std::vector<std::array<vtkIdType, 4>> TetsOf(vtkUnstructuredGrid* grid)
{
  std::vector<std::array<vtkIdType, 4>> tets(grid->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      tets[c][k] = ids->GetId(k);
    }
  }
  return tets;
}

//------------------------------------------------------------------------------
const char* RequestedArrayName(vtkAlgorithm* algorithm)
{
  vtkInformation* info = algorithm->GetInputArrayInformation(0);
  return info && info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME())
                                                        : nullptr;
}

//------------------------------------------------------------------------------
void BuildLatticeGrid(const std::vector<EmittedTet>& tets, const LatticeFrame& frame,
  const vtkLevelSetSampler* sampler, vtkUnstructuredGrid* out)
{
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  std::vector<uint64_t> keys(4 * tets.size());
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        keys[4 * t + k] = RedGreenHierarchy::Key(tets[t].V[k]);
      }
    }
  });
  std::vector<uint64_t> nodes(keys);
  vtkSMPTools::Sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  const vtkIdType numPoints = static_cast<vtkIdType>(nodes.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkIntArray> coords;
  coords->SetName("LatticeCoordinates");
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(numPoints);
  vtkNew<vtkFloatArray> phi;
  phi->SetName("SignedDistance");
  phi->SetNumberOfTuples(numPoints);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType p = b; p < e; ++p)
    {
      const LatticePoint lp = RedGreenHierarchy::Unkey(nodes[p]);
      const int c[3] = { lp[0], lp[1], lp[2] };
      double x[3];
      for (int a = 0; a < 3; ++a)
      {
        x[a] = frame.Origin[a] + frame.Unit * c[a];
      }
      points->SetPoint(p, x);
      coords->SetTypedTuple(p, c);
      phi->SetValue(p, sampler ? static_cast<float>(sampler->EvaluatePhi(x)) : 0.0f);
    }
  });

  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(4 * numTets);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(numTets + 1);
  vtkNew<vtkIntArray> level;
  level->SetName("RefinementLevel");
  level->SetNumberOfTuples(numTets);
  vtkNew<vtkUnsignedCharArray> redGreen;
  redGreen->SetName("RedGreen");
  redGreen->SetNumberOfTuples(numTets);
  vtkNew<vtkIdTypeArray> family;
  family->SetName("GreenParent");
  family->SetNumberOfTuples(numTets);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        const auto it = std::lower_bound(nodes.begin(), nodes.end(), keys[4 * t + k]);
        connectivity->SetValue(4 * t + k, static_cast<vtkIdType>(it - nodes.begin()));
      }
      offsets->SetValue(t, 4 * t);
      level->SetValue(t, tets[t].Level);
      redGreen->SetValue(t, tets[t].Green ? 1 : 0);
      family->SetValue(t, static_cast<vtkIdType>(tets[t].Family));
    }
  });
  offsets->SetValue(numTets, 4 * numTets);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  out->Initialize();
  out->SetPoints(points);
  out->SetCells(VTK_TETRA, cells);
  out->GetPointData()->AddArray(coords);
  out->GetPointData()->AddArray(phi);
  out->GetPointData()->SetActiveScalars("SignedDistance");
  out->GetCellData()->AddArray(level);
  out->GetCellData()->AddArray(redGreen);
  out->GetCellData()->AddArray(family);

  vtkNew<vtkDoubleArray> origin;
  origin->SetName("LatticeOrigin");
  origin->SetNumberOfComponents(3);
  origin->InsertNextTuple(frame.Origin);
  vtkNew<vtkDoubleArray> unit;
  unit->SetName("LatticeUnit");
  unit->InsertNextValue(frame.Unit);
  vtkNew<vtkDoubleArray> coarse;
  coarse->SetName("CoarseCellSize");
  coarse->InsertNextValue(frame.CoarseCellSize);
  out->GetFieldData()->AddArray(origin);
  out->GetFieldData()->AddArray(unit);
  out->GetFieldData()->AddArray(coarse);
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
bool LeavesFromGrid(vtkUnstructuredGrid* mesh, const LatticeFrame& frame, vtkDataArray* indicator,
  RedGreenHierarchy& hierarchy, int& deepest, std::string& error)
{
  hierarchy.MaxLevel = frame.FinestLevel();
  deepest = 0;
  vtkDataArray* levels = mesh->GetCellData()->GetArray("RefinementLevel");
  vtkDataArray* redGreen = mesh->GetCellData()->GetArray("RedGreen");
  vtkDataArray* family = mesh->GetCellData()->GetArray("GreenParent");
  vtkDataArray* coords = mesh->GetPointData()->GetArray("LatticeCoordinates");
  std::map<vtkIdType, std::vector<vtkIdType>> families;
  vtkNew<vtkIdList> ids;
  auto corner = [&](vtkIdType point) {
    double c[3];
    coords->GetTuple(point, c);
    return LatticePoint{ static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]),
      static_cast<int32_t>(c[2]) };
  };
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int level = static_cast<int>(levels->GetComponent(c, 0));
    deepest = std::max(deepest, level);
    if (redGreen->GetComponent(c, 0) != 0)
    {
      families[static_cast<vtkIdType>(family->GetComponent(c, 0))].push_back(c);
      continue;
    }
    RedTet t;
    mesh->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      t.V[k] = corner(ids->GetId(k));
    }
    t.Level = level;
    if (indicator)
    {
      t.Indicator = static_cast<float>(indicator->GetComponent(c, 0));
    }
    hierarchy.Leaves.push_back(t);
  }
  for (const auto& f : families)
  {
    std::vector<LatticePoint> nodes;
    float value = std::numeric_limits<float>::quiet_NaN();
    for (vtkIdType c : f.second)
    {
      mesh->GetCellPoints(c, ids);
      for (int k = 0; k < 4; ++k)
      {
        nodes.push_back(corner(ids->GetId(k)));
      }
      if (indicator)
      {
        const float v = static_cast<float>(indicator->GetComponent(c, 0));
        value = std::isnan(value) ? v : std::max(value, v);
      }
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    std::set<LatticePoint> midpoints;
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      for (size_t j = i + 1; j < nodes.size(); ++j)
      {
        LatticePoint sum = { nodes[i][0] + nodes[j][0], nodes[i][1] + nodes[j][1], nodes[i][2] + nodes[j][2] };
        if (sum[0] % 2 == 0 && sum[1] % 2 == 0 && sum[2] % 2 == 0)
        {
          midpoints.insert({ sum[0] / 2, sum[1] / 2, sum[2] / 2 });
        }
      }
    }
    RedTet parent;
    int n = 0;
    for (const auto& p : nodes)
    {
      if (!midpoints.count(p) && n < 4)
      {
        parent.V[n++] = p;
      }
    }
    if (n != 4)
    {
      error = "green family " + std::to_string(f.first) +
        " does not outline a red parent (a family with missing siblings cannot be refined again)";
      return false;
    }
    crystalmesh::RedGreenHierarchy::Orient(parent.V);
    parent.Level = static_cast<int>(levels->GetComponent(f.second[0], 0));
    parent.Indicator = value;
    hierarchy.Leaves.push_back(parent);
  }

  return true;
}
}
