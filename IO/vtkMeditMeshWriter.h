// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeditMeshWriter
 * @brief   Write a tet mesh as a Medit / Gamma mesh file, ASCII (.mesh).
 *
 * MeshVersionFormatted 2 (double precision), Dimension 3, then Vertices,
 * Triangles, Tetrahedra and End. Every entity carries a reference number:
 * tetrahedra 1 (the domain), triangles 1 (the boundary: the triangles that
 * belong to exactly one tet, wound outward), vertices 1 on the boundary and
 * 0 inside. Indices are the VTK ids plus one.
 *
 * With several materials, each tetrahedron's reference is its Material
 * label, and the triangles between two materials follow the boundary's,
 * with reference 2 + the interface's rank (the pairs of labels in
 * ascending order; a comment line lists them).
 */
#ifndef vtkMeditMeshWriter_h
#define vtkMeditMeshWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkTetMeshWriter.h"

class CRYSTALMESHIO_EXPORT vtkMeditMeshWriter : public vtkTetMeshWriter
{
public:
  static vtkMeditMeshWriter* New();
  vtkTypeMacro(vtkMeditMeshWriter, vtkTetMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkMeditMeshWriter() = default;
  ~vtkMeditMeshWriter() override = default;
  bool WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error) override;
  const char* DefaultExtension() const override { return "mesh"; }

private:
  vtkMeditMeshWriter(const vtkMeditMeshWriter&) = delete;
  void operator=(const vtkMeditMeshWriter&) = delete;
};

#endif
