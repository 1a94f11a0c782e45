#include "vtkEnvelopedNodeSelector.h"

#include "vtkCellArray.h"
#include "vtkCrystalMeshLatticeGrid.h"
#include "vtkCrystalMeshRedGreen.h"
#include "vtkCrystalMeshSMP.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLevelSetSampler.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTetQuality.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unordered_set>
#include <vector>

vtkStandardNewMacro(vtkEnvelopedNodeSelector);

vtkEnvelopedNodeSelector::vtkEnvelopedNodeSelector()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SignedDistance");
}

//------------------------------------------------------------------------------
int vtkEnvelopedNodeSelector::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkImageData");
  return 1;
}

namespace
{
using Tet = std::array<vtkIdType, 4>;
using Edge = std::pair<vtkIdType, vtkIdType>;
constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

// The three requirements of section 6, measured on a set of tets.
struct Topology
{
  std::vector<char> Boundary; // per point
  std::vector<vtkIdType> NonManifold;
  std::vector<Edge> BadEdges; // interior edges joining two boundary nodes
  std::vector<vtkIdType> DegreeThree;
  vtkIdType FourBoundary = 0;
  bool Holds() const { return NonManifold.empty() && BadEdges.empty() && FourBoundary == 0; }
};

Topology Analyze(vtkIdType numPoints, const std::vector<Tet>& tets)
{
  Topology topo;
  topo.Boundary.assign(numPoints, 0);
  // Faces: sorted corners and the tet they come from.
  std::vector<std::array<vtkIdType, 3>> faces;
  faces.reserve(4 * tets.size());
  for (const Tet& t : tets)
  {
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<vtkIdType, 3> f;
      int n = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (k != skip)
        {
          f[n++] = t[k];
        }
      }
      std::sort(f.begin(), f.end());
      faces.push_back(f);
    }
  }
  vtkSMPTools::Sort(faces.begin(), faces.end());
  std::vector<std::array<vtkIdType, 3>> boundaryFaces;
  std::vector<char> nonManifold(numPoints, 0);
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i;
    while (j < faces.size() && faces[j] == faces[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      boundaryFaces.push_back(faces[i]);
    }
    else if (j - i > 2)
    {
      for (vtkIdType v : faces[i])
      {
        nonManifold[v] = 1;
      }
    }
    i = j;
  }
  // Boundary edges (each must bound exactly two boundary faces) and vertex links.
  std::vector<Edge> boundaryEdges;
  std::vector<std::array<vtkIdType, 3>> links; // centre, u, w
  for (const auto& f : boundaryFaces)
  {
    for (int k = 0; k < 3; ++k)
    {
      topo.Boundary[f[k]] = 1;
      boundaryEdges.push_back(MakeEdge(f[k], f[(k + 1) % 3]));
      links.push_back({ f[k], f[(k + 1) % 3], f[(k + 2) % 3] });
    }
  }
  vtkSMPTools::Sort(boundaryEdges.begin(), boundaryEdges.end());
  for (size_t i = 0; i < boundaryEdges.size();)
  {
    size_t j = i;
    while (j < boundaryEdges.size() && boundaryEdges[j] == boundaryEdges[i])
    {
      ++j;
    }
    if (j - i != 2)
    {
      nonManifold[boundaryEdges[i].first] = nonManifold[boundaryEdges[i].second] = 1;
    }
    i = j;
  }
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());
  // A manifold boundary vertex's link is one cycle.
  vtkSMPTools::Sort(links.begin(), links.end());
  for (size_t i = 0; i < links.size();)
  {
    size_t j = i;
    std::map<vtkIdType, std::vector<vtkIdType>> adjacency;
    while (j < links.size() && links[j][0] == links[i][0])
    {
      adjacency[links[j][1]].push_back(links[j][2]);
      adjacency[links[j][2]].push_back(links[j][1]);
      ++j;
    }
    const vtkIdType centre = links[i][0];
    bool cycle = true;
    for (const auto& a : adjacency)
    {
      cycle = cycle && a.second.size() == 2;
    }
    if (cycle)
    {
      // Walk from one link vertex; a single cycle visits them all.
      size_t visited = 1;
      vtkIdType previous = adjacency.begin()->first, current = adjacency.begin()->second[0];
      while (current != adjacency.begin()->first && visited <= adjacency.size())
      {
        const auto& next = adjacency[current];
        const vtkIdType step = next[0] == previous ? next[1] : next[0];
        previous = current;
        current = step;
        ++visited;
      }
      cycle = visited == adjacency.size();
    }
    if (!cycle)
    {
      nonManifold[centre] = 1;
    }
    if (adjacency.size() == 3)
    {
      topo.DegreeThree.push_back(centre);
    }
    i = j;
  }
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    if (nonManifold[v])
    {
      topo.NonManifold.push_back(v);
    }
  }
  // Interior edges joining two boundary nodes; tets with four boundary nodes.
  std::vector<Edge> edges;
  edges.reserve(6 * tets.size());
  for (const Tet& t : tets)
  {
    bool all = true;
    for (vtkIdType v : t)
    {
      all = all && topo.Boundary[v];
    }
    topo.FourBoundary += all ? 1 : 0;
    for (const auto& e : TetEdges)
    {
      if (topo.Boundary[t[e[0]]] && topo.Boundary[t[e[1]]])
      {
        edges.push_back(MakeEdge(t[e[0]], t[e[1]]));
      }
    }
  }
  vtkSMPTools::Sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const Edge& e : edges)
  {
    if (!std::binary_search(boundaryEdges.begin(), boundaryEdges.end(), e))
    {
      topo.BadEdges.push_back(e);
    }
  }
  return topo;
}

}

