// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetMeshWriter.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshWriterSupport.h"

#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
vtkTetMeshWriter::vtkTetMeshWriter() = default;

vtkTetMeshWriter::~vtkTetMeshWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkTetMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
void vtkTetMeshWriter::Fail(const std::string& message, unsigned long errorCode)
{
  vtkErrorMacro(<< message);
  this->SetErrorCode(errorCode);
  this->Succeeded = false;
}

//------------------------------------------------------------------------------
int vtkTetMeshWriter::Write()
{
  this->Succeeded = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  // Refuse before the pipeline runs: no point meshing for nothing.
  if (!this->FileName || !*this->FileName)
  {
    this->Fail(std::string("no file name: call SetFileName(\"mesh.") + this->DefaultExtension() +
        "\") before Write()",
      vtkErrorCode::NoFileNameError);
    return 0;
  }
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->Fail("no input: connect a tet mesh (a vtkUnstructuredGrid of VTK_TETRA cells, such "
               "as vtkCrystallineMesher's output) with SetInputConnection or SetInputData",
      vtkErrorCode::UnknownError);
    return 0;
  }
  this->Superclass::Write();
  return this->Succeeded ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkTetMeshWriter::WriteData()
{
  this->Succeeded = false;
  this->NumberOfBoundaryFaces = 0;
  this->NumberOfBoundaryNodes = 0;
  if (!this->FileName || !*this->FileName)
  {
    this->Fail("no file name: set FileName before writing", vtkErrorCode::NoFileNameError);
    return;
  }
  vtkDataObject* input = this->GetInput();
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (!grid)
  {
    this->Fail(std::string("the input is a ") + (input ? input->GetClassName() : "null object") +
        ", but the writer needs a vtkUnstructuredGrid of tetrahedra: mesh the shape with "
        "vtkCrystallineMesher first (or tetrahedralize a volume mesh with vtkDataSetTriangleFilter)",
      vtkErrorCode::FileFormatError);
    return;
  }
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  const vtkIdType numCells = grid->GetNumberOfCells();
  if (numPoints == 0 || numCells == 0)
  {
    std::ostringstream m;
    m << "the input mesh is empty (" << numPoints << " points, " << numCells
      << " cells): nothing to write; check that the filter before the writer succeeded";
    this->Fail(m.str(), vtkErrorCode::FileFormatError);
    return;
  }
  vtkIdType firstOther = -1, others = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      if (firstOther < 0)
      {
        firstOther = c;
      }
      ++others;
    }
  }
  if (others > 0)
  {
    std::ostringstream m;
    m << "cell " << firstOther << " is a "
      << vtkCellTypes::GetClassNameFromTypeId(grid->GetCellType(firstOther));
    if (others > 1)
    {
      m << " (and " << others - 1 << " more of the " << numCells << " cells are not tetrahedra)";
    }
    m << ": the writer takes VTK_TETRA cells only; tetrahedralize the mesh first (ParaView's "
         "Tetrahedralize, vtkDataSetTriangleFilter)";
    this->Fail(m.str(), vtkErrorCode::FileFormatError);
    return;
  }

  vtkTetMeshWriterMesh mesh;
  mesh.Points.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    grid->GetPoint(i, mesh.Points[i].data());
    const auto& p = mesh.Points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream m;
      m << "point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
        << p[2] << "): the mesh cannot be written";
      this->Fail(m.str(), vtkErrorCode::FileFormatError);
      return;
    }
  }
  mesh.Tets = crystalmesh::TetsOf(grid);
  this->UpdateProgress(0.2);
  std::string error;
  if (!crystalmesh::FindBoundaryFaces(mesh.Tets, mesh.Points, mesh.Boundary, error))
  {
    this->Fail(error, vtkErrorCode::FileFormatError);
    return;
  }
  mesh.OnBoundary = crystalmesh::BoundaryNodeFlags(numPoints, mesh.Boundary);
  for (const char b : mesh.OnBoundary)
  {
    mesh.NumberOfBoundaryNodes += b;
  }
  if (!this->ReadMaterials(grid, mesh, error))
  {
    this->Fail(error, vtkErrorCode::FileFormatError);
    return;
  }
  this->UpdateProgress(0.4);
  if (!this->WriteMesh(mesh, error))
  {
    this->Fail(error, vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->NumberOfBoundaryFaces = static_cast<vtkIdType>(mesh.Boundary.size());
  this->NumberOfBoundaryNodes = mesh.NumberOfBoundaryNodes;
  this->UpdateProgress(1.0);
  this->Succeeded = true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshWriter::ReadMaterials(vtkUnstructuredGrid* grid, vtkTetMeshWriterMesh& mesh, std::string& error)
{
  vtkDataArray* array = grid->GetCellData()->GetArray("Material");
  if (!array)
  {
    return true;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    error = "the cell array Material has " + std::to_string(array->GetNumberOfComponents()) +
      " components; it must hold one integer label per tet (as vtkCrystallineMesher writes it)";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  mesh.Materials.resize(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    const double v = array->GetComponent(c, 0);
    if (v != std::floor(v) || std::abs(v) > 2147483647.0)
    {
      std::ostringstream m;
      m << "tet " << c << " has Material " << v
        << ": the cell array Material must hold integer labels (as vtkCrystallineMesher writes it)";
      error = m.str();
      mesh.Materials.clear();
      return false;
    }
    mesh.Materials[c] = static_cast<int>(v);
  }
  mesh.Labels = mesh.Materials;
  std::sort(mesh.Labels.begin(), mesh.Labels.end());
  mesh.Labels.erase(std::unique(mesh.Labels.begin(), mesh.Labels.end()), mesh.Labels.end());
  mesh.Interfaces = crystalmesh::FindInterfaceFaces(mesh.Tets, mesh.Points, mesh.Materials, mesh.Across);
  for (std::size_t f = 0; f < mesh.Interfaces.size(); ++f)
  {
    mesh.Pairs.emplace_back(mesh.Materials[mesh.Interfaces[f].Tet], mesh.Across[f]);
  }
  std::sort(mesh.Pairs.begin(), mesh.Pairs.end());
  mesh.Pairs.erase(std::unique(mesh.Pairs.begin(), mesh.Pairs.end()), mesh.Pairs.end());
  return true;
}

//------------------------------------------------------------------------------
void vtkTetMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfBoundaryFaces: " << this->NumberOfBoundaryFaces << "\n";
  os << indent << "NumberOfBoundaryNodes: " << this->NumberOfBoundaryNodes << "\n";
}
