// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTetMeshWriterFactory
 * @brief   The writer for a tet mesh file, by the file's extension.
 *
 * The one table of the formats CrystalMesh writes: .vtu (VTK XML, appended
 * and zlib-compressed, every array), .msh (Gmsh 4.1), .mesh (Medit), .node
 * (TetGen .node/.ele/.face) and .inp (Abaqus). The command line, the
 * examples and ParaView's Save Data (through vtkTetMeshFileWriter, whose
 * proxies' extensions Testing/Python/test_plugin.py pins to this table) all
 * pick their writer here.
 */
#ifndef vtkTetMeshWriterFactory_h
#define vtkTetMeshWriterFactory_h

#include "CrystalMeshIOModule.h"
#include "vtkObject.h"
#include "vtkWrappingHints.h"

class vtkAlgorithm;
class vtkXMLWriter;

class CRYSTALMESHIO_EXPORT vtkTetMeshWriterFactory : public vtkObject
{
public:
  static vtkTetMeshWriterFactory* New();
  vtkTypeMacro(vtkTetMeshWriterFactory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A new writer for `fileName` (its FileName set), chosen by the name's
   * extension (case does not matter), or null for an extension no format has:
   * a vtkXMLUnstructuredGridWriter or a vtkTetMeshWriter.
   */
  VTK_NEWINSTANCE static vtkAlgorithm* NewWriter(const char* fileName);

  /**
   * Write() of a writer NewWriter made (or of any VTK XML writer, such as
   * crystalmesh-mpi's .pvtu one); 1 on success. A .vtu gets its field data's
   * text records as bytes (UTF-8, see the .cxx), so readers outside VTK such
   * as meshio can read it.
   */
  static int Write(vtkAlgorithm* writer);

  /**
   * How every .vtu and .pvtu piece of the project is written: appended
   * data, zlib at level 1 (at a million tets, 0.8 s against level 5's 1.5 s,
   * for a 9% larger file; meshio reads zlib, not LZ4).
   */
  static void SetXMLOptions(vtkXMLWriter* writer);

  /** The format's key ("vtu", "msh", "mesh", "node", "inp") for `fileName`, or "" for none. */
  static const char* GetFormat(const char* fileName);

  /** The formats for a message: ".vtu (VTK), .msh (Gmsh 4.1), ...". */
  static const char* GetFormatList();

protected:
  vtkTetMeshWriterFactory() = default;
  ~vtkTetMeshWriterFactory() override = default;

private:
  vtkTetMeshWriterFactory(const vtkTetMeshWriterFactory&) = delete;
  void operator=(const vtkTetMeshWriterFactory&) = delete;
};

#endif
