#include "vtkBoundaryCompressor.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCrystalMeshCompression.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkCrystalMeshOpenVDB.h"
#include "vtkCrystalMeshPhysics.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLevelSetSampler.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTetQuality.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBoundaryCompressor);

vtkBoundaryCompressor::vtkBoundaryCompressor()
{
  this->SetNumberOfInputPorts(3);
  this->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SignedDistance");
}

//------------------------------------------------------------------------------
int vtkBoundaryCompressor::FillInputPortInformation(int port, vtkInformation* info)
{
  const char* types[3] = { "vtkUnstructuredGrid", "vtkImageData", "vtkPolyData" };
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), types[port]);
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBoundaryCompressor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("the candidate mesh is empty: connect the output of vtkEnvelopedNodeSelector "
                  "(or a tet mesh) to port 0");
    return 0;
  }
  if (const vtkIdType c = crystalmesh::FirstNonTet(input); c >= 0)
  {
    vtkErrorMacro("cell " << c << " of the candidate mesh is not a tetrahedron: compression "
                          << "needs a tet mesh such as vtkEnvelopedNodeSelector's output");
    return 0;
  }
  vtkNew<vtkLevelSetSampler> sampler;
  if (!sampler->SetLevelSetFromInput(image, this->GetInputArrayToProcess(0, inputVector),
        crystalmesh::RequestedArrayName(this)))
  {
    vtkErrorMacro(<< sampler->GetLastError());
    return 0;
  }

  // ---- Plain arrays for the method.
  std::vector<std::array<double, 3>> points = crystalmesh::PointsOf(input);
  const std::vector<std::array<vtkIdType, 4>> tets = crystalmesh::TetsOf(input);
  double finestEdge = VTK_DOUBLE_MAX;
  for (const auto& t : tets)
  {
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        double d2 = 0;
        for (int c = 0; c < 3; ++c)
        {
          const double d = points[t[a]][c] - points[t[b]][c];
          d2 += d * d;
        }
        finestEdge = std::min(finestEdge, d2);
      }
    }
  }
  finestEdge = std::sqrt(finestEdge);

  // The optional surface the level set was made from: fit it exactly.
  crystalmesh::SurfaceProjector projector;
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[2]);
  if (surface)
  {
    std::vector<std::array<double, 3>> sp(surface->GetNumberOfPoints());
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      surface->GetPoint(i, sp[i].data());
    }
    std::vector<std::array<vtkIdType, 3>> triangles;
    if (surface->GetPolys())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
      for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
      {
        iter->GetCurrentCell(npts, pts);
        for (vtkIdType k = 2; k < npts; ++k)
        {
          triangles.push_back({ pts[0], pts[k - 1], pts[k] });
        }
      }
    }
    if (!projector.Build(sp, triangles, finestEdge))
    {
      vtkErrorMacro("the surface on port 2 has no polygons: connect the closed surface the "
                    "level set was made from, or leave port 2 empty to fit the level set");
      return 0;
    }
  }

  crystalmesh::CompressionMesh mesh;
  std::string error;
  if (!mesh.Build(std::move(points), tets, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  crystalmesh::CompressionReport report;
  crystalmesh::PhysicsReport physics;
  const bool physical = this->Method == MASS_SPRING || this->Method == FINITE_ELEMENT;
  if (this->Method == OPTIMIZATION)
  {
    crystalmesh::OptimizationSettings settings;
    settings.PartialSweeps = this->PartialSweeps;
    settings.PartialFraction = this->PartialFraction;
    settings.FullSweeps = this->FullSweeps;
    settings.SkipFraction = this->SkipFraction;
    settings.Metric.CapWeight = this->CapWeight;
    settings.PolishSweeps = this->PolishSweeps;
    settings.PolishMetric =
      crystalmesh::QualityMetric::AspectWithin(this->PolishDihedralRange[0], this->PolishDihedralRange[1]);
    settings.SoftMinSharpness = this->SoftMinSharpness;
    settings.MaxMovesPerNode = this->MaxMovesPerNode;
    settings.MendAspect = this->MendAspectRatio;
    settings.FitTolerance = this->FitTolerance * finestEdge;
    if (!crystalmesh::OptimizeCompression(mesh, sampler, surface ? &projector : nullptr, settings,
          crystalmesh::AlgorithmProgress(this, 0.0, 0.95), report, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  else if (physical)
  {
    crystalmesh::PhysicsSettings settings;
    settings.FiniteElements = this->Method == FINITE_ELEMENT;
    settings.Material.YoungsModulus = this->YoungsModulus;
    settings.Material.PoissonRatio = this->PoissonRatio;
    settings.Material.Density = this->Density;
    settings.Material.Damping = this->Damping;
    settings.TimeStepFraction = this->TimeStepFraction;
    settings.ForceStiffness = this->ForceStiffness;
    settings.ForceSteps = this->ForceSteps;
    settings.VelocityRate = this->VelocityRate;
    settings.MaxSteps = this->MaxSteps;
    settings.FitTolerance = this->FitTolerance * finestEdge;
    settings.FinestEdge = finestEdge;
    if (!crystalmesh::PhysicsCompression(mesh, sampler, surface ? &projector : nullptr, settings,
          crystalmesh::AlgorithmProgress(this, 0.0, 0.95), report, physics, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  else
  {
    crystalmesh::MeasureBoundaryFit(mesh, sampler, surface ? &projector : nullptr,
      this->FitTolerance * finestEdge, report);
  }

  // ---- Output: the input's arrays (of the nodes and tets that remain after
  // any edge collapses), the moved points, tets oriented positive.
  const vtkIdType outPoints = mesh.NumberOfNodes();
  const vtkIdType outCells = static_cast<vtkIdType>(mesh.Tets.size());
  output->ShallowCopy(input);
  // Counts alone do not tell: a 2-3 and a 3-2 flip keep the number of tets
  // but not their order.
  if (report.CollapsedEdges + report.Flips > 0)
  {
    output->GetPointData()->CopyAllocate(input->GetPointData(), outPoints);
    for (vtkIdType i = 0; i < outPoints; ++i)
    {
      output->GetPointData()->CopyData(input->GetPointData(), mesh.InputNode[i], i);
    }
    output->GetCellData()->CopyAllocate(input->GetCellData(), outCells);
    for (vtkIdType c = 0; c < outCells; ++c)
    {
      output->GetCellData()->CopyData(input->GetCellData(), mesh.InputTet[c], c);
    }
  }
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(outPoints);
  vtkNew<vtkFloatArray> phi;
  phi->SetName("SignedDistance");
  phi->SetNumberOfTuples(outPoints);
  vtkSMPTools::For(0, outPoints, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      moved->SetPoint(i, mesh.X[i].data());
      phi->SetValue(i, static_cast<float>(sampler->EvaluatePhi(mesh.X[i].data())));
    }
  });
  output->SetPoints(moved);
  output->GetPointData()->AddArray(phi);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(outCells + 1);
  connectivity->SetNumberOfTuples(4 * outCells);
  for (vtkIdType c = 0; c <= outCells; ++c)
  {
    offsets->SetValue(c, 4 * c);
  }
  for (vtkIdType c = 0; c < outCells; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      connectivity->SetValue(4 * c + k, mesh.Tets[c][k]);
    }
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(VTK_TETRA, cells);
  vtkTetQuality::AddQualityArrays(output);
  vtkTetQuality::MakeAspectRatioActive(output); // ParaView shows it coloured by AspectRatio

  vtkNew<vtkStringArray> method;
  method->SetName("CompressionMethod");
  method->InsertNextValue(GetMethodName(this->Method));
  output->GetFieldData()->AddArray(method);
  auto addFigure = [&](const char* name, double value) {
    crystalmesh::AddFieldValue(output->GetFieldData(), name, value);
  };
  addFigure("CompressionSweeps", report.Sweeps);
  addFigure("OptimizedNodeFraction", report.MeanOptimizedFraction);
  addFigure("FinestEdge", finestEdge);
  addFigure("MendCollapses", static_cast<double>(report.CollapsedEdges));
  addFigure("MendFlips", static_cast<double>(report.Flips));
  addFigure("BoundaryDistanceMax", report.MaxBoundaryDistance);
  const bool fits = report.MaxBoundaryDistance <= this->FitTolerance * finestEdge * (1 + 1e-9);
  {
    vtkNew<vtkIntArray> a;
    a->SetName("BoundaryFits");
    a->InsertNextValue(fits ? 1 : 0);
    output->GetFieldData()->AddArray(a);
  }
  if (physical)
  {
    vtkNew<vtkStringArray> stop;
    stop->SetName("CompressionStop");
    stop->InsertNextValue(physics.Fitted ? "fit" : "step limit");
    output->GetFieldData()->AddArray(stop);
    addFigure("TimeStep", physics.TimeStep);
    addFigure("ForceSteps", physics.ForceSteps);
    addFigure("MeanCGIterations", physics.MeanCGIterations);
    addFigure("LimitedAltitudes", static_cast<double>(physics.LimitedAltitudes));
    if (!physics.Fitted)
    {
      vtkWarningMacro("the physics-based compression stopped at MaxSteps (" << this->MaxSteps
        << ") before the boundary fitted and the mesh settled: raise MaxSteps");
    }
  }
  if (this->Method != NONE && !fits)
  {
    vtkWarningMacro("the boundary is up to " << report.MaxBoundaryDistance / finestEdge
      << " finest edges from the shape (tolerance " << this->FitTolerance << "): add FullSweeps, "
      << "or refine more (--levels) where the shape has thin or sharp parts");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBoundaryCompressor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "PartialSweeps: " << this->PartialSweeps << "\n";
  os << indent << "PartialFraction: " << this->PartialFraction << "\n";
  os << indent << "FullSweeps: " << this->FullSweeps << "\n";
  os << indent << "SkipFraction: " << this->SkipFraction << "\n";
  os << indent << "CapWeight: " << this->CapWeight << "\n";
  os << indent << "PolishSweeps: " << this->PolishSweeps << "\n";
  os << indent << "PolishDihedralRange: " << this->PolishDihedralRange[0] << " "
     << this->PolishDihedralRange[1] << "\n";
  os << indent << "MendAspectRatio: " << this->MendAspectRatio << "\n";
  os << indent << "SoftMinSharpness: " << this->SoftMinSharpness << "\n";
  os << indent << "MaxMovesPerNode: " << this->MaxMovesPerNode << "\n";
  os << indent << "FitTolerance: " << this->FitTolerance << "\n";
  os << indent << "YoungsModulus: " << this->YoungsModulus << "\n";
  os << indent << "PoissonRatio: " << this->PoissonRatio << "\n";
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
  os << indent << "TimeStepFraction: " << this->TimeStepFraction << "\n";
  os << indent << "ForceStiffness: " << this->ForceStiffness << "\n";
  os << indent << "ForceSteps: " << this->ForceSteps << "\n";
  os << indent << "VelocityRate: " << this->VelocityRate << "\n";
  os << indent << "MaxSteps: " << this->MaxSteps << "\n";
}

//------------------------------------------------------------------------------
const char* vtkBoundaryCompressor::GetMethodName(int method)
{
  switch (method)
  {
    case OPTIMIZATION:
      return "Optimization";
    case MASS_SPRING:
      return "MassSpring";
    case FINITE_ELEMENT:
      return "FiniteElement";
    default:
      return "None";
  }
}
