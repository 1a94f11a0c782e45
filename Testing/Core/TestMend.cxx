// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the mend (Core/Compression/Mend.h): on a Kuhn box with one node
// pushed out of shape, the edge collapses and flips remove the bad tets,
// keep the box whole (volume, boundary) and every rule of the selection, and
// keep the surviving nodes where they were (an edge split, and a collapse
// with moves, may move interior ones, never a boundary node). Jittered boxes
// take collapses with moves too, and keep every rule. With two materials,
// they mend within one material and leave the interface as it is. After
// every round, the mesh the mend updated in place (CompressionMesh::Change)
// is the one a full Build of its points and tets gives.
#include "TestHarness.h"
#include "TestMeshes.h"
#include "Common/TetQuality.h"
#include "Compression/Mend.h"
#include "LevelSet/MaterialLevelSets.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>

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

// The mend updates the mesh's faces and adjacency around its changes only:
// they must be those a full Build gives.
void CheckAsBuilt(const std::string& what, const CompressionMesh& mesh)
{
  CompressionMesh built;
  std::string error;
  CHECK(built.Build(mesh.X, mesh.Tets, error, mesh.Material), what << ": " << error);
  CHECK(built.Tets == mesh.Tets, what << ": a tet's corners are not in the order Build gives");
  CHECK(built.Faces == mesh.Faces && built.Interface == mesh.Interface,
    what << ": the boundary triangles differ from those Build finds (" << mesh.Faces.size()
         << " against " << built.Faces.size() << ")");
  CHECK(built.Boundary == mesh.Boundary && built.Regions == mesh.Regions,
    what << ": the boundary nodes or their regions differ from Build's");
  const std::pair<const crystalmesh::Adjacency*, const crystalmesh::Adjacency*> tables[] = {
    { &built.NodeTets, &mesh.NodeTets }, { &built.NodeFaces, &mesh.NodeFaces },
    { &built.NodeNodes, &mesh.NodeNodes }
  };
  for (const auto& t : tables)
  {
    CHECK(t.first->Start == t.second->Start && t.first->Items == t.second->Items,
      what << ": the node-to-tet, -face or -node table differs from Build's");
  }
}

