// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEnvelopedNodeSelector.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkLevelSetSampler.h"
#include "vtkTetQuality.h"

#include "Selection/Selection.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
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
        crystalmesh::AlgorithmProgress(this, 0, 1), kept, report, error, &this->Materials))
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
  vtkTetQuality::MakeDisplayScalarsActive(output); // ParaView shows it coloured by AspectRatio (or Material)
  vtkFieldData* fd = output->GetFieldData();
  crystalmesh::AddFieldInt(fd, "SelectionPasses", report.Passes);
  crystalmesh::AddFieldInt(fd, "EdgesBisected", static_cast<int>(report.EdgesBisected));
  crystalmesh::AddFieldInt(fd, "NodesAdded", static_cast<int>(report.NodesAdded));
  crystalmesh::AddFieldInt(fd, "Manifold", final.NonManifold.empty());
  crystalmesh::AddFieldInt(fd, "NoTetWithFourBoundaryNodes", final.FourBoundary == 0);
  crystalmesh::AddFieldInt(fd, "NoInteriorEdgeJoiningBoundaryNodes", final.BadEdges.empty());
  if (!this->Materials.Empty())
  {
    this->AddMaterials(output, report);
  }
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
// Several materials: each kept tet's, and whether each material's sub-mesh
// has the section 6 topology (Core/Selection/Materials.h).
void vtkEnvelopedNodeSelector::AddMaterials(
  vtkUnstructuredGrid* output, const crystalmesh::SelectionReport& report)
{
  crystalmesh::AddMaterialRecords(output, this->Materials.Labels, report.Material);
  vtkFieldData* fd = output->GetFieldData();
  const crystalmesh::MaterialPartitionReport& m = report.Materials;
  crystalmesh::AddFieldInt(fd, "MaterialRepairMoves", static_cast<int>(m.Moves));
  crystalmesh::AddFieldInt(fd, "MaterialsManifold", m.NonManifoldNodes == 0);
  crystalmesh::AddFieldInt(fd, "MaterialsNoTetOnOnePatch", m.FourOnOnePatch == 0);
  crystalmesh::AddFieldInt(fd, "MaterialsNoInteriorEdgeOnOnePatch", m.InteriorEdgesOnOnePatch == 0);
  crystalmesh::AddFieldInt(fd, "MaterialsJunctionRule", m.JunctionFaults == 0);
  if (!m.Holds())
  {
    vtkWarningMacro("the materials' sub-meshes still break the topology after "
      << m.Moves << " repairs: " << m.NonManifoldNodes << " non-manifold nodes, "
      << m.InteriorEdgesOnOnePatch << " interior edges and " << m.FourOnOnePatch
      << " tets with all their nodes on one surface of their material's boundary, "
      << m.JunctionFaults << " faces or edges on one junction curve or point. Raise the "
         "lattice's NumberOfCells or the refinement levels (MaxLevel) so the lattice resolves "
         "every material");
  }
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
