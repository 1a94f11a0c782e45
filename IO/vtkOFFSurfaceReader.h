// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFSurfaceReader
 * @brief   Read an Object File Format (.off) polygon surface.
 *
 * VTK 9.2 has no OFF reader (VTK 9.4's is vtkOFFReader, hence this name);
 * the CGAL test shapes (elephant, fandisk, eight) come as OFF. Reads "OFF"
 * headers with vertex and face counts, '#' comments, and polygons of any
 * size; colours after a face's indices are ignored.
 */
#ifndef vtkOFFSurfaceReader_h
#define vtkOFFSurfaceReader_h

#include "CrystalMeshIOModule.h"
#include "vtkPolyDataAlgorithm.h"

class CRYSTALMESHIO_EXPORT vtkOFFSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFSurfaceReader* New();
  vtkTypeMacro(vtkOFFSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkOFFSurfaceReader();
  ~vtkOFFSurfaceReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkOFFSurfaceReader(const vtkOFFSurfaceReader&) = delete;
  void operator=(const vtkOFFSurfaceReader&) = delete;
};

#endif
