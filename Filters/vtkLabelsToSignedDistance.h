/**
 * @class   vtkLabelsToSignedDistance
 * @brief   Label or mask image -> signed distance image (negative inside).
 *
 * The inside is the set of voxels equal to `LabelValue` (Mode = Label) or at
 * least `Threshold` (Mode = Threshold) in the input's point scalar chosen
 * with SetInputArrayToProcess. The mask is smoothed with a Gaussian of
 * `SmoothingSigma` voxels (segmentations are staircases; the paper smooths
 * fine level sets by mean-curvature motion for the same reason), its 0.5
 * isosurface is extracted, and the distance to that surface is sampled by
 * the same OpenVDB path as vtkSurfaceToSignedDistance, over the selected
 * region's bounds plus `Padding` voxels.
 *
 * The output voxel size is `VoxelSize` when positive, else the input's
 * smallest spacing.
 */
#ifndef vtkLabelsToSignedDistance_h
#define vtkLabelsToSignedDistance_h

#include "CrystalMeshFiltersModule.h"
#include "vtkImageAlgorithm.h"

namespace crystalmesh
{
struct DistanceBox;
}

class CRYSTALMESHFILTERS_EXPORT vtkLabelsToSignedDistance : public vtkImageAlgorithm
{
public:
  static vtkLabelsToSignedDistance* New();
  vtkTypeMacro(vtkLabelsToSignedDistance, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SelectionModes
  {
    LABEL = 0,
    THRESHOLD = 1
  };

  ///@{
  /** Label (default): inside == LabelValue. Threshold: inside >= Threshold. */
  vtkSetClampMacro(Mode, int, LABEL, THRESHOLD);
  vtkGetMacro(Mode, int);
  ///@}

  vtkSetMacro(LabelValue, double);
  vtkGetMacro(LabelValue, double);
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);

  ///@{
  /** Gaussian standard deviation in input voxels applied to the mask (default 1; 0 = none). */
  vtkSetMacro(SmoothingSigma, double);
  vtkGetMacro(SmoothingSigma, double);
  ///@}

  ///@{
  /** Output voxel size; 0 (default) means the input's smallest spacing. */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /** Voxels added around the shape on every side (default 6). */
  vtkSetMacro(Padding, int);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /** Name of the output point array (default "SignedDistance"). */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /** Memory limit in bytes for the output box; 0 (default) means 80% of physical memory. */
  vtkSetMacro(MemoryLimit, double);
  vtkGetMacro(MemoryLimit, double);
  ///@}

protected:
  vtkLabelsToSignedDistance();
  ~vtkLabelsToSignedDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = LABEL;
  double LabelValue = 1.0;
  double Threshold = 0.5;
  double SmoothingSigma = 1.0;
  double VoxelSize = 0.0;
  int Padding = 6;
  char* OutputArrayName = nullptr;
  double MemoryLimit = 0.0;

private:
  bool IsInside(double value) const;
  // Index box of the selected voxels and the output's box; false after an error.
  bool ComputeRegion(vtkInformationVector** inputVector, int lo[3], int hi[3],
    crystalmesh::DistanceBox& box);

  vtkLabelsToSignedDistance(const vtkLabelsToSignedDistance&) = delete;
  void operator=(const vtkLabelsToSignedDistance&) = delete;
};

#endif
