// SPDX-License-Identifier: BSD-3-Clause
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
 * smallest spacing. The defaults are crystalmesh::LabelLevelSetSettings
 * (Core/Settings.h).
 */
#ifndef vtkLabelsToSignedDistance_h
#define vtkLabelsToSignedDistance_h

#include "CrystalMeshFiltersModule.h"
#include "vtkCrystalMeshSettingMacros.h"
#include "vtkImageAlgorithm.h"

#include "LevelSet/DistanceField.h" // for DistanceBox, FarField
#include "Settings.h" // for LabelLevelSetSettings

#include <string>
#include <vector>

class vtkDataArray;

class CRYSTALMESHFILTERS_EXPORT vtkLabelsToSignedDistance : public vtkImageAlgorithm
{
public:
  static vtkLabelsToSignedDistance* New();
  vtkTypeMacro(vtkLabelsToSignedDistance, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SelectionModes
  {
    LABEL = crystalmesh::LabelLevelSetSettings::LABEL,
    THRESHOLD = crystalmesh::LabelLevelSetSettings::THRESHOLD,
    MATERIALS = crystalmesh::LabelLevelSetSettings::MATERIALS
  };

  ///@{
  /**
   * Label (default): inside == LabelValue. Threshold: inside >= Threshold.
   * Materials: every label but Background (or those in MaterialLabels) is a
   * material; the output's OutputArrayName is the signed distance of their
   * union, and each material adds its own (Documentation/materials.md).
   */
  vtkCrystalMeshClampedSettingMacro(Mode, int, Mode, LABEL, MATERIALS);
  ///@}

  ///@{
  /** Materials mode: the label that is outside (default 0). */
  vtkCrystalMeshSettingMacro(Background, double, Background);
  ///@}

  ///@{
  /**
   * Materials mode: the labels to mesh, comma-separated ("84,85,255"); the
   * others are background. Empty (default): every label but Background.
   */
  vtkSetStringMacro(MaterialLabels);
  vtkGetStringMacro(MaterialLabels);
  ///@}

  vtkCrystalMeshSettingMacro(LabelValue, double, LabelValue);
  vtkCrystalMeshSettingMacro(Threshold, double, Threshold);

  ///@{
  /** Gaussian standard deviation in input voxels applied to the mask (default 1; 0 = none). */
  vtkCrystalMeshSettingMacro(SmoothingSigma, double, SmoothingSigma);
  ///@}

  ///@{
  /** Output voxel size; 0 (default) means the input's smallest spacing. */
  vtkCrystalMeshSettingMacro(VoxelSize, double, VoxelSize);
  ///@}

  ///@{
  /** Voxels added around the shape on every side (default 6). */
  vtkCrystalMeshSettingMacro(Padding, int, Padding);
  ///@}

  ///@{
  /** Name of the output point array (default "SignedDistance"). */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /** Memory limit in bytes for the output box; 0 (default) means 80% of physical memory. */
  vtkCrystalMeshSettingMacro(MemoryLimit, double, MemoryLimit);
  ///@}

protected:
  vtkLabelsToSignedDistance();
  ~vtkLabelsToSignedDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  crystalmesh::LabelLevelSetSettings Settings;
  char* OutputArrayName = nullptr;
  char* MaterialLabels = nullptr;

private:
  // Materials mode: the label values that are materials, sorted; false with
  // `error` when a listed label is absent or none is left.
  bool ChooseMaterials(vtkDataArray* labels, std::string& error);
  // Whether MaterialLabels lists labels (else every label but Background).
  bool ListsMaterials() const;
  // The signed distance to the 0.5 isosurface of the smoothed mask of the
  // voxels for which `inside(value)` holds, which all lie in the index box
  // lo..hi, over the output `box` and extended beyond its band by
  // `farField`, as the float point array `name` of `target`. `vanished` (if
  // given) is set when it fails because smoothing erased the region.
  template <typename Inside>
  bool SignedDistance(vtkImageData* input, vtkDataArray* labels, const int lo[3], const int hi[3],
    const crystalmesh::DistanceBox& box, Inside inside, crystalmesh::FarField farField,
    const char* name, vtkImageData* target, double from, double to, std::string& error,
    bool* vanished = nullptr);
  std::vector<double> Materials; // the chosen labels (Materials mode)
  bool IsInside(double value) const;
  // Index box of the voxels of `labels` (an image of `dims`) for which
  // `inside(value)` holds; returns how many.
  template <typename Inside>
  static vtkIdType SelectedBox(
    vtkDataArray* labels, const int dims[3], Inside inside, int lo[3], int hi[3]);
  // Why no voxel is selected, naming the labels the image holds.
  std::string NoSelectionMessage(vtkDataArray* labels) const;
  // Index box of the selected voxels and the output's box; false with the
  // reason in `error` (RequestData reports it; RequestInformation may come
  // before the GUI has set the defaults).
  bool ComputeRegion(vtkInformationVector** inputVector, int lo[3], int hi[3],
    crystalmesh::DistanceBox& box, std::string& error);

  vtkLabelsToSignedDistance(const vtkLabelsToSignedDistance&) = delete;
  void operator=(const vtkLabelsToSignedDistance&) = delete;
};

#endif
