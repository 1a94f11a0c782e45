// SPDX-License-Identifier: BSD-3-Clause
// The crystalmesh program, for both of its front ends:
//
//   crystalmesh INPUT -o OUTPUT.EXT [options]   (EXT: vtu msh mesh node inp)
//   mpirun -np N crystalmesh-mpi INPUT -o OUTPUT.pvtu [the same options]
//
// INPUT is a closed surface, a signed distance image, a label image or an
// OpenVDB level set; the program builds the level set, then runs
// vtkCrystallineMesher up to --stop-after and writes the mesh (under MPI,
// each process its piece of it: Documentation/parallel.md). The options set
// the filters' own properties, so their defaults are the filters'. See --help.

#include "MeshProgram.h"

#include "CommandLine.h"

#include "vtkBoundaryCompressor.h"
#include "vtkCrystallineMesher.h"
#include "vtkBoundingBox.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"
#include "vtkLabelsToSignedDistance.h"
#include "vtkLevelSetSampler.h"
#include "vtkOFFSurfaceReader.h"
#include "vtkSurfaceToSignedDistance.h"
#include "vtkTetMeshWriter.h"
#include "vtkTetMeshWriterFactory.h"
#include "vtkVDBLevelSetReader.h"

#include "Common/Memory.h"
#include "Common/Threads.h"
#include "Lattice/Lattice.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkMultiProcessController.h"
#include "vtkMultiProcessStream.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkOBJReader.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPUnstructuredGridWriter.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace crystalmesh::cli;

namespace
{
const char* Synopsis = R"(usage: crystalmesh INPUT [INPUT ...] -o OUTPUT.EXT [options]

Meshes the inside of a shape with tetrahedra on the body-centred cubic lattice
(Molino, Bridson, Teran, Fedkiw 2003).

)";

const char* ParallelSynopsis = R"(usage: mpirun -np N crystalmesh-mpi INPUT [INPUT ...] -o OUTPUT.pvtu [options]

Meshes the inside of a shape with tetrahedra on the body-centred cubic lattice
(Molino, Bridson, Teran, Fedkiw 2003), as crystalmesh does, and writes the mesh
in N pieces, one per process: OUTPUT.pvtu and OUTPUT_0.vtu ... OUTPUT_<N-1>.vtu,
whose points and cells carry GlobalIds (their ids in crystalmesh's mesh).

)";

const char* Formats = R"(INPUT
  surface            .stl .obj .ply .off .vtp    (closed triangle surface; several
                     surfaces are several materials of one mesh, labels 1, 2, ...
                     in order, the later winning where they overlap)
  distance image     .vti .mha .mhd .nrrd .nii .nii.gz  (negative inside; --array NAME)
  label image        same formats: every label but --background (0) a material of one
                     mesh (as --labels all), or --labels L1,L2,..., or one shape with
                     --label L or --threshold T
  OpenVDB level set  .vdb                         (--grid NAME)

OUTPUT, by extension (each solver format also carries the boundary faces,
wound outward, and their nodes)
  .vtu   VTK XML unstructured grid, with every CrystalMesh array
  .msh   Gmsh 4.1 ASCII: physical groups "volume" (tets) and "boundary" (triangles)
  .mesh  Medit: Tetrahedra ref 1, boundary Triangles ref 1, boundary vertices ref 1
  .node  TetGen: OUTPUT.node (boundary marker), .ele and .face (boundary triangles)
  .inp   Abaqus: C3D4 elements, ELSET Volume, NSET BoundaryNodes,
         SURFACE Boundary (element faces S1-S4)

)";

const std::vector<std::string> SurfaceExtensions = { ".stl", ".obj", ".ply", ".off", ".vtp" };
const std::vector<std::string> ImageExtensions = { ".vti", ".mha", ".mhd", ".nrrd", ".nhdr",
  ".nii", ".nii.gz" };

bool HasExtension(const std::string& file, const std::vector<std::string>& extensions)
{
  for (const std::string& e : extensions)
  {
    if (EndsWith(Lower(file), e))
    {
      return true;
    }
  }
  return false;
}

// What the command line sets besides the mesher's and the label filter's properties.
struct Options
{
  std::string Input, Output, Array, Grid, SaveLevelSet, Stats;
  std::vector<std::string> Inputs; // several surfaces: several materials (Input is the first)
  double VoxelSize = 0;
  bool Labels = false, Threshold = false, Materials = false, Quiet = false;
  int Threads = 0;
};

