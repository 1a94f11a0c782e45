// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGmshMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkGmshMeshWriter);

namespace
{
constexpr int VolumeTag = 1;   // physical group "volume", dimension 3
constexpr int BoundaryTag = 2; // physical group "boundary", dimension 2

// minX minY minZ maxX maxY maxZ, as $Entities lists them.
void Bounds(const vtkTetMeshWriterMesh& mesh, bool boundaryOnly, double b[6])
{
  b[0] = b[1] = b[2] = VTK_DOUBLE_MAX;
  b[3] = b[4] = b[5] = VTK_DOUBLE_MIN;
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (boundaryOnly && !mesh.OnBoundary[i])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::min(b[k], mesh.Points[i][k]);
      b[k + 3] = std::max(b[k + 3], mesh.Points[i][k]);
    }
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
  const long long numFaces = static_cast<long long>(mesh.Boundary.size());
  const long long numBoundaryNodes = mesh.NumberOfBoundaryNodes;

  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n2\n";
  out << 2 << ' ' << BoundaryTag << " \"boundary\"\n";
  out << 3 << ' ' << VolumeTag << " \"volume\"\n";
  out << "$EndPhysicalNames\n";

  // One surface (tag 1, the boundary) bounding one volume (tag 1).
  double surface[6], volume[6];
  Bounds(mesh, true, surface);
  Bounds(mesh, false, volume);
  out << "$Entities\n0 0 1 1\n";
  out << 1;
  for (double v : surface)
  {
    out << ' ' << v;
  }
  out << " 1 " << BoundaryTag << " 0\n";
  out << 1;
  for (double v : volume)
  {
    out << ' ' << v;
  }
  out << " 1 " << VolumeTag << " 1 1\n";
  out << "$EndEntities\n";

  // Boundary nodes on the surface entity, the others on the volume; tags are
  // point ids + 1 in both blocks.
  out << "$Nodes\n" << 2 << ' ' << numPoints << ' ' << 1 << ' ' << numPoints << '\n';
  for (const bool onBoundary : { true, false })
  {
    out << (onBoundary ? 2 : 3) << " 1 0 "
        << (onBoundary ? numBoundaryNodes : numPoints - numBoundaryNodes) << '\n';
    for (long long i = 0; i < numPoints; ++i)
    {
      if (static_cast<bool>(mesh.OnBoundary[i]) == onBoundary)
      {
        out << i + 1 << '\n';
      }
    }
    for (long long i = 0; i < numPoints; ++i)
    {
      if (static_cast<bool>(mesh.OnBoundary[i]) == onBoundary)
      {
        const auto& p = mesh.Points[i];
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      }
    }
  }
  out << "$EndNodes\n";
  this->UpdateProgress(0.6);

  // Tets (type 4) tagged 1..T on the volume, boundary triangles (type 2)
  // tagged T+1..T+F on the surface.
  out << "$Elements\n"
      << 2 << ' ' << numTets + numFaces << ' ' << 1 << ' ' << numTets + numFaces << '\n';
  out << "3 1 4 " << numTets << '\n';
  for (long long t = 0; t < numTets; ++t)
  {
    const auto& tet = mesh.Tets[t];
    out << t + 1 << ' ' << tet[0] + 1 << ' ' << tet[1] + 1 << ' ' << tet[2] + 1 << ' '
        << tet[3] + 1 << '\n';
  }
  out << "2 1 2 " << numFaces << '\n';
  for (long long f = 0; f < numFaces; ++f)
  {
    const auto& n = mesh.Boundary[f].Nodes;
    out << numTets + f + 1 << ' ' << n[0] + 1 << ' ' << n[1] + 1 << ' ' << n[2] + 1 << '\n';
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
