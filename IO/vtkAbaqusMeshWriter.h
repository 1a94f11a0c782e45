// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAbaqusMeshWriter
 * @brief   Write a tet mesh as an Abaqus input file (.inp).
 *
 * *NODE (ids from 1), *ELEMENT TYPE=C3D4 in element set Volume (ids from 1,
 * VTK's corner order, which is Abaqus's), *NSET BoundaryNodes (the corners of
 * the boundary faces), and the boundary as *SURFACE, TYPE=ELEMENT,
 * NAME=Boundary: one element set Boundary_S1..Boundary_S4 per C3D4 face
 * (S1 = nodes 1-2-3, S2 = 1-4-2, S3 = 2-4-3, S4 = 3-4-1) listing the tets
 * whose face of that number lies on the boundary. No material or section
 * is written: *INCLUDE the file in a model, or add them.
 *
 * With several materials, an element set Material_L per Material label L,
 * and a surface Interface_A_B per pair of labels that share faces: the
 * faces of the tets of A (the lower label) that touch B, in element sets
 * Interface_A_B_S1..S4 as for the boundary. Labels below 0 are written
 * as mL (Material_m3).
 */
#ifndef vtkAbaqusMeshWriter_h
#define vtkAbaqusMeshWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkTetMeshWriter.h"

class CRYSTALMESHIO_EXPORT vtkAbaqusMeshWriter : public vtkTetMeshWriter
{
public:
  static vtkAbaqusMeshWriter* New();
  vtkTypeMacro(vtkAbaqusMeshWriter, vtkTetMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkAbaqusMeshWriter() = default;
  ~vtkAbaqusMeshWriter() override = default;
  bool WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error) override;
  const char* DefaultExtension() const override { return "inp"; }

private:
  vtkAbaqusMeshWriter(const vtkAbaqusMeshWriter&) = delete;
  void operator=(const vtkAbaqusMeshWriter&) = delete;
};

#endif