// The options: most set a property of `mesher` or `labels` directly.
void AddOptions(ArgumentParser& cli, Options& o, vtkCrystallineMesher* m, vtkLabelsToSignedDistance* l)
{
  cli.Section(Formats);
  cli.Text("--output", "FILE", "output mesh (.vtu .msh .mesh .node .inp, see OUTPUT)",
    [&o](const std::string& v) { o.Output = v; });
  cli.Alias("-o", "--output");
  cli.Integer("--cells", "N", "coarse cubes along the longest side of the shape",
    Show(m->GetNumberOfCells()), [m](int v) { m->SetNumberOfCells(v); }, AtLeast(1));
  cli.Number("--cell-size", "H", "coarse cube size in world units (overrides --cells)", "",
    [m](double v) { m->SetCellSize(v); }, Positive());
  cli.Integer("--levels", "L", "red-green refinement levels below the lattice",
    Show(m->GetLevels()), [m](int v) { m->SetLevels(v); }, Between(0, 12));
  const Choices criteria = { { "interface", vtkCrystallineMesher::INTERFACE },
    { "curvature", vtkCrystallineMesher::CURVATURE } };
  cli.Choice("--refine", "CRITERION",
    "interface (every tet the surface crosses, to L levels) | curvature (only where the longest "
    "edge exceeds C / (|k1| + |k2|))",
    criteria, NameOf(criteria, m->GetRefinementCriterion()), [m](int v) { m->SetRefinementCriterion(v); });
  cli.Number("--curvature-factor", "C", "the C of --refine curvature",
    Show(m->GetCurvatureFactor()), [m](double v) { m->SetCurvatureFactor(v); }, Positive());
  const Choices stages = { { "lattice", vtkCrystallineMesher::LATTICE },
    { "refine", vtkCrystallineMesher::REFINE }, { "select", vtkCrystallineMesher::SELECT },
    { "compress", vtkCrystallineMesher::COMPRESS } };
  cli.Choice("--stop-after", "STAGE", "lattice | refine | select | compress", stages,
    NameOf(stages, m->GetLastStage()), [m](int v) { m->SetLastStage(v); });
  const Choices methods = { { "optimization", vtkBoundaryCompressor::OPTIMIZATION },
    { "mass-spring", vtkBoundaryCompressor::MASS_SPRING },
    { "fem", vtkBoundaryCompressor::FINITE_ELEMENT }, { "none", vtkBoundaryCompressor::NONE } };
  cli.Choice("--compression", "METHOD",
    "optimization (fit the boundary to the shape, optimizing quality, paper section 8) | "
    "mass-spring | fem (compress the mesh as an elastic body of springs or finite elements, "
    "paper section 7) | none (the candidate mesh as selected)",
    methods, NameOf(methods, m->GetCompressionMethod()), [m](int v) { m->SetCompressionMethod(v); });
  cli.Number("--youngs-modulus", "E", "mass-spring, fem: Young's modulus", Show(m->GetYoungsModulus()),
    [m](double v) { m->SetYoungsModulus(v); },
    [](double v) { return v > 0 && v <= 1e12 ? "" : "must be positive (and at most 1e12)"; });
  cli.Number("--poisson-ratio", "NU", "mass-spring, fem: Poisson ratio, 0 to 0.49",
    Show(m->GetPoissonRatio()), [m](double v) { m->SetPoissonRatio(v); }, Between(0, 0.49));
  cli.Number("--damping", "D", "mass-spring, fem: damping, in sound-crossing times of the body",
    Show(m->GetDamping()), [m](double v) { m->SetDamping(v); }, Between(0, 1000));
  cli.Integer("--max-steps", "N", "mass-spring, fem: most time steps", Show(m->GetMaxSteps()),
    [m](int v) { m->SetMaxSteps(v); }, Between(1, 1000000));
  cli.Switch("--pure-physics",
    "mass-spring, fem: keep the physics result as it is, without the optimization's final polish "
    "and mend of the tets still below --mend-quality",
    [m]() { m->FinalPolishOff(); });
  cli.Number("--polish-quality", "Q",
    "optimization: polish around the tets below shape quality Q (1: the lattice's tet, 0: flat; "
    "0 takes the worst quarter of the range)",
    Show(m->GetPolishQuality()), [m](double v) { m->SetPolishQuality(v); },
    [](double v) { return v >= 0 && v <= 1 ? "" : "must be between 0 and 1 (the lattice tet's quality)"; });
  cli.Number("--mend-quality", "Q",
    "optimization: collapse an edge, flip a face or remove an edge of each tet still below shape "
    "quality Q after the polish (1: the lattice's tet, 0: flat; 0 turns it off)",
    Show(m->GetMendQuality()), [m](double v) { m->SetMendQuality(v); },
    [](double v) { return v >= 0 && v <= 1 ? "" : "must be between 0 (off) and 1 (the lattice tet's quality)"; });
  cli.Number("--relax-distance", "D",
    "optimization, for a level set or an open surface (no exact surface to fit): then let the "
    "boundary of tets still above the mend's aspect ratio stand off the shape by up to D finest "
    "edges to improve them (a node the fit left farther off may keep its distance; 0 keeps the "
    "boundary on the shape)",
    Show(m->GetRelaxDistance()), [m](double v) { m->SetRelaxDistance(v); }, Between(0, 10));
  cli.Number("--envelope-fraction", "F",
    "select: how far inside, as a fraction of each incident edge, a node must be to be enveloped",
    Show(m->GetEnvelopeFraction()), [m](double v) { m->SetEnvelopeFraction(v); },
    [](double v) { return v >= 0 && v < 1 ? "" : "must be at least 0 and below 1"; });
  cli.Integer("--voxels", "N", "level-set voxels along the longest side for surfaces",
    m->GetVoxels() ? Show(m->GetVoxels()) : "2 x cells x 2^levels, between 64 and 384",
    [m](int v) { m->SetVoxels(v); },
    [](double v) { return v == 0 || v >= 8 ? "" : "must be at least 8"; });
  cli.Number("--voxel-size", "D", "level-set voxel size (overrides --voxels)", "",
    [&o](double v) { o.VoxelSize = v; }, Positive());
  cli.Text("--array", "NAME", "signed distance (or label) array of an image input",
    [&o](const std::string& v) { o.Array = v; });
  cli.Number("--label", "L", "label image: the shape is the voxels equal to L", "", [&o, l](double v) {
    o.Labels = true;
    l->SetMode(vtkLabelsToSignedDistance::LABEL);
    l->SetLabelValue(v);
  });
  cli.Number("--threshold", "T", "mask image: the shape is the voxels >= T", "", [&o, l](double v) {
    o.Threshold = true;
    l->SetMode(vtkLabelsToSignedDistance::THRESHOLD);
    l->SetThreshold(v);
  });
  cli.Text("--labels", "all|L1,L2,...",
    "label image: mesh several labels as materials of one conforming mesh (cell array "
    "Material); all: every label but --background",
    [&o, l](const std::string& v) {
      o.Materials = true;
      l->SetMode(vtkLabelsToSignedDistance::MATERIALS);
      l->SetMaterialLabels(Lower(v) == "all" ? "" : v.c_str());
    });
  cli.Number("--background", "B", "--labels: the label that is outside",
    Show(l->GetBackground()), [l](double v) { l->SetBackground(v); });
  cli.Number("--smoothing", "S", "label images: Gaussian sigma in voxels",
    Show(l->GetSmoothingSigma()), [l](double v) { l->SetSmoothingSigma(v); });
  cli.Text("--grid", "NAME", "a .vdb input's grid to read (default: the first float grid)",
    [&o](const std::string& v) { o.Grid = v; });
  cli.Text("--save-level-set", "FILE", "also write the level set image (.vti)",
    [&o](const std::string& v) { o.SaveLevelSet = v; });
  cli.Integer("--threads", "N", "worker threads (0: all cores)", "0", [&o](int v) { o.Threads = v; },
    AtLeast(0));
  cli.Number("--memory-limit", "GIB",
    "the most memory the run may hold, in GiB: a run that would need more is refused before "
    "it allocates, naming the --cells or --levels that fits",
    "80% of physical memory", [m, l](double v) {
      m->SetMemoryLimit(v * 1073741824.0);
      l->SetMemoryLimit(v * 1073741824.0);
    },
    Positive());
  cli.Text("--stats", "FILE.json", "per-stage wall time, tets, points and quality, as JSON",
    [&o](const std::string& v) { o.Stats = v; });
  cli.Switch("--quiet", "no progress lines", [&o]() { o.Quiet = true; });
  // The properties the filters' messages name, and their flags.
  for (const auto& p : std::vector<std::pair<const char*, const char*>>{ { "NumberOfCells", "--cells" },
         { "CellSize", "--cell-size" }, { "Levels", "--levels" }, { "MaxLevel", "--levels" },
         { "CurvatureFactor", "--curvature-factor" }, { "EnvelopeFraction", "--envelope-fraction" },
         { "YoungsModulus", "--youngs-modulus" }, { "PoissonRatio", "--poisson-ratio" },
         { "Damping", "--damping" }, { "MaxSteps", "--max-steps" }, { "MendQuality", "--mend-quality" }, { "PolishQuality", "--polish-quality" }, { "RelaxDistance", "--relax-distance" }, { "MemoryLimit", "--memory-limit" },
         { "VoxelSize", "--voxel-size" }, { "Dimension", "--voxels" }, { "LabelValue", "--label L" },
         { "Threshold", "--threshold T" }, { "SmoothingSigma", "--smoothing" },
         { "MaterialLabels", "--labels" }, { "Background", "--background" },
         { "SetInputArrayToProcess", "--array NAME" } })
  {
    cli.Names(p.first, p.second);
  }
}

