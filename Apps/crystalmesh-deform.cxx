// SPDX-License-Identifier: BSD-3-Clause
// crystalmesh-deform: simulate a tet mesh under large deformation before a
// solver does (paper section 10, figure 11) with vtkDeformationSimulation.
//
//   crystalmesh-deform MESH.vtu --scenario contraction|compression|twist
//                      -o frames.pvd --table quality.csv
//
// Writes one .vtu per frame (in FRAMES_DIR next to the .pvd, named after it)
// and a ParaView .pvd collection over them, and the per-frame quality table
// as CSV. The options set the filter's own properties. See --help.

#include "CommandLine.h"

#include "vtkDeformationSimulation.h"

#include "Common/Memory.h"
#include "Common/Threads.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTetMeshWriterFactory.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkVariant.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace crystalmesh::cli;

namespace
{
const char* Synopsis = R"(usage: crystalmesh-deform MESH.vtu --scenario NAME -o FRAMES.pvd [options]

Simulates a large deformation of a tet mesh (a transversely isotropic,
quasi-incompressible muscle material after Weiss et al. 1996) and reports the
quality of every frame: does the mesh stay good while it deforms?

MESH            a tetrahedral .vtu (or legacy .vtk), e.g. crystalmesh's output

)";

struct Options
{
  std::string Input, Output, Table;
  int Threads = 0;
  bool Quiet = false;
};

Check<double> NotNegative()
{
  return [](double v) { return v >= 0 ? "" : "must be >= 0"; };
}

void AddOptions(ArgumentParser& cli, Options& o, vtkDeformationSimulation* t)
{
  const Choices scenarios = { { "contraction", vtkDeformationSimulation::CONTRACTION },
    { "compression", vtkDeformationSimulation::COMPRESSION },
    { "twist", vtkDeformationSimulation::TWIST } };
  cli.Choice("--scenario", "S",
    "contraction (both ends held, activation 0 -> 1 -> 0) | compression (one end held, the other "
    "pushed along the axis) | twist (one end held, the other turned about it)",
    scenarios, NameOf(scenarios, t->GetScenario()), [t](int v) { t->SetScenario(v); });
  cli.Text("--output", "FILE",
    ".pvd collection of the frames; the frames go to FILE_frames/frame_NNNN.vtu next to it",
    [&o](const std::string& v) { o.Output = v; });
  cli.Alias("-o", "--output");
  cli.Text("--table", "FILE.csv",
    "per-frame quality: Time, MaxAspectRatio, MinDihedralAngle, MaxDihedralAngle, InvertedTets, "
    "RelativeMaxAspectChange, Load, Energy",
    [&o](const std::string& v) { o.Table = v; });
  cli.Integer("--frames", "N", "frames including the rest state", Show(t->GetNumberOfFrames()),
    [t](int v) { t->SetNumberOfFrames(v); }, AtLeast(2));
  cli.Integer("--steps-per-frame", "K", "integrator steps between frames",
    Show(t->GetStepsPerFrame()), [t](int v) { t->SetStepsPerFrame(v); }, AtLeast(1));
  cli.Number("--duration", "T", "scenario time of the last frame", Show(t->GetDuration()),
    [t](double v) { t->SetDuration(v); }, Positive());
  cli.Number("--strain", "E", "compression: strain at the end", Show(t->GetCompressionStrain()),
    [t](double v) { t->SetCompressionStrain(v); },
    [](double v) { return v > -1 && v < 1 ? "" : "must be between -1 and 1 (exclusive)"; });
  cli.Number("--angle", "DEG", "twist: angle at the end", Show(t->GetTwistAngle()),
    [t](double v) { t->SetTwistAngle(v); });
  cli.Number("--end-fraction", "F", "held nodes: within F x the length of each end",
    Show(t->GetEndFraction()), [t](double v) { t->SetEndFraction(v); },
    [](double v) { return v > 0 && v < 0.5 ? "" : "must be between 0 and 0.5 (exclusive)"; });
  cli.Text("--fibre-array", "NAME",
    "cell or point vectors: fibre directions (default: the mesh's principal axis)",
    [t](const std::string& v) { t->SetFibreArrayName(v.c_str()); });
  cli.Text("--tissues", "TABLE",
    "tissues by the Material label, ';' between entries: \"2 stiffness=10 activation=0\" "
    "(a tendon: C1, C2, C3 x 10, never active); unlisted labels are muscle",
    [t](const std::string& v) { t->SetMaterialParameters(v.c_str()); });
  cli.Names("MaterialParameters", "--tissues");
  cli.Number("--max-active-stress", "S", "contraction: peak active fibre stress",
    Show(t->GetMaxActiveStress()), [t](double v) { t->SetMaxActiveStress(v); }, NotNegative());
  cli.Number("--c1", "C", "Mooney-Rivlin matrix C1", Show(t->GetMatrixC1()),
    [t](double v) { t->SetMatrixC1(v); }, NotNegative());
  cli.Number("--c2", "C", "Mooney-Rivlin matrix C2", Show(t->GetMatrixC2()),
    [t](double v) { t->SetMatrixC2(v); }, NotNegative());
  cli.Number("--bulk-modulus", "K", "the volume term's K", Show(t->GetBulkModulus()),
    [t](double v) { t->SetBulkModulus(v); }, [](double v) { return v > 0 ? "" : "must be > 0"; });
  cli.Number("--damping", "D", "in shear-wave crossing times", Show(t->GetDamping()),
    [t](double v) { t->SetDamping(v); }, NotNegative());
  cli.Integer("--threads", "N", "worker threads (0: all cores)", "0", [&o](int v) { o.Threads = v; },
    AtLeast(0));
  cli.Switch("--quiet", "no progress line", [&o]() { o.Quiet = true; });
}

