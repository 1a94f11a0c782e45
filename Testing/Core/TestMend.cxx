// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the mend (Core/Compression/Mend.h): on a Kuhn box with one node
// pushed out of shape, the edge collapses and flips remove the bad tets,
// keep the box whole (volume, boundary) and every rule of the selection, and
// keep the surviving nodes where they were (an edge split may move interior
// ones, never a boundary node).
#include "TestHarness.h"
#include "TestMeshes.h"
#include "Common/TetQuality.h"
#include "Compression/Mend.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
using crystalmesh::CompressionMesh;

const crystalmesh::QualityMetric Shape = crystalmesh::QualityMetric::ShapeQuality();

struct Figures
{
  double WorstAspect = 0, WorstShape = 1e300, Volume = 0, MinDihedral = 180, MaxDihedral = 0;
  int Inverted = 0, FourBoundary = 0, InteriorBoundaryEdges = 0;
  size_t BoundaryFaces = 0;
};

Figures Measure(const CompressionMesh& mesh)
{
  Figures f;
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (const auto& t : mesh.Tets)
  {
    const crystalmesh::TetQuality q = crystalmesh::ComputeTetQuality(
      mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data());
    const double aspect = q.AspectRatio, volume = q.Volume;
    f.WorstAspect = std::max(f.WorstAspect, aspect);
    f.MinDihedral = std::min(f.MinDihedral, q.MinDihedral);
    f.MaxDihedral = std::max(f.MaxDihedral, q.MaxDihedral);
    f.WorstShape = std::min(f.WorstShape, crystalmesh::TetOptimizationQuality(mesh.X[t[0]].data(),
      mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data(), Shape));
    f.Volume += volume;
    f.Inverted += volume <= 0 ? 1 : 0;
    int boundary = 0;
    for (vtkIdType v : t)
    {
      boundary += mesh.Boundary[v];
    }
    f.FourBoundary += boundary == 4 ? 1 : 0;
    for (const auto& e : crystalmesh::TetEdges)
    {
      edges.insert(std::minmax(t[e[0]], t[e[1]]));
    }
  }
  std::set<std::pair<vtkIdType, vtkIdType>> boundaryEdges;
  for (const auto& t : mesh.Faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      boundaryEdges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    }
  }
  for (const auto& e : edges)
  {
    f.InteriorBoundaryEdges +=
      mesh.Boundary[e.first] && mesh.Boundary[e.second] && !boundaryEdges.count(e) ? 1 : 0;
  }
  f.BoundaryFaces = mesh.Faces.size();
  return f;
}