// The options after parsing: the input, the output and what goes together.
void Parse(int argc, char* argv[], ArgumentParser& cli, Options& o, bool pieces)
{
  const std::vector<std::string> inputs = cli.Parse(argc, argv);
  if (inputs.empty())
    Fail("no INPUT given (see --help)");
  for (const std::string& input : inputs)
  {
    if (inputs.size() > 1 && !HasExtension(input, SurfaceExtensions))
      Fail("more than one input, and '" + input + "' is no surface: several inputs are several "
        "surfaces (.stl .obj .ply .off .vtp), one material each");
    if (access(input.c_str(), R_OK) != 0)
      Fail("cannot read '" + input + "'");
  }
  o.Input = inputs[0];
  o.Inputs = inputs;
  if (o.Output.empty())
    Fail("no output given: add -o OUTPUT.vtu");
  if (pieces && !EndsWith(Lower(o.Output), ".pvtu"))
    Fail("the output '" + o.Output + "' is no .pvtu: crystalmesh-mpi writes the mesh in pieces, "
      "give -o OUTPUT.pvtu (or run crystalmesh for one file)");
  if (!pieces && !*vtkTetMeshWriterFactory::GetFormat(o.Output.c_str()))
    Fail("unknown output format '" + o.Output + "': use " + vtkTetMeshWriterFactory::GetFormatList());
  if (int(o.Labels) + int(o.Threshold) + int(o.Materials) > 1)
    Fail("give one of --label, --threshold and --labels");
}

