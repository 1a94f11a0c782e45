/**
 * @class   vtkLevelSetSampler
 * @brief   Answers phi, gradient, Hessian and principal curvatures of a level set image.
 *
 * The level set is a vtkImageData with a point scalar of signed distance,
 * negative inside (paper section 5). Phi is trilinear; gradient and Hessian
 * are central differences at the grid nodes, interpolated trilinearly, so all
 * three are continuous. Principal curvatures are the two non-normal
 * eigenvalues of P H P / |grad phi| with P = I - N N^T.
 *
 * Outside the image, phi is extended by the distance to the image box
 * (phi(clamp(x)) + |x - clamp(x)|), which keeps far-away lattice nodes positive.
 *
 * All Evaluate* methods are const and safe to call from several threads
 * after SetLevelSet() has succeeded.
 */
#ifndef vtkLevelSetSampler_h
#define vtkLevelSetSampler_h

#include "CrystalMeshFiltersModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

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

  /**
   * The reason the last SetLevelSet() failed, written for a user: what is
   * wrong and what to do.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  double EvaluatePhi(const double x[3]) const;
  void EvaluateGradient(const double x[3], double gradient[3]) const;
  /** Row-major 3x3 Hessian. */
  void EvaluateHessian(const double x[3], double hessian[9]) const;
  /** k[0] >= k[1]; positive on convex parts of a shape (1/r on a sphere of radius r). */
  void EvaluatePrincipalCurvatures(const double x[3], double k[2]) const;

  /** The smallest grid spacing (the level set's voxel size). */
  double GetVoxelSize() const;
  /** Bounds of the region where phi <= 0, grown by one voxel. */
  void GetInsideBounds(double bounds[6]) const;
  double GetMinimumPhi() const { return this->MinPhi; }
  double GetMaximumPhi() const { return this->MaxPhi; }

  /**
   * Check an image and name the array for a user; returns an empty string
   * when `image` holds a usable level set in the array named `name`.
   */
  static std::string Validate(vtkImageData* image, const char* name);

protected:
  vtkLevelSetSampler();
  ~vtkLevelSetSampler() override;

private:
  vtkLevelSetSampler(const vtkLevelSetSampler&) = delete;
  void operator=(const vtkLevelSetSampler&) = delete;

  double Value(int i, int j, int k) const;
  void NodeGradient(int i, int j, int k, double g[3]) const;
  void NodeHessian(int i, int j, int k, double h[9]) const;
  // Cell index and local coordinates of a clamped point; returns |x - clamp(x)|.
  double Locate(const double x[3], int ijk[3], double t[3]) const;

  std::vector<float> Phi;
  int Dimensions[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double InsideBounds[6] = { 0, 0, 0, 0, 0, 0 };
  double MinPhi = 0;
  double MaxPhi = 0;
  std::string LastError;
};

#endif
