// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBoundaryCompressor.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkLevelSetSampler.h"
#include "vtkTetQuality.h"

#include "Compression/Compress.h"
#include "Compression/SurfaceProjector.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBoundaryCompressor);

vtkBoundaryCompressor::vtkBoundaryCompressor()
  : vtkMeshStageAlgorithm(3)
{
}

namespace
{
// A tet with a dihedral angle below this many degrees is nearly flat: a
// solver's stiffness matrix is ill-conditioned there, and no mesh whose
// selection met the rules has come near it (the worst of the shipped
// shapes, the random soups and the 100 random phantoms but one is 16.0
// degrees), so the compression warns when one is left.
constexpr double FlatDihedralAngle = 5.0;

// The triangles of `surface` as a projector (binned at about `binSize`);
// false when it has none.
bool BuildProjector(vtkPolyData* surface, double binSize, crystalmesh::SurfaceProjector& projector)
{
  std::vector<crystalmesh::Point> points(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, points[i].data());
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
  return projector.Build(points, triangles, binSize);
}

// The output: the input's arrays (of the nodes and tets that remain after
// any edge collapses), the moved points, phi re-sampled there, tets oriented
// positive, the quality arrays.
void WriteMesh(vtkUnstructuredGrid* input, const crystalmesh::CompressionMesh& mesh,
  bool remapped, const crystalmesh::LevelSetGrid& levelSet, vtkUnstructuredGrid* output)
{
  const vtkIdType outPoints = mesh.NumberOfNodes();
  const vtkIdType outCells = static_cast<vtkIdType>(mesh.Tets.size());
  output->ShallowCopy(input);
  // Counts alone do not tell: a 2-3 and a 3-2 flip keep the number of tets
  // but not their order.
  if (remapped)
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
  auto moved = crystalmesh::NewPoints(outPoints);
  auto phi = crystalmesh::NewArray<vtkFloatArray>("SignedDistance", outPoints);
  vtkSMPTools::For(0, outPoints, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      moved->SetPoint(i, mesh.X[i].data());
      phi->SetValue(i, static_cast<float>(levelSet.EvaluatePhi(mesh.X[i].data())));
    }
  });
  output->SetPoints(moved);
  output->GetPointData()->AddArray(phi);
  crystalmesh::SetTetCells(output, mesh.Tets);
  vtkTetQuality::AddQualityArrays(output);
  vtkTetQuality::MakeDisplayScalarsActive(output); // ParaView shows it coloured by AspectRatio (or Material)
}
}

