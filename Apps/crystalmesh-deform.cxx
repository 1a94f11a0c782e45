// crystalmesh-deform: test a tet mesh under large deformation before a
// simulation does (paper section 10, figure 11) with vtkDeformationTest.
//
//   crystalmesh-deform MESH.vtu --scenario contraction|compression|twist
//                      -o frames.pvd --table quality.csv
//
// Writes one .vtu per frame (in FRAMES_DIR next to the .pvd, named after it)
// and a ParaView .pvd collection over them, and the per-frame quality table
// as CSV. See --help.

#include "CrystalMeshCLI.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDeformationTest.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkVariant.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include "../Filters/vtkCrystalMeshSMP.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
const char* Usage = R"(usage: crystalmesh-deform MESH.vtu --scenario NAME -o FRAMES.pvd [options]

Simulates a large deformation of a tet mesh (a transversely isotropic,
quasi-incompressible muscle material after Weiss et al. 1996) and reports the
quality of every frame: does the mesh stay good while it deforms?

MESH            a tetrahedral .vtu (or legacy .vtk), e.g. crystalmesh's output

Options
  --scenario S          contraction (both ends held, activation 0 -> 1 -> 0) |
                        compression (one end held, the other pushed along the
                        axis) | twist (one end held, the other turned about it)
                        (default contraction)
  -o, --output FILE     .pvd collection of the frames; the frames go to
                        FILE_frames/frame_NNNN.vtu next to it
  --table FILE.csv      per-frame quality: Time, MaxAspectRatio,
                        MinDihedralAngle, MaxDihedralAngle, InvertedTets,
                        RelativeMaxAspectChange, Load, Energy
  --frames N            frames including the rest state (default 21)
  --steps-per-frame K   integrator steps between frames (default 40)
  --duration T          scenario time of the last frame (default 1)
  --strain E            compression: strain at the end (default 0.2)
  --angle DEG           twist: angle at the end (default 90)
  --end-fraction F      held nodes: within F x the length of each end (default 0.1)
  --fibre-array NAME    cell or point vectors: fibre directions (default: the
                        mesh's principal axis)
  --max-active-stress S contraction: peak active fibre stress (default 1e4)
  --c1 C --c2 C         Mooney-Rivlin matrix (default 1000, 0)
  --bulk-modulus K      (default 1e5)
  --damping D           in shear-wave crossing times (default 1)
  --threads N           worker threads (default: all cores)
  --quiet               no progress line
  -h, --help            this text
)";

} // namespace

// Declared in CrystalMeshCLI.h, whose parsers call it.
void Fail(const std::string& message, int code)
{
  std::cerr << "crystalmesh-deform: " << message << std::endl;
  std::exit(code);
}

namespace
{

struct Watch
{
  std::string Errors;
  bool Quiet = false;
  bool Tty = isatty(2);
  int Last = -1;
  static void Callback(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto self = static_cast<Watch*>(client);
    if (event == vtkCommand::ProgressEvent)
    {
      const int pct = static_cast<int>(std::round(100 * *static_cast<double*>(data)));
      const int step = self->Tty ? 1 : 25;
      if (self->Quiet || (self->Last >= 0 && pct / step == self->Last / step))
        return;
      self->Last = pct;
      std::cerr << (self->Tty ? "\r" : "") << "crystalmesh-deform: simulate " << pct << "%"
                << (self->Tty ? "" : "\n") << std::flush;
    }
    else
    {
      std::string m = static_cast<const char*>(data);
      const auto colon = m.find("): ");
      if (colon != std::string::npos)
        m = m.substr(colon + 3);
      while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
        m.pop_back();
      if (event == vtkCommand::ErrorEvent)
        self->Errors += (self->Errors.empty() ? "" : "\n") + m;
      else
        std::cerr << "crystalmesh-deform: warning: " << m << std::endl;
    }
  }
};
}

