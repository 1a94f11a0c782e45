// crystalmesh: the command-line front end of the CrystalMesh pipeline.
//
//   crystalmesh INPUT -o OUTPUT.EXT [options]   (EXT: vtu msh mesh node inp)
//
// INPUT is a closed surface, a signed distance image, a label image or an
// OpenVDB level set; the program builds the level set, then runs the mesher
// stages up to --stop-after. See --help.

#include "CrystalMeshCLI.h"
#include "vtkAbaqusMeshWriter.h"
#include "vtkBCCLatticeSource.h"
#include "vtkBoundaryCompressor.h"
#include "vtkCrystallineMesher.h"
#include "vtkStringArray.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkGmshMeshWriter.h"
#include "vtkImageData.h"
#include "vtkLabelsToSignedDistance.h"
#include "vtkLevelSetSampler.h"
#include "vtkMeditMeshWriter.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkOpenVDBReader.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkSurfaceToSignedDistance.h"
#include "vtkTetGenMeshWriter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include "../Filters/vtkCrystalMeshSMP.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

namespace
{
const char* Usage = R"(usage: crystalmesh INPUT -o OUTPUT.EXT [options]

Meshes the inside of a shape with tetrahedra on the body-centred cubic lattice
(Molino, Bridson, Teran, Fedkiw 2003).

INPUT
  surface            .stl .obj .ply .off .vtp    (closed triangle surface)
  distance image     .vti .mha .mhd .nrrd .nii .nii.gz  (negative inside; --array NAME)
  label image        same formats, with --label L or --threshold T
  OpenVDB level set  .vdb                         (--grid NAME)

OUTPUT, by extension (each solver format also carries the boundary faces,
wound outward, and their nodes)
  .vtu   VTK XML unstructured grid, with every CrystalMesh array
  .msh   Gmsh 4.1 ASCII: physical groups "volume" (tets) and "boundary" (triangles)
  .mesh  Medit: Tetrahedra ref 1, boundary Triangles ref 1, boundary vertices ref 1
  .node  TetGen: OUTPUT.node (boundary marker), .ele and .face (boundary triangles)
  .inp   Abaqus: C3D4 elements, ELSET Volume, NSET BoundaryNodes,
         SURFACE Boundary (element faces S1-S4)

Options
  -o, --output FILE      output mesh (.vtu .msh .mesh .node .inp, see OUTPUT)
  --cells N              coarse cubes along the longest side of the shape (default 16)
  --cell-size H          coarse cube size in world units (overrides --cells)
  --levels L             red-green refinement levels below the lattice (default 1)
  --refine CRITERION     interface (default: every tet the surface crosses, to L
                         levels) | curvature (only where the longest edge exceeds
                         C / (|k1| + |k2|))
  --curvature-factor C   the C of --refine curvature (default 1)
  --stop-after STAGE     lattice | refine | select | compress (default compress)
  --compression METHOD   optimization (default: fit the boundary to the shape,
                         optimizing quality, paper section 8) | mass-spring |
                         fem (compress the mesh as an elastic body of springs
                         or finite elements, paper section 7) | none (the
                         candidate mesh as selected)
  --youngs-modulus E     mass-spring, fem: Young's modulus (default 1)
  --poisson-ratio NU     mass-spring, fem: Poisson ratio, 0 to 0.49 (default 0.3)
  --damping D            mass-spring, fem: damping, in sound-crossing times of
                         the body (default 0.3)
  --max-steps N          mass-spring, fem: most time steps (default 3000)
  --mend-aspect A        optimization: collapse an edge or flip a face of each
                         tet still above aspect ratio A after the polish
                         (default 4; 0 turns it off)
  --envelope-fraction F  select: how far inside, as a fraction of each incident
                         edge, a node must be to be enveloped (default 0.25)
  --voxels N             level-set voxels along the longest side for surfaces
                         (default 2 x cells x 2^levels, between 64 and 384)
  --voxel-size D         level-set voxel size (overrides --voxels)
  --array NAME           signed distance (or label) array of an image input
  --label L              label image: the shape is the voxels equal to L
  --threshold T          mask image: the shape is the voxels >= T
  --smoothing S          label images: Gaussian sigma in voxels (default 1)
  --grid NAME            .vdb input: the grid to read (default: first float grid)
  --save-level-set FILE  also write the level set image (.vti)
  --threads N            worker threads (default: all cores)
  --stats FILE.json      per-stage wall time, tets, points and quality, as JSON
  --quiet                no progress lines
  -h, --help             this text
)";

