// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeditMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <string>

vtkStandardNewMacro(vtkMeditMeshWriter);

namespace
{
constexpr int DomainRef = 1;   // every tetrahedron
constexpr int BoundaryRef = 1; // every boundary triangle and boundary vertex
constexpr int FirstInterfaceRef = 2; // the triangles of the first interface (several materials)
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
  out << "# CrystalMesh: tetrahedra ref " << (mesh.HasMaterials() ? "their Material label" : std::to_string(DomainRef))
      << ", boundary triangles ref " << BoundaryRef << " (outward), vertices ref " << BoundaryRef
      << " on the boundary and 0 inside\n";
  for (std::size_t k = 0; k < mesh.Pairs.size(); ++k)
  {
    out << "# CrystalMesh: triangles ref " << static_cast<int>(FirstInterfaceRef + k)
        << " between materials " << mesh.Pairs[k].first << " and " << mesh.Pairs[k].second
        << " (wound out of " << mesh.Pairs[k].first << ")\n";
  }
  out << "Vertices\n" << static_cast<long long>(mesh.Points.size()) << '\n';
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    const auto& p = mesh.Points[i];
    out << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << (mesh.OnBoundary[i] ? BoundaryRef : 0)
        << '\n';
  }
  this->UpdateProgress(0.6);
  out << "Triangles\n" << static_cast<long long>(mesh.Boundary.size() + mesh.Interfaces.size()) << '\n';
  for (const auto& f : mesh.Boundary)
  {
    out << f.Nodes[0] + 1 << ' ' << f.Nodes[1] + 1 << ' ' << f.Nodes[2] + 1 << ' ' << BoundaryRef
        << '\n';
  }
  for (std::size_t k = 0; k < mesh.Interfaces.size(); ++k)
  {
    const auto& n = mesh.Interfaces[k].Nodes;
    out << n[0] + 1 << ' ' << n[1] + 1 << ' ' << n[2] + 1 << ' ' << FirstInterfaceRef + mesh.PairOf(k)
        << '\n';
  }
  out << "Tetrahedra\n" << static_cast<long long>(mesh.Tets.size()) << '\n';
  for (std::size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    const auto& t = mesh.Tets[c];
    out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1 << ' '
        << (mesh.HasMaterials() ? mesh.Materials[c] : DomainRef) << '\n';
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
