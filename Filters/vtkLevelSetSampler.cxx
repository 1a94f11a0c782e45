#include "vtkLevelSetSampler.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkLevelSetSampler);

vtkLevelSetSampler::vtkLevelSetSampler() = default;
vtkLevelSetSampler::~vtkLevelSetSampler() = default;

//------------------------------------------------------------------------------
std::string vtkLevelSetSampler::Validate(vtkImageData* image, const char* name)
{
  std::ostringstream msg;
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return "the level set image is empty: connect a vtkImageData with a signed distance point "
           "array (for example the output of vtkSurfaceToSignedDistance)";
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    msg << "the level set image is " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " points; it must be 3-D with at least 2 points along each axis";
    return msg.str();
  }
  vtkDataArray* array = name ? image->GetPointData()->GetArray(name) : nullptr;
  if (!array)
  {
    msg << "the level set image has no point array named '" << (name ? name : "(none)")
        << "'; its point arrays are:";
    vtkPointData* pd = image->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      msg << (a ? ", " : " ") << "'" << (pd->GetArrayName(a) ? pd->GetArrayName(a) : "") << "'";
    }
    if (pd->GetNumberOfArrays() == 0)
    {
      msg << " (none)";
    }
    msg << ". Choose the signed distance array (SetInputArrayToProcess, or --array NAME)";
    return msg.str();
  }
  if (array->GetNumberOfComponents() != 1)
  {
    msg << "the level set array '" << name << "' has " << array->GetNumberOfComponents()
        << " components; a signed distance has exactly one";
    return msg.str();
  }
  const vtkIdType n = array->GetNumberOfTuples();
  std::atomic<vtkIdType> bad(0);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    vtkIdType local = 0;
    for (vtkIdType i = b; i < e; ++i)
    {
      local += std::isfinite(array->GetComponent(i, 0)) ? 0 : 1;
    }
    bad += local;
  });
  if (bad > 0)
  {
    msg << "the level set array '" << name << "' holds " << bad.load()
        << " NaN or infinite values; fill or recompute the distance field (every voxel needs a "
           "finite signed distance)";
    return msg.str();
  }
  double range[2];
  array->GetRange(range, 0);
  if (!(range[0] < 0.0 && range[1] > 0.0))
  {
    msg << "the level set array '" << name << "' has no zero crossing (values from " << range[0]
        << " to " << range[1]
        << "); a signed distance must be negative inside the shape and positive outside. "
           "Check the sign convention, the array, or that the image covers the whole shape";
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkLevelSetSampler::SetLevelSet(vtkImageData* image, vtkDataArray* values)
{
  this->LastError = Validate(image, values ? values->GetName() : nullptr);
  if (!this->LastError.empty())
  {
    return false;
  }
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  if (direction && !direction->IsIdentity())
  {
    this->LastError = "the level set image has a rotated direction matrix; resample it onto an "
                      "axis-aligned image first";
    return false;
  }
  image->GetDimensions(this->Dimensions);
  image->GetOrigin(this->Origin);
  image->GetSpacing(this->Spacing);
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    // Point (extent[2a]) sits at origin + extent[2a] * spacing.
    this->Origin[a] += extent[2 * a] * this->Spacing[a];
    if (!(this->Spacing[a] > 0))
    {
      this->LastError = "the level set image has a spacing that is not positive";
      return false;
    }
  }
  const vtkIdType n = values->GetNumberOfTuples();
  this->Phi.resize(n);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      this->Phi[i] = static_cast<float>(values->GetComponent(i, 0));
    }
  });
  auto mm = std::minmax_element(this->Phi.begin(), this->Phi.end());
  this->MinPhi = *mm.first;
  this->MaxPhi = *mm.second;

  int lo[3] = { this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] };
  int hi[3] = { -1, -1, -1 };
  for (int k = 0; k < this->Dimensions[2]; ++k)
  {
    for (int j = 0; j < this->Dimensions[1]; ++j)
    {
      for (int i = 0; i < this->Dimensions[0]; ++i)
      {
        if (this->Value(i, j, k) <= 0)
        {
          const int ijk[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min(lo[a], ijk[a]);
            hi[a] = std::max(hi[a], ijk[a]);
          }
        }
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->InsideBounds[2 * a] = this->Origin[a] + (lo[a] - 1) * this->Spacing[a];
    this->InsideBounds[2 * a + 1] = this->Origin[a] + (hi[a] + 1) * this->Spacing[a];
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkLevelSetSampler::SetLevelSetFromInput(
  vtkImageData* image, vtkDataArray* chosen, const char* requestedName)
{
  const bool unnamed = !requestedName || !*requestedName;
  if (!chosen && unnamed && image)
  {
    chosen = image->GetPointData()->GetArray("SignedDistance");
    chosen = chosen ? chosen : image->GetPointData()->GetScalars();
  }
  if (!chosen)
  {
    this->LastError = Validate(image, unnamed ? "SignedDistance" : requestedName);
    return false;
  }
  return this->SetLevelSet(image, chosen);
}

//------------------------------------------------------------------------------
double vtkLevelSetSampler::Value(int i, int j, int k) const
{
  i = std::clamp(i, 0, this->Dimensions[0] - 1);
  j = std::clamp(j, 0, this->Dimensions[1] - 1);
  k = std::clamp(k, 0, this->Dimensions[2] - 1);
  return this->Phi[i + static_cast<size_t>(this->Dimensions[0]) *
      (j + static_cast<size_t>(this->Dimensions[1]) * k)];
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::NodeGradient(int i, int j, int k, double g[3]) const
{
  const int ijk[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    int lo[3] = { i, j, k }, hi[3] = { i, j, k };
    lo[a] = std::max(ijk[a] - 1, 0);
    hi[a] = std::min(ijk[a] + 1, this->Dimensions[a] - 1);
    g[a] = (this->Value(hi[0], hi[1], hi[2]) - this->Value(lo[0], lo[1], lo[2])) /
      ((hi[a] - lo[a]) * this->Spacing[a]);
  }
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::NodeHessian(int i, int j, int k, double h[9]) const
{
  // Nodes on the image border reuse their inner neighbour's stencil.
  int c[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    c[a] = std::clamp(c[a], 1, std::max(1, this->Dimensions[a] - 2));
  }
  const double f0 = this->Value(c[0], c[1], c[2]);
  for (int a = 0; a < 3; ++a)
  {
    int p[3] = { c[0], c[1], c[2] }, m[3] = { c[0], c[1], c[2] };
    ++p[a];
    --m[a];
    h[4 * a] = (this->Value(p[0], p[1], p[2]) - 2 * f0 + this->Value(m[0], m[1], m[2])) /
      (this->Spacing[a] * this->Spacing[a]);
    for (int b = a + 1; b < 3; ++b)
    {
      int pp[3] = { c[0], c[1], c[2] }, pm[3] = { c[0], c[1], c[2] };
      int mp[3] = { c[0], c[1], c[2] }, mm[3] = { c[0], c[1], c[2] };
      ++pp[a], ++pp[b];
      ++pm[a], --pm[b];
      --mp[a], ++mp[b];
      --mm[a], --mm[b];
      const double v = (this->Value(pp[0], pp[1], pp[2]) - this->Value(pm[0], pm[1], pm[2]) -
                         this->Value(mp[0], mp[1], mp[2]) + this->Value(mm[0], mm[1], mm[2])) /
        (4 * this->Spacing[a] * this->Spacing[b]);
      h[3 * a + b] = h[3 * b + a] = v;
    }
  }
}

//------------------------------------------------------------------------------
double vtkLevelSetSampler::Locate(const double x[3], int ijk[3], double t[3]) const
{
  double outside2 = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double hi = this->Origin[a] + (this->Dimensions[a] - 1) * this->Spacing[a];
    const double c = std::clamp(x[a], this->Origin[a], hi);
    outside2 += (x[a] - c) * (x[a] - c);
    const double u = (c - this->Origin[a]) / this->Spacing[a];
    ijk[a] = std::min(static_cast<int>(std::floor(u)), this->Dimensions[a] - 2);
    t[a] = u - ijk[a];
  }
  return std::sqrt(outside2);
}

//------------------------------------------------------------------------------
double vtkLevelSetSampler::EvaluatePhi(const double x[3]) const
{
  int c[3];
  double t[3];
  const double outside = this->Locate(x, c, t);
  double v = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    const double w = (d[0] ? t[0] : 1 - t[0]) * (d[1] ? t[1] : 1 - t[1]) * (d[2] ? t[2] : 1 - t[2]);
    v += w * this->Value(c[0] + d[0], c[1] + d[1], c[2] + d[2]);
  }
  return v + outside;
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::EvaluateGradient(const double x[3], double gradient[3]) const
{
  int c[3];
  double t[3];
  this->Locate(x, c, t);
  gradient[0] = gradient[1] = gradient[2] = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    const double w = (d[0] ? t[0] : 1 - t[0]) * (d[1] ? t[1] : 1 - t[1]) * (d[2] ? t[2] : 1 - t[2]);
    double g[3];
    this->NodeGradient(c[0] + d[0], c[1] + d[1], c[2] + d[2], g);
    for (int a = 0; a < 3; ++a)
    {
      gradient[a] += w * g[a];
    }
  }
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::EvaluateHessian(const double x[3], double hessian[9]) const
{
  int c[3];
  double t[3];
  this->Locate(x, c, t);
  std::fill(hessian, hessian + 9, 0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    const double w = (d[0] ? t[0] : 1 - t[0]) * (d[1] ? t[1] : 1 - t[1]) * (d[2] ? t[2] : 1 - t[2]);
    double h[9];
    this->NodeHessian(c[0] + d[0], c[1] + d[1], c[2] + d[2], h);
    for (int m = 0; m < 9; ++m)
    {
      hessian[m] += w * h[m];
    }
  }
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::EvaluatePrincipalCurvatures(const double x[3], double k[2]) const
{
  double g[3], h[9];
  this->EvaluateGradient(x, g);
  this->EvaluateHessian(x, h);
  const Eigen::Vector3d grad(g[0], g[1], g[2]);
  const double norm = grad.norm();
  if (norm == 0)
  {
    k[0] = k[1] = 0;
    return;
  }
  const Eigen::Vector3d n = grad / norm;
  const Eigen::Matrix3d H = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h);
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d S = P * H * P / norm;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (S + S.transpose()));
  // Discard the eigenvalue whose eigenvector is the normal.
  int normalIndex = 0;
  double best = -1;
  for (int e = 0; e < 3; ++e)
  {
    const double alignment = std::abs(solver.eigenvectors().col(e).dot(n));
    if (alignment > best)
    {
      best = alignment;
      normalIndex = e;
    }
  }
  double kk[2];
  int m = 0;
  for (int e = 0; e < 3; ++e)
  {
    if (e != normalIndex)
    {
      kk[m++] = solver.eigenvalues()(e);
    }
  }
  k[0] = std::max(kk[0], kk[1]);
  k[1] = std::min(kk[0], kk[1]);
}

//------------------------------------------------------------------------------
double vtkLevelSetSampler::GetVoxelSize() const
{
  return std::min({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::GetInsideBounds(double bounds[6]) const
{
  std::copy(this->InsideBounds, this->InsideBounds + 6, bounds);
}

//------------------------------------------------------------------------------
void vtkLevelSetSampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "PhiRange: " << this->MinPhi << " " << this->MaxPhi << "\n";
}
