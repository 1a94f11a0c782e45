#include "vtkRedGreenRefiner.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshRedGreen.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLevelSetSampler.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkRedGreenRefiner);

vtkRedGreenRefiner::vtkRedGreenRefiner()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SignedDistance");
}

vtkRedGreenRefiner::~vtkRedGreenRefiner()
{
  this->SetIndicatorArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkRedGreenRefiner::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkImageData");
  return 1;
}

namespace
{
using crystalmesh::LatticePoint;
using crystalmesh::RedTet;

// The paper's section 5 interface test, plus the largest |k1| + |k2| seen
// near the interface (for the curvature criterion).
struct InterfaceProbe
{
  const vtkLevelSetSampler* Sampler;
  crystalmesh::LatticeFrame Frame;
  double Voxel;

  void Position(const LatticePoint& c, double x[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Frame.Origin[a] + this->Frame.Unit * c[a];
    }
  }

  // Returns whether the tet meets phi = 0; `curvature` gets max |k1|+|k2|
  // over the samples within a voxel of it (when asked for).
  bool Meets(const RedTet& t, double& longest, double* curvature) const
  {
    double x[4][3], phi[4];
    longest = 0;
    for (int k = 0; k < 4; ++k)
    {
      this->Position(t.V[k], x[k]);
      phi[k] = this->Sampler->EvaluatePhi(x[k]);
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        longest = std::max(longest,
          std::sqrt(vtkMath::Distance2BetweenPoints(x[i], x[j])));
      }
    }
    const double lo = *std::min_element(phi, phi + 4), hi = *std::max_element(phi, phi + 4);
    const double nearest = std::min(std::abs(lo), std::abs(hi));
    if (lo > 0 || hi < 0)
    {
      if (nearest > longest)
      {
        return false; // no node is within an edge of the surface
      }
    }
    const bool signChange = lo <= 0 && hi >= 0;
    if (signChange && !curvature)
    {
      return true;
    }
    // Sample at the level set's voxel size.
    const int n = std::clamp(static_cast<int>(std::ceil(longest / this->Voxel)), 1, 16);
    bool meets = signChange;
    double kmax = 0;
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        for (int k = 0; i + j + k <= n; ++k)
        {
          const int l = n - i - j - k;
          double s[3];
          for (int a = 0; a < 3; ++a)
          {
            s[a] = (i * x[0][a] + j * x[1][a] + k * x[2][a] + l * x[3][a]) / n;
          }
          const double p = this->Sampler->EvaluatePhi(s);
          if (std::abs(p) < this->Voxel)
          {
            meets = true;
            if (!curvature)
            {
              return true;
            }
            double kk[2];
            this->Sampler->EvaluatePrincipalCurvatures(s, kk);
            kmax = std::max(kmax, std::abs(kk[0]) + std::abs(kk[1]));
          }
        }
      }
    }
    if (curvature)
    {
      *curvature = kmax;
    }
    return meets;
  }
};
}

