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
constexpr int FirstInterfaceMarker = 2; // the first interface's triangles (several materials)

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
    ele << "# CrystalMesh: tetrahedra, corners in VTK order"
        << (mesh.HasMaterials() ? ", region attribute: the Material label" : "") << "\n";
    ele << static_cast<long long>(mesh.Tets.size()) << " 4 " << (mesh.HasMaterials() ? 1 : 0) << "\n";
    for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    {
      const auto& c = mesh.Tets[t];
      ele << static_cast<long long>(t + 1) << ' ' << c[0] + 1 << ' ' << c[1] + 1 << ' '
          << c[2] + 1 << ' ' << c[3] + 1;
      if (mesh.HasMaterials())
      {
        ele << ' ' << mesh.Materials[t];
      }
      ele << '\n';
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
  face << "# CrystalMesh: boundary triangles, wound outward, boundary marker " << BoundaryMarker;
  for (std::size_t k = 0; k < mesh.Pairs.size(); ++k)
  {
    face << "; marker " << static_cast<int>(FirstInterfaceMarker + k) << ": between materials "
         << mesh.Pairs[k].first << " and " << mesh.Pairs[k].second;
  }
  face << "\n";
  const std::size_t faces = mesh.Boundary.size() + mesh.Interfaces.size();
  face << static_cast<long long>(faces) << " 1\n";
  for (std::size_t f = 0; f < faces; ++f)
  {
    const bool outer = f < mesh.Boundary.size();
    const auto& n = outer ? mesh.Boundary[f].Nodes : mesh.Interfaces[f - mesh.Boundary.size()].Nodes;
    face << static_cast<long long>(f + 1) << ' ' << n[0] + 1 << ' ' << n[1] + 1 << ' '
         << n[2] + 1 << ' '
         << (outer ? BoundaryMarker : FirstInterfaceMarker + mesh.PairOf(f - mesh.Boundary.size()))
         << '\n';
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
