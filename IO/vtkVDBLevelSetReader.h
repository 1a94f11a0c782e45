// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVDBLevelSetReader
 * @brief   Read a FloatGrid level set from a .vdb file as a signed distance image.
 *
 * A narrow-band VDB level set holds +-background outside its band, not a
 * distance. This reader extracts the grid's zero isosurface (OpenVDB
 * volumeToMesh) and samples the exact signed distance to it over the
 * band's bounding box plus `Padding` voxels, through the same code as
 * vtkSurfaceToSignedDistance, so every voxel of the output is a distance.
 *
 * `GridName` picks the grid (default: the first FloatGrid). The output voxel
 * size is the grid's (uniform scale transforms only). The reading is
 * crystalmesh::ReadVDBLevelSet (Core/LevelSet/VDBFile.h). (VTK 9.3's own
 * reader of .vdb files is vtkOpenVDBReader, hence this name.)
 */
#ifndef vtkVDBLevelSetReader_h
#define vtkVDBLevelSetReader_h

#include "CrystalMeshIOModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkImageAlgorithm.h"

#include "Settings.h" // for VDBLevelSetSettings

namespace crystalmesh
{
struct VDBLevelSet;
}

class CRYSTALMESHIO_EXPORT vtkVDBLevelSetReader : public vtkImageAlgorithm
{
public:
  static vtkVDBLevelSetReader* New();
  vtkTypeMacro(vtkVDBLevelSetReader, vtkImageAlgorithm);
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
  vtkCrystalMeshSettingMacro(Padding, int, Padding);
  ///@}

  ///@{
  /** Name of the output point array (default "SignedDistance"). */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  /** True when the file opens as an OpenVDB file. */
  static int CanReadFile(const char* fileName);

protected:
  vtkVDBLevelSetReader();
  ~vtkVDBLevelSetReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* GridName = nullptr;
  crystalmesh::VDBLevelSetSettings Settings;
  char* OutputArrayName = nullptr;

private:
  // The file's box (and, unless boxOnly, its surface); false after an error.
  bool Read(bool boxOnly, crystalmesh::VDBLevelSet& levelSet);

  vtkVDBLevelSetReader(const vtkVDBLevelSetReader&) = delete;
  void operator=(const vtkVDBLevelSetReader&) = delete;
};

#endif
