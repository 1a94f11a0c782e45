// SPDX-License-Identifier: BSD-3-Clause
// The peer for scripts/benchmark_cgal.py: CGAL Mesh_3 on a label image, with
// every label but 0 a subdomain, as CGAL's own documentation meshes one
// (Labeled_mesh_domain_3, make_mesh_3), then its four optimizers. Not part of
// CrystalMesh: the benchmark builds it against Debian's libcgal-dev.
//
//   mesh_label_image IMAGE.inr SIZE OUT.vtk [OX OY OZ]
//
// SIZE sets the criteria the way CGAL's liver example scales them: facet
// size and cell size SIZE, facet distance SIZE/2, facet angle 30 degrees,
// cell radius-edge ratio 3. OX OY OZ is the image's origin (INR has none).
// Writes the tets of the complex with their subdomain (the label) as the
// cell array Material, in legacy VTK, and prints the seconds meshing took.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
namespace params = CGAL::parameters;

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 7)
  {
    std::cerr << "usage: mesh_label_image IMAGE.inr SIZE OUT.vtk [OX OY OZ]\n";
    return 2;
  }
  CGAL::Image_3 image;
  if (!image.read(argv[1]))
  {
    std::cerr << "mesh_label_image: cannot read " << argv[1] << "\n";
    return 2;
  }
  const double size = std::atof(argv[2]);
  const double origin[3] = { argc == 7 ? std::atof(argv[4]) : 0.0,
    argc == 7 ? std::atof(argv[5]) : 0.0, argc == 7 ? std::atof(argv[6]) : 0.0 };
  const auto start = std::chrono::steady_clock::now();
  Domain domain = Domain::create_labeled_image_mesh_domain(image);
  Criteria criteria(params::facet_angle = 30, params::facet_size = size,
    params::facet_distance = size / 2, params::cell_radius_edge_ratio = 3,
    params::cell_size = size);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(
    domain, criteria, params::lloyd(), params::odt(), params::perturb(), params::exude());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::map<Tr::Vertex_handle, int> index;
  std::vector<K::Point_3> points;
  std::vector<int> tets, labels;
  const Tr& tr = c3t3.triangulation();
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    for (int i = 0; i < 4; ++i)
    {
      const auto v = c->vertex(i);
      auto it = index.find(v);
      if (it == index.end())
      {
        it = index.emplace(v, static_cast<int>(points.size())).first;
        points.push_back(tr.geom_traits().construct_point_3_object()(tr.point(v)));
      }
      tets.push_back(it->second);
    }
    labels.push_back(static_cast<int>(c3t3.subdomain_index(c)));
  }
  std::ofstream out(argv[3]);
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nCGAL Mesh_3\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << points.size() << " double\n";
  for (const auto& p : points)
  {
    out << p.x() + origin[0] << " " << p.y() + origin[1] << " " << p.z() + origin[2] << "\n";
  }
  const size_t n = labels.size();
  out << "CELLS " << n << " " << 5 * n << "\n";
  for (size_t c = 0; c < n; ++c)
  {
    out << "4 " << tets[4 * c] << " " << tets[4 * c + 1] << " " << tets[4 * c + 2] << " "
        << tets[4 * c + 3] << "\n";
  }
  out << "CELL_TYPES " << n << "\n";
  for (size_t c = 0; c < n; ++c)
  {
    out << "10\n";
  }
  out << "CELL_DATA " << n << "\nSCALARS Material int 1\nLOOKUP_TABLE default\n";
  for (int l : labels)
  {
    out << l << "\n";
  }
  std::cout << "tets " << n << " seconds " << seconds << "\n";
  return out ? 0 : 1;
}
