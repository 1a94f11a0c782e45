// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLevelSetSampler.h"

#include "vtkCrystalMeshDataSupport.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <sstream>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkLevelSetSampler);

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
    vtkPointData* pd = image->GetPointData();
    msg << "the level set image has no point array named '" << (name ? name : "(none)")
        << "'; its point arrays are: " << crystalmesh::ArrayNames(pd) << ". Choose the signed distance array (SetInputArrayToProcess)";
    // Only never-negative arrays (labels, masks): none of them is a distance.
    bool allLabels = pd->GetNumberOfArrays() > 0;
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      double range[2];
      vtkDataArray* other = pd->GetArray(a);
      allLabels = allLabels && other && (other->GetRange(range, 0), range[0] >= 0);
    }
    if (allLabels)
    {
      msg << ". " << LabelImageHint();
    }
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
        << "); a signed distance must be negative inside the shape and positive outside. ";
    // Labels and masks are never negative: the likeliest mistake.
    msg << (range[0] >= 0 ? LabelImageHint()
                          : "Check the sign convention, the array, or that the image covers the whole shape");
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkLevelSetSampler::IsLabelImage(vtkImageData* image, const char* name)
{
  if (!image)
  {
    return false;
  }
  vtkPointData* pd = image->GetPointData();
  vtkDataArray* labels = name ? pd->GetArray(name) : nullptr;
  labels = labels ? labels : pd->GetScalars();
  labels = labels ? labels : (pd->GetNumberOfArrays() == 1 ? pd->GetArray(0) : nullptr);
  if (!labels || labels->GetNumberOfComponents() != 1)
  {
    return false;
  }
  // A level set goes negative: it is known from the (cached) range, before
  // Validate scans every value.
  double range[2];
  labels->GetRange(range, 0);
  if (!(range[0] >= 0) || Validate(image, name).find(LabelImageHint()) == std::string::npos)
  {
    return false;
  }
  // Never negative is not enough (a distance with no zero crossing is that
  // too): labels are whole numbers.
  if (labels->GetDataType() != VTK_FLOAT && labels->GetDataType() != VTK_DOUBLE)
  {
    return true;
  }
  std::atomic<bool> whole(true);
  vtkSMPTools::For(0, labels->GetNumberOfTuples(), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e && whole; ++i)
    {
      const double v = labels->GetComponent(i, 0);
      whole = whole && v == std::floor(v);
    }
  });
  return whole;
}

//------------------------------------------------------------------------------
const char* vtkLevelSetSampler::LabelImageHint()
{
  return "If this is a label image or a mask, make its signed distance first with Labels To "
         "Signed Distance (vtkLabelsToSignedDistance)";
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
  int dimensions[3], extent[6];
  double origin[3], spacing[3];
  image->GetDimensions(dimensions);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    // Point (extent[2a]) sits at origin + extent[2a] * spacing.
    origin[a] += extent[2 * a] * spacing[a];
    if (!(spacing[a] > 0))
    {
      this->LastError = "the level set image has a spacing that is not positive";
      return false;
    }
  }
  const vtkIdType n = values->GetNumberOfTuples();
  // Read the image's own doubles or floats (the level sets this project
  // makes) rather than a copy: a stage then holds the level set once, not
  // twice.
  auto borrow = [&](auto* typed) {
    using Array = std::remove_pointer_t<decltype(typed)>;
    typed->Register(nullptr);
    std::shared_ptr<const void> owner(
      typed, [](const void* a) { static_cast<Array*>(const_cast<void*>(a))->UnRegister(nullptr); });
    this->Grid.Set(dimensions, origin, spacing, typed->GetPointer(0), std::move(owner));
    this->Modified();
    return true;
  };
  if (values->GetNumberOfComponents() == 1)
  {
    if (auto doubles = vtkDoubleArray::SafeDownCast(values))
    {
      return borrow(doubles);
    }
    if (auto floats = vtkFloatArray::SafeDownCast(values))
    {
      return borrow(floats);
    }
  }
  std::vector<double> phi(n);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      phi[i] = values->GetComponent(i, 0);
    }
  });
  this->Grid.Set(dimensions, origin, spacing, std::move(phi));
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
void vtkLevelSetSampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const int* d = this->Grid.GetDimensions();
  const double* o = this->Grid.GetOrigin();
  const double* s = this->Grid.GetSpacing();
  os << indent << "Dimensions: " << d[0] << " " << d[1] << " " << d[2] << "\n";
  os << indent << "Origin: " << o[0] << " " << o[1] << " " << o[2] << "\n";
  os << indent << "Spacing: " << s[0] << " " << s[1] << " " << s[2] << "\n";
  os << indent << "PhiRange: " << this->Grid.GetMinimumPhi() << " " << this->Grid.GetMaximumPhi()
     << "\n";
}