bool ParentWritable(const std::string& file)
{
  const auto cut = file.find_last_of('/');
  const std::string parent = cut == std::string::npos ? "." : (cut == 0 ? "/" : file.substr(0, cut));
  return access(parent.c_str(), W_OK) == 0;
}

void Parse(int argc, char* argv[], ArgumentParser& cli, Options& o, vtkDeformationSimulation* test)
{
  const std::vector<std::string> inputs = cli.Parse(argc, argv);
  if (inputs.empty())
    Fail("no input mesh (see --help)");
  if (inputs.size() > 1)
    Fail("more than one input: '" + inputs[0] + "' and '" + inputs[1] + "'");
  o.Input = inputs[0];
  if (o.Output.empty())
    Fail("no output: give -o FRAMES.pvd");
  if (!EndsWith(o.Output, ".pvd"))
    Fail("the output must be a .pvd collection, got '" + o.Output + "'");
  if (!o.Table.empty() && !EndsWith(o.Table, ".csv"))
    Fail("--table must name a .csv file, got '" + o.Table + "'");
  if (test->GetMatrixC1() + test->GetMatrixC2() <= 0)
    Fail("--c1 + --c2 must be > 0");
  if (!ParentWritable(o.Output))
    Fail("cannot write '" + o.Output + "': its directory does not exist or is not writable");
  if (!o.Table.empty() && !ParentWritable(o.Table))
    Fail("cannot write '" + o.Table + "': its directory does not exist or is not writable");
}

vtkSmartPointer<vtkUnstructuredGrid> ReadMesh(const std::string& input)
{
  struct stat st;
  if (stat(input.c_str(), &st) != 0)
    Fail("cannot read '" + input + "': no such file");
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(input, ".vtu"))
  {
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName(input.c_str());
    reader = r;
  }
  else if (EndsWith(input, ".vtk"))
  {
    auto r = vtkSmartPointer<vtkUnstructuredGridReader>::New();
    r->SetFileName(input.c_str());
    reader = r;
  }
  else
    Fail("unknown input format '" + input + "': use a tetrahedral .vtu or .vtk");
  Watch watch;
  watch.Attach(reader);
  reader->Update();
  auto mesh = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  if (!watch.Errors.empty() || !mesh || mesh->GetNumberOfCells() == 0)
    Fail("cannot read a tet mesh from '" + input + "'" + (watch.Errors.empty() ? "" : ": " + watch.Errors));
  return mesh;
}

