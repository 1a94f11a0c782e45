// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfaceToSignedDistance
 * @brief   Closed triangle surface -> signed distance image (negative inside).
 *
 * Samples the exact signed distance to a closed surface on a regular image
 * that covers the surface's bounds plus `Padding` voxels, with OpenVDB's
 * mesh-to-volume conversion, extended to the whole box by fast sweeping
 * (distances everywhere, not +-background outside a narrow band). The sign comes from
 * OpenVDB's flood fill, which copes with self-intersecting input.
 *
 * The voxel size is `VoxelSize` when positive, else the longest side of the
 * bounds divided by `Dimension`. Input that is empty or not closed (an edge
 * not shared by exactly two triangles) is refused with an error, and so is a
 * box whose memory estimate exceeds `MemoryLimit`.
 *
 * Distances are exact within three voxels of the surface and a fast-sweeping
 * (first-order) estimate beyond, a few percent high far from the surface.
 *
 * Output: vtkImageData with the double point array `OutputArrayName`
 * (default "SignedDistance").
 *
 * Several input connections (several surfaces, AddInputConnection) are
 * several materials, labels 1..N in input order, as a material level set
 * (Documentation/materials.md): one box covers them all, MaterialPhi_<i>
 * is surface i's region and `OutputArrayName` their union. Where surfaces
 * overlap the later one wins, so a bone inside a muscle is given after it.
 * A multiblock input (ParaView's Group Datasets) is the same: its polydata
 * blocks, depth first, are the surfaces. The distance is crystalmesh::MeshToDistance
 * (Core/LevelSet/DistanceField.h); the defaults are
 * crystalmesh::SurfaceLevelSetSettings (Core/Settings.h).
 */
#ifndef vtkSurfaceToSignedDistance_h
#define vtkSurfaceToSignedDistance_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkImageAlgorithm.h"

#include "Settings.h" // for SurfaceLevelSetSettings

#include <string> // for Distance

class vtkPolyData;
namespace crystalmesh
{
struct DistanceBox;
}

class CRYSTALMESHFILTERS_EXPORT vtkSurfaceToSignedDistance : public vtkImageAlgorithm
{
public:
  static vtkSurfaceToSignedDistance* New();
  vtkTypeMacro(vtkSurfaceToSignedDistance, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Voxel size in world units; 0 (default) means use Dimension. */
  vtkCrystalMeshSettingMacro(VoxelSize, double, VoxelSize);
  ///@}

  ///@{
  /** Voxels along the longest side of the surface's bounds (default 128). */
  vtkCrystalMeshSettingMacro(Dimension, int, Dimension);
  ///@}

  ///@{
  /** Voxels added around the bounds on every side (default 6). */
  vtkCrystalMeshSettingMacro(Padding, int, Padding);
  ///@}

  ///@{
  /**
   * The world length of one unit of the input's coordinates (default 1):
   * the mesher and the CLI give surfaces in a scale-free frame
   * (crystalmesh::SurfaceFrame), and the report (SurfaceHoleLength,
   * SurfaceWeldTolerance, SurfaceCrackTolerance and the warning) is in world
   * units.
   */
  vtkCrystalMeshSettingMacro(LengthUnit, double, LengthUnit);
  ///@}

  ///@{
  /** Name of the output point array (default "SignedDistance"). */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Refuse boxes whose memory estimate exceeds this many bytes; 0 (default)
   * means 80% of the machine's physical memory.
   */
  vtkCrystalMeshSettingMacro(MemoryLimit, double, MemoryLimit);
  ///@}

protected:
  vtkSurfaceToSignedDistance();
  ~vtkSurfaceToSignedDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  crystalmesh::SurfaceLevelSetSettings Settings;
  char* OutputArrayName = nullptr;

private:
  // The surfaces of the inputs (crystalmesh::CollectSurfaces) and the
  // output's box for them and the properties; false after an error.
  bool ComputeBox(vtkInformationVector* inputs, std::vector<vtkPolyData*>& surfaces,
    crystalmesh::DistanceBox& box);
  // One surface's distance over `box` as the array `name` of `output`
  // (progress from..to); errors and warnings start with `which`.
  bool Distance(vtkPolyData* input, const crystalmesh::DistanceBox& box, const char* name,
    vtkImageData* output, double from, double to, const std::string& which);

  vtkSurfaceToSignedDistance(const vtkSurfaceToSignedDistance&) = delete;
  void operator=(const vtkSurfaceToSignedDistance&) = delete;
};

#endif
