// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDeformationSimulation.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkTetQuality.h"

#include "Common/TetQuality.h"
#include "Common/Threads.h"
#include "Physics/DeformationSimulation.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkDeformationSimulation);

struct vtkDeformationSimulation::Cache
{
  vtkMTimeType InputTime = 0, FilterTime = 0;
  vtkSmartPointer<vtkUnstructuredGrid> Rest; // the input, shallow
  crystalmesh::DeformationResult Result;
  std::vector<std::array<double, 3>> Fibres;
  vtkNew<vtkTable> Table;
  vtkNew<vtkTable> Chart;
};

//------------------------------------------------------------------------------
vtkDeformationSimulation::vtkDeformationSimulation()
{
  this->SetNumberOfOutputPorts(3);
  this->SetFibreArrayName("None"); // ParaView's no-array entry: the principal axis
  this->SetTendonArrayName("Tendon");
  this->SetMaterialArrayName("Material");
}

vtkDeformationSimulation::~vtkDeformationSimulation()
{
  this->SetFibreArrayName(nullptr);
  this->SetTendonArrayName(nullptr);
  this->SetMaterialParameters(nullptr);
  this->SetMaterialArrayName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkDeformationSimulation::GetScenarioName(int scenario)
{
  switch (scenario)
  {
    case CONTRACTION:
      return "contraction";
    case COMPRESSION:
      return "compression";
    case TWIST:
      return "twist";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkDeformationSimulation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
vtkTable* vtkDeformationSimulation::GetTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkDeformationSimulation::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int frames = this->Settings.Frames;
  std::vector<double> times(frames);
  for (int f = 0; f < frames; ++f)
  {
    times[f] = this->Settings.Duration * f / (frames - 1);
  }
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), frames);
  const double range[2] = { 0, this->Settings.Duration };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  // The table holds every frame: not temporal.
  vtkInformation* tableInfo = outputVector->GetInformationObject(1);
  tableInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  tableInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
// The fibre direction per cell from a cell array or (averaged) a point array.
bool FibresFromArray(vtkUnstructuredGrid* input, const char* name,
  std::vector<std::array<double, 3>>& fibres, std::string& error)
{
  const vtkIdType numCells = input->GetNumberOfCells();
  vtkDataArray* cells = input->GetCellData()->GetArray(name);
  vtkDataArray* points = cells ? nullptr : input->GetPointData()->GetArray(name);
  vtkDataArray* array = cells ? cells : points;
  if (!array)
  {
    error = std::string("no cell or point array named '") + name + "' for the fibre direction";
    return false;
  }
  if (array->GetNumberOfComponents() != 3)
  {
    error = std::string("the fibre array '") + name + "' must have 3 components";
    return false;
  }
  fibres.assign(numCells, { 0, 0, 0 });
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (cells)
    {
      cells->GetTuple(c, fibres[c].data());
      continue;
    }
    input->GetCellPoints(c, ids);
    double ref[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double d[3];
      points->GetTuple(ids->GetId(k), d);
      // Directions, not vectors: align each with the first before summing.
      if (k == 0)
      {
        std::copy(d, d + 3, ref);
      }
      const double sign = d[0] * ref[0] + d[1] * ref[1] + d[2] * ref[2] < 0 ? -1.0 : 1.0;
      for (int i = 0; i < 3; ++i)
      {
        fibres[c][i] += sign * d[i];
      }
    }
  }
  return true;
}
}

