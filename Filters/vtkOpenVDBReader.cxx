#include "vtkOpenVDBReader.h"

#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>

vtkStandardNewMacro(vtkOpenVDBReader);

vtkOpenVDBReader::vtkOpenVDBReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetOutputArrayName("SignedDistance");
}

vtkOpenVDBReader::~vtkOpenVDBReader()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkOpenVDBReader::CanReadFile(const char* fileName)
{
  openvdb::initialize();
  try
  {
    openvdb::io::File file(fileName ? fileName : "");
    file.open(false);
    file.close();
    return 1;
  }
  catch (const std::exception&)
  {
    return 0;
  }
}

//------------------------------------------------------------------------------
int vtkOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The box follows the grid's band, known once the file is read.
  outputVector->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName: set the .vdb file to read");
    return 0;
  }
  openvdb::initialize();
  openvdb::FloatGrid::Ptr grid;
  try
  {
    openvdb::io::File file(this->FileName);
    file.open(false);
    openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    std::string names;
    for (const auto& g : *grids)
    {
      names += (names.empty() ? "" : ", ") + g->getName() + " (" + g->valueType() + ")";
      auto fg = openvdb::gridPtrCast<openvdb::FloatGrid>(g);
      if (fg && !grid && (!this->GridName || !*this->GridName || g->getName() == this->GridName))
      {
        grid = fg;
      }
    }
    if (!grid)
    {
      vtkErrorMacro("'" << this->FileName << "' has no float grid"
                        << (this->GridName && *this->GridName ? std::string(" named ") + this->GridName : "")
                        << "; its grids are: " << (names.empty() ? "(none)" : names));
      return 0;
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot read '" << this->FileName << "' as an OpenVDB file: " << e.what());
    return 0;
  }
  this->UpdateProgress(0.1);

  const openvdb::Vec3d voxel = grid->voxelSize();
  if (!grid->transform().isLinear() || std::abs(voxel[0] - voxel[1]) > 1e-9 * voxel[0] ||
    std::abs(voxel[0] - voxel[2]) > 1e-9 * voxel[0])
  {
    vtkErrorMacro("grid '" << grid->getName() << "' has a non-uniform or non-linear transform; "
                           << "resample it to cubic voxels first");
    return 0;
  }
  if (grid->getGridClass() != openvdb::GRID_LEVEL_SET)
  {
    vtkWarningMacro("grid '" << grid->getName() << "' is not marked as a level set; its zero "
                             << "isosurface is taken as the shape all the same");
  }

  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  try
  {
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0, false);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("OpenVDB could not extract the zero isosurface: " << e.what());
    return 0;
  }
  if (points.empty())
  {
    vtkErrorMacro("grid '" << grid->getName() << "' has no zero crossing (no surface); a level "
                           << "set must be negative inside and positive outside");
    return 0;
  }

  crystalmesh::DistanceMesh mesh;
  double bounds[6] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN,
    VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  mesh.Points.reserve(points.size());
  for (const auto& p : points)
  {
    mesh.Points.push_back({ p[0], p[1], p[2] });
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], static_cast<double>(p[a]));
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], static_cast<double>(p[a]));
    }
  }
  for (const auto& t : triangles)
  {
    mesh.Triangles.push_back({ t[0], t[1], t[2] });
  }
  for (const auto& q : quads)
  {
    mesh.Quads.push_back({ q[0], q[1], q[2], q[3] });
  }
  crystalmesh::DistanceBox box = crystalmesh::MakeDistanceBox(bounds, voxel[0], 0, this->Padding);
  std::string error;
  auto progress = [this](double f) {
    if (f >= 0)
    {
      this->UpdateProgress(0.1 + 0.9 * f);
    }
    return this->GetAbortExecute() != 0;
  };
  if (!crystalmesh::MeshToDistanceImage(mesh, box, this->OutputArrayName, output, progress, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(first float grid)") << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
}