// Move the nodes of a 3x3x3 Kuhn box by `shift` and mend what is below
// shape quality `limit`; the totals of the rounds. `pushed`: the shift made a
// bad tet, which the mend must better; otherwise (a jitter) a box the shift
// folded is left out, and the mend must only keep every rule.
crystalmesh::MendReport ShiftAndMend(const std::string& what,
  const std::function<void(std::vector<crystalmesh::Point>&)>& shift, double limit, bool pushed)
{
  const CompressionMesh box = crystalmesh_test::KuhnBox(3, 3, 3);
  std::vector<crystalmesh::Point> points = box.X;
  shift(points);
  CompressionMesh mesh;
  std::string error;
  CHECK(mesh.Build(points, box.Tets, error), what << ": " << error);
  const CompressionMesh input = mesh;
  const Figures before = Measure(mesh);
  crystalmesh::MendReport total;
  if (!pushed && (before.Inverted > 0 || std::abs(before.Volume - 27) > 1e-9))
  {
    return total; // folded: no input the mend is for
  }
  CHECK(before.Inverted == 0 && (!pushed || before.WorstShape < limit),
    what << ": the shifted box has no inverted tet and a tet below " << limit << " (worst "
         << before.WorstShape << ")");
  const auto metric = Shape;
  // The shape is the box [0, 3]^3: distance to its surface.
  const crystalmesh::ShapeDistance distance = [](const double* x) {
    double inside = 3, outside = 0;
    for (int k = 0; k < 3; ++k)
    {
      inside = std::min({ inside, x[k], 3 - x[k] });
      const double out = std::max({ 0.0, -x[k], x[k] - 3 });
      outside += out * out;
    }
    return outside > 0 ? std::sqrt(outside) : std::abs(inside);
  };
  const double maxDeviation = crystalmesh::WorstDeviation(mesh, distance, 1e-9);
  for (int round = 0; round < 8; ++round)
  {
    // As the optimizer does: four rounds of collapses and flips, then four
    // that may split too.
    const Figures was = Measure(mesh);
    const auto r = crystalmesh::MendBadTets(
      mesh, limit, metric, distance, maxDeviation, nullptr, nullptr, round >= 4);
    CheckAsBuilt(what + ", round " + std::to_string(round), mesh);
    total.Collapses += r.Collapses;
    total.Flips += r.Flips;
    total.Splits += r.Splits;
    // A split (and a collapse that moves nodes) makes no figure of the tets
    // it changes worse than they were or than the worst of the tets the
    // round leaves alone, so a round of them cannot make the mesh's worst
    // figures worse.
    total.SettledCollapses += r.SettledCollapses;
    if (r.Splits + r.SettledCollapses > 0 && r.Collapses == r.SettledCollapses && r.Flips == 0)
    {
      const Figures is = Measure(mesh);
      CHECK(is.WorstAspect <= was.WorstAspect && is.WorstShape >= was.WorstShape &&
          is.MinDihedral >= was.MinDihedral && is.MaxDihedral <= was.MaxDihedral,
        what << ": a round of splits and settled collapses made the worst figures worse");
      std::cout << what << ": a round of " << r.Splits << " splits and " << r.SettledCollapses
                << " settled collapses, worst shape quality "
                << was.WorstShape << " -> " << is.WorstShape << "\n";
    }
  }
  const Figures after = Measure(mesh);
  std::cout << what << ": worst aspect " << before.WorstAspect << " -> " << after.WorstAspect
            << ", shape quality " << before.WorstShape << " -> " << after.WorstShape << " by " << total.Collapses << " collapses (" << total.SettledCollapses << " settled), " << total.Flips << " flips and " << total.Splits
            << " splits\n";
  if (pushed)
  {
    CHECK(total.Collapses + total.Flips + total.Splits > 0, what << ": nothing was mended");
    CHECK(after.WorstAspect < before.WorstAspect, what << ": the worst aspect ratio did not fall");
    CHECK(after.WorstShape > before.WorstShape, what << ": the worst shape quality did not rise");
  }
  // Every change replaces tets by better ones than the worst it replaces.
  CHECK(after.WorstShape >= before.WorstShape, what << ": the worst shape quality fell");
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
  // Flips move no node; a split and a collapse move only interior ones (in
  // the split rounds), and a split's new node takes an interior node's arrays.
  bool kept = mesh.InputNode.size() == mesh.X.size() && mesh.InputTet.size() == mesh.Tets.size();
  for (vtkIdType i = 0; kept && i < mesh.NumberOfNodes(); ++i)
  {
    const vtkIdType from = mesh.InputNode[i];
    kept = from >= 0 && from < input.NumberOfNodes() &&
      (mesh.X[i] == input.X[from] || (!mesh.Boundary[i] && !input.Boundary[from]));
  }
  CHECK(kept, what << ": a surviving node moved, or InputNode does not name it");
  for (vtkIdType t : mesh.InputTet)
  {
    CHECK(t >= 0 && t < static_cast<vtkIdType>(input.Tets.size()), what << ": InputTet out of range");
  }
  // A limit below the worst tet changes nothing.
  const auto none = crystalmesh::MendBadTets(mesh, after.WorstShape, metric, distance, maxDeviation);
  CHECK(none.Collapses + none.Flips + none.Splits == 0, what << ": changes with no tet below the limit");
  return total;
}

// Push node `node` of the box by `shift`.
void PushAndMend(const char* what, vtkIdType node, const std::array<double, 3>& shift, double limit)
{
  ShiftAndMend(
    what,
    [&](std::vector<crystalmesh::Point>& x) {
      for (int k = 0; k < 3; ++k)
      {
        x[node][k] += shift[k];
      }
    },
    limit, true);
}

