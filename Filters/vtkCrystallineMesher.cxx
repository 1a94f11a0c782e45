// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystallineMesher.h"

#include "vtkBCCLatticeSource.h"
#include "vtkBoundaryCompressor.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkEnvelopedNodeSelector.h"
#include "vtkLabelsToSignedDistance.h"
#include "vtkLevelSetSampler.h"
#include "vtkRedGreenRefiner.h"
#include "vtkSurfaceToSignedDistance.h"
#include "vtkTetQuality.h"

#include "Common/Memory.h"
#include "Common/Threads.h"

#include "vtkCallbackCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCrystalMeshLevelSetSupport.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iomanip>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCrystallineMesher);

vtkCrystallineMesher::vtkCrystallineMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2); // 1: the quality summary table
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, crystalmesh::DefaultLevelSetArray);
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    // A multiblock of surfaces: one material each (Surface To Signed Distance).
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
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
  return crystalmesh::AutomaticVoxels(numberOfCells, levels);
}

//------------------------------------------------------------------------------
// One RequestData: runs the inner stages, forwards their progress into this
// filter's range (weighted by roughly their share of the time) and this
// filter's abort flag into them, reports their errors and warnings as this
// filter's (prefixed with the stage; an observer stops VTK printing them
// twice), and records each stage's time and mesh.
struct vtkCrystallineMesher::Run
{
  // A stage's figures, taken when it ends, so that its mesh can be released
  // (NaN for the level set, an image).
  struct Record
  {
    std::string Name;
    double Seconds;
    double Tets, Points, MaxAspectRatio, MinDihedralAngle, MaxDihedralAngle;
  };

  vtkCrystallineMesher* Outer;
  crystalmesh::SurfaceFrame Frame; // the stages' frame (the identity for images)
  double Weights[5]; // level set, lattice, refine, select, compress
  double Total = 0, Done = 0;
  double From = 0, To = 1;
  vtkAlgorithm* Inner = nullptr;
  std::string Errors, Warnings;
  std::vector<Record> Records;

  static constexpr double LevelSetWeight = 0.15; // of the progress bar, when the level set is made

  Run(vtkCrystallineMesher* outer, bool levelSetStage)
    : Outer(outer)
  {
    const crystalmesh::MesherSettings& s = outer->Settings;
    const bool refine = s.Levels > 0 && s.LastStage >= REFINE;
    const double weights[5] = { levelSetStage ? LevelSetWeight : 0.0, 0.05, refine ? 0.3 : 0.0,
      s.LastStage >= SELECT ? 0.2 : 0.0, s.LastStage >= COMPRESS ? 0.3 : 0.0 };
    for (int k = 0; k < 5; ++k)
    {
      this->Weights[k] = weights[k];
      this->Total += weights[k];
    }
  }

  // The stage's messages speak of its own properties; where the mesher names
  // one differently, the mesher's name.
  static std::string InMesherTerms(const std::string& message)
  {
    return std::regex_replace(message, std::regex("\\bMaxLevel\\b"), "Levels");
  }

  static void OnEvent(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto self = static_cast<Run*>(client);
    if (event == vtkCommand::ProgressEvent)
    {
      const double f = *static_cast<double*>(data);
      self->Outer->StageProgress = f;
      self->Outer->UpdateProgress(self->From + (self->To - self->From) * f);
      if (self->Outer->GetAbortExecute())
      {
        self->Inner->SetAbortExecute(1);
      }
      return;
    }
    std::string& into = event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings;
    into += (into.empty() ? "" : "; ") + InMesherTerms(crystalmesh::MessageText(data));
  }

