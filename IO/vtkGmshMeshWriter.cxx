// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGmshMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkGmshMeshWriter);

namespace
{
constexpr int VolumeTag = 1;   // physical group "volume", dimension 3 (one material)
constexpr int BoundaryTag = 2; // physical group "boundary", dimension 2 (one material)

// An entity of the file and its physical group.
struct Entity
{
  std::string Name;
  int Physical = 0;
  std::vector<vtkIdType> Elements; // tets (volumes) or faces (surfaces: indices into Faces)
  std::vector<int> Bounding;       // a volume's surfaces (entity tags)
};

// An entity's tag and the bounds of its flagged points (minX minY minZ maxX
// maxY maxZ), as $Entities lists them.
void EntityHead(crystalmesh::TextFile& out, long long tag, const vtkTetMeshWriterMesh& mesh,
  const std::vector<char>& use)
{
  double b[6] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN,
    VTK_DOUBLE_MIN };
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (!use[i])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::min(b[k], mesh.Points[i][k]);
      b[k + 3] = std::max(b[k + 3], mesh.Points[i][k]);
    }
  }
  out << tag;
  for (double v : b)
  {
    out << ' ' << v;
  }
}
}

//------------------------------------------------------------------------------
bool vtkGmshMeshWriter::WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error)
{
  crystalmesh::TextFile out;
  if (!out.Open(this->FileName, error))
  {
    return false;
  }
  const long long numPoints = static_cast<long long>(mesh.Points.size());
  const long long numTets = static_cast<long long>(mesh.Tets.size());

  // The faces: the boundary, then the interfaces.
  std::vector<const crystalmesh::BoundaryFace*> faces;
  for (const auto& f : mesh.Boundary)
  {
    faces.push_back(&f);
  }
  for (const auto& f : mesh.Interfaces)
  {
    faces.push_back(&f);
  }
  const long long numFaces = static_cast<long long>(faces.size());

  // The entities: one volume and one surface, or a volume per material and
  // a surface per material's boundary and per interface.
  std::vector<Entity> volumes, surfaces;
  if (!mesh.HasMaterials())
  {
    volumes.push_back({ "volume", VolumeTag, {}, { 1 } });
    surfaces.push_back({ "boundary", BoundaryTag, {}, {} });
    for (vtkIdType t = 0; t < numTets; ++t)
    {
      volumes[0].Elements.push_back(t);
    }
    for (vtkIdType f = 0; f < numFaces; ++f)
    {
      surfaces[0].Elements.push_back(f);
    }
  }
  else
  {
    const int m = static_cast<int>(mesh.Labels.size());
    for (int k = 0; k < m; ++k)
    {
      volumes.push_back({ "material_" + std::to_string(mesh.Labels[k]), k + 1, {}, {} });
    }
    for (vtkIdType t = 0; t < numTets; ++t)
    {
      volumes[mesh.RankOf(mesh.Materials[t])].Elements.push_back(t);
    }
    std::vector<int> boundaryOf(m, -1); // material rank -> its boundary surface
    for (std::size_t f = 0; f < mesh.Boundary.size(); ++f)
    {
      const int k = mesh.RankOf(mesh.Materials[mesh.Boundary[f].Tet]);
      if (boundaryOf[k] < 0)
      {
        boundaryOf[k] = -2; // seen; numbered below in label order
      }
    }
    for (int k = 0; k < m; ++k)
    {
      if (boundaryOf[k] == -2)
      {
        boundaryOf[k] = static_cast<int>(surfaces.size());
        surfaces.push_back({ "boundary_" + std::to_string(mesh.Labels[k]), 0, {}, {} });
        volumes[k].Bounding.push_back(static_cast<int>(surfaces.size()));
      }
    }
    for (std::size_t f = 0; f < mesh.Boundary.size(); ++f)
    {
      surfaces[boundaryOf[mesh.RankOf(mesh.Materials[mesh.Boundary[f].Tet])]].Elements.push_back(
        static_cast<vtkIdType>(f));
    }
    const int firstInterface = static_cast<int>(surfaces.size());
    for (const auto& pair : mesh.Pairs)
    {
      surfaces.push_back(
        { "interface_" + std::to_string(pair.first) + "_" + std::to_string(pair.second), 0, {}, {} });
      volumes[mesh.RankOf(pair.first)].Bounding.push_back(static_cast<int>(surfaces.size()));
      volumes[mesh.RankOf(pair.second)].Bounding.push_back(static_cast<int>(surfaces.size()));
    }
    for (std::size_t f = 0; f < mesh.Interfaces.size(); ++f)
    {
      surfaces[firstInterface + mesh.PairOf(f)].Elements.push_back(
        static_cast<vtkIdType>(mesh.Boundary.size() + f));
    }
    for (std::size_t k = 0; k < surfaces.size(); ++k)
    {
      surfaces[k].Physical = m + 1 + static_cast<int>(k);
    }
  }

  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << static_cast<long long>(surfaces.size() + volumes.size()) << '\n';
  for (const auto& e : surfaces)
  {
    out << 2 << ' ' << e.Physical << " \"" << e.Name << "\"\n";
  }
  for (const auto& e : volumes)
  {
    out << 3 << ' ' << e.Physical << " \"" << e.Name << "\"\n";
  }
  out << "$EndPhysicalNames\n";

  // Where each node is classified: (dimension, entity tag).
  std::vector<std::pair<int, int>> home(mesh.Points.size(), { 3, 1 });
  std::vector<char> placed(mesh.Points.size(), 0);
  for (std::size_t k = 0; k < surfaces.size(); ++k)
  {
    for (vtkIdType f : surfaces[k].Elements)
    {
      if (static_cast<std::size_t>(f) >= mesh.Boundary.size())
      {
        continue; // interface nodes stay on a volume
      }
      for (vtkIdType v : faces[f]->Nodes)
      {
        if (!placed[v])
        {
          placed[v] = 1;
          home[v] = { 2, static_cast<int>(k + 1) };
        }
      }
    }
  }
  for (std::size_t k = 0; k < volumes.size(); ++k)
  {
    for (vtkIdType t : volumes[k].Elements)
    {
      for (vtkIdType v : mesh.Tets[t])
      {
        if (!placed[v])
        {
          placed[v] = 1;
          home[v] = { 3, static_cast<int>(k + 1) };
        }
      }
    }
  }

  out << "$Entities\n0 0 " << static_cast<long long>(surfaces.size()) << ' '
      << static_cast<long long>(volumes.size()) << '\n';
  for (std::size_t k = 0; k < surfaces.size(); ++k)
  {
    std::vector<char> use(mesh.Points.size(), 0);
    for (vtkIdType f : surfaces[k].Elements)
    {
      for (vtkIdType v : faces[f]->Nodes)
      {
        use[v] = 1;
      }
    }
    EntityHead(out, static_cast<long long>(k + 1), mesh, use);
    out << " 1 " << surfaces[k].Physical << " 0\n";
  }
  for (std::size_t k = 0; k < volumes.size(); ++k)
  {
    // One material's volume spans every point (unused ones too).
    std::vector<char> use(mesh.Points.size(), mesh.HasMaterials() ? 0 : 1);
    for (vtkIdType t : volumes[k].Elements)
    {
      for (vtkIdType v : mesh.Tets[t])
      {
        use[v] = 1;
      }
    }
    EntityHead(out, static_cast<long long>(k + 1), mesh, use);
    out << " 1 " << volumes[k].Physical << ' ' << static_cast<long long>(volumes[k].Bounding.size());
    for (int tag : volumes[k].Bounding)
    {
      out << ' ' << tag;
    }
    out << '\n';
  }
  out << "$EndEntities\n";

  // One node block per entity, surfaces first; tags are point ids + 1.
  std::vector<std::pair<int, int>> blocks;
  for (std::size_t k = 0; k < surfaces.size(); ++k)
  {
    blocks.emplace_back(2, static_cast<int>(k + 1));
  }
  for (std::size_t k = 0; k < volumes.size(); ++k)
  {
    blocks.emplace_back(3, static_cast<int>(k + 1));
  }
  out << "$Nodes\n" << static_cast<long long>(blocks.size()) << ' ' << numPoints << ' ' << 1 << ' '
      << numPoints << '\n';
  for (const auto& block : blocks)
  {
    long long count = 0;
    for (long long i = 0; i < numPoints; ++i)
    {
      count += home[i] == block ? 1 : 0;
    }
    out << block.first << ' ' << block.second << " 0 " << count << '\n';
    for (long long i = 0; i < numPoints; ++i)
    {
      if (home[i] == block)
      {
        out << i + 1 << '\n';
      }
    }
    for (long long i = 0; i < numPoints; ++i)
    {
      if (home[i] == block)
      {
        const auto& p = mesh.Points[i];
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      }
    }
  }
  out << "$EndNodes\n";
  this->UpdateProgress(0.6);

  // Tets (type 4) tagged with their cell id + 1, block by volume; then the
  // triangles (type 2), block by surface, tagged T+1.. in file order.
  out << "$Elements\n" << static_cast<long long>(blocks.size()) << ' ' << numTets + numFaces << ' '
      << 1 << ' ' << numTets + numFaces << '\n';
  for (std::size_t k = 0; k < volumes.size(); ++k)
  {
    out << "3 " << static_cast<long long>(k + 1) << " 4 "
        << static_cast<long long>(volumes[k].Elements.size()) << '\n';
    for (vtkIdType t : volumes[k].Elements)
    {
      const auto& tet = mesh.Tets[t];
      out << static_cast<long long>(t) + 1 << ' ' << tet[0] + 1 << ' ' << tet[1] + 1 << ' '
          << tet[2] + 1 << ' ' << tet[3] + 1 << '\n';
    }
  }
  long long tag = numTets;
  for (std::size_t k = 0; k < surfaces.size(); ++k)
  {
    out << "2 " << static_cast<long long>(k + 1) << " 2 "
        << static_cast<long long>(surfaces[k].Elements.size()) << '\n';
    for (vtkIdType f : surfaces[k].Elements)
    {
      const auto& n = faces[f]->Nodes;
      out << ++tag << ' ' << n[0] + 1 << ' ' << n[1] + 1 << ' ' << n[2] + 1 << '\n';
    }
  }
  out << "$EndElements\n";
  return out.Close(error);
}

//------------------------------------------------------------------------------
void vtkGmshMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: Gmsh 4.1 ASCII, physical groups volume (3, " << VolumeTag
     << ") and boundary (2, " << BoundaryTag << ")\n";
}