namespace
{
// Per frame the worst quality of the tets (in the mesh's positive
// orientation) and the relative change of the largest aspect ratio.
void QualityTable(const crystalmesh::CompressionMesh& mesh,
  const crystalmesh::DeformationResult& result, vtkTable* table)
{
  const char* names[] = { "Time", "MaxAspectRatio", "MinDihedralAngle", "MaxDihedralAngle",
    "InvertedTets", "RelativeMaxAspectChange", "Load", "Energy" };
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  for (const char* name : names)
  {
    auto column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetName(name);
    table->AddColumn(column);
    columns.push_back(column);
  }
  double aspect0 = 0;
  for (size_t f = 0; f < result.Frames.size(); ++f)
  {
    const auto& frame = result.Frames[f];
    const double* x = frame.X.data();
    double maxAspect = 0, minDihedral = 180, maxDihedral = 0;
    double inverted = 0;
    for (const auto& t : mesh.Tets)
    {
      const crystalmesh::TetQuality q =
        crystalmesh::ComputeTetQuality(x + 3 * t[0], x + 3 * t[1], x + 3 * t[2], x + 3 * t[3]);
      if (q.Volume <= 0)
      {
        ++inverted;
        continue;
      }
      maxAspect = std::max(maxAspect, q.AspectRatio);
      minDihedral = std::min(minDihedral, q.MinDihedral);
      maxDihedral = std::max(maxDihedral, q.MaxDihedral);
    }
    if (f == 0)
    {
      aspect0 = maxAspect;
    }
    const double row[] = { frame.Time, maxAspect, minDihedral, maxDihedral, inverted,
      aspect0 > 0 ? maxAspect / aspect0 - 1 : 0, frame.Load, frame.Energy };
    for (size_t k = 0; k < columns.size(); ++k)
    {
      columns[k]->InsertNextValue(row[k]);
    }
  }
}

// Figure 11's series for a line chart, on one scale: the angles in degrees
// and the aspect change in percent (as a fraction it would read as a flat
// line beside angles near 130). Only these columns, so a chart shows them
// by default; the full record stays on port 1.
void ChartTable(vtkTable* table, vtkTable* chart)
{
  chart->AddColumn(table->GetColumnByName("Time"));
  auto change = vtkSmartPointer<vtkDoubleArray>::New();
  change->SetName("MaxAspectChangePercent");
  vtkDataArray* relative = vtkArrayDownCast<vtkDataArray>(table->GetColumnByName("RelativeMaxAspectChange"));
  for (vtkIdType r = 0; r < relative->GetNumberOfTuples(); ++r)
  {
    change->InsertNextValue(100 * relative->GetComponent(r, 0));
  }
  chart->AddColumn(change);
  chart->AddColumn(table->GetColumnByName("MinDihedralAngle"));
  chart->AddColumn(table->GetColumnByName("MaxDihedralAngle"));
}
}

//------------------------------------------------------------------------------
bool vtkDeformationSimulation::UsesFibreArray() const
{
  // "None" is what ParaView's array list offers for no array.
  return this->FibreArrayName && *this->FibreArrayName && strcmp(this->FibreArrayName, "None") != 0;
}

