// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeditMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMeditMeshWriter);

namespace
{
constexpr int DomainRef = 1;   // every tetrahedron
constexpr int BoundaryRef = 1; // every boundary triangle and boundary vertex
}

//------------------------------------------------------------------------------
bool vtkMeditMeshWriter::WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error)
{
  crystalmesh::TextFile out;
  if (!out.Open(this->FileName, error))
  {
    return false;
  }
  out << "MeshVersionFormatted 2\nDimension 3\n";
  out << "# CrystalMesh: tetrahedra ref " << DomainRef << ", boundary triangles ref "
      << BoundaryRef << " (outward), vertices ref " << BoundaryRef
      << " on the boundary and 0 inside\n";
  out << "Vertices\n" << static_cast<long long>(mesh.Points.size()) << '\n';
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    const auto& p = mesh.Points[i];
    out << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << (mesh.OnBoundary[i] ? BoundaryRef : 0)
        << '\n';
  }
  this->UpdateProgress(0.6);
  out << "Triangles\n" << static_cast<long long>(mesh.Boundary.size()) << '\n';
  for (const auto& f : mesh.Boundary)
  {
    out << f.Nodes[0] + 1 << ' ' << f.Nodes[1] + 1 << ' ' << f.Nodes[2] + 1 << ' ' << BoundaryRef
        << '\n';
  }
  out << "Tetrahedra\n" << static_cast<long long>(mesh.Tets.size()) << '\n';
  for (const auto& t : mesh.Tets)
  {
    out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1 << ' ' << DomainRef
        << '\n';
  }
  out << "End\n";
  return out.Close(error);
}

//------------------------------------------------------------------------------
void vtkMeditMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: Medit ASCII, MeshVersionFormatted 2; tetrahedra ref " << DomainRef
     << ", boundary triangles ref " << BoundaryRef << "\n";
}