// Boxes whose inside nodes, and the nodes inside their faces (within the
// face), are jittered (a fixed sequence): crowded nodes of every kind, as
// compression leaves them, for the collapses with moves too.
void JitteredBoxes()
{
  uint64_t state = 2024;
  auto jitter = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.6 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
  };
  crystalmesh::MendReport all;
  int mended = 0;
  for (int n = 0; n < 40; ++n)
  {
    const auto r = ShiftAndMend("jittered one-material box " + std::to_string(n),
      [&](std::vector<crystalmesh::Point>& x) {
        for (auto& p : x)
        {
          for (int c = 0; c < 3; ++c)
          {
            if (p[c] > 0 && p[c] < 3 && (p[(c + 1) % 3] > 0 && p[(c + 1) % 3] < 3 ? 1 : 0) +
                  (p[(c + 2) % 3] > 0 && p[(c + 2) % 3] < 3 ? 1 : 0) >= 1)
            {
              p[c] += jitter(); // inside the box, or within a face
            }
          }
        }
      },
      0.5, false);
    mended += r.Collapses + r.Flips + r.Splits > 0 ? 1 : 0;
    all.Collapses += r.Collapses;
    all.SettledCollapses += r.SettledCollapses;
    all.Flips += r.Flips;
    all.Splits += r.Splits;
  }
  std::cout << "jittered boxes: " << mended << " of 40 mended, by " << all.Collapses
            << " collapses (" << all.SettledCollapses << " settled), " << all.Flips
            << " flips and " << all.Splits << " splits\n";
  CHECK(mended >= 20, "jittered boxes: only " << mended << " of 40 were mended");
  CHECK(all.SettledCollapses > 0, "jittered boxes: no collapse with moves was taken");
}

// Per material, its volume; and the interface triangles (between tets of
// two materials), named by their input nodes.
void Materials(const CompressionMesh& mesh, std::vector<double>& volumes,
  std::set<std::array<vtkIdType, 3>>& interface)
{
  volumes.assign(2, 0.0);
  std::map<std::array<vtkIdType, 3>, std::set<int>> faceMaterials;
  for (size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    const auto& t = mesh.Tets[c];
    volumes[mesh.Material[c]] += crystalmesh::ComputeTetQuality(
      mesh.X[t[0]].data(), mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data())
                                   .Volume;
    for (int k = 0; k < 4; ++k)
    {
      std::array<vtkIdType, 3> f;
      for (int j = 0, n = 0; j < 4; ++j)
      {
        if (j != k)
        {
          f[n++] = mesh.InputNode[t[j]];
        }
      }
      std::sort(f.begin(), f.end());
      faceMaterials[f].insert(mesh.Material[c]);
    }
  }
  interface.clear();
  for (const auto& fm : faceMaterials)
  {
    if (fm.second.size() == 2)
    {
      interface.insert(fm.first);
    }
  }
}

// The worst shape quality of the tets with no node on an interface (their
// nodes inside their material or on the outer boundary).
double WorstAwayFromInterface(const CompressionMesh& mesh)
{
  double worst = 1e300;
  for (size_t c = 0; c < mesh.Tets.size(); ++c)
  {
    const auto& t = mesh.Tets[c];
    const uint64_t own = (uint64_t(1) << mesh.Material[c]) | (uint64_t(1) << crystalmesh::OutsideRegion);
    if (std::none_of(t.begin(), t.end(), [&](vtkIdType v) { return mesh.Regions[v] & ~own; }))
    {
      worst = std::min(worst, crystalmesh::TetOptimizationQuality(mesh.X[t[0]].data(),
        mesh.X[t[1]].data(), mesh.X[t[2]].data(), mesh.X[t[3]].data(), Shape));
    }
  }
  return worst;
}

