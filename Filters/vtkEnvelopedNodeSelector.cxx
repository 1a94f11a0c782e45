// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEnvelopedNodeSelector.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkLevelSetSampler.h"
#include "vtkTetQuality.h"

#include "Selection/Selection.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkEnvelopedNodeSelector);

vtkEnvelopedNodeSelector::vtkEnvelopedNodeSelector() = default;

//------------------------------------------------------------------------------
bool vtkEnvelopedNodeSelector::Execute(vtkUnstructuredGrid* input,
  const vtkLevelSetSampler* levelSet, vtkInformationVector**, vtkUnstructuredGrid* output)
{
  // The hierarchy of the input, so that bisections can go through red-green.
  crystalmesh::RedGreenHierarchy hierarchy;
  int deepest = 0;
  if (!this->ReadHierarchy(input, nullptr, hierarchy, deepest))
  {
    return false;
  }
  crystalmesh::LatticeFrame frame = this->InputFrame;
  std::string error;
  std::vector<crystalmesh::EmittedTet> kept;
  crystalmesh::SelectionReport report;
  if (!crystalmesh::SelectEnvelopedTets(hierarchy, frame, levelSet->GetGrid(), this->Settings,
        crystalmesh::AlgorithmProgress(this, 0, 1), kept, report, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  // The kept tets, renumbered, with BoundaryNode and the repair's figures.
  crystalmesh::BuildLatticeGrid(kept, frame, &levelSet->GetGrid(), output);
  const crystalmesh::Topology& final = report.Final;
  auto boundary = crystalmesh::NewArray<vtkUnsignedCharArray>("BoundaryNode", output->GetNumberOfPoints());
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    boundary->SetValue(v, final.Boundary[v] ? 1 : 0);
  }
  output->GetPointData()->AddArray(boundary);
  vtkTetQuality::MakeAspectRatioActive(output); // ParaView shows it coloured by AspectRatio
  vtkFieldData* fd = output->GetFieldData();
  crystalmesh::AddFieldInt(fd, "SelectionPasses", report.Passes);
  crystalmesh::AddFieldInt(fd, "EdgesBisected", static_cast<int>(report.EdgesBisected));
  crystalmesh::AddFieldInt(fd, "NodesAdded", static_cast<int>(report.NodesAdded));
  crystalmesh::AddFieldInt(fd, "Manifold", final.NonManifold.empty());
  crystalmesh::AddFieldInt(fd, "NoTetWithFourBoundaryNodes", final.FourBoundary == 0);
  crystalmesh::AddFieldInt(fd, "NoInteriorEdgeJoiningBoundaryNodes", final.BadEdges.empty());
  this->UpdateProgress(1.0);
  if (!final.Holds())
  {
    // The mesh is output all the same, for a user to see where.
    vtkErrorMacro("after " << report.Passes << " passes the topology still fails: "
      << final.NonManifold.size() << " non-manifold boundary nodes, " << final.BadEdges.size()
      << " interior edges joining boundary nodes, " << final.FourBoundary
      << " tets with four boundary nodes. Raise the lattice's NumberOfCells or the refinement "
         "levels (MaxLevel), or MaxIterations");
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkEnvelopedNodeSelector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EnvelopeFraction: " << this->Settings.EnvelopeFraction << "\n";
  os << indent << "BisectionPasses: " << this->Settings.BisectionPasses << "\n";
  os << indent << "AddProblemNodes: " << (this->Settings.AddProblemNodes ? "On" : "Off") << "\n";
  os << indent << "AddDegreeThreeNodes: " << (this->Settings.AddDegreeThreeNodes ? "On" : "Off") << "\n";
  os << indent << "MaxIterations: " << this->Settings.MaxIterations << "\n";
}
