// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGmshMeshWriter
 * @brief   Write a tet mesh as a Gmsh mesh file, format 4.1 ASCII (.msh).
 *
 * The file has $MeshFormat 4.1, $PhysicalNames, $Entities, $Nodes and
 * $Elements. One volume entity (tag 1) holds the tets (element type 4) and
 * one surface entity (tag 1), its boundary, holds the boundary triangles
 * (element type 2), wound outward. Physical group 1 (dimension 3) is named
 * "volume", physical group 2 (dimension 2) "boundary": a solver applies
 * boundary conditions to Physical Surface "boundary". Boundary nodes are
 * classified on the surface entity, the others on the volume. Node tags are
 * the VTK point ids plus one, tet tags the cell ids plus one, triangle tags
 * follow the tets.
 *
 * With several materials (the Material cell array), each material is a
 * volume entity and a 3D physical group "material_L" (L its label), and the
 * triangles are grouped by what they separate: "boundary_L" (material L
 * and the outside) and "interface_A_B" (materials A < B, wound out of A),
 * each a surface entity and a 2D physical group. Volume entities and
 * physical groups are numbered 1..M in label order, surfaces 1..S and their
 * groups M+1..M+S. A boundary node is classified on the first boundary
 * surface that holds it, another node on the volume of its first tet.
 *
 * (Not vtkGmshWriter: ParaView's GmshIO plugin has a class of that name.)
 */
#ifndef vtkGmshMeshWriter_h
#define vtkGmshMeshWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkTetMeshWriter.h"

class CRYSTALMESHIO_EXPORT vtkGmshMeshWriter : public vtkTetMeshWriter
{
public:
  static vtkGmshMeshWriter* New();
  vtkTypeMacro(vtkGmshMeshWriter, vtkTetMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkGmshMeshWriter() = default;
  ~vtkGmshMeshWriter() override = default;
  bool WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error) override;
  const char* DefaultExtension() const override { return "msh"; }

private:
  vtkGmshMeshWriter(const vtkGmshMeshWriter&) = delete;
  void operator=(const vtkGmshMeshWriter&) = delete;
};

#endif