// Two materials in a 5x3x3 Kuhn box, x < 4 and x > 4, with `shift` applied
// to its nodes, mended below shape quality 0.5: each material keeps its
// volume, the interface its triangles, and Material follows the tets. (A
// change at the interface would flip an interface face away, or give the
// tets on one side the material of those on the other.) Returns the mesh
// (empty if the shift folded the box), and in `worstAwayBefore`, if given,
// WorstAwayFromInterface before the mend.
CompressionMesh MendTwoMaterials(const std::string& what,
  const std::function<void(std::vector<crystalmesh::Point>&)>& shift,
  double* worstAwayBefore = nullptr)
{
  const CompressionMesh box = crystalmesh_test::KuhnBox(5, 3, 3);
  std::vector<int> material;
  for (const auto& t : box.Tets)
  {
    const double x = (box.X[t[0]][0] + box.X[t[1]][0] + box.X[t[2]][0] + box.X[t[3]][0]) / 4;
    material.push_back(x < 4 ? 0 : 1);
  }
  std::vector<crystalmesh::Point> points = box.X;
  shift(points);
  CompressionMesh mesh;
  std::string error;
  CHECK(mesh.Build(points, box.Tets, error, material), what << ": " << error);
  std::vector<double> volumesBefore, volumesAfter;
  std::set<std::array<vtkIdType, 3>> interfaceBefore, interfaceAfter;
  Materials(mesh, volumesBefore, interfaceBefore);
  if (Measure(mesh).Inverted > 0 || std::abs(volumesBefore[0] + volumesBefore[1] - 45) > 1e-9)
  {
    return CompressionMesh(); // the shift folded the box: no input the mend is for
  }
  if (worstAwayBefore)
  {
    *worstAwayBefore = WorstAwayFromInterface(mesh);
  }
  const crystalmesh::ShapeDistance distance = [](const double* x) {
    double inside = 1e300;
    for (int k = 0; k < 3; ++k)
    {
      inside = std::min({ inside, x[k], (k == 0 ? 5 : 3) - x[k] });
    }
    return std::abs(inside);
  };
  const double maxDeviation = crystalmesh::WorstDeviation(mesh, distance, 1e-9);
  for (int round = 0; round < 8; ++round)
  {
    crystalmesh::MendBadTets(mesh, 0.5, Shape, distance, maxDeviation, nullptr, nullptr, round >= 4);
    CheckAsBuilt(what + ", round " + std::to_string(round), mesh);
  }
  CHECK(mesh.Material.size() == mesh.Tets.size() && mesh.Regions.size() == mesh.X.size(),
    what << ": Material or Regions no longer follow the tets and nodes");
  Materials(mesh, volumesAfter, interfaceAfter);
  CHECK(Measure(mesh).Inverted == 0, what << ": inverted tets");
  for (int m = 0; m < 2; ++m)
  {
    CHECK(std::abs(volumesAfter[m] - volumesBefore[m]) < 1e-9,
      what << ": material " << m << "'s volume " << volumesBefore[m] << " -> " << volumesAfter[m]);
  }
  CHECK(interfaceAfter == interfaceBefore, what << ": the interface's triangles changed ("
                                                << interfaceBefore.size() << " -> "
                                                << interfaceAfter.size() << ")");
  return mesh;
}

void MendWithMaterials()
{
  auto id = [](int i, int j, int k) { return static_cast<vtkIdType>(i + 6 * (j + 4 * k)); };
  // A node crowding its neighbour inside material 0 is mended as with one
  // material; an interface node crowding its neighbour is left as it is.
  double worstAwayBefore = 0;
  const CompressionMesh mesh = MendTwoMaterials(
    "two materials",
    [&](std::vector<crystalmesh::Point>& x) {
      x[id(1, 1, 1)][0] += 0.8;
      x[id(4, 1, 1)][0] -= 0.8;
    },
    &worstAwayBefore);
  CHECK(mesh.NumberOfNodes() > 0, "two materials: the pushed box is folded");
  const double worstAway = WorstAwayFromInterface(mesh), worst = Measure(mesh).WorstShape;
  std::cout << "two materials: worst shape quality away from the interface " << worstAwayBefore
            << " -> " << worstAway << ", at the interface " << worst << "\n";
  CHECK(worstAway > worstAwayBefore && worstAway > worst,
    "two materials: away from the interface the worst shape quality went "
      << worstAwayBefore << " -> " << worstAway << " (at the interface " << worst << ")");
  // The interface and the nodes beside it jittered (a fixed sequence):
  // without the rule that a change keeps to one material's inside, a
  // quarter of these lose volume from one material to the other.
  uint64_t state = 12345;
  auto jitter = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.9 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
  };
  int unfolded = 0;
  for (int n = 0; n < 40; ++n)
  {
    const CompressionMesh jittered =
      MendTwoMaterials("jittered box " + std::to_string(n), [&](std::vector<crystalmesh::Point>& x) {
        for (int k = 1; k < 3; ++k)
          for (int j = 1; j < 3; ++j)
            for (int i = 3; i < 5; ++i)
              for (int c = 0; c < 3; ++c)
                x[id(i, j, k)][c] += jitter();
      });
    unfolded += jittered.NumberOfNodes() > 0 ? 1 : 0;
  }
  std::cout << "two materials: " << unfolded << " of 40 jittered boxes (the others folded) mended, none changing a material\n";
  CHECK(unfolded >= 20, "two materials: only " << unfolded << " of 40 jittered boxes were not folded");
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
  JitteredBoxes();
  MendWithMaterials();
  return TEST_RESULT();
}
