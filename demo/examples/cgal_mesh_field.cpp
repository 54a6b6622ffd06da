// A 4-ReSy field on a CGAL::Surface_mesh, written into the mesh's own property maps: one unit
// Vector_3 per vertex, its normal, and the singularities as (face, barycentric point, index).
// Then the stateful solver: prescribe a direction, solve, turn it, solve again on the same factor.
// Poincare-Hopf holds every time: the index numerators add up to N chi = 4 * 2 on the sphere.
#include <ReSy/field/Reflection_field_solver_3.h>
#include <ReSy/field/compute_reflection_field.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Singular_point = ReSy::Singular_point<Mesh::Face_index, Kernel::Point_3>;

int main()
{
  Mesh mesh; // a sphere: an icosahedron, Loop-subdivided three times (1280 faces)
  CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(3));

  auto directions = mesh.add_property_map<Mesh::Vertex_index, Kernel::Vector_3>("v:direction").first;
  auto normals = mesh.add_property_map<Mesh::Vertex_index, Kernel::Vector_3>("v:normal").first;
  std::vector<Singular_point> singular;
  const int n = 4;
  ReSy::Error_detail detail;
  if(ReSy::compute_reflection_field(mesh, directions,
                                    ReSy::parameters::symmetry_order(n)
                                        .vertex_normal_map(normals)
                                        .singularity_output_iterator(std::back_inserter(singular))
                                        .error_detail(detail)) != ReSy::Error_code::OK)
  {
    std::cerr << detail.message << "\n";
    return EXIT_FAILURE;
  }
  const Mesh::Vertex_index v0 = *mesh.vertices().begin();
  std::cout << "vertex " << v0 << ": direction " << directions[v0] << ", normal " << normals[v0] << "\n";
  int sum = 0;
  for(const Singular_point& s : singular) {
    std::cout << "face " << s.face << " at " << s.point << ": index " << s.index_numerator << "/" << n << "\n";
    sum += s.index_numerator;
  }
  std::cout << "smoothest field: numerators sum to " << sum << ", N chi = " << n * 2 << "\n";
  bool ok = sum == n * 2;

  // The stateful solver: bind once, prescribe a direction at v0 along one of its edges, solve;
  // then turn it to another edge and solve again with the same factorization.
  ReSy::Reflection_field_solver_3<Mesh> solver;
  if(solver.set_mesh(mesh, ReSy::parameters::symmetry_order(n).linear_solver(ReSy::Linear_solver_kind::DIRECT)) !=
     ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const Mesh::Halfedge_index h = mesh.halfedge(v0); // its target is v0
  const std::size_t element =
      solver.add_design_element(solver.regular_element(v0, mesh.point(mesh.source(h)) - mesh.point(v0)));
  for(int round = 0; round < 2; ++round) {
    if(round == 1 && solver.set_design_element(
                         element, solver.regular_element(v0, mesh.point(mesh.target(mesh.next(h))) - mesh.point(v0))) !=
                         ReSy::Error_code::OK)
      return EXIT_FAILURE;
    singular.clear();
    if(solver.solve(directions, ReSy::parameters::singularity_output_iterator(std::back_inserter(singular))) !=
       ReSy::Error_code::OK)
      return EXIT_FAILURE;
    sum = 0;
    for(const Singular_point& s : singular)
      sum += s.index_numerator;
    std::cout << "designed field " << round << ": direction at vertex " << v0 << " " << directions[v0]
              << ", numerators sum to " << sum << ", " << solver.number_of_factorizations() << " factorization(s)\n";
    ok = ok && sum == n * 2;
  }
  return ok && solver.number_of_factorizations() == 1 ? EXIT_SUCCESS : EXIT_FAILURE;
}
