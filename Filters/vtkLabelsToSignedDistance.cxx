// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLabelsToSignedDistance.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLevelSetSupport.h"

#include "Common/Threads.h"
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
#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <cstdlib>
#include <sstream>

vtkStandardNewMacro(vtkLabelsToSignedDistance);

vtkLabelsToSignedDistance::vtkLabelsToSignedDistance()
{
  this->SetOutputArrayName(crystalmesh::DefaultLevelSetArray);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkLabelsToSignedDistance::~vtkLabelsToSignedDistance()
{
  this->SetOutputArrayName(nullptr);
  this->SetMaterialLabels(nullptr);
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkLabelsToSignedDistance::IsInside(double value) const
{
  switch (this->Settings.Mode)
  {
    case LABEL:
      return value == this->Settings.LabelValue;
    case THRESHOLD:
      return value >= this->Settings.Threshold;
    default:
      return std::binary_search(this->Materials.begin(), this->Materials.end(), value);
  }
}

//------------------------------------------------------------------------------
bool vtkLabelsToSignedDistance::ListsMaterials() const
{
  return this->MaterialLabels && std::string(this->MaterialLabels).find_first_not_of(" ,") != std::string::npos;
}

//------------------------------------------------------------------------------
bool vtkLabelsToSignedDistance::ChooseMaterials(vtkDataArray* labels, std::string& error)
{
  this->Materials.clear();
  std::set<double> present;
  {
    vtkSMPThreadLocal<std::set<double>> local;
    vtkSMPTools::For(0, labels->GetNumberOfTuples(), [&](vtkIdType b, vtkIdType e) {
      std::set<double>& mine = local.Local();
      for (vtkIdType p = b; p < e; ++p)
      {
        mine.insert(labels->GetComponent(p, 0));
      }
    });
    for (const auto& mine : local)
    {
      present.insert(mine.begin(), mine.end());
    }
  }
  std::ostringstream held;
  int shown = 0;
  for (double v : present)
  {
    if (shown++ < 32)
    {
      held << " " << v;
    }
  }
  held << (present.size() > 32 ? " ..." : "");
  const std::string list = this->MaterialLabels ? this->MaterialLabels : "";
  if (!this->ListsMaterials())
  {
    for (double v : present)
    {
      if (v != this->Settings.Background)
      {
        this->Materials.push_back(v);
      }
    }
  }
  else
  {
    std::istringstream in(list);
    std::string item;
    while (std::getline(in, item, ','))
    {
      if (item.find_first_not_of(' ') == std::string::npos)
      {
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (end == item.c_str() || std::string(end).find_first_not_of(' ') != std::string::npos)
      {
        error = "MaterialLabels must be label values separated by commas (\"84,85,255\"), got \"" +
          list + "\"";
        return false;
      }
      if (!present.count(v) || v == this->Settings.Background)
      {
        std::ostringstream msg;
        msg << "MaterialLabels lists " << v
            << (v == this->Settings.Background ? ", the Background label" : ", which no voxel has")
            << "; the image holds the values" << held.str() << ". List only materials";
        error = msg.str();
        return false;
      }
      this->Materials.push_back(v);
    }
    std::sort(this->Materials.begin(), this->Materials.end());
    this->Materials.erase(std::unique(this->Materials.begin(), this->Materials.end()), this->Materials.end());
  }
  if (this->Materials.empty())
  {
    std::ostringstream msg;
    msg << "every voxel has the Background label " << this->Settings.Background
        << "; the image holds the values" << held.str()
        << ". Set Background to the label of the outside";
    error = msg.str();
    return false;
  }
  if (this->Materials.size() > static_cast<size_t>(crystalmesh::MaxMaterials))
  {
    std::ostringstream msg;
    msg << "the image has " << this->Materials.size() << " labels besides the Background; at most "
        << crystalmesh::MaxMaterials << " materials are meshed together. List the "
           "ones to mesh in MaterialLabels";
    error = msg.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
template <typename Inside>
vtkIdType vtkLabelsToSignedDistance::SelectedBox(
  vtkDataArray* labels, const int dims[3], Inside inside, int lo[3], int hi[3])
{
  std::atomic<vtkIdType> count(0);
  struct Box
  {
    int Lo[3] = { VTK_INT_MAX, VTK_INT_MAX, VTK_INT_MAX };
    int Hi[3] = { -1, -1, -1 };
  };
  vtkSMPThreadLocal<Box> local;
  vtkSMPTools::For(0, dims[2], [&](vtkIdType k0, vtkIdType k1) {
    Box& b = local.Local();
    vtkIdType n = 0;
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        const vtkIdType row = dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k);
        for (int i = 0; i < dims[0]; ++i)
        {
          if (inside(labels->GetComponent(row + i, 0)))
          {
            const int ijk[3] = { i, j, static_cast<int>(k) };
            for (int a = 0; a < 3; ++a)
            {
              b.Lo[a] = std::min(b.Lo[a], ijk[a]);
              b.Hi[a] = std::max(b.Hi[a], ijk[a]);
            }
            ++n;
          }
        }
      }
    }
    count += n;
  });
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = VTK_INT_MAX;
    hi[a] = -1;
  }
  for (const Box& b : local)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], b.Lo[a]);
      hi[a] = std::max(hi[a], b.Hi[a]);
    }
  }
  return count;
}