// One .vtu per frame beside the .pvd collection that lists them.
void WriteFrames(vtkDeformationSimulation* test, vtkTable* table, const std::string& output)
{
  const std::string dir = output.substr(0, output.size() - 4) + "_frames";
  const auto slash = dir.find_last_of('/');
  const std::string dirName = slash == std::string::npos ? dir : dir.substr(slash + 1);
  mkdir(dir.c_str(), 0777);
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  // The factory's .vtu writer: its text records are bytes that meshio reads.
  auto writer = vtkSmartPointer<vtkAlgorithm>::Take(vtkTetMeshWriterFactory::NewWriter("frame.vtu"));
  auto xml = vtkXMLUnstructuredGridWriter::SafeDownCast(writer);
  Watch watch;
  watch.Attach(writer);
  for (vtkIdType f = 0; f < table->GetNumberOfRows(); ++f)
  {
    const double t = table->GetValueByName(f, "Time").ToDouble();
    test->UpdateTimeStep(t);
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%04lld.vtu", static_cast<long long>(f));
    xml->SetInputData(test->GetOutput());
    xml->SetFileName((dir + "/" + name).c_str());
    if (!vtkTetMeshWriterFactory::Write(xml))
      Fail("cannot write '" + dir + "/" + name + "'" + (watch.Errors.empty() ? "" : ": " + watch.Errors), 1);
    pvd << "    <DataSet timestep=\"" << std::setprecision(17) << t << "\" group=\"\" part=\"0\" file=\""
        << dirName << "/" << name << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  std::ofstream out(output);
  out << pvd.str();
  if (!out)
    Fail("cannot write '" + output + "'", 1);
}

void WriteTable(vtkTable* table, const std::string& path)
{
  std::ofstream csv(path);
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    csv << (c ? "," : "") << table->GetColumnName(c);
  csv << "\n" << std::setprecision(10);
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      csv << (c ? "," : "") << table->GetValue(r, c).ToDouble();
    csv << "\n";
  }
  if (!csv)
    Fail("cannot write '" + path + "'", 1);
}

void Summary(vtkDeformationSimulation* test, vtkTable* table, vtkIdType tets, const Options& o)
{
  double worstChange = 0, inverted = 0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    worstChange = std::max(worstChange, table->GetValueByName(r, "RelativeMaxAspectChange").ToDouble());
    inverted = std::max(inverted, table->GetValueByName(r, "InvertedTets").ToDouble());
  }
  vtkFieldData* fd = test->GetOutput()->GetFieldData();
  std::cerr << "crystalmesh-deform: " << vtkDeformationSimulation::GetScenarioName(test->GetScenario())
            << ", " << tets << " tets, " << table->GetNumberOfRows() << " frames, "
            << fd->GetArray("Steps")->GetTuple1(0) << " steps in "
            << fd->GetArray("SimulationSeconds")->GetTuple1(0) << " s; max aspect ratio change "
            << std::setprecision(3) << 100 * worstChange << "%, most inverted tets " << inverted
            << std::endl;
  std::cerr << "crystalmesh-deform: wrote " << o.Output << (o.Table.empty() ? "" : " and " + o.Table)
            << std::endl;
}
}

int main(int argc, char* argv[])
{
  crystalmesh::ReturnFreedMemory();
  vtkNew<vtkDeformationSimulation> test;
  ArgumentParser cli("crystalmesh-deform", Synopsis);
  Options opt;
  AddOptions(cli, opt, test);
  Parse(argc, argv, cli, opt, test);
  crystalmesh::SetThreadCount(opt.Threads);
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();
  vtkSmartPointer<vtkUnstructuredGrid> mesh = ReadMesh(opt.Input);

  // Simulate once; then each frame is a time request on the cache.
  test->SetInputData(mesh);
  ProgressLine line;
  line.Quiet = opt.Quiet;
  Watch watch;
  watch.Line = &line;
  watch.CatchWarnings = true;
  watch.Flags = &cli;
  watch.Attach(test);
  line.Begin("simulate");
  test->UpdateInformation();
  test->UpdateTimeStep(0.0);
  if (!watch.Errors.empty() || test->GetOutput()->GetNumberOfCells() == 0)
    Fail(watch.Errors.empty() ? "the deformation simulation failed" : watch.Errors, 1);
  line.End();
  test->RemoveObservers(vtkCommand::ProgressEvent); // the other frames come from the cache
  vtkTable* table = test->GetTable();
  WriteFrames(test, table, opt.Output);
  if (!opt.Table.empty())
    WriteTable(table, opt.Table);
  if (!opt.Quiet)
    Summary(test, table, mesh->GetNumberOfCells(), opt);
  return 0;
}
