#include "vtkOpenVDBReader.h"

#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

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

namespace
{
// The chosen float grid (only its metadata when `metadataOnly` and the file
// records its bounding box) and the output's box; null after an error.
openvdb::GridBase::Ptr ReadGrid(
  vtkOpenVDBReader* self, bool metadataOnly, crystalmesh::DistanceBox& box)
{
  const char* fileName = self->GetFileName();
  const char* gridName = self->GetGridName();
  if (!fileName || !*fileName)
  {
    vtkErrorWithObjectMacro(self, "no FileName: set the .vdb file to read");
    return nullptr;
  }
  openvdb::initialize();
  openvdb::GridBase::Ptr grid;
  try
  {
    openvdb::io::File file(fileName);
    file.open(false);
    openvdb::GridPtrVecPtr grids = file.readAllGridMetadata();
    std::string names, chosen;
    for (const auto& g : *grids)
    {
      names += (names.empty() ? "" : ", ") + g->getName() + " (" + g->valueType() + ")";
      if (chosen.empty() && g->isType<openvdb::FloatGrid>() &&
        (!gridName || !*gridName || g->getName() == gridName))
      {
        chosen = g->getName();
        grid = g;
      }
    }
    if (!grid)
    {
      vtkErrorWithObjectMacro(self, "'" << fileName << "' has no float grid"
                        << (gridName && *gridName ? std::string(" named ") + gridName : "")
                        << "; its grids are: " << (names.empty() ? "(none)" : names));
      return nullptr;
    }
    // Without the bounding-box metadata the tree is needed to find the box.
    if (!metadataOnly || !grid->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN))
    {
      grid = file.readGrid(chosen);
    }
    file.close();
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "cannot read '" << fileName << "' as an OpenVDB file: " << e.what());
    return nullptr;
  }

  const openvdb::Vec3d voxel = grid->voxelSize();
  if (!grid->transform().isLinear() || std::abs(voxel[0] - voxel[1]) > 1e-9 * voxel[0] ||
    std::abs(voxel[0] - voxel[2]) > 1e-9 * voxel[0])
  {
    vtkErrorWithObjectMacro(self, "grid '" << grid->getName() << "' has a non-uniform or non-linear transform; "
                           << "resample it to cubic voxels first");
    return nullptr;
  }
  openvdb::CoordBBox active;
  auto bboxMin = grid->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
  auto bboxMax = grid->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
  if (bboxMin && bboxMax)
  {
    active = openvdb::CoordBBox(openvdb::Coord(bboxMin->value()), openvdb::Coord(bboxMax->value()));
  }
  else
  {
    active = grid->evalActiveVoxelBoundingBox();
  }
  if (active.empty())
  {
    vtkErrorWithObjectMacro(self, "grid '" << grid->getName() << "' has no active voxels: nothing to read");
    return nullptr;
  }
  // The band's world bounds; the box is those plus Padding voxels.
  const openvdb::Vec3d lo = grid->indexToWorld(active.min().asVec3d());
  const openvdb::Vec3d hi = grid->indexToWorld(active.max().asVec3d());
  const double bounds[6] = { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] };
  std::string error;
  if (!crystalmesh::MakeDistanceBox(bounds, voxel[0], 0, self->GetPadding(), 0, box, error))
  {
    vtkErrorWithObjectMacro(self, << error);
    return nullptr;
  }
  return grid;
}
}

//------------------------------------------------------------------------------
int vtkOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  crystalmesh::DistanceBox box;
  if (!ReadGrid(this, true, box))
  {
    vtkImageData::GetData(outputVector)->Initialize(); // no stale image after an error
    return 0;
  }
  crystalmesh::PublishBox(outputVector->GetInformationObject(0), box);
  return 1;
}

//------------------------------------------------------------------------------
int vtkOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  crystalmesh::DistanceBox box;
  openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(ReadGrid(this, false, box));
  if (!grid)
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  if (grid->getGridClass() != openvdb::GRID_LEVEL_SET)
  {
    vtkWarningMacro("grid '" << grid->getName() << "' is not marked as a level set; its zero "
                             << "isosurface is taken as the shape all the same");
  }

  // The zero isosurface, in world coordinates.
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
  mesh.Points.reserve(points.size());
  for (const auto& p : points)
  {
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  for (const auto& t : triangles)
  {
    mesh.Triangles.push_back({ t[0], t[1], t[2] });
  }
  for (const auto& q : quads)
  {
    mesh.Quads.push_back({ q[0], q[1], q[2], q[3] });
  }
  std::string error;
  if (!crystalmesh::MeshToDistanceImage(mesh, box, this->OutputArrayName, output,
        crystalmesh::AlgorithmProgress(this, 0.1, 1), error))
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