struct Options
{
  std::string Input, Output, StopAfter, Array, Grid, SaveLevelSet, Stats, Refine = "interface",
    Compression = "optimization";
  int Cells = 16, Levels = 0, Voxels = 0, Threads = 0;
  double CellSize = 0, VoxelSize = 0, Smoothing = 1.0, CurvatureFactor = 1.0, EnvelopeFraction = 0.25;
  bool HasLabel = false, HasThreshold = false, Quiet = false;
  double Label = 0, Threshold = 0;
  double YoungsModulus = 1, PoissonRatio = 0.3, Damping = 0.3;
  int MaxSteps = 3000;
  double MendAspect = 4.0;
};

} // namespace

// Declared in CrystalMeshCLI.h, whose parsers call it.
void Fail(const std::string& message, int code)
{
  std::cerr << "crystalmesh: " << message << std::endl;
  std::exit(code);
}

namespace
{

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The output formats, by extension: "vtu", "msh", "mesh", "node", "inp",
// or empty for anything else.
const char* SupportedOutputs = ".vtu (VTK), .msh (Gmsh 4.1), .mesh (Medit), .node (TetGen "
                               ".node/.ele/.face) or .inp (Abaqus)";
std::string OutputFormat(const std::string& file)
{
  const std::string f = Lower(file);
  for (const char* ext : { "vtu", "msh", "mesh", "node", "inp" })
  {
    if (EndsWith(f, std::string(".") + ext) && f.size() > std::string(ext).size() + 1)
      return ext;
  }
  return "";
}

Options Parse(int argc, char* argv[])
{
  Options o;
  {
    // The defaults are the mesher's, so the CLI, pvpython and the GUI agree.
    vtkNew<vtkCrystallineMesher> defaults;
    o.Cells = defaults->GetNumberOfCells();
    o.Levels = defaults->GetLevels();
    o.EnvelopeFraction = defaults->GetEnvelopeFraction();
    o.YoungsModulus = defaults->GetYoungsModulus();
    o.PoissonRatio = defaults->GetPoissonRatio();
    o.Damping = defaults->GetDamping();
    o.MaxSteps = defaults->GetMaxSteps();
    o.MendAspect = defaults->GetMendAspectRatio();
  }
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
      {
        Fail(a + " needs a value (see --help)");
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help")
    {
      std::cout << Usage;
      std::exit(0);
    }
    else if (a == "-o" || a == "--output")
      o.Output = value();
    else if (a == "--cells")
      o.Cells = ParseInt(a, value());
    else if (a == "--cell-size")
    {
      o.CellSize = ParseNumber(a, value());
      if (!(o.CellSize > 0))
        Fail("--cell-size must be positive, got " + std::string(argv[i]));
    }
    else if (a == "--levels")
      o.Levels = ParseInt(a, value());
    else if (a == "--refine")
      o.Refine = value();
    else if (a == "--curvature-factor")
      o.CurvatureFactor = ParseNumber(a, value());
    else if (a == "--envelope-fraction")
      o.EnvelopeFraction = ParseNumber(a, value());
    else if (a == "--stop-after")
      o.StopAfter = value();
    else if (a == "--compression")
      o.Compression = value();
    else if (a == "--youngs-modulus")
      o.YoungsModulus = ParseNumber(a, value());
    else if (a == "--poisson-ratio")
      o.PoissonRatio = ParseNumber(a, value());
    else if (a == "--damping")
      o.Damping = ParseNumber(a, value());
    else if (a == "--max-steps")
      o.MaxSteps = ParseInt(a, value());
    else if (a == "--mend-aspect")
      o.MendAspect = ParseNumber(a, value());
    else if (a == "--voxels")
      o.Voxels = ParseInt(a, value());
    else if (a == "--voxel-size")
    {
      o.VoxelSize = ParseNumber(a, value());
      if (!(o.VoxelSize > 0))
        Fail("--voxel-size must be positive, got " + std::string(argv[i]));
    }
    else if (a == "--array")
      o.Array = value();
    else if (a == "--label")
      o.HasLabel = true, o.Label = ParseNumber(a, value());
    else if (a == "--threshold")
      o.HasThreshold = true, o.Threshold = ParseNumber(a, value());
    else if (a == "--smoothing")
      o.Smoothing = ParseNumber(a, value());
    else if (a == "--grid")
      o.Grid = value();
    else if (a == "--save-level-set")
      o.SaveLevelSet = value();
    else if (a == "--threads")
      o.Threads = ParseInt(a, value());
    else if (a == "--stats")
      o.Stats = value();
    else if (a == "--quiet")
      o.Quiet = true;
    else if (!a.empty() && a[0] == '-')
      Fail("unknown option '" + a + "' (see --help)");
    else if (o.Input.empty())
      o.Input = a;
    else
      Fail("more than one input: '" + o.Input + "' and '" + a + "'");
  }
  if (o.Input.empty())
    Fail("no INPUT given (see --help)");
  if (o.Output.empty())
    Fail("no output given: add -o OUTPUT.vtu");
  if (OutputFormat(o.Output).empty())
    Fail("unknown output format '" + o.Output + "': use " + SupportedOutputs);
  if (access(o.Input.c_str(), R_OK) != 0)
    Fail("cannot read '" + o.Input + "'");
  if (o.Cells < 1)
    Fail("--cells must be at least 1, got " + std::to_string(o.Cells));
  if (o.Levels < 0)
    Fail("--levels must not be negative");
  if (o.Voxels < 0 || (o.Voxels > 0 && o.Voxels < 8))
    Fail("--voxels must be at least 8");
  if (o.Threads < 0)
    Fail("--threads must not be negative");
  if (o.HasLabel && o.HasThreshold)
    Fail("give --label or --threshold, not both");
  if (o.Levels > 12)
    Fail("--levels must be at most 12, got " + std::to_string(o.Levels));
  if (o.Refine != "interface" && o.Refine != "curvature")
    Fail("--refine must be interface or curvature, got '" + o.Refine + "'");
  if (!(o.CurvatureFactor > 0))
    Fail("--curvature-factor must be positive");
  if (!(o.EnvelopeFraction >= 0 && o.EnvelopeFraction < 1))
    Fail("--envelope-fraction must be at least 0 and below 1");
  if (o.Compression != "optimization" && o.Compression != "mass-spring" && o.Compression != "fem" &&
    o.Compression != "none")
    Fail("--compression must be optimization, mass-spring, fem or none, got '" + o.Compression + "'");
  if (!(o.YoungsModulus > 0 && o.YoungsModulus <= 1e12))
    Fail("--youngs-modulus must be positive (and at most 1e12)");
  if (!(o.PoissonRatio >= 0 && o.PoissonRatio <= 0.49))
    Fail("--poisson-ratio must be between 0 and 0.49");
  if (!(o.Damping >= 0 && o.Damping <= 1000))
    Fail("--damping must be between 0 and 1000");
  if (o.MaxSteps < 1 || o.MaxSteps > 1000000)
    Fail("--max-steps must be between 1 and 1000000");
  if (!(o.MendAspect == 0 || (o.MendAspect >= 1.5 && o.MendAspect <= 1000)))
    Fail("--mend-aspect must be 0 (off) or an aspect ratio between 1.5 and 1000");
  if (o.StopAfter.empty())
    o.StopAfter = "compress";
  const std::vector<std::string> stages = { "lattice", "refine", "select", "compress" };
  if (std::find(stages.begin(), stages.end(), o.StopAfter) == stages.end())
    Fail("--stop-after must be lattice, refine, select or compress, got '" + o.StopAfter + "'");
  return o;
}

// Prints one progress line per stage: updated in place on a terminal, at
// 25% steps otherwise.
struct Progress
{
  std::string Stage;
  int LastShown = -1;
  bool Quiet = false;
  bool Tty = isatty(2);
  std::chrono::steady_clock::time_point Start;