// Push node `node` of a 3x3x3 Kuhn box by `shift` and mend what is below
// shape quality `limit`.
void PushAndMend(const char* what, vtkIdType node, const std::array<double, 3>& shift, double limit)
{
  CompressionMesh mesh = crystalmesh_test::KuhnBox(3, 3, 3);
  for (int k = 0; k < 3; ++k)
  {
    mesh.X[node][k] += shift[k];
  }
  const CompressionMesh input = mesh;
  const Figures before = Measure(mesh);
  CHECK(before.Inverted == 0 && before.WorstShape < limit,
    what << ": the pushed box has no inverted tet and a tet below " << limit << " (worst "
         << before.WorstShape << ")");
  const auto metric = Shape;
  // The shape is the box [0, 3]^3: distance to its surface.
  const crystalmesh::ShapeDistance box = [](const double* x) {
    double inside = 3, outside = 0;
    for (int k = 0; k < 3; ++k)
    {
      inside = std::min({ inside, x[k], 3 - x[k] });
      const double out = std::max({ 0.0, -x[k], x[k] - 3 });
      outside += out * out;
    }
    return outside > 0 ? std::sqrt(outside) : std::abs(inside);
  };
  const double maxDeviation = crystalmesh::WorstDeviation(mesh, box, 1e-9);
  crystalmesh::MendReport total;
  for (int round = 0; round < 8; ++round)
  {
    // As the optimizer does: four rounds of collapses and flips, then four
    // that may split too.
    const Figures was = Measure(mesh);
    const auto r = crystalmesh::MendBadTets(
      mesh, limit, metric, box, maxDeviation, nullptr, nullptr, round >= 4);
    total.Collapses += r.Collapses;
    total.Flips += r.Flips;
    total.Splits += r.Splits;
    // A split makes no figure of the tets it changes worse than they were,
    // so a round of splits alone cannot make the mesh's worst figures worse.
    if (r.Splits > 0 && r.Collapses + r.Flips == 0)
    {
      const Figures is = Measure(mesh);
      CHECK(is.WorstAspect <= was.WorstAspect && is.WorstShape >= was.WorstShape &&
          is.MinDihedral >= was.MinDihedral && is.MaxDihedral <= was.MaxDihedral,
        what << ": a round of splits made the worst figures worse");
      std::cout << what << ": a round of " << r.Splits << " splits, worst shape quality "
                << was.WorstShape << " -> " << is.WorstShape << "\n";
    }
  }
  const Figures after = Measure(mesh);
  std::cout << what << ": worst aspect " << before.WorstAspect << " -> " << after.WorstAspect
            << ", shape quality " << before.WorstShape << " -> " << after.WorstShape << " by " << total.Collapses << " collapses, " << total.Flips << " flips and " << total.Splits
            << " splits\n";
  CHECK(total.Collapses + total.Flips + total.Splits > 0, what << ": nothing was mended");
  CHECK(after.WorstAspect < before.WorstAspect, what << ": the worst aspect ratio did not fall");
  CHECK(after.WorstShape > before.WorstShape, what << ": the worst shape quality did not rise");
  CHECK(after.Inverted == 0, what << ": " << after.Inverted << " inverted tets");
  CHECK(std::abs(after.Volume - 27) < 1e-9, what << ": the box's volume is " << after.Volume);
  CHECK(after.FourBoundary <= before.FourBoundary,
    what << ": tets with four boundary nodes " << before.FourBoundary << " -> " << after.FourBoundary);
  CHECK(after.InteriorBoundaryEdges <= before.InteriorBoundaryEdges,
    what << ": interior edges joining boundary nodes " << before.InteriorBoundaryEdges << " -> "
         << after.InteriorBoundaryEdges);
  // Boundary collapses remove two boundary triangles each; flips none.
  CHECK(after.BoundaryFaces <= before.BoundaryFaces, what << ": boundary triangles were added");
  CHECK(input.NumberOfNodes() - mesh.NumberOfNodes() == total.Collapses - total.Splits,
    what << ": each collapse removes one node, each split adds one");
  // Collapses and flips move no node; a split moves only interior ones
  // (and its new node takes an interior node's arrays).
  bool kept = mesh.InputNode.size() == mesh.X.size() && mesh.InputTet.size() == mesh.Tets.size();
  for (vtkIdType i = 0; kept && i < mesh.NumberOfNodes(); ++i)
  {
    const vtkIdType from = mesh.InputNode[i];
    kept = from >= 0 && from < input.NumberOfNodes() &&
      (mesh.X[i] == input.X[from] || (total.Splits > 0 && !mesh.Boundary[i] && !input.Boundary[from]));
  }
  CHECK(kept, what << ": a surviving node moved, or InputNode does not name it");
  for (vtkIdType t : mesh.InputTet)
  {
    CHECK(t >= 0 && t < static_cast<vtkIdType>(input.Tets.size()), what << ": InputTet out of range");
  }
  // A limit below the worst tet changes nothing.
  const auto none = crystalmesh::MendBadTets(mesh, after.WorstShape, metric, box, maxDeviation);
  CHECK(none.Collapses + none.Flips + none.Splits == 0, what << ": changes with no tet below the limit");
}
}

int main()
{
  // Node (1,1,1) is interior; (2,1,1) is its neighbour along x: crowd them.
  const vtkIdType interior = 1 + 4 * (1 + 4 * 1);
  PushAndMend("interior node crowding its neighbour", interior, { 0.8, 0, 0 }, 0.5);
  // Node (1,1,0) is on the bottom face: crowd it towards (2,1,0) within the face.
  const vtkIdType onFace = 1 + 4 * 1;
  PushAndMend("boundary node crowding its neighbour", onFace, { 0.8, 0, 0 }, 0.5);
  // Node (1,1,1) pressed towards the bottom face: flat tets under it.
  PushAndMend("interior node pressed flat", interior, { 0.1, 0.25, -0.7 }, 0.5);
  return TEST_RESULT();
}
