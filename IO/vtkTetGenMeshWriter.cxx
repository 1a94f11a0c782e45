// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetGenMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkTetGenMeshWriter);

namespace
{
constexpr int BoundaryMarker = 1;

// The stem the three files share: FileName without a .node/.ele/.face.
std::string Stem(const std::string& name)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* ext : { ".node", ".ele", ".face" })
  {
    const std::string e(ext);
    if (lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0)
    {
      return name.substr(0, name.size() - e.size());
    }
  }
  return name;
}
}

//------------------------------------------------------------------------------
bool vtkTetGenMeshWriter::WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error)
{
  const std::string stem = Stem(this->FileName);
  {
    crystalmesh::TextFile node;
    if (!node.Open(stem + ".node", error))
    {
      return false;
    }
    node << "# CrystalMesh: points, boundary marker " << BoundaryMarker
         << " on the boundary and 0 inside\n";
    node << static_cast<long long>(mesh.Points.size()) << " 3 0 1\n";
    for (std::size_t i = 0; i < mesh.Points.size(); ++i)
    {
      const auto& p = mesh.Points[i];
      node << static_cast<long long>(i + 1) << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << ' '
           << (mesh.OnBoundary[i] ? BoundaryMarker : 0) << '\n';
    }
    if (!node.Close(error))
    {
      return false;
    }
  }
  this->UpdateProgress(0.6);
  {
    crystalmesh::TextFile ele;
    if (!ele.Open(stem + ".ele", error))
    {
      return false;
    }
    ele << "# CrystalMesh: tetrahedra, corners in VTK order\n";
    ele << static_cast<long long>(mesh.Tets.size()) << " 4 0\n";
    for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    {
      const auto& c = mesh.Tets[t];
      ele << static_cast<long long>(t + 1) << ' ' << c[0] + 1 << ' ' << c[1] + 1 << ' '
          << c[2] + 1 << ' ' << c[3] + 1 << '\n';
    }
    if (!ele.Close(error))
    {
      return false;
    }
  }
  this->UpdateProgress(0.8);
  crystalmesh::TextFile face;
  if (!face.Open(stem + ".face", error))
  {
    return false;
  }
  face << "# CrystalMesh: boundary triangles, wound outward, boundary marker " << BoundaryMarker
       << "\n";
  face << static_cast<long long>(mesh.Boundary.size()) << " 1\n";
  for (std::size_t f = 0; f < mesh.Boundary.size(); ++f)
  {
    const auto& n = mesh.Boundary[f].Nodes;
    face << static_cast<long long>(f + 1) << ' ' << n[0] + 1 << ' ' << n[1] + 1 << ' '
         << n[2] + 1 << ' ' << BoundaryMarker << '\n';
  }
  return face.Close(error);
}

//------------------------------------------------------------------------------
void vtkTetGenMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Files: " << (this->FileName ? Stem(this->FileName) : std::string("(none)"))
     << ".node/.ele/.face; boundary marker " << BoundaryMarker << "\n";
}