  void Begin(const std::string& stage)
  {
    this->Stage = stage;
    this->LastShown = -1;
    this->Start = std::chrono::steady_clock::now();
    this->Show(0.0);
  }
  void Show(double f)
  {
    if (this->Quiet)
      return;
    const int pct = static_cast<int>(std::round(100 * std::clamp(f, 0.0, 1.0)));
    const int step = this->Tty ? 1 : 25;
    if (pct / step == this->LastShown / step && this->LastShown >= 0)
      return;
    this->LastShown = pct;
    std::cerr << (this->Tty ? "\r" : "") << "crystalmesh: " << this->Stage << " " << pct << "%"
              << (this->Tty ? "" : "\n") << std::flush;
  }
  double End()
  {
    const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    if (!this->Quiet)
    {
      if (this->Tty)
        std::cerr << "\rcrystalmesh: " << this->Stage << " 100%";
      std::cerr << (this->Tty ? "" : "crystalmesh: " + this->Stage) << " done in " << s << " s"
                << std::endl;
    }
    return s;
  }
};

// Watches an algorithm: progress goes to the Progress line, errors are kept
// for the final message instead of VTK's raw output.
struct Watch
{
  Progress* Line;
  std::string Errors;
  static void Callback(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto self = static_cast<Watch*>(client);
    if (event == vtkCommand::ProgressEvent)
      self->Line->Show(*static_cast<double*>(data));
    else if (event == vtkCommand::ErrorEvent)
    {
      std::string m = static_cast<const char*>(data);
      // Keep the message, drop VTK's "ERROR: In file, line N / class (ptr):" prefix.
      const auto colon = m.find("): ");
      if (colon != std::string::npos)
        m = m.substr(colon + 3);
      while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
        m.pop_back();
      self->Errors += (self->Errors.empty() ? "" : "\n") + m;
    }
  }
  // `showProgress` is off for readers, so each stage has one rising line.
  void Attach(vtkAlgorithm* alg, bool showProgress)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Watch::Callback);
    cb->SetClientData(this);
    if (showProgress)
      alg->AddObserver(vtkCommand::ProgressEvent, cb);
    alg->AddObserver(vtkCommand::ErrorEvent, cb);
    // The executive repeats every failure as a dump of its request; the
    // algorithm's own message says it all.
    vtkNew<vtkCallbackCommand> quiet;
    alg->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  }
  void Run(vtkAlgorithm* alg, const std::string& what, bool showProgress = true)
  {
    this->Attach(alg, showProgress);
    alg->Update();
    if (!this->Errors.empty())
      Fail(what + ": " + this->Errors);
  }
};

