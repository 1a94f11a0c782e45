/**
 * @class   vtkOpenVDBReader
 * @brief   Read a FloatGrid level set from a .vdb file as a signed distance image.
 *
 * A narrow-band VDB level set holds +-background outside its band, not a
 * distance. This reader extracts the grid's zero isosurface (OpenVDB
 * volumeToMesh) and samples the exact signed distance to it over the
 * band's bounding box plus `Padding` voxels, through the same code as
 * vtkSurfaceToSignedDistance, so every voxel of the output is a distance.
 *
 * `GridName` picks the grid (default: the first FloatGrid). The output voxel
 * size is the grid's (uniform scale transforms only).
 */
#ifndef vtkOpenVDBReader_h
#define vtkOpenVDBReader_h

#include "CrystalMeshFiltersModule.h"
#include "vtkImageAlgorithm.h"

class CRYSTALMESHFILTERS_EXPORT vtkOpenVDBReader : public vtkImageAlgorithm
{
public:
  static vtkOpenVDBReader* New();
  vtkTypeMacro(vtkOpenVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  ///@{
  /** Name of the grid to read; empty (default) means the first FloatGrid. */
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /** Voxels added around the level set's band on every side (default 6). */
  vtkSetMacro(Padding, int);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /** Name of the output point array (default "SignedDistance"). */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  /** True when the file opens as an OpenVDB file. */
  static int CanReadFile(const char* fileName);

protected:
  vtkOpenVDBReader();
  ~vtkOpenVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* GridName = nullptr;
  int Padding = 6;
  char* OutputArrayName = nullptr;

private:
  vtkOpenVDBReader(const vtkOpenVDBReader&) = delete;
  void operator=(const vtkOpenVDBReader&) = delete;
};

#endif
