// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshDataSupport.h"

#include "LevelSet/MaterialLevelSets.h"
#include "vtkAlgorithm.h"
#include "vtkBoundingBox.h"
#include "vtkCellData.h"
#include "vtkCellArray.h"
#include "vtkCrystalMeshLevelSetSupport.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <functional>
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
std::vector<int> PartitionTets(const std::vector<Tet>& tets, const std::vector<Point>& points, int pieces)
{
  std::vector<Point> centroid(tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      centroid[t][c] = 0.25 *
        (points[tets[t][0]][c] + points[tets[t][1]][c] + points[tets[t][2]][c] + points[tets[t][3]][c]);
    }
  }
  std::vector<vtkIdType> order(tets.size());
  for (size_t t = 0; t < order.size(); ++t)
  {
    order[t] = static_cast<vtkIdType>(t);
  }
  std::vector<int> pieceOf(tets.size(), 0);
  // Split order[begin, end) into `count` pieces numbered from `first`.
  std::function<void(size_t, size_t, int, int)> split = [&](size_t begin, size_t end, int first, int count) {
    if (count == 1 || end - begin < 2)
    {
      for (size_t i = begin; i < end; ++i)
      {
        pieceOf[order[i]] = first;
      }
      return;
    }
    Point low = centroid[order[begin]], high = low;
    for (size_t i = begin; i < end; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        low[c] = std::min(low[c], centroid[order[i]][c]);
        high[c] = std::max(high[c], centroid[order[i]][c]);
      }
    }
    int axis = 0;
    for (int c = 1; c < 3; ++c)
    {
      if (high[c] - low[c] > high[axis] - low[axis])
      {
        axis = c;
      }
    }
    const int left = count / 2;
    const size_t middle = begin + (end - begin) * left / count;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
      [&](vtkIdType a, vtkIdType b) {
        return centroid[a][axis] < centroid[b][axis] ||
          (centroid[a][axis] == centroid[b][axis] && a < b);
      });
    split(begin, middle, first, left);
    split(middle, end, first + left, count - left);
  };
  split(0, order.size(), 0, std::max(pieces, 1));
  return pieceOf;
}