//------------------------------------------------------------------------------
bool vtkDeformationSimulation::Tissues(
  vtkUnstructuredGrid* input, std::vector<crystalmesh::Tissue>& tissues, std::string& error) const
{
  const vtkIdType numCells = input->GetNumberOfCells();
  tissues.clear();
  vtkDataArray* tendonArray = this->TendonArrayName && *this->TendonArrayName
    ? input->GetCellData()->GetArray(this->TendonArrayName)
    : nullptr;
  if (tendonArray)
  {
    tissues.resize(numCells);
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (tendonArray->GetComponent(c, 0) != 0)
      {
        tissues[c] = { this->Settings.Material.TendonStiffness, 0 };
      }
    }
  }
  const std::string table = this->MaterialParameters ? this->MaterialParameters : "";
  if (table.find_first_not_of(" \t;") == std::string::npos)
  {
    return true;
  }
  const std::string form = "; write entries as \"LABEL stiffness=S activation=A\" separated by "
                           "';' (S between 1e-6 and 1e6, A between 0 and 1)";
  std::map<long, crystalmesh::Tissue> byLabel;
  std::istringstream entries(table);
  std::string entry;
  while (std::getline(entries, entry, ';'))
  {
    std::istringstream words(entry);
    std::string word;
    if (!(words >> word))
    {
      continue;
    }
    char* end = nullptr;
    const long label = std::strtol(word.c_str(), &end, 10);
    if (end == word.c_str() || *end)
    {
      error = "MaterialParameters: '" + word + "' is not a material label" + form;
      return false;
    }
    if (byLabel.count(label))
    {
      error = "MaterialParameters gives label " + word + " twice" + form;
      return false;
    }
    crystalmesh::Tissue tissue;
    while (words >> word)
    {
      const size_t eq = word.find('=');
      const std::string key = word.substr(0, eq);
      const char* text = eq == std::string::npos ? "" : word.c_str() + eq + 1;
      const double value = std::strtod(text, &end);
      const bool number = end != text && !*end && std::isfinite(value);
      if (key == "stiffness" && number && value >= 1e-6 && value <= 1e6)
      {
        tissue.Stiffness = value;
      }
      else if (key == "activation" && number && value >= 0 && value <= 1)
      {
        tissue.Activation = value;
      }
      else
      {
        error = "MaterialParameters: '" + word + "' (label " + std::to_string(label) +
          ") is not stiffness=S or activation=A in range" + form;
        return false;
      }
    }
    byLabel[label] = tissue;
  }
  vtkDataArray* labels = this->MaterialArrayName && *this->MaterialArrayName
    ? input->GetCellData()->GetArray(this->MaterialArrayName)
    : nullptr;
  if (!labels)
  {
    std::ostringstream msg;
    msg << "MaterialParameters gives tissues by label, but the mesh has no cell array '"
        << (this->MaterialArrayName ? this->MaterialArrayName : "")
        << "' (its cell arrays: " << crystalmesh::ArrayNames(input->GetCellData()) << "). Mesh several materials (a label image, or several surfaces) or set MaterialArrayName";
    error = msg.str();
    return false;
  }
  std::set<long> present;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    present.insert(std::lround(labels->GetComponent(c, 0)));
  }
  for (const auto& given : byLabel)
  {
    if (!present.count(given.first))
    {
      std::ostringstream msg;
      msg << "MaterialParameters gives label " << given.first << ", which no cell of '"
          << this->MaterialArrayName << "' has; the mesh's labels are";
      for (long l : present)
      {
        msg << " " << l;
      }
      error = msg.str();
      return false;
    }
  }
  tissues.resize(numCells);
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const auto it = byLabel.find(std::lround(labels->GetComponent(c, 0)));
    if (it != byLabel.end())
    {
      tissues[c] = it->second;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeformationSimulation::Simulate(vtkUnstructuredGrid* input)
{
  this->Run.reset();
  const vtkIdType numCells = input->GetNumberOfCells();
  if (const vtkIdType c = crystalmesh::FirstNonTet(input); c >= 0)
  {
    vtkErrorMacro("cell " << c << " is not a tetrahedron: the deformation simulation needs a tet mesh");
    return false;
  }
  crystalmesh::CompressionMesh mesh;
  std::string error;
  if (!mesh.Build(crystalmesh::PointsOf(input), crystalmesh::TetsOf(input), error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  std::vector<std::array<double, 3>> fibres;
  if (this->UsesFibreArray() && !FibresFromArray(input, this->FibreArrayName, fibres, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  std::vector<crystalmesh::Tissue> tissues;
  if (!this->Tissues(input, tissues, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  auto run = std::make_unique<Cache>();
  run->Fibres = fibres;
  if (!crystalmesh::SimulateDeformation(mesh, this->Settings, std::move(fibres), tissues,
        crystalmesh::AlgorithmProgress(this, 0.0, 0.95), run->Result, error))
  {
    vtkErrorMacro(<< (error == "aborted" ? "deformation simulation aborted" : error));
    return false;
  }
  if (!run->Result.Warning.empty())
  {
    vtkWarningMacro(<< run->Result.Warning);
  }
  if (run->Fibres.empty())
  {
    run->Fibres.assign(numCells, run->Result.Axis);
  }
  for (auto& f : run->Fibres)
  {
    const double norm = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (double& x : f)
    {
      x /= norm;
    }
  }
  run->Rest = vtkSmartPointer<vtkUnstructuredGrid>::New();
  run->Rest->ShallowCopy(input);
  QualityTable(mesh, run->Result, run->Table);
  ChartTable(run->Table, run->Chart);
  run->InputTime = input->GetMTime();
  run->FilterTime = this->GetMTime();
  this->Run = std::move(run);
  return true;
}

//------------------------------------------------------------------------------
void vtkDeformationSimulation::OutputFrame(double time, bool timed, vtkUnstructuredGrid* output)
{
  const Cache& run = *this->Run;
  const auto& frames = run.Result.Frames;
  size_t index = 0;
  if (timed)
  {
    const double f = std::round(time / this->Settings.Duration * (this->Settings.Frames - 1));
    index = static_cast<size_t>(std::max(0.0, std::min(f, static_cast<double>(frames.size() - 1))));
  }
  const auto& frame = frames[index];
  output->ShallowCopy(run.Rest);
  const vtkIdType n = run.Rest->GetNumberOfPoints();
  auto points = crystalmesh::NewPoints(n);
  auto displacement = crystalmesh::NewArray<vtkDoubleArray>("Displacement", n, 3);
  const auto& rest = frames[0].X;
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &frame.X[3 * i]);
    for (int c = 0; c < 3; ++c)
    {
      displacement->SetComponent(i, c, frame.X[3 * i + c] - rest[3 * i + c]);
    }
  }
  output->SetPoints(points);
  // New arrays, not the input's: the shallow copy shares its attribute objects.
  vtkNew<vtkPointData> pd;
  pd->ShallowCopy(run.Rest->GetPointData());
  pd->AddArray(displacement);
  output->GetPointData()->ShallowCopy(pd);
  vtkNew<vtkCellData> cd;
  cd->ShallowCopy(run.Rest->GetCellData());
  auto fibre = crystalmesh::NewArray<vtkDoubleArray>("FibreDirection", static_cast<vtkIdType>(run.Fibres.size()), 3);
  for (size_t c = 0; c < run.Fibres.size(); ++c)
  {
    fibre->SetTypedTuple(static_cast<vtkIdType>(c), run.Fibres[c].data());
  }
  cd->AddArray(fibre);
  output->GetCellData()->ShallowCopy(cd);
  auto held = crystalmesh::NewArray<vtkIntArray>("HeldNode", n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    held->SetValue(i, run.Result.Fixed[i]);
  }
  output->GetPointData()->AddArray(held);
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(run.Rest->GetFieldData());
  output->SetFieldData(fd);
  vtkTetQuality::AddQualityArrays(output);
  vtkFieldData* out = output->GetFieldData();
  crystalmesh::AddFieldValue(out, "Time", frame.Time);
  crystalmesh::AddFieldValue(out, "Load", frame.Load);
  crystalmesh::AddFieldValue(out, "TimeStep", run.Result.TimeStep);
  crystalmesh::AddFieldValue(out, "Steps", run.Result.Steps);
  crystalmesh::AddFieldValue(out, "StepsPerFrame", run.Result.StepsPerFrame);
  crystalmesh::AddFieldValue(out, "MeanCGIterations", run.Result.MeanCGIterations);
  crystalmesh::AddFieldValue(out, "SimulationSeconds", run.Result.Seconds);
  crystalmesh::AddFieldString(out, "Scenario", GetScenarioName(this->Settings.Scenario));
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame.Time);
}

//------------------------------------------------------------------------------
int vtkDeformationSimulation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkTable* chart = vtkTable::GetData(outputVector, 2);
  output->Initialize();
  table->Initialize();
  chart->Initialize();

  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("the input mesh is empty: connect a tetrahedral mesh (vtkCrystallineMesher's output)");
    return 0;
  }
  // The simulation runs once; a new time only picks another frame.
  const bool stale = !this->Run || this->Run->InputTime != input->GetMTime() ||
    this->Run->FilterTime != this->GetMTime();
  if (stale && !this->Simulate(input))
  {
    return 0;
  }
  table->ShallowCopy(this->Run->Table);
  chart->ShallowCopy(this->Run->Chart);
  const bool timed = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  this->OutputFrame(
    timed ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) : 0, timed, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDeformationSimulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const crystalmesh::DeformationSettings& s = this->Settings;
  const crystalmesh::MuscleMaterial& m = s.Material;
  os << indent << "Scenario: " << GetScenarioName(s.Scenario) << "\n";
  os << indent << "Duration: " << s.Duration << "\n";
  os << indent << "NumberOfFrames: " << s.Frames << "\n";
  os << indent << "StepsPerFrame: " << s.StepsPerFrame << "\n";
  os << indent << "CompressionStrain: " << s.Strain << "\n";
  os << indent << "TwistAngle: " << s.Angle << "\n";
  os << indent << "EndFraction: " << s.EndFraction << "\n";
  os << indent << "FibreArrayName: " << (this->FibreArrayName ? this->FibreArrayName : "(none)") << "\n";
  os << indent << "TendonArrayName: " << (this->TendonArrayName ? this->TendonArrayName : "(none)") << "\n";
  os << indent << "MaterialParameters: " << (this->MaterialParameters ? this->MaterialParameters : "(none)") << "\n";
  os << indent << "MaterialArrayName: " << (this->MaterialArrayName ? this->MaterialArrayName : "(none)") << "\n";
  os << indent << "MatrixC1: " << m.C1 << "\n";
  os << indent << "MatrixC2: " << m.C2 << "\n";
  os << indent << "BulkModulus: " << m.BulkModulus << "\n";
  os << indent << "FibreC3: " << m.FibreC3 << "\n";
  os << indent << "FibreC4: " << m.FibreC4 << "\n";
  os << indent << "MaxActiveStress: " << m.MaxActiveStress << "\n";
  os << indent << "OptimalFibreStretch: " << m.OptimalStretch << "\n";
  os << indent << "TendonStiffness: " << m.TendonStiffness << "\n";
  os << indent << "Density: " << m.Density << "\n";
  os << indent << "Damping: " << m.Damping << "\n";
  os << indent << "TimeStepFraction: " << s.TimeStepFraction << "\n";
}
