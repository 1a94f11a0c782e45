// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTetMeshFileWriter
 * @brief   Write a tet mesh in the format its file name's extension names.
 *
 * A vtkWriter that asks vtkTetMeshWriterFactory for the writer of FileName's
 * extension and writes the input with it, passing on its errors: what
 * ParaView's Save Data runs for the solver formats (.msh, .mesh, .node,
 * .inp), so the GUI and the command line write through the same table.
 */
#ifndef vtkTetMeshFileWriter_h
#define vtkTetMeshFileWriter_h

#include "CrystalMeshIOModule.h"
#include "vtkWriter.h"

class CRYSTALMESHIO_EXPORT vtkTetMeshFileWriter : public vtkWriter
{
public:
  static vtkTetMeshFileWriter* New();
  vtkTypeMacro(vtkTetMeshFileWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to write; its extension picks the format. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** What the last successful write of a solver format wrote (0 for .vtu). */
  vtkGetMacro(NumberOfBoundaryFaces, vtkIdType);
  vtkGetMacro(NumberOfBoundaryNodes, vtkIdType);
  ///@}

protected:
  vtkTetMeshFileWriter() = default;
  ~vtkTetMeshFileWriter() override;

  // vtkDataObject, so that a wrong data type reaches the format's message.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  vtkIdType NumberOfBoundaryFaces = 0;
  vtkIdType NumberOfBoundaryNodes = 0;

private:
  vtkTetMeshFileWriter(const vtkTetMeshFileWriter&) = delete;
  void operator=(const vtkTetMeshFileWriter&) = delete;
};

#endif
