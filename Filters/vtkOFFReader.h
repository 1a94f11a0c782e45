/**
 * @class   vtkOFFReader
 * @brief   Read an Object File Format (.off) polygon surface.
 *
 * VTK has no OFF reader; the CGAL test shapes (elephant, fandisk, eight) come
 * as OFF. Reads "OFF" headers with vertex and face counts, '#' comments, and
 * polygons of any size; colours after a face's indices are ignored.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "CrystalMeshFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class CRYSTALMESHFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
