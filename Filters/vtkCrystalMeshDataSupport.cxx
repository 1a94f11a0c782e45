// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshDataSupport.h"

#include "LevelSet/MaterialLevelSets.h"
#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
//------------------------------------------------------------------------------
void AddMaterialRecords(
  vtkUnstructuredGrid* mesh, const std::vector<int>& labels, const std::vector<int>& material)
{
  const std::vector<Tet> tets = TetsOf(mesh);
  const std::vector<Point> x = PointsOf(mesh);
  const size_t count = labels.size();
  auto cells = NewArray<vtkIntArray>("Material", mesh->GetNumberOfCells());
  std::vector<vtkIdType> tetsOf(count, 0);
  std::vector<double> volumes(count, 0.0);
  // Each node's materials as a bit set (at most 64 tell apart; more count as one).
  std::vector<uint64_t> seen(x.size(), 0);
  for (size_t c = 0; c < tets.size(); ++c)
  {
    const int m = material[c];
    cells->SetValue(static_cast<vtkIdType>(c), labels[m]);
    ++tetsOf[m];
    const Tet& t = tets[c];
    volumes[m] += std::abs(Volume6(x[t[0]].data(), x[t[1]].data(), x[t[2]].data(), x[t[3]].data())) / 6;
    for (vtkIdType v : t)
    {
      seen[v] |= uint64_t(1) << std::min(m, 63);
    }
  }
  mesh->GetCellData()->AddArray(cells);
  auto meeting = NewArray<vtkUnsignedCharArray>("InterfaceNode", mesh->GetNumberOfPoints());
  for (size_t v = 0; v < seen.size(); ++v)
  {
    meeting->SetValue(static_cast<vtkIdType>(v), static_cast<unsigned char>(CountRegions(seen[v])));
  }
  mesh->GetPointData()->AddArray(meeting);
  vtkFieldData* fd = mesh->GetFieldData();
  auto labelArray = NewArray<vtkIntArray>("MaterialLabels", static_cast<vtkIdType>(count));
  auto tetArray = NewArray<vtkIdTypeArray>("MaterialTets", static_cast<vtkIdType>(count));
  auto volumeArray = NewArray<vtkDoubleArray>("MaterialVolumes", static_cast<vtkIdType>(count));
  for (size_t m = 0; m < count; ++m)
  {
    labelArray->SetValue(static_cast<vtkIdType>(m), labels[m]);
    tetArray->SetValue(static_cast<vtkIdType>(m), tetsOf[m]);
    volumeArray->SetValue(static_cast<vtkIdType>(m), volumes[m]);
  }
  for (const char* name : { "MaterialLabels", "MaterialTets", "MaterialVolumes" })
  {
    fd->RemoveArray(name);
  }
  fd->AddArray(labelArray);
  fd->AddArray(tetArray);
  fd->AddArray(volumeArray);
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
std::vector<Tet> TetsOf(vtkUnstructuredGrid* grid)
{
  std::vector<Tet> tets(grid->GetNumberOfCells());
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
std::vector<Point> PointsOf(vtkUnstructuredGrid* grid)
{
  std::vector<Point> points(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    grid->GetPoint(i, points[i].data());
  }
  return points;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPoints> NewPoints(vtkIdType count)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  return points;
}

//------------------------------------------------------------------------------
void SetTetCells(vtkUnstructuredGrid* grid, const std::vector<Tet>& tets)
{
  const vtkIdType numTets = static_cast<vtkIdType>(tets.size());
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(4 * numTets);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(numTets + 1);
  vtkSMPTools::For(0, numTets, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        connectivity->SetValue(4 * t + k, tets[t][k]);
      }
      offsets->SetValue(t, 4 * t);
    }
  });
  offsets->SetValue(numTets, 4 * numTets);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_TETRA, cells);
}

//------------------------------------------------------------------------------
namespace
{
template <typename ArrayType, typename Value>
void AddField(vtkFieldData* data, const char* name, Value value)
{
  vtkNew<ArrayType> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}
}

void AddFieldValue(vtkFieldData* data, const char* name, double value)
{
  AddField<vtkDoubleArray>(data, name, value);
}

void AddFieldInt(vtkFieldData* data, const char* name, int value)
{
  AddField<vtkIntArray>(data, name, value);
}

void AddFieldCount(vtkFieldData* data, const char* name, vtkIdType value)
{
  AddField<vtkIdTypeArray>(data, name, value);
}

void AddFieldString(vtkFieldData* data, const char* name, const char* value)
{
  AddField<vtkStringArray>(data, name, value);
}

//------------------------------------------------------------------------------
const char* RequestedArrayName(vtkAlgorithm* algorithm)
{
  vtkInformation* info = algorithm->GetInputArrayInformation(0);
  return info && info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME())
                                                        : nullptr;
}

//------------------------------------------------------------------------------
std::string MessageText(const void* callData)
{
  std::string m = callData ? static_cast<const char*>(callData) : "";
  const auto colon = m.find("): ");
  if (colon != std::string::npos)
  {
    m = m.substr(colon + 3); // drop VTK's "file, line / class (ptr):" prefix
  }
  while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
  {
    m.pop_back();
  }
  return m;
}

//------------------------------------------------------------------------------
Progress AlgorithmProgress(vtkAlgorithm* algorithm, double from, double to)
{
  return [algorithm, from, to](double f) {
    if (f >= 0)
    {
      algorithm->UpdateProgress(from + (to - from) * f);
    }
    return algorithm->GetAbortExecute() != 0;
  };
}
}