//------------------------------------------------------------------------------
int vtkRedGreenRefiner::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  if (this->MaxLevel < 0 || this->MaxLevel > 12)
  {
    vtkErrorMacro("MaxLevel (--levels) must be between 0 and 12, got " << this->MaxLevel);
    return 0;
  }
  if (this->RefineCurvature && !(this->CurvatureFactor > 0 && std::isfinite(this->CurvatureFactor)))
  {
    vtkErrorMacro("CurvatureFactor (--curvature-factor) must be positive, got " << this->CurvatureFactor);
    return 0;
  }
  crystalmesh::LatticeFrame inFrame;
  std::string error;
  if (!crystalmesh::ReadLatticeFrame(input, inFrame, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkLevelSetSampler> sampler;
  if (!sampler->SetLevelSetFromInput(image, this->GetInputArrayToProcess(0, inputVector),
        crystalmesh::RequestedArrayName(this)))
  {
    vtkErrorMacro(<< sampler->GetLastError());
    return 0;
  }
  // The level set must cover the mesh, give or take the lattice's margin.
  double meshBounds[6], imageBounds[6];
  input->GetBounds(meshBounds);
  image->GetBounds(imageBounds);
  const double H = inFrame.CoarseCellSize;
  for (int a = 0; a < 3; ++a)
  {
    if (meshBounds[2 * a] < imageBounds[2 * a] - 2 * H ||
      meshBounds[2 * a + 1] > imageBounds[2 * a + 1] + 2 * H)
    {
      vtkErrorMacro("the level set does not cover the mesh: along axis "
        << a << " the mesh spans " << meshBounds[2 * a] << " to " << meshBounds[2 * a + 1]
        << " but the level set " << imageBounds[2 * a] << " to " << imageBounds[2 * a + 1]
        << ". Use the level set the lattice was built from");
      return 0;
    }
  }
  this->UpdateProgress(0.05);

  // ---- The red leaves of the input: red tets, and the red parent of each
  // green family (its corners are the family's nodes that are no midpoint).
  crystalmesh::RedGreenHierarchy hierarchy;
  const int inLevel = inFrame.FinestLevel();
  vtkDataArray* indicator = this->IndicatorArrayName && *this->IndicatorArrayName
    ? input->GetCellData()->GetArray(this->IndicatorArrayName)
    : nullptr;
  if (this->IndicatorArrayName && *this->IndicatorArrayName && !indicator)
  {
    vtkErrorMacro("the input mesh has no cell array named '" << this->IndicatorArrayName
                                                             << "' to refine by");
    return 0;
  }
  int deepest = 0;
  if (!crystalmesh::LeavesFromGrid(input, inFrame, indicator, hierarchy, deepest, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // ---- Express every level up to the target in integer coordinates.
  const int target = std::max({ this->MaxLevel, inLevel, deepest });
  hierarchy.RefineUnits(target - inLevel);
  crystalmesh::LatticeFrame frame = inFrame;
  frame.Unit = H / std::exp2(target + 1);
  int32_t largest = 0;
  for (const RedTet& t : hierarchy.Leaves)
  {
    for (const auto& p : t.V)
    {
      largest = std::max({ largest, p[0], p[1], p[2] });
    }
  }
  if (largest >= (1 << 21))
  {
    vtkErrorMacro("the lattice at " << target << " levels needs coordinates beyond 2^21; "
                                    << "use fewer levels or a coarser lattice");
    return 0;
  }

  // ---- Memory: interface tets roughly quadruple per level.
  InterfaceProbe probe{ sampler, frame, sampler->GetVoxelSize() };
  size_t interface = 0;
  for (const RedTet& t : hierarchy.Leaves)
  {
    double longest;
    interface += (t.Level < target && probe.Meets(t, longest, nullptr)) ? 1 : 0;
  }
  const double bytesPerTet = 320; // leaves, emitted tets, the grid and its arrays
  auto estimate = [&](int levelsBelow) {
    return (hierarchy.Leaves.size() + 6.0 * interface * std::pow(4.0, levelsBelow)) * bytesPerTet;
  };
  const double limit = crystalmesh::EffectiveMemoryLimit(this->MemoryLimit);
  const int below = std::max(0, this->MaxLevel - deepest);
  if (this->RefineInterface && estimate(below) > limit)
  {
    int fits = below;
    while (fits > 0 && estimate(fits) > limit)
    {
      --fits;
    }
    vtkErrorMacro("refining to " << this->MaxLevel << " levels would need about "
      << estimate(below) / 1073741824.0 << " GiB, more than the " << limit / 1073741824.0
      << " GiB allowed; use at most " << deepest + fits << " levels (MaxLevel / --levels), or "
      << "a coarser lattice");
    return 0;
  }
  this->UpdateProgress(0.1);

  // ---- Refine to the fixed point of criteria, grading and green closure.
  const bool interfaceOn = this->RefineInterface, curvatureOn = this->RefineCurvature;
  const double factor = this->CurvatureFactor, threshold = this->IndicatorThreshold;
  auto wantsSplit = [&](const RedTet& t) {
    if (!std::isnan(t.Indicator) && t.Indicator > threshold)
    {
      return true;
    }
    if (!interfaceOn && !curvatureOn)
    {
      return false;
    }
    double longest, curvature = 0;
    if (!probe.Meets(t, longest, curvatureOn && !interfaceOn ? &curvature : nullptr))
    {
      return false;
    }
    return interfaceOn || longest * curvature > factor;
  };
  auto progress = [this](double f) {
    this->UpdateProgress(0.1 + 0.7 * f);
    return this->GetAbortExecute() != 0;
  };
  std::vector<uint8_t> masks;
  if (!hierarchy.Refine(wantsSplit, progress, masks))
  {
    vtkErrorMacro("refinement aborted");
    return 0;
  }
  // Indicators ask once per run: the children of an indicated tet do not inherit it.
  hierarchy.Canonicalize();
  hierarchy.Close(masks);
  this->UpdateProgress(0.85);

  crystalmesh::BuildLatticeGrid(hierarchy.Emit(masks), frame, sampler, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkRedGreenRefiner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxLevel: " << this->MaxLevel << "\n";
  os << indent << "RefineInterface: " << (this->RefineInterface ? "On" : "Off") << "\n";
  os << indent << "RefineCurvature: " << (this->RefineCurvature ? "On" : "Off") << "\n";
  os << indent << "CurvatureFactor: " << this->CurvatureFactor << "\n";
  os << indent << "IndicatorArrayName: "
     << (this->IndicatorArrayName ? this->IndicatorArrayName : "(none)") << "\n";
  os << indent << "IndicatorThreshold: " << this->IndicatorThreshold << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
}