template <typename Reader>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& file)
{
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(file.c_str());
  return r;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& file)
{
  const std::string ext = Lower(file);
  vtkSmartPointer<vtkAlgorithm> reader = EndsWith(ext, ".stl") ? NewReader<vtkSTLReader>(file)
    : EndsWith(ext, ".obj")                                    ? NewReader<vtkOBJReader>(file)
    : EndsWith(ext, ".ply")                                    ? NewReader<vtkPLYReader>(file)
    : EndsWith(ext, ".off")                                    ? NewReader<vtkOFFSurfaceReader>(file)
                                                               : NewReader<vtkXMLPolyDataReader>(file);
  Watch().Run(reader, "cannot read '" + file + "'");
  auto surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!surface || surface->GetNumberOfPoints() == 0)
    Fail("'" + file + "' holds no surface");
  return surface;
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& file)
{
  const std::string ext = Lower(file);
  vtkSmartPointer<vtkAlgorithm> reader = EndsWith(ext, ".vti") ? NewReader<vtkXMLImageDataReader>(file)
    : EndsWith(ext, ".mha") || EndsWith(ext, ".mhd")           ? NewReader<vtkMetaImageReader>(file)
    : EndsWith(ext, ".nrrd") || EndsWith(ext, ".nhdr")         ? NewReader<vtkNrrdReader>(file)
                                                               : NewReader<vtkNIFTIImageReader>(file);
  Watch().Run(reader, "cannot read '" + file + "'");
  auto image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() == 0)
    Fail("'" + file + "' holds no image");
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}