struct Stage
{
  std::string Name;
  double Seconds = 0;
  std::map<std::string, double> Figures;
};

// The high-water mark of this process's resident memory. (getrusage's
// ru_maxrss survives exec on Linux, so a process started by a big parent
// would report the parent's peak.)
long PeakMemoryKiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
      return std::atol(line.c_str() + 6);
  }
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& file, Watch& watch)
{
  const std::string ext = Lower(file);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(ext, ".stl"))
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (EndsWith(ext, ".obj"))
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (EndsWith(ext, ".ply"))
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (EndsWith(ext, ".off"))
  {
    auto r = vtkSmartPointer<vtkOFFReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  watch.Run(reader, "cannot read '" + file + "'", false);
  auto surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!surface || surface->GetNumberOfPoints() == 0)
    Fail("'" + file + "' holds no surface");
  return surface;
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& file, Watch& watch)
{
  const std::string ext = Lower(file);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(ext, ".vti"))
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (EndsWith(ext, ".mha") || EndsWith(ext, ".mhd"))
  {
    auto r = vtkSmartPointer<vtkMetaImageReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (EndsWith(ext, ".nrrd") || EndsWith(ext, ".nhdr"))
  {
    auto r = vtkSmartPointer<vtkNrrdReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkNIFTIImageReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  watch.Run(reader, "cannot read '" + file + "'", false);
  auto image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() == 0)
    Fail("'" + file + "' holds no image");
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}

