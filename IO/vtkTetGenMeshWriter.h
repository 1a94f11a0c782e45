// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTetGenMeshWriter
 * @brief   Write a tet mesh as TetGen files: .node, .ele and .face.
 *
 * FileName names the .node file (a trailing .node, .ele or .face is replaced;
 * without one, it is the stem): the .ele and .face files go beside it with the
 * same stem. .node lists the points (first index 1) with one boundary marker,
 * 1 on the boundary and 0 inside; .ele the tets (4 nodes, no attribute), in
 * VTK's corner order; .face the boundary triangles (the faces that belong to
 * exactly one tet, wound outward) with boundary marker 1.
 *
 * With several materials, .ele gives each tet one attribute, its Material
 * label (TetGen's region attribute), and .face follows the boundary with the
 * triangles between two materials, marker 2 + the interface's rank (the
 * pairs of labels in ascending order; the comment line lists them).
 */
#ifndef vtkTetGenMeshWriter_h
#define vtkTetGenMeshWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkTetMeshWriter.h"

class CRYSTALMESHIO_EXPORT vtkTetGenMeshWriter : public vtkTetMeshWriter
{
public:
  static vtkTetGenMeshWriter* New();
  vtkTypeMacro(vtkTetGenMeshWriter, vtkTetMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkTetGenMeshWriter() = default;
  ~vtkTetGenMeshWriter() override = default;
  bool WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error) override;
  const char* DefaultExtension() const override { return "node"; }

private:
  vtkTetGenMeshWriter(const vtkTetGenMeshWriter&) = delete;
  void operator=(const vtkTetGenMeshWriter&) = delete;
};

#endif