//------------------------------------------------------------------------------
std::string vtkLabelsToSignedDistance::NoSelectionMessage(vtkDataArray* labels) const
{
  std::ostringstream msg;
  if (this->Settings.Mode == LABEL)
  {
    std::set<double> values;
    for (vtkIdType p = 0; p < labels->GetNumberOfTuples() && values.size() <= 32; ++p)
    {
      values.insert(labels->GetComponent(p, 0));
    }
    msg << "no voxel has the label " << this->Settings.LabelValue << "; the image holds the values";
    for (double v : values)
    {
      msg << " " << v;
    }
    msg << (values.size() > 32 ? " ..." : "") << ". Pick one of them (LabelValue)";
    return msg.str();
  }
  double range[2];
  labels->GetRange(range, 0);
  msg << "no voxel reaches the threshold " << this->Settings.Threshold << "; values range from "
      << range[0] << " to " << range[1] << ". Lower the Threshold";
  return msg.str();
}

//------------------------------------------------------------------------------
bool vtkLabelsToSignedDistance::ComputeRegion(vtkInformationVector** inputVector, int lo[3],
  int hi[3], crystalmesh::DistanceBox& box, std::string& error)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    error = "the label image is empty: connect a vtkImageData of labels or a mask";
    return false;
  }
  vtkDataArray* labels = this->GetInputArrayToProcess(0, inputVector);
  if (!labels)
  {
    vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
    const char* wanted = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
      ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
      : nullptr;
    std::ostringstream msg;
    msg << "the label image has no point array "
      << (wanted ? std::string("named '") + wanted + "'" : std::string("of scalars"))
      << "; its point arrays are: " << crystalmesh::ArrayNames(input->GetPointData())
      << ". Choose the label array (SetInputArrayToProcess)";
    error = msg.str();
    return false;
  }
  if (!std::isfinite(this->Settings.SmoothingSigma) || this->Settings.SmoothingSigma < 0 || this->Settings.SmoothingSigma > 20)
  {
    std::ostringstream msg;
    msg << "SmoothingSigma must be between 0 and 20 voxels, got " << this->Settings.SmoothingSigma;
    error = msg.str();
    return false;
  }

  if (this->Settings.Mode == MATERIALS && !this->ChooseMaterials(labels, error))
  {
    return false;
  }

  // Index box of the selected voxels.
  int dims[3];
  input->GetDimensions(dims);
  if (SelectedBox(labels, dims, [this](double v) { return this->IsInside(v); }, lo, hi) == 0)
  {
    error = this->NoSelectionMessage(labels);
    return false;
  }

  // The 0.5 isosurface lies within half a voxel of the selected voxels.
  double spacing[3], origin[3], bounds[6];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  int extent[6];
  input->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = origin[a] + (extent[2 * a] + lo[a] - 0.5) * spacing[a];
    bounds[2 * a + 1] = origin[a] + (extent[2 * a] + hi[a] + 0.5) * spacing[a];
  }
  const double voxel =
    this->Settings.VoxelSize > 0 ? this->Settings.VoxelSize : std::min({ spacing[0], spacing[1], spacing[2] });
  std::string boxError;
  if (!std::isfinite(this->Settings.VoxelSize) || this->Settings.VoxelSize < 0 ||
    !crystalmesh::MakeDistanceBox(bounds, voxel, 0, this->Settings.Padding, this->Settings.MemoryLimit, box, boxError))
  {
    std::ostringstream msg;
    msg << (boxError.empty() ? "VoxelSize must be finite and not negative" : boxError)
        << " (VoxelSize " << this->Settings.VoxelSize << ", Padding " << this->Settings.Padding << ")";
    error = msg.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkLabelsToSignedDistance::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UpdateInputData(this); // the box follows the input's data
  int lo[3], hi[3];
  crystalmesh::DistanceBox box;
  std::string error;
  if (!this->ComputeRegion(inputVector, lo, hi, box, error))
  {
    // Not an error yet: ParaView asks for information while the panel's
    // defaults (the label array, LabelValue) are still being set. The
    // output keeps the input's box, and RequestData reports the problem.
    vtkImageData::GetData(outputVector)->Initialize(); // no stale image
    return 1;
  }
  // Float: a label image gives several level sets, and is not rescaled.
  crystalmesh::PublishBox(outputVector->GetInformationObject(0), box, VTK_FLOAT);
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
  crystalmesh::UseAllCores();
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  int lo[3], hi[3];
  crystalmesh::DistanceBox box;
  std::string error;
  if (!this->ComputeRegion(inputVector, lo, hi, box, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkDataArray* labels = this->GetInputArrayToProcess(0, inputVector);
  this->UpdateProgress(0.05);
  const bool materials = this->Settings.Mode == MATERIALS;
  // The body (in Materials mode the union of the materials), then each material.
  const double share = materials ? 0.95 / (1 + this->Materials.size()) : 0.95;
  if (!this->SignedDistance(input, labels, lo, hi, box,
        [this](double v) { return this->IsInside(v); }, crystalmesh::FarField::FastSweeping,
        this->OutputArrayName, output, 0.05, 0.05 + share, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  if (!materials)
  {
    return 1;
  }
  // Each material's own level set, from the mask over its own voxels' box
  // (the rest of the mask would be empty) and chamfered beyond its band:
  // the body's level set carries the far field, a material's only its sign
  // and its interfaces, so it needs no fast sweeping (the slow part).
  // A label that smoothing erases (a few stray voxels) is left out with a
  // warning when every label was asked for, and refused when the user
  // listed it.
  int dims[3];
  input->GetDimensions(dims);
  const bool listed = this->ListsMaterials();
  std::vector<int> kept;
  std::vector<vtkSmartPointer<vtkDataArray>> phis;
  for (size_t m = 0; m < this->Materials.size(); ++m)
  {
    const double label = this->Materials[m];
    const int value = static_cast<int>(label);
    if (value != label)
    {
      vtkErrorMacro("the material label " << label << " is not an integer; Materials mode meshes "
                    "integer labels (round the image, or use Label mode one label at a time)");
      output->Initialize();
      return 0;
    }
    vtkNew<vtkImageData> one;
    const double from = 0.05 + share * (1 + m);
    bool vanished = false;
    auto isLabel = [label](double v) { return v == label; };
    int own[2][3];
    SelectedBox(labels, dims, isLabel, own[0], own[1]);
    if (!this->SignedDistance(input, labels, own[0], own[1], box, isLabel,
          crystalmesh::FarField::Chamfer, crystalmesh::MaterialArrayName(value).c_str(), one, from,
          from + share, error, &vanished))
    {
      if (vanished && !listed)
      {
        vtkWarningMacro(<< "material " << value << " is left out: " << error
                        << " to keep it (or list the labels to mesh in MaterialLabels)");
        continue;
      }
      vtkErrorMacro(<< "material " << value << ": " << error);
      output->Initialize();
      return 0;
    }
    kept.push_back(value);
    phis.push_back(one->GetPointData()->GetScalars());
  }
  crystalmesh::AddMaterialLevelSets(
    output, kept, std::vector<vtkDataArray*>(phis.begin(), phis.end()));
  output->GetPointData()->SetActiveScalars(this->OutputArrayName);
  return 1;
}

//------------------------------------------------------------------------------
template <typename Inside>
bool vtkLabelsToSignedDistance::SignedDistance(vtkImageData* input, vtkDataArray* labels,
  const int lo[3], const int hi[3], const crystalmesh::DistanceBox& box, Inside inside,
  crystalmesh::FarField farField, const char* name, vtkImageData* target, double from, double to,
  std::string& error, bool* vanished)
{
  // The mask over the selected voxels' box, grown so that smoothing has room
  // and the isosurface closes (the margin is empty).
  const int margin = 2 + static_cast<int>(std::ceil(3 * this->Settings.SmoothingSigma));
  int dims[3], extent[6];
  double spacing[3], origin[3];
  input->GetDimensions(dims);
  input->GetExtent(extent);
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  int m[3];
  for (int a = 0; a < 3; ++a)
  {
    m[a] = hi[a] - lo[a] + 1 + 2 * margin;
    origin[a] += (extent[2 * a] + lo[a] - margin) * spacing[a];
  }
  vtkNew<vtkImageData> mask;
  mask->SetOrigin(origin);
  mask->SetSpacing(spacing);
  mask->SetDimensions(m);
  auto maskValues = crystalmesh::NewArray<vtkFloatArray>("Mask", mask->GetNumberOfPoints());
  maskValues->Fill(0.0f);
  vtkSMPTools::For(lo[2], hi[2] + 1, [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = lo[1]; j <= hi[1]; ++j)
      {
        const vtkIdType row = dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k);
        const vtkIdType maskRow =
          m[0] * ((j - lo[1] + margin) + static_cast<vtkIdType>(m[1]) * (k - lo[2] + margin));
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          if (inside(labels->GetComponent(row + i, 0)))
          {
            maskValues->SetValue(maskRow + i - lo[0] + margin, 1.0f);
          }
        }
      }
    }
  });
  mask->GetPointData()->SetScalars(maskValues);
  this->UpdateProgress(from + 0.05 * (to - from));

  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(mask);
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(this->Settings.SmoothingSigma, this->Settings.SmoothingSigma, this->Settings.SmoothingSigma);
  smooth->SetRadiusFactors(3, 3, 3);
  vtkNew<vtkFlyingEdges3D> contour;
  if (this->Settings.SmoothingSigma > 0)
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
  if (contour->GetOutput()->GetNumberOfPolys() == 0)
  {
    error = "the selected region is too thin to survive smoothing; lower SmoothingSigma";
    if (vanished)
    {
      *vanished = true;
    }
    return false;
  }
  this->UpdateProgress(from + 0.25 * (to - from));

  crystalmesh::DistanceMesh mesh;
  crystalmesh::SurfaceReport report;
  std::string warning;
  if (!crystalmesh::PolyDataToDistanceMesh(contour->GetOutput(), mesh, report, error, warning))
  {
    return false;
  }
  return crystalmesh::DistanceImage(mesh, box, name, target,
    crystalmesh::AlgorithmProgress(this, from + 0.25 * (to - from), to), error, farField, VTK_FLOAT);
}

//------------------------------------------------------------------------------
void vtkLabelsToSignedDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Label", "Threshold", "Materials" };
  os << indent << "Mode: " << modes[this->Settings.Mode] << "\n";
  os << indent << "Background: " << this->Settings.Background << "\n";
  os << indent << "MaterialLabels: " << (this->MaterialLabels ? this->MaterialLabels : "(all)") << "\n";
  os << indent << "LabelValue: " << this->Settings.LabelValue << "\n";
  os << indent << "Threshold: " << this->Settings.Threshold << "\n";
  os << indent << "SmoothingSigma: " << this->Settings.SmoothingSigma << "\n";
  os << indent << "VoxelSize: " << this->Settings.VoxelSize << "\n";
  os << indent << "Padding: " << this->Settings.Padding << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "MemoryLimit: " << this->Settings.MemoryLimit << "\n";
}
