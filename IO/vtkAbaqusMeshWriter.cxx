// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAbaqusMeshWriter.h"

#include "vtkCrystalMeshWriterSupport.h"
#include "vtkObjectFactory.h"

#include <string>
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

// A label in a set name (names take no minus sign).
std::string Name(int label)
{
  return label < 0 ? "m" + std::to_string(-static_cast<long long>(label)) : std::to_string(label);
}

// The faces `faces[f]` for which keep(f) as *SURFACE NAME: one element set
// NAME_S1..S4 per C3D4 face number (faces are sorted by tet, so each set is
// sorted too); empty ones are left out.
template <typename Keep>
void WriteSurface(crystalmesh::TextFile& out, const std::string& name,
  const std::vector<crystalmesh::BoundaryFace>& faces, Keep keep)
{
  std::vector<long long> byFace[5];
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (keep(f))
    {
      byFace[FaceNumber[faces[f].Opposite]].push_back(static_cast<long long>(faces[f].Tet) + 1);
    }
  }
  for (int s = 1; s <= 4; ++s)
  {
    if (!byFace[s].empty())
    {
      out << "*ELSET, ELSET=" << name << "_S" << s << '\n';
      WriteIdList(out, byFace[s]);
    }
  }
  out << "*SURFACE, TYPE=ELEMENT, NAME=" << name << '\n';
  for (int s = 1; s <= 4; ++s)
  {
    if (!byFace[s].empty())
    {
      out << name << "_S" << s << ", S" << s << '\n';
    }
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
  if (mesh.HasMaterials())
  {
    out << "** Element sets Material_L hold the tets of each Material label L; surfaces\n";
    out << "** Interface_A_B the faces of material A's tets that touch material B.\n";
  }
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

  for (int label : mesh.Labels)
  {
    std::vector<long long> ids;
    for (long long t = 0; t < numTets; ++t)
    {
      if (mesh.Materials[t] == label)
      {
        ids.push_back(t + 1);
      }
    }
    out << "*ELSET, ELSET=Material_" << Name(label) << '\n';
    WriteIdList(out, ids);
  }
  WriteSurface(out, "Boundary", mesh.Boundary, [](std::size_t) { return true; });
  for (std::size_t k = 0; k < mesh.Pairs.size(); ++k)
  {
    WriteSurface(out, "Interface_" + Name(mesh.Pairs[k].first) + "_" + Name(mesh.Pairs[k].second),
      mesh.Interfaces, [&mesh, k](std::size_t f) { return mesh.PairOf(f) == static_cast<int>(k); });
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