// The signed distance array of an image input: --array, else SignedDistance,
// else the image's only array; refused when unusable. Empty when the image
// is, by all signs, a label image or a mask (no array is ever negative) and
// no --array was named: it is then meshed as one, every label a material.
std::string DistanceArray(vtkImageData* image, const Options& o, const ArgumentParser& cli)
{
  vtkPointData* pd = image->GetPointData();
  std::string name = o.Array.empty() ? "SignedDistance" : o.Array;
  if (o.Array.empty() && !pd->GetArray(name.c_str()) && pd->GetNumberOfArrays() == 1 && pd->GetArrayName(0))
    name = pd->GetArrayName(0); // a single unnamed-in-doubt array is the distance
  if (o.Array.empty() && vtkLevelSetSampler::IsLabelImage(image, name.c_str()))
    return std::string();
  const std::string why = vtkLevelSetSampler::Validate(image, name.c_str());
  if (!why.empty())
  {
    // The filters' advice for label images names a filter; here it is a flag.
    std::string message = cli.InFlags(why);
    const std::string hint = vtkLevelSetSampler::LabelImageHint();
    if (const size_t at = message.find(hint); at != std::string::npos)
      message.replace(at, hint.size(), "If this is a label image, add --label L or --threshold T for one shape, or --labels all "
        "for every label as a material");
    Fail("'" + o.Input + "': " + message);
  }
  return name;
}

// The level set of the input, and the surface it came from (null for images).
// Surfaces, and so the level set and `surface`, are in their scale-free
// `frame` (crystalmesh::SurfaceFrame, as the mesher puts them in); images in
// world units (`frame` inactive).
vtkSmartPointer<vtkImageData> LevelSet(const Options& o, const ArgumentParser& cli,
  vtkCrystallineMesher* mesher, vtkLabelsToSignedDistance* labels, ProgressLine& line,
  vtkSmartPointer<vtkPolyData>& surface, std::string& arrayName, crystalmesh::SurfaceFrame& frame)
{
  Watch watch;
  watch.Line = &line;
  watch.Flags = &cli;
  watch.CatchWarnings = true;
  arrayName = "SignedDistance";
  if (HasExtension(o.Input, SurfaceExtensions))
  {
    // Several surfaces are several materials (the later wins where they
    // overlap); the boundary then fits the level set, not one surface.
    vtkNew<vtkSurfaceToSignedDistance> sdf;
    vtkBoundingBox all;
    std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
    std::vector<vtkPolyData*> read;
    for (const std::string& input : o.Inputs)
    {
      surfaces.push_back(ReadSurface(input));
      read.push_back(surfaces.back());
      all.AddBounds(surfaces.back()->GetBounds());
    }
    frame = crystalmesh::FrameOfSurfaces(read);
    for (auto& s : surfaces)
    {
      if (frame.Active)
        s = crystalmesh::InFrame(s, frame);
      sdf->AddInputData(s);
    }
    surface = o.Inputs.size() > 1 ? nullptr : surfaces[0];
    double bounds[6];
    all.GetBounds(bounds);
    // Refuse an oversized lattice before spending time on the level set.
    int cubes[3];
    double H;
    const std::string refusal = crystalmesh::PlanLattice(bounds, mesher->GetSettings().Lattice, cubes, H);
    if (!refusal.empty())
      Fail("lattice: " + cli.InFlags(refusal));
    const int voxels = mesher->GetVoxels() > 0
      ? mesher->GetVoxels()
      : vtkCrystallineMesher::AutomaticVoxels(mesher->GetNumberOfCells(), mesher->GetLevels());
    sdf->SetDimension(voxels);
    sdf->SetVoxelSize(o.VoxelSize / frame.Size);
    sdf->SetLengthUnit(frame.Size);
    watch.Run(sdf, "signed distance of '" + o.Input + "'" + (o.Inputs.size() > 1 ? " and the others" : ""));
    return sdf->GetOutput();
  }
  if (EndsWith(Lower(o.Input), ".vdb"))
  {
    vtkNew<vtkVDBLevelSetReader> reader;
    reader->SetFileName(o.Input.c_str());
    if (!o.Grid.empty())
      reader->SetGridName(o.Grid.c_str());
    watch.Run(reader, "cannot read '" + o.Input + "'");
    return reader->GetOutput();
  }
  auto image = ReadImage(o.Input);
  if (!o.Labels && !o.Threshold && !o.Materials)
  {
    arrayName = DistanceArray(image, o, cli);
    if (!arrayName.empty())
      return image;
    // A label image given as it is: every label but the background is a
    // material (one label gives a plain mesh), as with --labels all.
    labels->SetMode(vtkLabelsToSignedDistance::MATERIALS);
    labels->SetMaterialLabels("");
    std::cerr << ProgramName() << ": '" << o.Input << "' has no signed distance and is read as a label image: "
              << "every label but --background " << labels->GetBackground()
              << " is a material (as --labels all); give --label L for one shape\n";
  }
  labels->SetInputData(image);
  if (!o.Array.empty())
    labels->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.Array.c_str());
  labels->SetVoxelSize(o.VoxelSize);
  watch.Run(labels, "label image '" + o.Input + "'");
  return labels->GetOutput();
}