  // Run stage `inner` (weight `slot`); false after reporting its failure.
  bool Stage(vtkAlgorithm* inner, const char* name, int slot)
  {
    this->Inner = inner;
    this->From = this->Done / this->Total;
    this->Done += this->Weights[slot];
    this->To = this->Done / this->Total;
    this->Errors.clear();
    this->Warnings.clear();
    this->Outer->StageProgress = 0;
    this->Outer->SetProgressText(name);
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Run::OnEvent);
    cb->SetClientData(this);
    inner->AddObserver(vtkCommand::ProgressEvent, cb);
    inner->AddObserver(vtkCommand::ErrorEvent, cb);
    inner->AddObserver(vtkCommand::WarningEvent, cb);
    vtkNew<vtkCallbackCommand> quiet; // the executive's repeat of a failure
    inner->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    this->Outer->UpdateProgress(this->From);
    // What the last stage (or the level set, made outside) freed goes back
    // first, so no stage's peak sits on another's leftovers.
    crystalmesh::ReleaseFreedMemory();
    inner->Update();
    timer->StopTimer();
    vtkCrystallineMesher* self = this->Outer; // for the macros
    if (!this->Warnings.empty())
    {
      vtkWarningWithObjectMacro(self, << name << ": " << this->Warnings);
    }
    if (!this->Errors.empty() || self->GetAbortExecute())
    {
      vtkErrorWithObjectMacro(
        self, << name << ": " << (self->GetAbortExecute() ? "aborted" : this->Errors));
      return false;
    }
    auto mesh = vtkUnstructuredGrid::SafeDownCast(inner->GetOutputDataObject(0));
    auto stat = [&](const char* array, int component) {
      vtkDataArray* a = mesh ? mesh->GetFieldData()->GetArray(array) : nullptr;
      return a ? a->GetComponent(0, component) : std::nan("");
    };
    this->Records.push_back({ name, timer->GetElapsedTime(),
      mesh ? static_cast<double>(mesh->GetNumberOfCells()) : std::nan(""),
      mesh ? static_cast<double>(mesh->GetNumberOfPoints()) : std::nan(""),
      stat("AspectRatioStats", 1), stat("MinDihedralAngleStats", 0),
      stat("MaxDihedralAngleStats", 1) });
    return true;
  }

  // After the lattice (and the refinement): would selection and compression
  // of `mesh` fit in MemoryLimit? If not, say which setting would, before
  // they allocate.
  bool FitsInMemory(vtkUnstructuredGrid* mesh, bool refined) const
  {
    const crystalmesh::MesherSettings& s = this->Outer->Settings;
    if (s.LastStage < SELECT)
    {
      return true;
    }
    const double limit = crystalmesh::EffectiveMemoryLimit(s.MemoryLimit);
    const double held = crystalmesh::ResidentBytes();
    const vtkIdType tets = mesh->GetNumberOfCells();
    const double perTet = crystalmesh::MeshingPeakBytesPerTet;
    const double need = held + perTet * tets;
    if (need <= limit)
    {
      return true;
    }
    const double GiB = 1073741824.0, room = limit - held;
    std::ostringstream m;
    m << std::setprecision(3) << "selecting and compressing " << tets << " tets needs about "
      << need / GiB << " GiB (the process holds " << held / GiB << " GiB of it), more than the "
      << limit / GiB << " GiB allowed (MemoryLimit); ";
    // Uniform lattices grow as the cube of the cells; the 0.95 covers the
    // boundary layer, which grows as the square.
    const double shrink = room > 0 ? 0.95 * std::cbrt(room / (perTet * static_cast<double>(tets))) : 0;
    if (room <= 0)
    {
      m << "the level set and the lattice already hold more: raise MemoryLimit, or use fewer "
           "Levels, Voxels or NumberOfCells";
    }
    else if (refined)
    {
      m << "about " << static_cast<long long>(room / perTet) << " tets fit: use fewer Levels";
    }
    else if (s.Lattice.CellSize > 0)
    {
      m << "use a CellSize of at least " << s.Lattice.CellSize / shrink;
    }
    else
    {
      m << "use at most " << std::max(1, static_cast<int>(s.Lattice.NumberOfCells * shrink))
        << " cells along the longest side (NumberOfCells)";
    }
    vtkErrorWithObjectMacro(this->Outer, << m.str());
    return false;
  }

  // The level set of port 0 (made from a surface, or the image itself) and
  // the name of its signed distance array; null after an error.
  vtkSmartPointer<vtkImageData> LevelSet(
    vtkDataObject* input, vtkInformationVector** inputVector, std::string& arrayName);
  // Lattice, refinement, selection, compression, up to LastStage; null after an error.
  vtkSmartPointer<vtkUnstructuredGrid> Mesh(
    vtkImageData* levelSet, const std::string& arrayName, vtkPolyData* surface);
  // Each stage's record as the output's Stage* field arrays.
  void AddRecords(vtkFieldData* fd) const;
};

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkCrystallineMesher::Run::LevelSet(
  vtkDataObject* input, vtkInformationVector** inputVector, std::string& arrayName)
{
  const crystalmesh::MesherSettings& s = this->Outer->Settings;
  arrayName = crystalmesh::DefaultLevelSetArray;
  if (vtkPolyData::SafeDownCast(input) || vtkCompositeDataSet::SafeDownCast(input))
  {
    // A surface, or a multiblock of surfaces (several materials).
    vtkSmartPointer<vtkDataObject> copy;
    copy.TakeReference(input->NewInstance());
    copy->ShallowCopy(input);
    vtkNew<vtkSurfaceToSignedDistance> sdf;
    sdf->SetInputData(copy);
    sdf->SetDimension(
      s.Voxels > 0 ? s.Voxels : crystalmesh::AutomaticVoxels(s.Lattice.NumberOfCells, s.Levels));
    sdf->SetMemoryLimit(s.MemoryLimit);
    sdf->SetLengthUnit(this->Frame.Size);
    if (!this->Stage(sdf, "level set", 0))
    {
      return nullptr;
    }
    return sdf->GetOutput();
  }
  auto image = vtkImageData::SafeDownCast(input);
  if (!image)
  {
    vtkErrorWithObjectMacro(this->Outer, "the input must be a level set image, a label image, a "
                                         "triangle surface or a multiblock of surfaces");
    return nullptr;
  }
  auto levelSet = vtkSmartPointer<vtkImageData>::New();
  levelSet->ShallowCopy(image);
  vtkDataArray* chosen = this->Outer->GetInputArrayToProcess(0, inputVector);
  if (chosen && chosen->GetName())
  {
    arrayName = chosen->GetName();
  }
  if (vtkLevelSetSampler::IsLabelImage(levelSet, arrayName.c_str()))
  {
    // A label image or mask as it is: every label but 0 is a material, as
    // Labels To Signed Distance makes them in Materials mode (one label
    // gives a plain mesh).
    vtkNew<vtkLabelsToSignedDistance> labels;
    labels->SetInputData(levelSet);
    labels->SetMode(vtkLabelsToSignedDistance::MATERIALS);
    if (chosen && chosen->GetName())
    {
      labels->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, chosen->GetName());
    }
    labels->SetMemoryLimit(s.MemoryLimit);
    this->Total += LevelSetWeight - this->Weights[0]; // a stage after all
    this->Weights[0] = LevelSetWeight;
    if (!this->Stage(labels, "level set", 0))
    {
      return nullptr;
    }
    arrayName = crystalmesh::DefaultLevelSetArray;
    return labels->GetOutput();
  }
  return levelSet;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> vtkCrystallineMesher::Run::Mesh(
  vtkImageData* levelSet, const std::string& arrayName, vtkPolyData* surface)
{
  const crystalmesh::MesherSettings& s = this->Outer->Settings;
  // The stages look the level set's array up by name.
  auto chooseArray = [&](vtkAlgorithm* alg, int port) {
    alg->SetInputArrayToProcess(0, port, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  };
  vtkNew<vtkBCCLatticeSource> lattice;
  lattice->SetInputData(levelSet);
  chooseArray(lattice, 0);
  crystalmesh::LatticeSettings latticeSettings = s.Lattice;
  latticeSettings.MemoryLimit = s.MemoryLimit;
  latticeSettings.CellSize /= this->Frame.Size; // (world units: 0 stays 0)
  lattice->SetSettings(latticeSettings);
  if (!this->Stage(lattice, "lattice", 1) || !this->FitsInMemory(lattice->GetOutput(), false))
  {
    return nullptr;
  }
  // A big mesh is held at most twice (one stage's input and output), not once
  // per stage: refinement and selection empty their input once they have
  // read its hierarchy (ConsumeInput), and compression's input is emptied
  // once it has made its output. (Arrays it passed on by reference stay.)
  vtkSmartPointer<vtkUnstructuredGrid> mesh = lattice->GetOutput();
  if (s.Levels > 0 && s.LastStage >= REFINE)
  {
    vtkNew<vtkRedGreenRefiner> refiner;
    refiner->ConsumeInputOn();
    refiner->SetInputData(0, mesh);
    refiner->SetInputData(1, levelSet);
    chooseArray(refiner, 1);
    crystalmesh::RefinementSettings refinement;
    refinement.MaxLevel = s.Levels;
    refinement.RefineInterface = s.RefinementCriterion == INTERFACE;
    refinement.RefineCurvature = s.RefinementCriterion == CURVATURE;
    refinement.CurvatureFactor = s.CurvatureFactor;
    refinement.MemoryLimit = s.MemoryLimit;
    refiner->SetSettings(refinement);
    if (!this->Stage(refiner, "refine", 2) || !this->FitsInMemory(refiner->GetOutput(), true))
    {
      return nullptr;
    }
    mesh = refiner->GetOutput();
  }
  if (s.LastStage >= SELECT)
  {
    vtkNew<vtkEnvelopedNodeSelector> selector;
    selector->ConsumeInputOn();
    selector->SetInputData(0, mesh);
    selector->SetInputData(1, levelSet);
    chooseArray(selector, 1);
    selector->SetSettings(s.Selection);
    if (!this->Stage(selector, "select", 3))
    {
      return nullptr;
    }
    mesh = selector->GetOutput();
  }
  if (s.LastStage >= COMPRESS)
  {
    vtkNew<vtkBoundaryCompressor> compressor;
    compressor->SetInputData(0, mesh);
    compressor->SetInputData(1, levelSet);
    chooseArray(compressor, 1);
    if (surface)
    {
      compressor->SetInputData(2, surface);
    }
    compressor->SetSettings(s.Compression);
    if (!this->Stage(compressor, "compress", 4))
    {
      return nullptr;
    }
    mesh->Initialize(); // its input, consumed
    mesh = compressor->GetOutput();
  }
  return mesh;
}

//------------------------------------------------------------------------------
void vtkCrystallineMesher::Run::AddRecords(vtkFieldData* fd) const
{
  vtkNew<vtkStringArray> names;
  names->SetName("StageNames");
  auto column = [&](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    fd->AddArray(a);
    return a.GetPointer();
  };
  vtkDoubleArray* seconds = column("StageSeconds");
  vtkDoubleArray* tets = column("StageTets");
  vtkDoubleArray* points = column("StagePoints");
  vtkDoubleArray* aspect = column("StageMaxAspectRatio");
  vtkDoubleArray* minDihedral = column("StageMinDihedralAngle");
  vtkDoubleArray* maxDihedral = column("StageMaxDihedralAngle");
  for (const Record& r : this->Records)
  {
    names->InsertNextValue(r.Name);
    seconds->InsertNextValue(r.Seconds);
    tets->InsertNextValue(r.Tets);
    points->InsertNextValue(r.Points);
    aspect->InsertNextValue(r.MaxAspectRatio);
    minDihedral->InsertNextValue(r.MinDihedralAngle);
    maxDihedral->InsertNextValue(r.MaxDihedralAngle);
  }
  fd->AddArray(names);
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Any piece of the mesh can be asked for (RequestData cuts it out).
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Whatever piece is asked for, the mesh is made from the whole shape: ask
  // every input for all of it (a reader that does not split its data
  // gives piece 0 only, and nothing to the other pieces).
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* in = inputVector[port]->GetInformationObject(i);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
      if (in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
// `input` (a surface, or a composite of surfaces) with every surface in `frame`.
vtkSmartPointer<vtkDataObject> InFrame(vtkDataObject* input, const crystalmesh::SurfaceFrame& frame)
{
  if (auto surface = vtkPolyData::SafeDownCast(input))
  {
    return crystalmesh::InFrame(surface, frame);
  }
  auto composite = vtkCompositeDataSet::SafeDownCast(input);
  vtkSmartPointer<vtkCompositeDataSet> copy;
  copy.TakeReference(composite->NewInstance());
  copy->CopyStructure(composite);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    auto surface = vtkPolyData::SafeDownCast(leaf);
    copy->SetDataSet(it, surface ? crystalmesh::InFrame(surface, frame).GetPointer() : leaf);
  }
  return copy;
}
}

//------------------------------------------------------------------------------
int vtkCrystallineMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::SafeDownCast(input);
  const bool multiblock = vtkCompositeDataSet::SafeDownCast(input) != nullptr;
  const bool levelSetStage = surface || multiblock; // a surface or surfaces in, not an image
  std::vector<vtkPolyData*> blocks;
  std::string blockError; // (the level set stage reports it)
  if (multiblock && crystalmesh::CollectSurfaces(inputVector[0], blocks, blockError) &&
    blocks.size() == 1)
  {
    surface = blocks[0]; // a multiblock of one surface is that surface, fitted exactly
  }
  if (vtkPolyData* fit = vtkPolyData::GetData(inputVector[1]))
  {
    surface = fit;
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  vtkTable* summary = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  summary->Initialize();

  // Asked for piece p of N by N processes (crystalmesh-mpi, pvbatch,
  // pvserver), each holding the same whole mesh: they share each sweep of
  // the compression, and all end with the same mesh.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  std::unique_ptr<crystalmesh::ScopedDivision> division;
  if (pieces > 1 && controller && controller->GetNumberOfProcesses() == pieces &&
    controller->GetLocalProcessId() == piece)
  {
    crystalmesh::ProcessDivision d;
    d.Rank = piece;
    d.Size = pieces;
    d.AllGather = [controller](const std::vector<double>& mine, std::vector<double>& all,
                    const std::vector<vtkIdType>& counts) {
      std::vector<vtkIdType> lengths(counts), offsets(counts.size(), 0);
      for (size_t r = 1; r < counts.size(); ++r)
      {
        offsets[r] = offsets[r - 1] + counts[r - 1];
      }
      all.resize(static_cast<size_t>(offsets.back() + counts.back()));
      controller->AllGatherV(mine.data(), all.data(), static_cast<vtkIdType>(mine.size()),
        lengths.data(), offsets.data());
    };
    d.Any = [controller](bool mine) {
      int in = mine ? 1 : 0, out = 0;
      controller->AllReduce(&in, &out, 1, vtkCommunicator::MAX_OP);
      return out != 0;
    };
    division = std::make_unique<crystalmesh::ScopedDivision>(d);
  }

  Run run(this, levelSetStage);
  // Surfaces are meshed in their scale-free frame, so that the same shape at
  // any scale gives the same mesh, scaled (crystalmesh::SurfaceFrame); the
  // CLI gives its inputs in that frame already (SetInputFrame).
  vtkSmartPointer<vtkDataObject> framedInput = input;
  vtkSmartPointer<vtkPolyData> framedSurface = surface;
  if (this->InputFrameSize > 0)
  {
    std::copy(this->InputFrameCenter, this->InputFrameCenter + 3, run.Frame.Center);
    run.Frame.Size = this->InputFrameSize;
    run.Frame.Active = true;
  }
  else if (levelSetStage)
  {
    std::vector<vtkPolyData*> all;
    if (vtkPolyData* one = vtkPolyData::SafeDownCast(input))
    {
      all.push_back(one);
    }
    else
    {
      all = blocks;
    }
    run.Frame = crystalmesh::FrameOfSurfaces(all);
    if (run.Frame.Active)
    {
      framedInput = InFrame(input, run.Frame);
      framedSurface = surface ? crystalmesh::InFrame(surface, run.Frame) : nullptr;
    }
  }
  std::string arrayName;
  vtkSmartPointer<vtkImageData> levelSet = run.LevelSet(framedInput, inputVector, arrayName);
  vtkDataArray* winding =
    levelSet ? levelSet->GetFieldData()->GetArray("SurfaceWindingNumber") : nullptr;
  if (winding && winding->GetComponent(0, 0) != 0)
  {
    // An open or inconsistent surface: its holes have no triangles to fit,
    // so the boundary fits the level set (the winding number's 1/2
    // isosurface over holes, the exact distance's zero elsewhere).
    framedSurface = nullptr;
  }
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    levelSet ? run.Mesh(levelSet, arrayName, framedSurface) : nullptr;
  if (!mesh)
  {
    return 0;
  }
  output->ShallowCopy(mesh);
  // What the level set found of the input surface (SurfaceHoles, ...).
  vtkFieldData* found = levelSet->GetFieldData();
  for (int a = 0; a < found->GetNumberOfArrays(); ++a)
  {
    const char* name = found->GetArrayName(a);
    if (name && std::string(name).rfind("Surface", 0) == 0)
    {
      output->GetFieldData()->AddArray(found->GetAbstractArray(a));
    }
  }
  crystalmesh::AddFieldInt(output->GetFieldData(), "FitToSurface", framedSurface ? 1 : 0);
  if (run.Frame.Active)
  {
    crystalmesh::ToWorld(output, run.Frame);
  }
  // Whatever the last stage, the GUI colours the mesh by AspectRatio.
  vtkTetQuality::MakeDisplayScalarsActive(output);
  run.AddRecords(output->GetFieldData());
  vtkTetQuality::SummaryTable(output->GetFieldData(), summary);
  if (pieces > 1)
  {
    vtkNew<vtkUnstructuredGrid> whole;
    whole->ShallowCopy(output);
    crystalmesh::ExtractPiece(whole, piece, pieces,
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()), output);
    vtkTetQuality::MakeDisplayScalarsActive(output);
  }
  this->SetProgressText(nullptr);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCrystallineMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const crystalmesh::MesherSettings& s = this->Settings;
  os << indent << "NumberOfCells: " << s.Lattice.NumberOfCells << "\n";
  os << indent << "CellSize: " << s.Lattice.CellSize << "\n";
  os << indent << "Levels: " << s.Levels << "\n";
  os << indent << "RefinementCriterion: " << s.RefinementCriterion << "\n";
  os << indent << "CurvatureFactor: " << s.CurvatureFactor << "\n";
  os << indent << "EnvelopeFraction: " << s.Selection.EnvelopeFraction << "\n";
  os << indent << "CompressionMethod: " << s.Compression.Method << "\n";
  os << indent << "YoungsModulus: " << s.Compression.Physics.Material.YoungsModulus << "\n";
  os << indent << "PoissonRatio: " << s.Compression.Physics.Material.PoissonRatio << "\n";
  os << indent << "Damping: " << s.Compression.Physics.Material.Damping << "\n";
  os << indent << "MaxSteps: " << s.Compression.Physics.MaxSteps << "\n";
  os << indent << "FinalPolish: " << s.Compression.Physics.FinalPolish << "\n";
  os << indent << "PolishQuality: " << s.Compression.Optimization.PolishQuality << "\n";
  os << indent << "MendQuality: " << s.Compression.Optimization.MendQuality << "\n";
  os << indent << "RelaxDistance: " << s.Compression.Optimization.RelaxDistance << "\n";
  os << indent << "PartialSweeps: " << s.Compression.Optimization.PartialSweeps << "\n";
  os << indent << "FullSweeps: " << s.Compression.Optimization.FullSweeps << "\n";
  os << indent << "Voxels: " << s.Voxels << "\n";
  os << indent << "MemoryLimit: " << s.MemoryLimit << "\n";
  os << indent << "LastStage: " << s.LastStage << "\n";
}
