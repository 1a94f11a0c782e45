#include "vtkLabelsToSignedDistance.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSurfaceToSignedDistance.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkLabelsToSignedDistance);

vtkLabelsToSignedDistance::vtkLabelsToSignedDistance()
{
  this->SetOutputArrayName("SignedDistance");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkLabelsToSignedDistance::~vtkLabelsToSignedDistance()
{
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The output box follows the labelled region, known only in RequestData.
  outputVector->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("the label image is empty: connect a vtkImageData of labels or a mask");
    return 0;
  }
  vtkDataArray* labels = this->GetInputArrayToProcess(0, inputVector);
  if (!labels)
  {
    std::ostringstream names;
    vtkPointData* pd = input->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      names << (a ? ", '" : "'") << (pd->GetArrayName(a) ? pd->GetArrayName(a) : "") << "'";
    }
    vtkErrorMacro("the label image has no such point array; its point arrays are: "
      << (pd->GetNumberOfArrays() ? names.str() : std::string("(none)"))
      << ". Choose the label array with SetInputArrayToProcess (or --array NAME)");
    return 0;
  }
  if (!(this->VoxelSize >= 0) || this->Padding < 0 || !(this->SmoothingSigma >= 0))
  {
    vtkErrorMacro("VoxelSize and SmoothingSigma must not be negative and Padding not negative");
    return 0;
  }

  // Mask, padded with two empty voxels so its isosurface is closed.
  int dims[3];
  input->GetDimensions(dims);
  const int pad = 2;
  vtkNew<vtkImageData> mask;
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  int extent[6];
  input->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    origin[a] += (extent[2 * a] - pad) * spacing[a];
  }
  mask->SetOrigin(origin);
  mask->SetSpacing(spacing);
  mask->SetDimensions(dims[0] + 2 * pad, dims[1] + 2 * pad, dims[2] + 2 * pad);
  vtkNew<vtkFloatArray> maskValues;
  maskValues->SetName("Mask");
  maskValues->SetNumberOfTuples(mask->GetNumberOfPoints());
  maskValues->Fill(0.0f);
  const int mx = dims[0] + 2 * pad, my = dims[1] + 2 * pad;
  vtkIdType insideCount = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double v = labels->GetComponent(i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k), 0);
        const bool in = this->Mode == LABEL ? v == this->LabelValue : v >= this->Threshold;
        if (in)
        {
          maskValues->SetValue((i + pad) + mx * ((j + pad) + static_cast<vtkIdType>(my) * (k + pad)), 1.0f);
          ++insideCount;
        }
      }
    }
  }
  if (insideCount == 0)
  {
    std::ostringstream found;
    std::set<double> values;
    for (vtkIdType p = 0; p < labels->GetNumberOfTuples() && values.size() <= 32; ++p)
    {
      values.insert(labels->GetComponent(p, 0));
    }
    for (double v : values)
    {
      found << " " << v;
    }
    if (this->Mode == LABEL)
    {
      vtkErrorMacro("no voxel has the label " << this->LabelValue << "; the image holds the values"
        << found.str() << (values.size() > 32 ? " ..." : "") << ". Pick one of them (--label L)");
    }
    else
    {
      double range[2];
      labels->GetRange(range, 0);
      vtkErrorMacro("no voxel reaches the threshold " << this->Threshold << "; values range from "
        << range[0] << " to " << range[1] << ". Lower the threshold (--threshold T)");
    }
    return 0;
  }
  mask->GetPointData()->SetScalars(maskValues);
  this->UpdateProgress(0.1);

  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(mask);
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(this->SmoothingSigma, this->SmoothingSigma, this->SmoothingSigma);
  smooth->SetRadiusFactors(3, 3, 3);
  vtkNew<vtkFlyingEdges3D> contour;
  if (this->SmoothingSigma > 0)
  {
    contour->SetInputConnection(smooth->GetOutputPort());
  }
  else
  {
    contour->SetInputData(mask);
  }
  contour->SetValue(0, 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("the selected region is too thin to survive smoothing; lower SmoothingSigma");
    return 0;
  }
  this->UpdateProgress(0.3);

  vtkNew<vtkSurfaceToSignedDistance> distance;
  distance->SetInputData(surface);
  distance->SetVoxelSize(
    this->VoxelSize > 0 ? this->VoxelSize : std::min({ spacing[0], spacing[1], spacing[2] }));
  distance->SetPadding(this->Padding);
  distance->SetOutputArrayName(this->OutputArrayName);
  distance->SetMemoryLimit(this->MemoryLimit);
  // Forward errors and progress from the inner filter to this one.
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback([](vtkObject* caller, unsigned long event, void* client, void* data) {
    auto self = static_cast<vtkLabelsToSignedDistance*>(client);
    if (event == vtkCommand::ProgressEvent)
    {
      self->UpdateProgress(0.3 + 0.7 * *static_cast<double*>(data));
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(self->GetAbortExecute());
    }
    else if (event == vtkCommand::ErrorEvent)
    {
      vtkErrorWithObjectMacro(self, << static_cast<const char*>(data));
    }
  });
  distance->AddObserver(vtkCommand::ProgressEvent, forward);
  distance->AddObserver(vtkCommand::ErrorEvent, forward);
  distance->Update();
  vtkImageData* result = distance->GetOutput();
  if (result->GetNumberOfPoints() == 0)
  {
    return 0;
  }
  output->ShallowCopy(result);
  return 1;
}

//------------------------------------------------------------------------------
void vtkLabelsToSignedDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == LABEL ? "Label" : "Threshold") << "\n";
  os << indent << "LabelValue: " << this->LabelValue << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
}