// Runs the mesher with one progress line per stage (the mesher names the
// stage it runs), for piece `piece` of `pieces`.
void RunMesher(vtkCrystallineMesher* mesher, const ArgumentParser& cli, ProgressLine& line,
  int piece, int pieces)
{
  struct StageLines
  {
    ProgressLine* Line;
    vtkCrystallineMesher* Mesher;
    bool Open = false;
  } lines{ &line, mesher };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&lines);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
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
  });
  mesher->AddObserver(vtkCommand::ProgressEvent, onProgress);
  Watch watch;
  watch.Flags = &cli;
  watch.CatchWarnings = true; // (a stage's warning, as the level set's, not VTK's raw output)
  watch.Attach(mesher);
  mesher->UpdatePiece(piece, pieces, 0);
  if (lines.Open)
    line.End();
  if (!watch.Errors.empty())
    Fail(watch.Errors); // (Watch named the flags already)
}

// Write the mesh in the format its extension names.
void WriteMesh(vtkUnstructuredGrid* mesh, const Options& o)
{
  vtkSmartPointer<vtkAlgorithm> writer =
    vtkSmartPointer<vtkAlgorithm>::Take(vtkTetMeshWriterFactory::NewWriter(o.Output.c_str()));
  writer->SetInputDataObject(0, mesh);
  Watch watch;
  watch.Attach(writer);
  if (!vtkTetMeshWriterFactory::Write(writer) || !watch.Errors.empty())
    Fail(watch.Errors.empty() ? "cannot write '" + o.Output + "'" : watch.Errors);
  if (o.Quiet)
    return;
  std::cerr << ProgramName() << ": wrote " << mesh->GetNumberOfCells() << " tets, " << mesh->GetNumberOfPoints()
            << " points";
  if (auto solver = vtkTetMeshWriter::SafeDownCast(writer))
    std::cerr << ", " << solver->GetNumberOfBoundaryFaces() << " boundary faces";
  std::cerr << " to " << o.Output << (EndsWith(Lower(o.Output), ".node") ? " (and its .ele, .face)" : "")
            << std::endl;
}

// Called by every process at the same point with its own failure ("" for
// none): when any failed, rank 0 prints each failure (naming the rank of the
// others) and every process ends with status 2; else it returns.
void FailTogether(vtkMultiProcessController* controller, const std::string& failure)
{
  int failed = failure.empty() ? 0 : 1, any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  if (!any)
    return;
  vtkMultiProcessStream mine;
  mine << failure;
  std::vector<vtkMultiProcessStream> all;
  controller->Gather(mine, all, 0);
  for (size_t r = 0; r < all.size(); ++r)
  {
    std::string message;
    all[r] >> message;
    if (!message.empty())
      std::cerr << (r > 0 ? "[rank " + std::to_string(r) + "] " : "") << ProgramName() << ": " << message
                << std::endl;
  }
  controller->Finalize();
  std::exit(2);
}

