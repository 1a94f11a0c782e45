// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTetMeshWriter
 * @brief   Base of the solver-format writers: checks the tet mesh, finds its
 *          boundary, hands both to the format.
 *
 * The input is a vtkUnstructuredGrid of VTK_TETRA cells (any other cell
 * type, an empty mesh, non-finite coordinates or a non-conforming mesh is
 * refused with an error that says what to do). Every format writes all
 * points, all tets and the boundary: the triangles that belong to exactly one
 * tet, wound so their normal points out of the mesh, and their nodes, as a
 * set or a tagged surface a solver can apply boundary conditions to.
 *
 * A mesh of several materials (an integer cell array Material, as
 * vtkCrystallineMesher writes it) is written with its regions: each format
 * tags every tet with its material and the triangles between two materials
 * with their interface (see each subclass for how).
 *
 * Subclasses: vtkGmshMeshWriter (.msh 4.1), vtkMeditMeshWriter (.mesh),
 * vtkTetGenMeshWriter (.node/.ele/.face), vtkAbaqusMeshWriter (.inp).
 *
 * Write() returns 1 only when the whole file reached the disk.
 */
#ifndef vtkTetMeshWriter_h
#define vtkTetMeshWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkWriter.h"

#include <string> // for the subclasses' WriteMesh

struct vtkTetMeshWriterMesh;
class vtkUnstructuredGrid;

class CRYSTALMESHIO_EXPORT vtkTetMeshWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkTetMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to write. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /** Write the input; 1 on success, 0 (with an error event) otherwise. */
  int Write() override;

  ///@{
  /** What the last successful Write() wrote. */
  vtkGetMacro(NumberOfBoundaryFaces, vtkIdType);
  vtkGetMacro(NumberOfBoundaryNodes, vtkIdType);
  ///@}

protected:
  vtkTetMeshWriter();
  ~vtkTetMeshWriter() override;

  // vtkDataObject, so that a wrong data type reaches WriteData's message.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  /**
   * Write `mesh` to FileName (and the files beside it the format needs);
   * false with a message for a user in `error`.
   */
  virtual bool WriteMesh(const vtkTetMeshWriterMesh& mesh, std::string& error) = 0;
  /** The format's file extension, without the dot, for messages. */
  virtual const char* DefaultExtension() const = 0;

  char* FileName = nullptr;
  vtkIdType NumberOfBoundaryFaces = 0;
  vtkIdType NumberOfBoundaryNodes = 0;

private:
  vtkTetMeshWriter(const vtkTetMeshWriter&) = delete;
  void operator=(const vtkTetMeshWriter&) = delete;
  void Fail(const std::string& message, unsigned long errorCode);
  // The Material array's labels and the interface faces into `mesh`.
  bool ReadMaterials(vtkUnstructuredGrid* grid, vtkTetMeshWriterMesh& mesh, std::string& error);
  bool Succeeded = false;
};

#endif