//------------------------------------------------------------------------------
int vtkEnvelopedNodeSelector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  crystalmesh::UseAllCores();
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  crystalmesh::LatticeFrame frame;
  std::string error;
  if (!crystalmesh::ReadLatticeFrame(input, frame, error))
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

  // The hierarchy of the input, so that bisections can go through red-green.
  crystalmesh::RedGreenHierarchy hierarchy;
  int deepest = 0;
  if (!crystalmesh::LeavesFromGrid(input, frame, nullptr, hierarchy, deepest, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  std::vector<uint8_t> masks;
  std::vector<crystalmesh::EmittedTet> emitted;
  vtkNew<vtkUnstructuredGrid> current;
  auto rebuild = [&]() {
    hierarchy.Canonicalize();
    hierarchy.Close(masks);
    emitted = hierarchy.Emit(masks);
    crystalmesh::BuildLatticeGrid(emitted, frame, sampler, current);
  };
  rebuild();

  std::unordered_set<uint64_t> added; // nodes enveloped by the repair, by lattice key
  int passes = 0, bisections = 0;
  size_t edgesBisected = 0, nodesAdded = 0;
  std::vector<Tet> kept;
  std::vector<size_t> keptFrom; // index into `emitted`
  Topology topo;
  for (;; ++passes)
  {
    this->UpdateProgress(0.9 * passes / this->MaxIterations);
    if (this->GetAbortExecute())
    {
      vtkErrorMacro("selection aborted");
      return 0;
    }
    const vtkIdType numPoints = current->GetNumberOfPoints();
    vtkDataArray* phi = current->GetPointData()->GetArray("SignedDistance");
    vtkDataArray* coords = current->GetPointData()->GetArray("LatticeCoordinates");
    const std::vector<Tet> tets = crystalmesh::TetsOf(current);

    // Enveloped: inside, and every incident edge at least EnvelopeFraction inside.
    std::vector<char> enveloped(numPoints);
    for (vtkIdType v = 0; v < numPoints; ++v)
    {
      enveloped[v] = phi->GetComponent(v, 0) < 0;
    }
    const double fraction = this->EnvelopeFraction;
    for (const Tet& t : tets)
    {
      for (const auto& e : TetEdges)
      {
        const vtkIdType a = t[e[0]], b = t[e[1]];
        const double pa = phi->GetComponent(a, 0), pb = phi->GetComponent(b, 0);
        if (pa < 0 && pb >= 0 && pa / (pa - pb) < fraction)
        {
          enveloped[a] = 0;
        }
        if (pb < 0 && pa >= 0 && pb / (pb - pa) < fraction)
        {
          enveloped[b] = 0;
        }
      }
    }
    for (vtkIdType v = 0; v < numPoints; ++v)
    {
      double c[3];
      coords->GetTuple(v, c);
      const crystalmesh::LatticePoint p = { static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]),
        static_cast<int32_t>(c[2]) };
      if (added.count(crystalmesh::RedGreenHierarchy::Key(p)))
      {
        enveloped[v] = 1;
      }
    }
    kept.clear();
    keptFrom.clear();
    for (size_t c = 0; c < tets.size(); ++c)
    {
      const Tet& t = tets[c];
      if (enveloped[t[0]] || enveloped[t[1]] || enveloped[t[2]] || enveloped[t[3]])
      {
        kept.push_back(t);
        keptFrom.push_back(c);
      }
    }
    if (kept.empty())
    {
      vtkErrorMacro("no node is enveloped (inside the shape with every edge at least "
        << this->EnvelopeFraction << " inside): the lattice is too coarse for the shape. Raise "
        << "the number of cells (--cells) or the refinement levels (--levels)");
      return 0;
    }
    topo = Analyze(numPoints, kept);
    const bool degreeThree = this->AddDegreeThreeNodes && !topo.DegreeThree.empty();
    if ((topo.Holds() && !degreeThree) || passes + 1 >= this->MaxIterations)
    {
      break;
    }

    if (!topo.Holds() && bisections < this->BisectionPasses)
    {
      // Bisect the bad interior edges and every kept edge at a non-manifold node.
      std::vector<char> badNode(numPoints, 0);
      for (vtkIdType v : topo.NonManifold)
      {
        badNode[v] = 1;
      }
      // Edge -> a kept tet holding it, for just the edges to bisect.
      std::set<Edge> bad(topo.BadEdges.begin(), topo.BadEdges.end());
      std::map<Edge, size_t> toBisect;
      for (size_t k = 0; k < kept.size(); ++k)
      {
        for (const auto& e : TetEdges)
        {
          const Edge edge = MakeEdge(kept[k][e[0]], kept[k][e[1]]);
          if (badNode[edge.first] || badNode[edge.second] || bad.count(edge))
          {
            toBisect.emplace(edge, k);
          }
        }
      }
      auto pointOf = [&](vtkIdType v) {
        double c[3];
        coords->GetTuple(v, c);
        return crystalmesh::LatticePoint{ static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]),
          static_cast<int32_t>(c[2]) };
      };
      // Finer points need one more level of integer resolution.
      hierarchy.RefineUnits(1);
      frame.Unit *= 0.5;
      std::unordered_set<uint64_t> scaledAdded;
      for (uint64_t k : added)
      {
        auto p = crystalmesh::RedGreenHierarchy::Unkey(k);
        scaledAdded.insert(crystalmesh::RedGreenHierarchy::Key({ 2 * p[0], 2 * p[1], 2 * p[2] }));
      }
      added.swap(scaledAdded);
      std::vector<char> split(hierarchy.Leaves.size(), 0);
      for (const auto& b : toBisect)
      {
        auto p = pointOf(b.first.first), q = pointOf(b.first.second);
        for (auto* x : { &p, &q })
        {
          for (auto& c : *x)
          {
            c *= 2;
          }
        }
        const int64_t leaf = emitted[keptFrom[b.second]].Leaf;
        const auto& corners = hierarchy.Leaves[leaf].V;
        const bool leafEdge = std::find(corners.begin(), corners.end(), p) != corners.end() &&
          std::find(corners.begin(), corners.end(), q) != corners.end();
        if (leafEdge)
        {
          hierarchy.Forced.insert(
            crystalmesh::RedGreenHierarchy::Key(crystalmesh::RedGreenHierarchy::Midpoint(p, q)));
        }
        else
        {
          split[leaf] = 1; // an edge inside a green family: refine its red parent
        }
      }
      hierarchy.SplitLeaves(split);
      edgesBisected += toBisect.size();
      ++bisections;
      rebuild();
      continue;
    }

    // Add nodes to the enveloped set.
    size_t before = added.size();
    auto addNode = [&](vtkIdType v) {
      double c[3];
      coords->GetTuple(v, c);
      added.insert(crystalmesh::RedGreenHierarchy::Key(
        { static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]), static_cast<int32_t>(c[2]) }));
    };
    if (this->AddProblemNodes)
    {
      for (vtkIdType v : topo.NonManifold)
      {
        addNode(v);
      }
      for (const Edge& e : topo.BadEdges)
      {
        addNode(phi->GetComponent(e.first, 0) <= phi->GetComponent(e.second, 0) ? e.first : e.second);
      }
    }
    if (this->AddDegreeThreeNodes)
    {
      for (vtkIdType v : topo.DegreeThree)
      {
        addNode(v);
      }
    }
    nodesAdded += added.size() - before;
    if (added.size() == before)
    {
      break; // nothing left to try
    }
  }

  // ---- Output: the kept tets, renumbered, with BoundaryNode.
  std::vector<crystalmesh::EmittedTet> keptTets;
  keptTets.reserve(keptFrom.size());
  for (size_t k : keptFrom)
  {
    keptTets.push_back(emitted[k]);
  }
  crystalmesh::BuildLatticeGrid(keptTets, frame, sampler, output);
  const Topology final = Analyze(output->GetNumberOfPoints(), crystalmesh::TetsOf(output));
  vtkNew<vtkUnsignedCharArray> boundary;
  boundary->SetName("BoundaryNode");
  boundary->SetNumberOfTuples(output->GetNumberOfPoints());
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    boundary->SetValue(v, final.Boundary[v] ? 1 : 0);
  }
  output->GetPointData()->AddArray(boundary);
  vtkTetQuality::MakeAspectRatioActive(output); // ParaView shows it coloured by AspectRatio
  auto addFigure = [&](const char* name, double value) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(static_cast<int>(value));
    output->GetFieldData()->AddArray(a);
  };
  addFigure("SelectionPasses", passes + 1);
  addFigure("EdgesBisected", static_cast<double>(edgesBisected));
  addFigure("NodesAdded", static_cast<double>(nodesAdded));
  addFigure("Manifold", final.NonManifold.empty());
  addFigure("NoTetWithFourBoundaryNodes", final.FourBoundary == 0);
  addFigure("NoInteriorEdgeJoiningBoundaryNodes", final.BadEdges.empty());
  this->UpdateProgress(1.0);
  if (!final.Holds())
  {
    vtkErrorMacro("after " << passes + 1 << " passes the topology still fails: "
      << final.NonManifold.size() << " non-manifold boundary nodes, " << final.BadEdges.size()
      << " interior edges joining boundary nodes, " << final.FourBoundary
      << " tets with four boundary nodes. Raise --cells or --levels, or MaxIterations");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkEnvelopedNodeSelector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EnvelopeFraction: " << this->EnvelopeFraction << "\n";
  os << indent << "BisectionPasses: " << this->BisectionPasses << "\n";
  os << indent << "AddProblemNodes: " << (this->AddProblemNodes ? "On" : "Off") << "\n";
  os << indent << "AddDegreeThreeNodes: " << (this->AddDegreeThreeNodes ? "On" : "Off") << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
}