int main(int argc, char* argv[])
{
  std::string input, output, tablePath, scenario = "contraction", fibreArray;
  vtkNew<vtkDeformationTest> test;
  int threads = 0;
  bool quiet = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
        Fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "-h" || a == "--help")
    {
      std::cout << Usage;
      return 0;
    }
    else if (a == "-o" || a == "--output")
      output = value();
    else if (a == "--table")
      tablePath = value();
    else if (a == "--scenario")
      scenario = value();
    else if (a == "--frames")
    {
      const int n = ParseInt(a, value());
      if (n < 2)
        Fail("--frames must be at least 2");
      test->SetNumberOfFrames(n);
    }
    else if (a == "--steps-per-frame")
    {
      const int n = ParseInt(a, value());
      if (n < 1)
        Fail("--steps-per-frame must be at least 1");
      test->SetStepsPerFrame(n);
    }
    else if (a == "--duration")
    {
      const double d = ParseNumber(a, value());
      if (!(d > 0))
        Fail("--duration must be > 0");
      test->SetDuration(d);
    }
    else if (a == "--strain")
    {
      const double e = ParseNumber(a, value());
      if (!(e > -1 && e < 1))
        Fail("--strain must be between -1 and 1 (exclusive)");
      test->SetCompressionStrain(e);
    }
    else if (a == "--angle")
      test->SetTwistAngle(ParseNumber(a, value()));
    else if (a == "--end-fraction")
    {
      const double f = ParseNumber(a, value());
      if (!(f > 0 && f < 0.5))
        Fail("--end-fraction must be between 0 and 0.5 (exclusive)");
      test->SetEndFraction(f);
    }
    else if (a == "--fibre-array")
      fibreArray = value();
    else if (a == "--max-active-stress" || a == "--c1" || a == "--c2" || a == "--bulk-modulus" ||
      a == "--damping")
    {
      const double v = ParseNumber(a, value());
      if (v < 0 || ((a == "--bulk-modulus") && v == 0))
        Fail(a + " must be " + (a == "--bulk-modulus" ? "> 0" : ">= 0"));
      if (a == "--max-active-stress")
        test->SetMaxActiveStress(v);
      else if (a == "--c1")
        test->SetMatrixC1(v);
      else if (a == "--c2")
        test->SetMatrixC2(v);
      else if (a == "--bulk-modulus")
        test->SetBulkModulus(v);
      else
        test->SetDamping(v);
    }
    else if (a == "--threads")
      threads = ParseInt(a, value());
    else if (a == "--quiet")
      quiet = true;
    else if (!a.empty() && a[0] == '-')
      Fail("unknown option '" + a + "' (see --help)");
    else if (input.empty())
      input = a;
    else
      Fail("more than one input: '" + input + "' and '" + a + "'");
  }
  if (input.empty())
    Fail("no input mesh (see --help)");
  if (output.empty())
    Fail("no output: give -o FRAMES.pvd");
  if (!EndsWith(output, ".pvd"))
    Fail("the output must be a .pvd collection, got '" + output + "'");
  if (!tablePath.empty() && !EndsWith(tablePath, ".csv"))
    Fail("--table must name a .csv file, got '" + tablePath + "'");
  if (scenario == "contraction")
    test->SetScenarioToContraction();
  else if (scenario == "compression")
    test->SetScenarioToCompression();
  else if (scenario == "twist")
    test->SetScenarioToTwist();
  else
    Fail("--scenario must be contraction, compression or twist, got '" + scenario + "'");
  if (!fibreArray.empty())
    test->SetFibreArrayName(fibreArray.c_str());
  if (test->GetMatrixC1() + test->GetMatrixC2() <= 0)
    Fail("--c1 + --c2 must be > 0");
  auto parentWritable = [](const std::string& file) {
    const auto cut = file.find_last_of('/');
    const std::string parent = cut == std::string::npos ? "." : (cut == 0 ? "/" : file.substr(0, cut));
    return access(parent.c_str(), W_OK) == 0;
  };
  if (!parentWritable(output))
    Fail("cannot write '" + output + "': its directory does not exist or is not writable");
  if (!tablePath.empty() && !parentWritable(tablePath))
    Fail("cannot write '" + tablePath + "': its directory does not exist or is not writable");
  crystalmesh::SetThreadCount(threads);
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();

  // ---- Read.
  struct stat st;
  if (stat(input.c_str(), &st) != 0)
    Fail("cannot read '" + input + "': no such file");
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  if (EndsWith(input, ".vtu"))
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(input.c_str());
    Watch w;
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Watch::Callback);
    cb->SetClientData(&w);
    reader->AddObserver(vtkCommand::ErrorEvent, cb);
    reader->Update();
    if (!w.Errors.empty() || reader->GetOutput()->GetNumberOfCells() == 0)
      Fail("cannot read a tet mesh from '" + input + "'" + (w.Errors.empty() ? "" : ": " + w.Errors));
    mesh = reader->GetOutput();
  }
  else if (EndsWith(input, ".vtk"))
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    if (!reader->GetOutput() || reader->GetOutput()->GetNumberOfCells() == 0)
      Fail("cannot read a tet mesh from '" + input + "'");
    mesh = reader->GetOutput();
  }
  else
    Fail("unknown input format '" + input + "': use a tetrahedral .vtu or .vtk");

  // ---- Simulate (once; then each frame is a time request on the cache).
  test->SetInputData(mesh);
  Watch watch;
  watch.Quiet = quiet;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&Watch::Callback);
  cb->SetClientData(&watch);
  test->AddObserver(vtkCommand::ProgressEvent, cb);
  test->AddObserver(vtkCommand::ErrorEvent, cb);
  test->AddObserver(vtkCommand::WarningEvent, cb);
  test->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
  test->UpdateInformation();
  test->UpdateTimeStep(0.0);
  if (!watch.Errors.empty() || test->GetOutput()->GetNumberOfCells() == 0)
    Fail(watch.Errors.empty() ? "the deformation test failed" : watch.Errors, 1);
  if (!quiet)
    std::cerr << (watch.Tty ? "\n" : "");
  // The other frames come from the cache: no more progress lines.
  test->RemoveObservers(vtkCommand::ProgressEvent);
  vtkTable* table = test->GetTable();
  const vtkIdType rows = table->GetNumberOfRows();

  // ---- Frames and the collection.
  std::string base = output.substr(0, output.size() - 4);
  const std::string dir = base + "_frames";
  const auto slash = dir.find_last_of('/');
  const std::string dirName = slash == std::string::npos ? dir : dir.substr(slash + 1);
  mkdir(dir.c_str(), 0777);
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  Watch writeWatch;
  vtkNew<vtkCallbackCommand> writeCb;
  writeCb->SetCallback(&Watch::Callback);
  writeCb->SetClientData(&writeWatch);
  writer->AddObserver(vtkCommand::ErrorEvent, writeCb);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
  for (vtkIdType f = 0; f < rows; ++f)
  {
    const double t = table->GetValueByName(f, "Time").ToDouble();
    test->UpdateTimeStep(t);
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%04lld.vtu", static_cast<long long>(f));
    writer->SetInputData(test->GetOutput());
    writer->SetFileName((dir + "/" + name).c_str());
    if (!writer->Write())
      Fail("cannot write '" + dir + "/" + name + "'" + (writeWatch.Errors.empty() ? "" : ": " + writeWatch.Errors), 1);
    pvd << "    <DataSet timestep=\"" << std::setprecision(17) << t << "\" group=\"\" part=\"0\" file=\""
        << dirName << "/" << name << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  std::ofstream out(output);
  out << pvd.str();
  if (!out)
    Fail("cannot write '" + output + "'", 1);

  // ---- Table.
  if (!tablePath.empty())
  {
    std::ofstream csv(tablePath);
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      csv << (c ? "," : "") << table->GetColumnName(c);
    csv << "\n" << std::setprecision(10);
    for (vtkIdType r = 0; r < rows; ++r)
    {
      for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
        csv << (c ? "," : "") << table->GetValue(r, c).ToDouble();
      csv << "\n";
    }
    if (!csv)
      Fail("cannot write '" + tablePath + "'", 1);
  }

  // ---- Summary.
  double worstChange = 0, inverted = 0;
  for (vtkIdType r = 0; r < rows; ++r)
  {
    worstChange = std::max(worstChange, table->GetValueByName(r, "RelativeMaxAspectChange").ToDouble());
    inverted = std::max(inverted, table->GetValueByName(r, "InvertedTets").ToDouble());
  }
  vtkFieldData* fd = test->GetOutput()->GetFieldData();
  if (!quiet)
  {
    std::cerr << "crystalmesh-deform: " << scenario << ", " << mesh->GetNumberOfCells() << " tets, "
              << rows << " frames, " << fd->GetArray("Steps")->GetTuple1(0) << " steps in "
              << fd->GetArray("SimulationSeconds")->GetTuple1(0) << " s; max aspect ratio change "
              << std::setprecision(3) << 100 * worstChange << "%, most inverted tets " << inverted
              << std::endl;
    std::cerr << "crystalmesh-deform: wrote " << output << (tablePath.empty() ? "" : " and " + tablePath)
              << std::endl;
  }
  return 0;
}