//------------------------------------------------------------------------------
void ExtractPiece(
  vtkUnstructuredGrid* whole, int piece, int pieces, int ghostLevels, vtkUnstructuredGrid* output)
{
  const std::vector<Tet> tets = TetsOf(whole);
  const std::vector<int> pieceOf = PartitionTets(tets, PointsOf(whole), pieces);
  const vtkIdType numberOfPoints = whole->GetNumberOfPoints();
  // A point's owner is the lowest piece one of its tets is in.
  std::vector<int> owner(numberOfPoints, pieces);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    for (vtkIdType p : tets[t])
    {
      owner[p] = std::min(owner[p], pieceOf[t]);
    }
  }
  // The piece's tets, then each ghost level: the other tets that share a
  // point with the tets so far (level 0: none).
  std::vector<int> level(tets.size(), -1);
  std::vector<char> reached(numberOfPoints, 0);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    if (pieceOf[t] == piece)
    {
      level[t] = 0;
      for (vtkIdType p : tets[t])
      {
        reached[p] = 1;
      }
    }
  }
  for (int g = 1; g <= ghostLevels; ++g)
  {
    for (size_t t = 0; t < tets.size(); ++t)
    {
      if (level[t] < 0 &&
        (reached[tets[t][0]] || reached[tets[t][1]] || reached[tets[t][2]] || reached[tets[t][3]]))
      {
        level[t] = g;
      }
    }
    for (size_t t = 0; t < tets.size(); ++t)
    {
      if (level[t] == g)
      {
        for (vtkIdType p : tets[t])
        {
          reached[p] = 1;
        }
      }
    }
  }
  std::vector<vtkIdType> cells, local(numberOfPoints, -1);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    if (level[t] >= 0)
    {
      cells.push_back(static_cast<vtkIdType>(t));
      for (vtkIdType p : tets[t])
      {
        local[p] = 0; // used; numbered below, in the whole mesh's order
      }
    }
  }
  std::vector<vtkIdType> used;
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    if (local[p] == 0)
    {
      local[p] = static_cast<vtkIdType>(used.size());
      used.push_back(p);
    }
  }

  vtkNew<vtkUnstructuredGrid> part;
  vtkNew<vtkPoints> points;
  points->SetDataType(whole->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
  vtkPointData* inPoints = whole->GetPointData();
  vtkPointData* outPoints = part->GetPointData();
  outPoints->CopyAllocate(inPoints, static_cast<vtkIdType>(used.size()));
  vtkNew<vtkIdTypeArray> pointIds;
  pointIds->SetName("GlobalIds");
  pointIds->SetNumberOfTuples(static_cast<vtkIdType>(used.size()));
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(static_cast<vtkIdType>(used.size()));
  for (size_t i = 0; i < used.size(); ++i)
  {
    const vtkIdType id = static_cast<vtkIdType>(i);
    points->SetPoint(id, whole->GetPoint(used[i]));
    outPoints->CopyData(inPoints, used[i], id);
    pointIds->SetValue(id, used[i]);
    ghosts->SetValue(id, owner[used[i]] == piece ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  part->SetPoints(points);
  outPoints->SetGlobalIds(pointIds);
  outPoints->AddArray(ghosts);

  std::vector<Tet> partTets(cells.size());
  vtkCellData* inCells = whole->GetCellData();
  vtkCellData* outCells = part->GetCellData();
  outCells->CopyAllocate(inCells, static_cast<vtkIdType>(cells.size()));
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalIds");
  cellIds->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
  for (size_t i = 0; i < cells.size(); ++i)
  {
    const vtkIdType id = static_cast<vtkIdType>(i);
    for (int k = 0; k < 4; ++k)
    {
      partTets[i][k] = local[tets[cells[i]][k]];
    }
    outCells->CopyData(inCells, cells[i], id);
    cellIds->SetValue(id, cells[i]);
  }
  SetTetCells(part, partTets);
  outCells->SetGlobalIds(cellIds);
  if (ghostLevels > 0)
  {
    vtkNew<vtkUnsignedCharArray> ghostCells;
    ghostCells->SetName(vtkDataSetAttributes::GhostArrayName());
    ghostCells->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
    for (size_t i = 0; i < cells.size(); ++i)
    {
      ghostCells->SetValue(static_cast<vtkIdType>(i), level[cells[i]] == 0 ? 0 : vtkDataSetAttributes::DUPLICATECELL);
    }
    outCells->AddArray(ghostCells);
  }
  part->GetFieldData()->ShallowCopy(whole->GetFieldData());
  output->ShallowCopy(part);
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
std::string ArrayNames(vtkFieldData* data)
{
  std::string names;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    names += (a ? ", '" : "'") + std::string(data->GetArrayName(a) ? data->GetArrayName(a) : "") + "'";
  }
  return names.empty() ? "(none)" : names;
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

//------------------------------------------------------------------------------
SurfaceFrame FrameOfSurfaces(const std::vector<vtkPolyData*>& surfaces)
{
  SurfaceFrame frame;
  vtkBoundingBox box;
  for (vtkPolyData* surface : surfaces)
  {
    double b[6];
    if (surface && PolygonBounds(surface, b))
    {
      box.AddBounds(b);
    }
  }
  if (!box.IsValid())
  {
    return frame;
  }
  double bounds[6];
  box.GetBounds(bounds);
  double size = 0;
  for (int a = 0; a < 3; ++a)
  {
    size = std::max(size, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (!(size > 0) || !std::isfinite(size))
  {
    return frame; // nothing to mesh: the stages say so in world units
  }
  for (int a = 0; a < 3; ++a)
  {
    frame.Center[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
  }
  frame.Size = size;
  frame.Active = true;
  return frame;
}

//------------------------------------------------------------------------------
namespace
{
// New double points, f(coordinate, axis) of each coordinate of `in`.
template <typename F>
vtkSmartPointer<vtkPoints> MapPoints(vtkPoints* in, F f)
{
  const vtkIdType n = in->GetNumberOfPoints();
  vtkSmartPointer<vtkPoints> out = NewPoints(n);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      double x[3];
      in->GetPoint(i, x);
      for (int a = 0; a < 3; ++a)
      {
        x[a] = f(x[a], a);
      }
      out->SetPoint(i, x);
    }
  });
  return out;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> InFrame(vtkPolyData* surface, const SurfaceFrame& frame)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(surface);
  vtkPoints* in = surface->GetPoints();
  if (!in)
  {
    return copy;
  }
  // (A NaN stays NaN, for the level set's own message.)
  copy->SetPoints(MapPoints(in, [&](double x, int a) {
    return std::nearbyint((x - frame.Center[a]) / frame.Size / FrameStep) * FrameStep;
  }));
  return copy;
}

//------------------------------------------------------------------------------
namespace
{
// A copy of `data`'s array `name` with every value times `factor` (none: nothing).
void ScaleArray(vtkFieldData* data, const char* name, double factor)
{
  vtkDataArray* a = data ? data->GetArray(name) : nullptr;
  if (!a)
  {
    return;
  }
  vtkSmartPointer<vtkDataArray> scaled;
  scaled.TakeReference(a->NewInstance());
  scaled->DeepCopy(a);
  const vtkIdType n = scaled->GetNumberOfValues();
  for (vtkIdType k = 0; k < n; ++k)
  {
    scaled->SetVariantValue(k, scaled->GetVariantValue(k).ToDouble() * factor);
  }
  data->AddArray(scaled); // replaces the array of that name
}
}

//------------------------------------------------------------------------------
void ToWorld(vtkUnstructuredGrid* mesh, const SurfaceFrame& frame)
{
  const double s = frame.Size;
  if (vtkPoints* in = mesh->GetPoints())
  {
    mesh->SetPoints(MapPoints(in, [&](double x, int a) { return frame.Center[a] + s * x; }));
  }
  ScaleArray(mesh->GetPointData(), "SignedDistance", s);
  ScaleArray(mesh->GetCellData(), "Volume", s * s * s);
  vtkFieldData* fd = mesh->GetFieldData();
  for (const char* name : { "LatticeUnit", "CoarseCellSize", "FinestEdge", "BoundaryDistanceMax" })
  {
    ScaleArray(fd, name, s);
  }
  ScaleArray(fd, "VolumeStats", s * s * s);
  if (vtkDataArray* origin = fd->GetArray("LatticeOrigin"))
  {
    ScaleArray(fd, "LatticeOrigin", s);
    origin = fd->GetArray("LatticeOrigin");
    for (int a = 0; a < 3 && a < origin->GetNumberOfComponents(); ++a)
    {
      origin->SetComponent(0, a, origin->GetComponent(0, a) + frame.Center[a]);
    }
  }
}

//------------------------------------------------------------------------------
void ToWorld(vtkImageData* levelSet, const SurfaceFrame& frame)
{
  double origin[3], spacing[3];
  levelSet->GetOrigin(origin);
  levelSet->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = frame.Center[a] + frame.Size * origin[a];
    spacing[a] *= frame.Size;
  }
  levelSet->SetOrigin(origin);
  levelSet->SetSpacing(spacing);
  vtkPointData* pd = levelSet->GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* a = pd->GetArray(k);
    if (a && a->GetName() && (a->GetDataType() == VTK_FLOAT || a->GetDataType() == VTK_DOUBLE))
    {
      ScaleArray(pd, a->GetName(), frame.Size);
    }
  }
}
}