// The mesher's record of each stage, plus the figures its stages left on the
// output (selection and compression), and the final quality summary.
void AddStageFigures(vtkUnstructuredGrid* mesh, std::vector<Stage>& stages)
{
  vtkFieldData* fd = mesh->GetFieldData();
  auto names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("StageNames"));
  if (!names)
    return;
  for (vtkIdType s = 0; s < names->GetNumberOfValues(); ++s)
  {
    Stage record;
    record.Name = names->GetValue(s) == "level set" ? "level_set" : names->GetValue(s);
    auto value = [&](const char* array) {
      vtkDataArray* a = fd->GetArray(array);
      return a && s < a->GetNumberOfTuples() ? a->GetComponent(s, 0) : std::nan("");
    };
    record.Seconds = value("StageSeconds");
    record.Figures["tets"] = value("StageTets");
    record.Figures["points"] = value("StagePoints");
    record.Figures["tets_per_second"] = value("StageTets") / std::max(record.Seconds, 1e-9);
    record.Figures["AspectRatio_max"] = value("StageMaxAspectRatio");
    record.Figures["MinDihedralAngle_min"] = value("StageMinDihedralAngle");
    record.Figures["MaxDihedralAngle_max"] = value("StageMaxDihedralAngle");
    std::vector<const char*> own;
    if (record.Name == "select")
      own = { "SelectionPasses", "EdgesBisected", "NodesAdded", "Manifold",
        "NoTetWithFourBoundaryNodes", "NoInteriorEdgeJoiningBoundaryNodes" };
    if (record.Name == "compress")
      own = { "CompressionSweeps", "OptimizedNodeFraction", "MendCollapses", "MendFlips",
        "FinestEdge", "BoundaryDistanceMax", "BoundaryFits", "TimeStep", "ForceSteps",
        "MeanCGIterations", "LimitedAltitudes" };
    for (const char* f : own)
    {
      if (vtkDataArray* a = fd->GetArray(f))
        record.Figures[f] = a->GetComponent(0, 0);
    }
    if (s + 1 == names->GetNumberOfValues())
    {
      for (const char* q :
        { "AspectRatioStats", "MinDihedralAngleStats", "MaxDihedralAngleStats", "VolumeStats" })
      {
        vtkDataArray* st = fd->GetArray(q);
        if (!st)
          continue;
        const std::string base(q, std::string(q).size() - 5);
        record.Figures[base + "_min"] = st->GetComponent(0, 0);
        record.Figures[base + "_max"] = st->GetComponent(0, 1);
        record.Figures[base + "_mean"] = st->GetComponent(0, 2);
      }
    }
    stages.push_back(record);
  }
}

std::string JsonNumber(double v)
{
  if (!std::isfinite(v))
    return "null";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}