//------------------------------------------------------------------------------
bool vtkBoundaryCompressor::CheckMesh(vtkUnstructuredGrid* input, std::string& error)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    error = "the candidate mesh is empty: connect the output of vtkEnvelopedNodeSelector (or a "
            "tet mesh) to port 0";
    return false;
  }
  if (const vtkIdType c = crystalmesh::FirstNonTet(input); c >= 0)
  {
    error = "cell " + std::to_string(c) + " of the candidate mesh is not a tetrahedron: "
      "compression needs a tet mesh such as vtkEnvelopedNodeSelector's output";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBoundaryCompressor::Execute(vtkUnstructuredGrid* input, const vtkLevelSetSampler* levelSet,
  vtkInformationVector** inputVector, vtkUnstructuredGrid* output)
{
  crystalmesh::CompressionMesh mesh;
  std::string error;
  std::vector<int> material;
  if (!this->Materials.Empty() && !this->ReadMaterials(input, material))
  {
    return false;
  }
  if (!mesh.Build(crystalmesh::PointsOf(input), crystalmesh::TetsOf(input), error, material))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  const double finestEdge = mesh.ShortestEdge();
  // The optional surface the level set was made from: fit it exactly.
  crystalmesh::SurfaceProjector projector;
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[2]);
  if (surface && !BuildProjector(surface, finestEdge, projector))
  {
    vtkErrorMacro("the surface on port 2 has no polygons: connect the closed surface the level "
                  "set was made from, or leave port 2 empty to fit the level set");
    return false;
  }
  crystalmesh::TargetShape shape(levelSet->GetGrid(), surface ? &projector : nullptr);
  shape.SetMaterials(&this->Materials, &mesh.Regions);
  crystalmesh::CompressionReport report;
  crystalmesh::PhysicsReport physics;
  if (!crystalmesh::Compress(mesh, shape, this->Settings, finestEdge,
        crystalmesh::AlgorithmProgress(this, 0.0, 0.95), report, physics, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  mesh.ReleaseAdjacency(); // room for the output
  WriteMesh(input, mesh, report.CollapsedEdges + report.Flips + report.SplitEdges > 0, levelSet->GetGrid(), output);
  if (!mesh.Material.empty())
  {
    crystalmesh::AddMaterialRecords(output, this->Materials.Labels, mesh.Material);
  }
  this->AddFigures(report, physics, finestEdge, output);
  this->UpdateProgress(1.0);
  return true;
}

//------------------------------------------------------------------------------
// Each tet's material index, from the input's Material labels.
bool vtkBoundaryCompressor::ReadMaterials(vtkUnstructuredGrid* input, std::vector<int>& material)
{
  vtkDataArray* labels = input->GetCellData()->GetArray("Material");
  if (!labels)
  {
    vtkErrorMacro("the level set has several materials but the mesh has no Material cell array: "
                  "compress the output of vtkEnvelopedNodeSelector made with this level set");
    return false;
  }
  material.resize(input->GetNumberOfCells());
  const std::vector<int>& known = this->Materials.Labels;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int label = static_cast<int>(labels->GetComponent(c, 0));
    const auto it = std::find(known.begin(), known.end(), label);
    if (it == known.end())
    {
      vtkErrorMacro("tet " << c << " has Material " << label
                           << ", which the level set does not have (its MaterialLabels)");
      return false;
    }
    material[c] = static_cast<int>(it - known.begin());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBoundaryCompressor::AddFigures(const crystalmesh::CompressionReport& report,
  const crystalmesh::PhysicsReport& physics, double finestEdge, vtkUnstructuredGrid* output)
{
  vtkFieldData* fd = output->GetFieldData();
  crystalmesh::AddFieldString(fd, "CompressionMethod", GetMethodName(this->Settings.Method));
  crystalmesh::AddFieldValue(fd, "CompressionSweeps", report.Sweeps);
  crystalmesh::AddFieldValue(fd, "OptimizedNodeFraction", report.MeanOptimizedFraction);
  crystalmesh::AddFieldValue(fd, "FinestEdge", finestEdge);
  crystalmesh::AddFieldValue(fd, "MendCollapses", static_cast<double>(report.CollapsedEdges));
  crystalmesh::AddFieldValue(fd, "MendFlips", static_cast<double>(report.Flips));
  crystalmesh::AddFieldValue(fd, "MendSplits", static_cast<double>(report.SplitEdges));
  crystalmesh::AddFieldValue(fd, "BoundaryDistanceMax", report.MaxBoundaryDistance);
  const double tolerance = this->Settings.FitTolerance * finestEdge;
  // The landing leaves nodes at the tolerance itself; far from the origin the
  // coordinates' rounding adds a few of their ulps to that distance.
  double bounds[6];
  output->GetBounds(bounds);
  const double magnitude = std::abs(*std::max_element(bounds, bounds + 6,
    [](double x, double y) { return std::abs(x) < std::abs(y); }));
  const bool fits = report.MaxBoundaryDistance <=
    tolerance * (1 + 1e-9) + 64 * std::numeric_limits<double>::epsilon() * magnitude;
  crystalmesh::AddFieldInt(fd, "BoundaryFits", fits ? 1 : 0);
  const int method = this->Settings.Method;
  if (method == MASS_SPRING || method == FINITE_ELEMENT)
  {
    crystalmesh::AddFieldString(fd, "CompressionStop", physics.Fitted ? "fit" : "step limit");
    crystalmesh::AddFieldValue(fd, "TimeStep", physics.TimeStep);
    crystalmesh::AddFieldValue(fd, "ForceSteps", physics.ForceSteps);
    crystalmesh::AddFieldValue(fd, "MeanCGIterations", physics.MeanCGIterations);
    crystalmesh::AddFieldValue(fd, "LimitedAltitudes", static_cast<double>(physics.LimitedAltitudes));
    if (!physics.Fitted)
    {
      vtkWarningMacro("the physics-based compression stopped at MaxSteps ("
        << this->Settings.Physics.MaxSteps
        << ") before the boundary fitted and the mesh settled: raise MaxSteps");
    }
  }
  // BoundaryFits records the strict test. A near miss (within twice the
  // tolerance, as a node or two held back by the quality bounds leave it;
  // more sweeps do not move them) is not worth a warning on every run, nor
  // is the relax's standing off a level set's zero within RelaxDistance,
  // which was asked for: warn when the boundary clearly stays off the shape.
  // A flattened tet is where the selection left a tet with its four nodes
  // on one surface (it warns too), or where the shape or its materials are
  // finer than the lattice: say so rather than hand on a mesh a solver may
  // fail on in silence.
  // (The quality summary's minimum says whether to count them.)
  vtkDataArray* least = fd->GetArray("MeshMinDihedralAngle");
  vtkDataArray* angles = output->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* aspects = output->GetCellData()->GetArray("AspectRatio");
  if (method != NONE && least && least->GetComponent(0, 0) < FlatDihedralAngle && angles && aspects)
  {
    vtkIdType flat = 0;
    double worst = 180, aspect = 0;
    for (vtkIdType c = 0; c < angles->GetNumberOfTuples(); ++c)
    {
      const double a = angles->GetComponent(c, 0);
      if (a < FlatDihedralAngle)
      {
        ++flat;
        worst = std::min(worst, a);
        aspect = std::max(aspect, aspects->GetComponent(c, 0));
      }
    }
    if (flat > 0)
    {
      vtkWarningMacro(<< flat << (flat == 1 ? " tet is" : " tets are")
                      << " nearly flat (a dihedral angle below " << FlatDihedralAngle
                      << " degrees; the worst " << worst << " degrees, aspect ratio up to " << aspect
                      << "), which a solver may fail on: raise the lattice's NumberOfCells or the "
                         "refinement levels (MaxLevel) where the shape or its materials are finer "
                         "than the lattice");
    }
  }
  if (method != NONE &&
    report.MaxBoundaryDistance > std::max(2 * tolerance, report.RelaxBand + tolerance))
  {
    vtkWarningMacro("the boundary is up to " << report.MaxBoundaryDistance / finestEdge
      << " finest edges from the shape (tolerance " << this->Settings.FitTolerance
      << "): refine more (MaxLevel) where the shape has thin or sharp parts, or add FullSweeps");
  }
}

//------------------------------------------------------------------------------
void vtkBoundaryCompressor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const crystalmesh::OptimizationSettings& o = this->Settings.Optimization;
  const crystalmesh::PhysicsSettings& p = this->Settings.Physics;
  os << indent << "Method: " << GetMethodName(this->Settings.Method) << "\n";
  os << indent << "PartialSweeps: " << o.PartialSweeps << "\n";
  os << indent << "PartialFraction: " << o.PartialFraction << "\n";
  os << indent << "FullSweeps: " << o.FullSweeps << "\n";
  os << indent << "SkipFraction: " << o.SkipFraction << "\n";
  os << indent << "CapWeight: " << o.CapWeight << "\n";
  os << indent << "PolishSweeps: " << o.PolishSweeps << "\n";
  os << indent << "PolishQuality: " << o.PolishQuality << "\n";
  os << indent << "MendQuality: " << o.MendQuality << "\n";
  os << indent << "RelaxDistance: " << o.RelaxDistance << "\n";
  os << indent << "SoftMinSharpness: " << o.SoftMinSharpness << "\n";
  os << indent << "MaxMovesPerNode: " << o.MaxMovesPerNode << "\n";
  os << indent << "FitTolerance: " << this->Settings.FitTolerance << "\n";
  os << indent << "YoungsModulus: " << p.Material.YoungsModulus << "\n";
  os << indent << "PoissonRatio: " << p.Material.PoissonRatio << "\n";
  os << indent << "Density: " << p.Material.Density << "\n";
  os << indent << "Damping: " << p.Material.Damping << "\n";
  os << indent << "TimeStepFraction: " << p.TimeStepFraction << "\n";
  os << indent << "ForceStiffness: " << p.ForceStiffness << "\n";
  os << indent << "FinalPolish: " << p.FinalPolish << "\n";
  os << indent << "ForceSteps: " << p.ForceSteps << "\n";
  os << indent << "VelocityRate: " << p.VelocityRate << "\n";
  os << indent << "MaxSteps: " << p.MaxSteps << "\n";
}

//------------------------------------------------------------------------------
const char* vtkBoundaryCompressor::GetMethodName(int method)
{
  return crystalmesh::CompressionMethodName(method);
}