// Write this process's piece of the .pvtu; rank 0 also writes the .pvtu. If
// any piece fails, no file of the .pvtu is left.
void WritePiece(vtkUnstructuredGrid* piece, const Options& o, vtkMultiProcessController* controller)
{
  const int rank = controller->GetLocalProcessId(), ranks = controller->GetNumberOfProcesses();
  vtkNew<vtkXMLPUnstructuredGridWriter> writer;
  writer->SetController(controller);
  writer->SetFileName(o.Output.c_str());
  writer->SetNumberOfPieces(ranks);
  writer->SetStartPiece(rank);
  writer->SetEndPiece(rank);
  vtkTetMeshWriterFactory::SetXMLOptions(writer); // (as crystalmesh's .vtu)
  writer->SetInputDataObject(0, piece);
  Watch watch;
  watch.Attach(writer);
  // (The writer's piece writer reports its failure to VTK's output only: the
  // file it should have made says whether it did.)
  const std::string file = o.Output.substr(0, o.Output.size() - 5) + "_" + std::to_string(rank) + ".vtu";
  struct stat written;
  const bool ok = vtkTetMeshWriterFactory::Write(writer) && watch.Errors.empty() &&
    stat(file.c_str(), &written) == 0 && S_ISREG(written.st_mode) && written.st_size > 0;
  int mine = ok ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  if (!all)
  {
    if (ok)
      std::remove(file.c_str());
    if (rank == 0)
      std::remove(o.Output.c_str());
  }
  FailTogether(controller, ok ? "" : "cannot write piece " + std::to_string(rank) + " of '" + o.Output +
      "' to '" + file + "'" + (watch.Errors.empty() ? "" : ": " + watch.Errors));
  // The mesh's size: its tets, and the points each piece owns (the others are ghosts).
  vtkIdType counts[2] = { piece->GetNumberOfCells(), 0 }, totals[2] = { 0, 0 };
  vtkDataArray* ghosts = piece->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  for (vtkIdType p = 0; p < piece->GetNumberOfPoints(); ++p)
    counts[1] += !ghosts || ghosts->GetComponent(p, 0) == 0 ? 1 : 0;
  controller->Reduce(counts, totals, 2, vtkCommunicator::SUM_OP, 0);
  if (rank == 0 && !o.Quiet)
    std::cerr << ProgramName() << ": wrote " << totals[0] << " tets, " << totals[1] << " points to "
              << o.Output << " in " << ranks << " pieces" << std::endl;
}

struct Stage
{
  std::string Name;
  double Seconds = 0;
  std::map<std::string, double> Figures;
};

