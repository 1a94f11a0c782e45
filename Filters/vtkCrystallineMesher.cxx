#include "vtkCrystallineMesher.h"

#include "vtkBCCLatticeSource.h"
#include "vtkBoundaryCompressor.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkEnvelopedNodeSelector.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkRedGreenRefiner.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkSurfaceToSignedDistance.h"
#include "vtkTetQuality.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkCrystallineMesher);

vtkCrystallineMesher::vtkCrystallineMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SignedDistance");
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::AutomaticVoxels(int numberOfCells, int levels)
{
  return static_cast<int>(std::clamp(2.0 * numberOfCells * std::pow(2.0, levels), 64.0, 384.0));
}

namespace
{
// Runs one inner stage: forwards its progress into this filter's range and
// this filter's abort flag into it, and keeps its errors and warnings for
// the outer filter to report (an observer stops VTK printing them twice).
struct StageRunner
{
  vtkCrystallineMesher* Outer;
  double From = 0, To = 1;
  vtkAlgorithm* Inner = nullptr;
  std::string Errors, Warnings;

  static void OnEvent(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto self = static_cast<StageRunner*>(client);
    if (event == vtkCommand::ProgressEvent)
    {
      const double f = *static_cast<double*>(data);
      self->Outer->UpdateProgress(self->From + (self->To - self->From) * f);
      if (self->Outer->GetAbortExecute())
      {
        self->Inner->SetAbortExecute(1);
      }
      return;
    }
    std::string m = data ? static_cast<const char*>(data) : "";
    const auto colon = m.find("): ");
    if (colon != std::string::npos)
    {
      m = m.substr(colon + 3); // drop VTK's "file, line / class (ptr):" prefix
    }
    while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
    {
      m.pop_back();
    }
    std::string& into = event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings;
    into += (into.empty() ? "" : "; ") + m;
  }