int main(int argc, char* argv[])
{
  const Options opt = Parse(argc, argv);
  crystalmesh::SetThreadCount(opt.Threads);
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();

  Progress line;
  line.Quiet = opt.Quiet;
  std::vector<Stage> stages;
  const std::string ext = Lower(opt.Input);
  const bool isSurface = EndsWith(ext, ".stl") || EndsWith(ext, ".obj") || EndsWith(ext, ".ply") ||
    EndsWith(ext, ".off") || EndsWith(ext, ".vtp");
  const bool isVdb = EndsWith(ext, ".vdb");
  const bool isImage = EndsWith(ext, ".vti") || EndsWith(ext, ".mha") || EndsWith(ext, ".mhd") ||
    EndsWith(ext, ".nrrd") || EndsWith(ext, ".nhdr") || EndsWith(ext, ".nii") ||
    EndsWith(ext, ".nii.gz");
  if (!isSurface && !isVdb && !isImage)
    Fail("unknown input format '" + opt.Input +
      "': use a surface (.stl .obj .ply .off .vtp), an image (.vti .mha .mhd .nrrd .nii) or .vdb");
  if ((opt.HasLabel || opt.HasThreshold) && !isImage)
    Fail("--label and --threshold apply to image inputs only");

  // ---- Level set --------------------------------------------------------
  vtkSmartPointer<vtkImageData> levelSet;
  vtkSmartPointer<vtkPolyData> surface; // a surface input: the boundary fits it exactly
  std::string arrayName = "SignedDistance";
  {
    Stage stage;
    stage.Name = "level_set";
    line.Begin("level set");
    Watch watch{ &line, {} };
    if (isSurface)
    {
      surface = ReadSurface(opt.Input, watch);
      // Refuse an oversized lattice before spending time on the level set.
      double bounds[6];
      surface->GetBounds(bounds);
      int cubes[3];
      double H;
      const std::string refusal =
        vtkBCCLatticeSource::PlanLattice(bounds, opt.CellSize, opt.Cells, 0, cubes, H);
      if (!refusal.empty())
        Fail("lattice: " + refusal);
      vtkNew<vtkSurfaceToSignedDistance> sdf;
      sdf->SetInputData(surface);
      const int voxels =
        opt.Voxels > 0 ? opt.Voxels : vtkCrystallineMesher::AutomaticVoxels(opt.Cells, opt.Levels);
      sdf->SetDimension(voxels);
      sdf->SetVoxelSize(opt.VoxelSize);
      watch.Run(sdf, "signed distance of '" + opt.Input + "'");
      levelSet = sdf->GetOutput();
    }
    else if (isVdb)
    {
      vtkNew<vtkOpenVDBReader> reader;
      reader->SetFileName(opt.Input.c_str());
      if (!opt.Grid.empty())
        reader->SetGridName(opt.Grid.c_str());
      watch.Run(reader, "cannot read '" + opt.Input + "'");
      levelSet = reader->GetOutput();
    }
    else
    {
      auto image = ReadImage(opt.Input, watch);
      if (opt.HasLabel || opt.HasThreshold)
      {
        vtkNew<vtkLabelsToSignedDistance> labels;
        labels->SetInputData(image);
        if (!opt.Array.empty())
          labels->SetInputArrayToProcess(
            0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, opt.Array.c_str());
        labels->SetMode(opt.HasLabel ? vtkLabelsToSignedDistance::LABEL
                                     : vtkLabelsToSignedDistance::THRESHOLD);
        labels->SetLabelValue(opt.Label);
        labels->SetThreshold(opt.Threshold);
        labels->SetSmoothingSigma(opt.Smoothing);
        labels->SetVoxelSize(opt.VoxelSize);
        watch.Run(labels, "label image '" + opt.Input + "'");
        levelSet = labels->GetOutput();
      }
      else
      {
        levelSet = image;
        vtkPointData* pd = image->GetPointData();
        if (!opt.Array.empty())
          arrayName = opt.Array;
        else if (!pd->GetArray(arrayName.c_str()) && pd->GetNumberOfArrays() == 1 &&
          pd->GetArrayName(0))
          arrayName = pd->GetArrayName(0); // a single unnamed-in-doubt array is the distance
        const std::string why = vtkLevelSetSampler::Validate(image, arrayName.c_str());
        if (!why.empty())
        {
          vtkDataArray* a = pd->GetArray(arrayName.c_str());
          double range[2] = { 0, 0 };
          if (a)
            a->GetRange(range);
          const bool looksLikeLabels = a && range[0] >= 0 && why.find("zero crossing") != std::string::npos;
          Fail("'" + opt.Input + "': " + why +
            (looksLikeLabels ? ". If this is a label image, add --label L or --threshold T" : ""));
        }
      }
    }
    stage.Seconds = line.End();
    int dims[3];
    levelSet->GetDimensions(dims);
    stage.Figures["voxels"] = static_cast<double>(dims[0]) * dims[1] * dims[2];
    stage.Figures["voxel_size"] = levelSet->GetSpacing()[0];
    stages.push_back(stage);
    if (!opt.SaveLevelSet.empty())
    {
      vtkNew<vtkXMLImageDataWriter> w;
      w->SetFileName(opt.SaveLevelSet.c_str());
      w->SetInputData(levelSet);
      if (!w->Write())
        Fail("cannot write '" + opt.SaveLevelSet + "'");
    }
  }

  // ---- Lattice, refinement, selection, compression: one vtkCrystallineMesher,
  // one progress line per stage (the mesher names the stage it runs).
  vtkNew<vtkCrystallineMesher> mesher;
  mesher->SetInputData(0, levelSet);
  if (surface)
    mesher->SetInputData(1, surface);
  mesher->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  mesher->SetNumberOfCells(opt.Cells);
  mesher->SetCellSize(opt.CellSize);
  mesher->SetLevels(opt.Levels);
  mesher->SetRefinementCriterion(
    opt.Refine == "curvature" ? vtkCrystallineMesher::CURVATURE : vtkCrystallineMesher::INTERFACE);
  mesher->SetCurvatureFactor(opt.CurvatureFactor);
  mesher->SetEnvelopeFraction(opt.EnvelopeFraction);
  mesher->SetCompressionMethod(opt.Compression == "none" ? vtkBoundaryCompressor::NONE
      : opt.Compression == "mass-spring"                 ? vtkBoundaryCompressor::MASS_SPRING
      : opt.Compression == "fem"                         ? vtkBoundaryCompressor::FINITE_ELEMENT
                                                         : vtkBoundaryCompressor::OPTIMIZATION);
  mesher->SetYoungsModulus(opt.YoungsModulus);
  mesher->SetPoissonRatio(opt.PoissonRatio);
  mesher->SetDamping(opt.Damping);
  mesher->SetMaxSteps(opt.MaxSteps);
  mesher->SetMendAspectRatio(opt.MendAspect);
  const std::vector<std::string> stageNames = { "lattice", "refine", "select", "compress" };
  mesher->SetLastStage(static_cast<int>(
    std::find(stageNames.begin(), stageNames.end(), opt.StopAfter) - stageNames.begin()));
  struct StageLines
  {
    Progress* Line;
    vtkCrystallineMesher* Mesher;
    bool Open = false;
    static void OnProgress(vtkObject*, unsigned long, void* client, void*)
    {
      auto self = static_cast<StageLines*>(client);
      const char* text = self->Mesher->GetProgressText();
      if (!text)
        return;
      if (!self->Open || self->Line->Stage != text)
      {
        if (self->Open)
          self->Line->End();
        self->Line->Begin(text);
        self->Open = true;
      }
      self->Line->Show(self->Mesher->GetStageProgress());
    }
  } lines{ &line, mesher };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetCallback(&StageLines::OnProgress);
  onProgress->SetClientData(&lines);
  mesher->AddObserver(vtkCommand::ProgressEvent, onProgress);
  {
    Watch watch{ &line, {} };
    watch.Attach(mesher, false);
    mesher->Update();
    if (lines.Open)
      line.End();
    if (!watch.Errors.empty())
      Fail(watch.Errors);
  }
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  AddStageFigures(mesh, stages);
  const std::string format = OutputFormat(opt.Output);
  if (format == "vtu")
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(opt.Output.c_str());
    writer->SetInputData(mesh);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (!writer->Write())
      Fail("cannot write '" + opt.Output + "'");
    if (!opt.Quiet)
      std::cerr << "crystalmesh: wrote " << mesh->GetNumberOfCells() << " tets, "
                << mesh->GetNumberOfPoints() << " points to " << opt.Output << std::endl;
  }
  else
  {
    // A solver format: the writer also writes the boundary faces.
    vtkSmartPointer<vtkTetMeshWriter> writer;
    if (format == "msh")
      writer = vtkSmartPointer<vtkGmshMeshWriter>::New();
    else if (format == "mesh")
      writer = vtkSmartPointer<vtkMeditMeshWriter>::New();
    else if (format == "node")
      writer = vtkSmartPointer<vtkTetGenMeshWriter>::New();
    else
      writer = vtkSmartPointer<vtkAbaqusMeshWriter>::New();
    writer->SetFileName(opt.Output.c_str());
    writer->SetInputData(mesh);
    Watch watch{ &line, {} };
    watch.Attach(writer, false);
    if (!writer->Write() || !watch.Errors.empty())
      Fail(watch.Errors.empty() ? "cannot write '" + opt.Output + "'" : watch.Errors);
    if (!opt.Quiet)
      std::cerr << "crystalmesh: wrote " << mesh->GetNumberOfCells() << " tets, "
                << mesh->GetNumberOfPoints() << " points, " << writer->GetNumberOfBoundaryFaces()
                << " boundary faces to " << opt.Output
                << (format == "node" ? " (and its .ele, .face)" : "") << std::endl;
  }

  if (!opt.Stats.empty())
  {
    std::ofstream js(opt.Stats);
    if (!js)
      Fail("cannot write '" + opt.Stats + "'");
    js << "{\n  \"input\": \"" << opt.Input << "\",\n  \"threads\": "
       << vtkSMPTools::GetEstimatedNumberOfThreads() << ",\n  \"smp_backend\": \""
       << vtkSMPTools::GetBackend() << "\",\n  \"peak_memory_mib\": "
       << JsonNumber(PeakMemoryKiB() / 1024.0) << ",\n  \"stages\": [\n";
    for (size_t s = 0; s < stages.size(); ++s)
    {
      js << "    {\"name\": \"" << stages[s].Name << "\", \"seconds\": "
         << JsonNumber(stages[s].Seconds);
      for (const auto& f : stages[s].Figures)
        js << ", \"" << f.first << "\": " << JsonNumber(f.second);
      js << "}" << (s + 1 < stages.size() ? "," : "") << "\n";
    }
    js << "  ]\n}\n";
  }
  return 0;
}
