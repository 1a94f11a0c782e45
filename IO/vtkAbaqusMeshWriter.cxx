// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAbaqusMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkAbaqusMeshWriter);

namespace
{
// Abaqus C3D4 faces: S1 = 1-2-3, S2 = 1-4-2, S3 = 2-4-3, S4 = 3-4-1, so the
// face without local node k (0-based) is S[FaceNumber[k]].
constexpr int FaceNumber[4] = { 3, 4, 2, 1 };

// Abaqus takes at most 16 entries on a data line of a set.
void WriteIdList(crystalmesh::TextFile& out, const std::vector<long long>& ids)
{
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    out << ids[i] << (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
  }
}
}

//------------------------------------------------------------------------------
bool vtkAbaqusMeshWriter::WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error)
{
  crystalmesh::TextFile out;
  if (!out.Open(this->FileName, error))
  {
    return false;
  }
  const long long numPoints = static_cast<long long>(mesh.Points.size());
  const long long numTets = static_cast<long long>(mesh.Tets.size());
  out << "*HEADING\n";
  out << "CrystalMesh tetrahedral mesh: " << numPoints << " nodes; " << numTets << " C3D4 elements; "
      << static_cast<long long>(mesh.Boundary.size()) << " boundary faces\n";
  out << "** Element set Volume holds every tet; node set BoundaryNodes the boundary's nodes;\n";
  out << "** surface Boundary the boundary faces (outward), by C3D4 face number.\n";
  out << "** No material or section: *INCLUDE this file in a model, or add them.\n";
  out << "*NODE, NSET=AllNodes\n";
  for (long long i = 0; i < numPoints; ++i)
  {
    const auto& p = mesh.Points[i];
    out << i + 1 << ", " << p[0] << ", " << p[1] << ", " << p[2] << '\n';
  }
  this->UpdateProgress(0.6);
  out << "*ELEMENT, TYPE=C3D4, ELSET=Volume\n";
  for (long long t = 0; t < numTets; ++t)
  {
    const auto& c = mesh.Tets[t];
    out << t + 1 << ", " << c[0] + 1 << ", " << c[1] + 1 << ", " << c[2] + 1 << ", " << c[3] + 1
        << '\n';
  }

  std::vector<long long> nodes;
  for (long long i = 0; i < numPoints; ++i)
  {
    if (mesh.OnBoundary[i])
    {
      nodes.push_back(i + 1);
    }
  }
  out << "*NSET, NSET=BoundaryNodes\n";
  WriteIdList(out, nodes);

  // One element set per face number (Boundary is sorted by tet, so each set
  // is sorted too); empty ones are left out.
  std::vector<long long> byFace[5];
  for (const auto& f : mesh.Boundary)
  {
    byFace[FaceNumber[f.Opposite]].push_back(static_cast<long long>(f.Tet) + 1);
  }
  for (int s = 1; s <= 4; ++s)
  {
    if (!byFace[s].empty())
    {
      out << "*ELSET, ELSET=Boundary_S" << s << '\n';
      WriteIdList(out, byFace[s]);
    }
  }
  out << "*SURFACE, TYPE=ELEMENT, NAME=Boundary\n";
  for (int s = 1; s <= 4; ++s)
  {
    if (!byFace[s].empty())
    {
      out << "Boundary_S" << s << ", S" << s << '\n';
    }
  }
  return out.Close(error);
}

//------------------------------------------------------------------------------
void vtkAbaqusMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Format: Abaqus input, C3D4; ELSET Volume, NSET BoundaryNodes, SURFACE Boundary\n";
}
