// A Klein bottle as a CGAL::Surface_mesh cut open into a cylinder, plus its gluing: an edge
// property map naming, for every border halfedge, the border halfedge it is glued to, and an edge
// property map of seam flags (true: glued with a flip, the two run the same way). ReSy computes the
// field on the glued, non-orientable surface; the numerators add up to N chi = 0.
#include <ReSy/field/compute_reflection_field.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using halfedge_descriptor = Mesh::Halfedge_index;

int main()
{
  // The figure-8 Klein bottle over u in [0, 2 pi], v periodic: the column u = 2 pi is the column
  // u = 0 read backwards in v, point(2 pi, v) = point(0, -v).
  const int nu = 32, nv = 16;
  const double pi = std::acos(-1.);
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex; // (i, j) -> i * nv + j, i = 0..nu
  for(int i = 0; i <= nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      const double r = 2 + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
      vertex.push_back(mesh.add_vertex(Kernel::Point_3(
          r * std::cos(u), r * std::sin(u), std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v))));
    }
  auto at = [&](int i, int j) { return vertex[static_cast<std::size_t>(i * nv + (j % nv + nv) % nv)]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }

  // The gluing, derived from which vertex of the closed surface each mesh vertex is.
  auto closed = [&](Mesh::Vertex_index x) {
    const int k = static_cast<int>(x), i = k / nv, j = k % nv;
    return i == nu ? (nv - j) % nv : i * nv + j;
  };
  auto glued = mesh.add_property_map<halfedge_descriptor, halfedge_descriptor>("h:glued", Mesh::null_halfedge()).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  std::map<std::pair<int, int>, std::vector<halfedge_descriptor>> border_over;
  for(const halfedge_descriptor h : mesh.halfedges())
    if(mesh.is_border(h))
      border_over[std::minmax(closed(mesh.source(h)), closed(mesh.target(h)))].push_back(h);
  for(const auto& [edge, pair] : border_over) {
    if(pair.size() != 2)
      return EXIT_FAILURE;
    glued[pair[0]] = pair[1];
    glued[pair[1]] = pair[0];
    const bool flip = closed(mesh.source(pair[0])) == closed(mesh.source(pair[1]));
    seam[mesh.edge(pair[0])] = seam[mesh.edge(pair[1])] = flip;
  }

  auto directions = mesh.add_property_map<Mesh::Vertex_index, Kernel::Vector_3>("v:direction").first;
  std::vector<ReSy::Singular_point<Mesh::Face_index, Kernel::Point_3>> singular;
  ReSy::Singularity_report report;
  ReSy::Error_detail detail;
  const int n = 4;
  if(ReSy::compute_reflection_field(mesh, glued, seam, directions,
                                    ReSy::parameters::symmetry_order(n)
                                        .singularity_output_iterator(std::back_inserter(singular))
                                        .singularity_report(report)
                                        .error_detail(detail)) != ReSy::Error_code::OK)
  {
    std::cerr << detail.message << "\n";
    return EXIT_FAILURE;
  }
  int sum = 0;
  for(const auto& s : singular)
    sum += s.index_numerator;
  // The two copies of a glued vertex hold the same N directions (up to the N-fold symmetry).
  const Kernel::Vector_3 a = directions[at(nu, 1)], b = directions[at(0, nv - 1)];
  std::cout << mesh.number_of_faces() << " faces, " << border_over.size()
            << " glued edges; chi = " << report.euler_characteristic << ", " << singular.size()
            << " singularities, numerators sum to " << sum << "; the copies of a glued vertex: " << a << " and " << b
            << "\n";
  return report.euler_characteristic == 0 && sum == n * report.euler_characteristic ? EXIT_SUCCESS : EXIT_FAILURE;
}
