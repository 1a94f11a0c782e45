// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLevelSetSampler
 * @brief   A level set image as the stages read it: checked, then sampled.
 *
 * The level set is a vtkImageData with a point scalar of signed distance,
 * negative inside (paper section 5). SetLevelSet() checks it (3-D, one
 * finite component, a zero crossing, axis-aligned) and hands its values to
 * crystalmesh::LevelSetGrid (Core/LevelSet/LevelSetGrid.h), which every
 * stage samples: phi trilinear, gradient and Hessian from central
 * differences, principal curvatures from the projected Hessian, and outside
 * the image phi extended by the distance to its box.
 *
 * All Evaluate* methods are const and safe to call from several threads
 * after SetLevelSet() has succeeded.
 */
#ifndef vtkLevelSetSampler_h
#define vtkLevelSetSampler_h

#include "CrystalMeshFiltersModule.h"
#include "vtkObject.h"

#include "LevelSet/LevelSetGrid.h" // for GetGrid

#include <string>

class vtkDataArray;
class vtkImageData;

class CRYSTALMESHFILTERS_EXPORT vtkLevelSetSampler : public vtkObject
{
public:
  static vtkLevelSetSampler* New();
  vtkTypeMacro(vtkLevelSetSampler, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Take the level set from `image` and its point array `values` (one
   * component). Returns false and leaves a message in GetLastError() when the
   * image is not 3-D, the array is missing or not a scalar, phi holds NaN or
   * infinity, or phi has no zero crossing.
   */
  bool SetLevelSet(vtkImageData* image, vtkDataArray* values);

  /**
   * Like SetLevelSet(), for a filter's level-set input: `chosen` is the array
   * the user selected (may be null, e.g. for a proxy made before its input
   * ran), else "SignedDistance", else the active point scalars. On failure
   * GetLastError() explains, naming `requestedName`.
   */
  bool SetLevelSetFromInput(vtkImageData* image, vtkDataArray* chosen, const char* requestedName);

  /** Why the last SetLevelSet() failed, for a user: what is wrong and what to do. */
  const char* GetLastError() const { return this->LastError.c_str(); }

  double EvaluatePhi(const double x[3]) const { return this->Grid.EvaluatePhi(x); }
  void EvaluateGradient(const double x[3], double gradient[3]) const
  {
    this->Grid.EvaluateGradient(x, gradient);
  }
  /** Row-major 3x3 Hessian. */
  void EvaluateHessian(const double x[3], double hessian[9]) const
  {
    this->Grid.EvaluateHessian(x, hessian);
  }
  /** k[0] >= k[1]; positive on convex parts of a shape (1/r on a sphere of radius r). */
  void EvaluatePrincipalCurvatures(const double x[3], double k[2]) const
  {
    this->Grid.EvaluatePrincipalCurvatures(x, k);
  }

  /** The smallest grid spacing (the level set's voxel size). */
  double GetVoxelSize() const { return this->Grid.GetVoxelSize(); }
  /** Bounds of the region where phi <= 0, grown by one voxel. */
  void GetInsideBounds(double bounds[6]) const { this->Grid.GetInsideBounds(bounds); }
  double GetMinimumPhi() const { return this->Grid.GetMinimumPhi(); }
  double GetMaximumPhi() const { return this->Grid.GetMaximumPhi(); }

  /** The sampled level set, for the Core algorithms. */
  VTK_WRAPEXCLUDE const crystalmesh::LevelSetGrid& GetGrid() const { return this->Grid; }

  /**
   * Check an image and name the array for a user; returns an empty string
   * when `image` holds a usable level set in the array named `name`.
   */
  static std::string Validate(vtkImageData* image, const char* name);

  /** The advice Validate gives when the array looks like labels (never negative). */
  static const char* LabelImageHint();

  /**
   * True when `name` is no usable level set because the image looks like a
   * label image or a mask (the case of LabelImageHint) and its labels
   * (`name`, else the active or only point array) are whole numbers: the
   * mesher and the CLI then take its labels as the materials.
   */
  static bool IsLabelImage(vtkImageData* image, const char* name);

protected:
  vtkLevelSetSampler() = default;
  ~vtkLevelSetSampler() override = default;

private:
  vtkLevelSetSampler(const vtkLevelSetSampler&) = delete;
  void operator=(const vtkLevelSetSampler&) = delete;

  crystalmesh::LevelSetGrid Grid;
  std::string LastError;
};

#endif