// The mesher's record of each stage, plus the figures its stages left on the
// output (selection and compression), and the final quality summary.
void AddStageFigures(vtkUnstructuredGrid* mesh, std::vector<Stage>& stages)
{
  vtkFieldData* fd = mesh->GetFieldData();
  auto names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("StageNames"));
  if (!names)
    return;
  const std::map<std::string, std::vector<const char*>> own = {
    { "select", { "SelectionPasses", "EdgesBisected", "NodesAdded", "Manifold",
                  "NoTetWithFourBoundaryNodes", "NoInteriorEdgeJoiningBoundaryNodes" } },
    { "compress", { "CompressionSweeps", "OptimizedNodeFraction", "MendCollapses", "MendFlips",
                    "MendSplits",
                    "FinestEdge", "BoundaryDistanceMax", "BoundaryFits", "TimeStep", "ForceSteps",
                    "MeanCGIterations", "LimitedAltitudes" } } };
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
    const auto figures = own.find(record.Name);
    for (const char* f : figures == own.end() ? std::vector<const char*>() : figures->second)
    {
      if (vtkDataArray* a = fd->GetArray(f))
        record.Figures[f] = a->GetComponent(0, 0);
    }
    for (const char* q :
      { "AspectRatioStats", "MinDihedralAngleStats", "MaxDihedralAngleStats", "VolumeStats" })
    {
      vtkDataArray* st = fd->GetArray(q);
      if (!st || s + 1 != names->GetNumberOfValues())
        continue;
      const std::string base(q, std::string(q).size() - 5);
      record.Figures[base + "_min"] = st->GetComponent(0, 0);
      record.Figures[base + "_max"] = st->GetComponent(0, 1);
      record.Figures[base + "_mean"] = st->GetComponent(0, 2);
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

// The stages' figures as JSON; `peakKiB` is the process's peak memory (the
// largest of all processes' under MPI, of which there are `processes`).
void WriteStats(const std::string& file, const std::string& input, const std::vector<Stage>& stages,
  long peakKiB, int processes)
{
  std::ofstream js(file);
  if (!js)
    Fail("cannot write '" + file + "'");
  js << "{\n  \"input\": \"" << input << "\",\n  \"threads\": "
     << vtkSMPTools::GetEstimatedNumberOfThreads() << ",\n  \"smp_backend\": \""
     << vtkSMPTools::GetBackend() << "\",\n  \"processes\": " << processes
     << ",\n  \"peak_memory_mib\": " << JsonNumber(peakKiB / 1024.0) << ",\n  \"stages\": [\n";
  for (size_t s = 0; s < stages.size(); ++s)
  {
    js << "    {\"name\": \"" << stages[s].Name << "\", \"seconds\": " << JsonNumber(stages[s].Seconds);
    for (const auto& f : stages[s].Figures)
      js << ", \"" << f.first << "\": " << JsonNumber(f.second);
    js << "}" << (s + 1 < stages.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";
}
}

//------------------------------------------------------------------------------
int crystalmesh::cli::MeshProgram(int argc, char* argv[], vtkMultiProcessController* controller)
{
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  crystalmesh::ReturnFreedMemory();
  vtkNew<vtkCrystallineMesher> mesher;
  vtkNew<vtkLabelsToSignedDistance> labels;
  ArgumentParser cli(controller ? "crystalmesh-mpi" : "crystalmesh", controller ? ParallelSynopsis : Synopsis);
  Options opt;
  AddOptions(cli, opt, mesher, labels);
  Parse(argc, argv, cli, opt, controller != nullptr);
  const bool isSurface = HasExtension(opt.Input, SurfaceExtensions);
  const bool isImage = HasExtension(opt.Input, ImageExtensions);
  if (!isSurface && !isImage && !EndsWith(Lower(opt.Input), ".vdb"))
    Fail("unknown input format '" + opt.Input +
      "': use a surface (.stl .obj .ply .off .vtp), an image (.vti .mha .mhd .nrrd .nii) or .vdb");
  if ((opt.Labels || opt.Threshold || opt.Materials) && !isImage)
    Fail("--label, --threshold and --labels apply to image inputs only");
  crystalmesh::SetThreadCount(opt.Threads);
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();
  if (rank > 0)
  {
    // Every process computes the same figures and warnings: rank 0 reports them.
    opt.Quiet = true;
    Watch::PrintWarnings = false;
    opt.SaveLevelSet.clear();
  }

  ProgressLine line;
  line.Quiet = opt.Quiet;
  std::vector<Stage> stages(1);
  stages[0].Name = "level_set";
  line.Begin("level set");
  vtkSmartPointer<vtkPolyData> surface; // a surface input: the boundary fits it exactly
  std::string arrayName;
  crystalmesh::SurfaceFrame frame;
  vtkSmartPointer<vtkImageData> levelSet =
    LevelSet(opt, cli, mesher, labels, line, surface, arrayName, frame);
  stages[0].Seconds = line.End();
  int dims[3];
  levelSet->GetDimensions(dims);
  stages[0].Figures["voxels"] = static_cast<double>(dims[0]) * dims[1] * dims[2];
  stages[0].Figures["voxel_size"] = levelSet->GetSpacing()[0] * frame.Size;
  if (!opt.SaveLevelSet.empty())
  {
    vtkNew<vtkImageData> world; // the level set as the input's units give it
    world->ShallowCopy(levelSet);
    if (frame.Active)
      crystalmesh::ToWorld(world, frame);
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetFileName(opt.SaveLevelSet.c_str());
    w->SetInputData(world);
    if (!w->Write())
      Fail("cannot write '" + opt.SaveLevelSet + "'");
  }

  mesher->SetInputData(0, levelSet);
  if (surface)
    mesher->SetInputData(1, surface);
  if (frame.Active)
    mesher->SetInputFrame(frame.Center, frame.Size);
  mesher->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  RunMesher(mesher, cli, line, rank, ranks);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  AddStageFigures(mesh, stages);
  long peakKiB = PeakMemoryKiB();
  if (!controller)
  {
    WriteMesh(mesh, opt);
  }
  else
  {
    vtkNew<vtkUnstructuredGrid> piece; // one piece is the whole mesh, with GlobalIds all the same
    if (ranks == 1)
      crystalmesh::ExtractPiece(mesh, 0, 1, 0, piece);
    WritePiece(ranks == 1 ? piece.Get() : mesh, opt, controller);
    long mine = PeakMemoryKiB();
    controller->Reduce(&mine, &peakKiB, 1, vtkCommunicator::MAX_OP, 0);
  }
  if (!opt.Stats.empty() && rank == 0)
    WriteStats(opt.Stats, opt.Input, stages, peakKiB, ranks);
  return 0;
}