  bool Run(vtkAlgorithm* inner, const char* name, double from, double to)
  {
    this->Inner = inner;
    this->From = from;
    this->To = to;
    this->Errors.clear();
    this->Warnings.clear();
    this->Outer->SetProgressText(name);
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&StageRunner::OnEvent);
    cb->SetClientData(this);
    inner->AddObserver(vtkCommand::ProgressEvent, cb);
    inner->AddObserver(vtkCommand::ErrorEvent, cb);
    inner->AddObserver(vtkCommand::WarningEvent, cb);
    vtkNew<vtkCallbackCommand> quiet; // the executive's repeat of a failure
    inner->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    this->Outer->UpdateProgress(from);
    inner->Update();
    return this->Errors.empty() && !this->Outer->GetAbortExecute();
  }
};
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::SafeDownCast(input);
  if (vtkPolyData* fit = vtkPolyData::GetData(inputVector[1]))
  {
    surface = fit;
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  struct Record
  {
    std::string Name;
    double Seconds;
    vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  };
  std::vector<Record> records;
  StageRunner runner{ this };
  // Stage weights in the progress bar, roughly their share of the time.
  const bool refine = this->Levels > 0 && this->LastStage >= REFINE;
  const bool levelSetStage = vtkPolyData::SafeDownCast(input) != nullptr;
  const double weights[5] = { levelSetStage ? 0.15 : 0.0, 0.05, refine ? 0.3 : 0.0,
    this->LastStage >= SELECT ? 0.2 : 0.0, this->LastStage >= COMPRESS ? 0.3 : 0.0 };
  double total = 0;
  for (double w : weights)
  {
    total += w;
  }
  double done = 0;
  auto run = [&](vtkAlgorithm* alg, const char* name, int slot) {
    const double from = done / total;
    done += weights[slot];
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    this->StageProgress = 0;
    vtkNew<vtkCallbackCommand> local;
    local->SetClientData(this);
    local->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
      static_cast<vtkCrystallineMesher*>(client)->StageProgress = *static_cast<double*>(data);
    });
    alg->AddObserver(vtkCommand::ProgressEvent, local, 1.0); // before the forwarding one
    const bool ok = runner.Run(alg, name, from, done / total);
    timer->StopTimer();
    if (!runner.Warnings.empty())
    {
      vtkWarningMacro(<< name << ": " << runner.Warnings);
    }
    if (!ok)
    {
      if (this->GetAbortExecute())
      {
        vtkErrorMacro(<< name << ": aborted");
      }
      else
      {
        vtkErrorMacro(<< name << ": " << runner.Errors);
      }
      return false;
    }
    // The level set's record has no mesh (its output is an image).
    records.push_back({ name, timer->GetElapsedTime(),
      vtkUnstructuredGrid::SafeDownCast(alg->GetOutputDataObject(0)) });
    return true;
  };

  // ---- Level set.
  vtkSmartPointer<vtkImageData> levelSet;
  const char* arrayName = "SignedDistance";
  if (auto polys = vtkPolyData::SafeDownCast(input))
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(polys);
    vtkNew<vtkSurfaceToSignedDistance> sdf;
    sdf->SetInputData(copy);
    sdf->SetDimension(
      this->Voxels > 0 ? this->Voxels : AutomaticVoxels(this->NumberOfCells, this->Levels));
    if (!run(sdf, "level set", 0))
    {
      return 0;
    }
    levelSet = sdf->GetOutput();
  }
  else if (auto image = vtkImageData::SafeDownCast(input))
  {
    levelSet = vtkSmartPointer<vtkImageData>::New();
    levelSet->ShallowCopy(image);
    vtkDataArray* chosen = this->GetInputArrayToProcess(0, inputVector);
    if (chosen && chosen->GetName())
    {
      arrayName = chosen->GetName();
    }
  }
  else
  {
    vtkErrorMacro("the input must be a level set image or a closed surface");
    return 0;
  }
  std::string array = arrayName; // the stages look it up by name
  auto chooseArray = [&](vtkAlgorithm* alg, int port) {
    alg->SetInputArrayToProcess(0, port, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.c_str());
  };

  // ---- Lattice, refinement, selection, compression.
  vtkNew<vtkBCCLatticeSource> lattice;
  lattice->SetInputData(levelSet);
  chooseArray(lattice, 0);
  lattice->SetNumberOfCells(this->NumberOfCells);
  lattice->SetCellSize(this->CellSize);
  if (!run(lattice, "lattice", 1))
  {
    return 0;
  }
  vtkSmartPointer<vtkUnstructuredGrid> mesh = lattice->GetOutput();

  if (refine)
  {
    vtkNew<vtkRedGreenRefiner> refiner;
    refiner->SetInputData(0, mesh);
    refiner->SetInputData(1, levelSet);
    chooseArray(refiner, 1);
    refiner->SetMaxLevel(this->Levels);
    refiner->SetRefineInterface(this->RefinementCriterion == INTERFACE);
    refiner->SetRefineCurvature(this->RefinementCriterion == CURVATURE);
    refiner->SetCurvatureFactor(this->CurvatureFactor);
    if (!run(refiner, "refine", 2))
    {
      return 0;
    }
    mesh = refiner->GetOutput();
  }

  if (this->LastStage >= SELECT)
  {
    vtkNew<vtkEnvelopedNodeSelector> selector;
    selector->SetInputData(0, mesh);
    selector->SetInputData(1, levelSet);
    chooseArray(selector, 1);
    selector->SetEnvelopeFraction(this->EnvelopeFraction);
    if (!run(selector, "select", 3))
    {
      return 0;
    }
    mesh = selector->GetOutput();
  }

  if (this->LastStage >= COMPRESS)
  {
    vtkNew<vtkBoundaryCompressor> compressor;
    compressor->SetInputData(0, mesh);
    compressor->SetInputData(1, levelSet);
    chooseArray(compressor, 1);
    if (surface)
    {
      compressor->SetInputData(2, surface);
    }
    compressor->SetMethod(this->CompressionMethod);
    compressor->SetYoungsModulus(this->YoungsModulus);
    compressor->SetPoissonRatio(this->PoissonRatio);
    compressor->SetDamping(this->Damping);
    compressor->SetMaxSteps(this->MaxSteps);
    compressor->SetMendAspectRatio(this->MendAspectRatio);
    compressor->SetPartialSweeps(this->PartialSweeps);
    compressor->SetFullSweeps(this->FullSweeps);
    if (!run(compressor, "compress", 4))
    {
      return 0;
    }
    mesh = compressor->GetOutput();
  }

  output->ShallowCopy(mesh);
  // Whatever the last stage, the GUI colours the mesh by AspectRatio.
  vtkTetQuality::MakeAspectRatioActive(output);
  // ---- The record of every stage.
  vtkNew<vtkStringArray> names;
  names->SetName("StageNames");
  auto column = [&](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    output->GetFieldData()->AddArray(a);
    return a.GetPointer();
  };
  vtkDoubleArray* seconds = column("StageSeconds");
  vtkDoubleArray* tets = column("StageTets");
  vtkDoubleArray* points = column("StagePoints");
  vtkDoubleArray* aspect = column("StageMaxAspectRatio");
  vtkDoubleArray* minDihedral = column("StageMinDihedralAngle");
  vtkDoubleArray* maxDihedral = column("StageMaxDihedralAngle");
  for (const Record& r : records)
  {
    names->InsertNextValue(r.Name);
    seconds->InsertNextValue(r.Seconds);
    auto stat = [&](const char* name, int component) {
      vtkDataArray* s = r.Mesh ? r.Mesh->GetFieldData()->GetArray(name) : nullptr;
      return s ? s->GetComponent(0, component) : std::nan("");
    };
    tets->InsertNextValue(r.Mesh ? static_cast<double>(r.Mesh->GetNumberOfCells()) : std::nan(""));
    points->InsertNextValue(r.Mesh ? static_cast<double>(r.Mesh->GetNumberOfPoints()) : std::nan(""));
    aspect->InsertNextValue(stat("AspectRatioStats", 1));
    minDihedral->InsertNextValue(stat("MinDihedralAngleStats", 0));
    maxDihedral->InsertNextValue(stat("MaxDihedralAngleStats", 1));
  }
  output->GetFieldData()->AddArray(names);
  this->SetProgressText(nullptr);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCrystallineMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCells: " << this->NumberOfCells << "\n";
  os << indent << "CellSize: " << this->CellSize << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "RefinementCriterion: " << this->RefinementCriterion << "\n";
  os << indent << "CurvatureFactor: " << this->CurvatureFactor << "\n";
  os << indent << "EnvelopeFraction: " << this->EnvelopeFraction << "\n";
  os << indent << "CompressionMethod: " << this->CompressionMethod << "\n";
  os << indent << "YoungsModulus: " << this->YoungsModulus << "\n";
  os << indent << "PoissonRatio: " << this->PoissonRatio << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
  os << indent << "MaxSteps: " << this->MaxSteps << "\n";
  os << indent << "MendAspectRatio: " << this->MendAspectRatio << "\n";
  os << indent << "PartialSweeps: " << this->PartialSweeps << "\n";
  os << indent << "FullSweeps: " << this->FullSweeps << "\n";
  os << indent << "Voxels: " << this->Voxels << "\n";
  os << indent << "LastStage: " << this->LastStage << "\n";
}
