// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The stateful CGAL facade: factor once, change the constraints, solve again; the free function is
// the same computation done once.
#include <ReSy/field/Reflection_field_solver_3.h>
#include <ReSy/field/compute_reflection_field.h>

#include "cgal_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <unordered_map>
#include <vector>

namespace {

template <typename Mesh, typename Kernel>
struct Solve_result
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::unordered_map<vertex_descriptor, typename Kernel::Vector_3> directions, normals;
  std::vector<ReSy::Singular_point<face_descriptor, typename Kernel::Point_3>> singular;
  ReSy::Reflection_field field;

  long numerator_sum() const
  {
    long sum = 0;
    for(const auto& s : singular)
      sum += s.index_numerator;
    return sum;
  }
};

/// the smallest, over the vertices, of the best cosine between a's direction and b's N directions
/// (b's direction rotated by 2πj/N about its normal): 1 when both hold the same N directions
template <typename Result>
double agreement(const Result& a, const Result& b, int n)
{
  const double pi = std::acos(-1.);
  double worst = 1.;
  for(const auto& [v, d] : a.directions) {
    const ReSy::Vector_3d da = cgal_test::doubles(d), db = cgal_test::doubles(b.directions.at(v)),
                          nb = cgal_test::doubles(b.normals.at(v));
    double best = -2.;
    for(int j = 0; j < n; ++j)
      best = std::max(best, cgal_test::dot(da, cgal_test::rotated(db, nb, 2 * pi * j / n)));
    worst = std::min(worst, best);
  }
  return worst;
}

template <typename Combo>
void check_resolve()
{
  using Kernel = typename Combo::Kernel;
  using Mesh = typename Combo::Mesh;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  using Result = Solve_result<Mesh, Kernel>;
  const int n = 4;
  // a torus stored with its numbering shuffled and every triangle reversed
  const auto stored = cgal_test::renumbered(cgal_test::all_reversed(ReSy_test::grid_surface("torus", 24, 12)), 5);
  Mesh mesh;
  cgal_test::mesh_of(stored.soup, mesh);
  const face_descriptor f = *std::next(faces(mesh).begin(), 17);
  const vertex_descriptor v = *std::next(vertices(mesh).begin(), 101);
  const auto h = halfedge(v, mesh);
  const auto point = get(CGAL::vertex_point, mesh);
  const typename Kernel::Vector_3 along = get(point, source(h, mesh)) - get(point, v);              // an edge at v
  const typename Kernel::Vector_3 across = get(point, target(next(h, mesh), mesh)) - get(point, v); // another one

  ReSy::Reflection_field_solver_3<Mesh> solver;
  REQUIRE(solver.set_mesh(mesh, ReSy::parameters::symmetry_order(n).linear_solver(ReSy::Linear_solver_kind::DIRECT)) ==
          ReSy::Error_code::OK);
  const std::array<double, 3> location{0.3, 0.3, 0.4};
  solver.add_design_element(solver.singular_element(std::make_pair(f, location), 1));
  solver.add_design_element(solver.regular_element(v, along));

  auto solve = [&](Result& r) {
    ReSy::Error_detail detail;
    const auto code = solver.solve(boost::make_assoc_property_map(r.directions),
                                   ReSy::parameters::vertex_normal_map(boost::make_assoc_property_map(r.normals))
                                       .singularity_output_iterator(std::back_inserter(r.singular))
                                       .reflection_field(r.field)
                                       .error_detail(detail));
    INFO(detail.message);
    REQUIRE(code == ReSy::Error_code::OK);
  };
  auto fresh = [&](Result& r) { // the free function with the solver's elements, from scratch
    REQUIRE(ReSy::compute_reflection_field(mesh, boost::make_assoc_property_map(r.directions),
                                           ReSy::parameters::symmetry_order(n)
                                               .design_elements(solver.design_elements())
                                               .vertex_normal_map(boost::make_assoc_property_map(r.normals))
                                               .singularity_output_iterator(std::back_inserter(r.singular))) ==
            ReSy::Error_code::OK);
  };
  // A hard regular element: the prescribed edge is one of the field's own N directions at v (the
  // field lives in the flattened one-ring, whose member directions run along the edges they name).
  const std::uint32_t v_index = 101; // the field numbers the vertices in the mesh's order
  auto honours = [&](const Result& r, const typename Kernel::Vector_3& edge) {
    ReSy::Vector_3d e = cgal_test::doubles(edge);
    const double l = std::sqrt(cgal_test::dot(e, e));
    e = {e[0] / l, e[1] / l, e[2] / l};
    double best = -2.;
    for(const auto& m : r.field.member_directions(v_index))
      best = std::max(best, cgal_test::dot(e, m));
    return best;
  };
  Result first, second, reference;
  solve(first);
  CHECK(solver.number_of_factorizations() == 1);
  CHECK(first.directions.size() == num_vertices(mesh));
  CHECK(first.numerator_sum() == 0); // Poincaré–Hopf: N·χ, χ = 0
  CHECK(honours(first, along) > 1 - 1e-9);
  fresh(reference);
  CHECK(agreement(first, reference, n) > 1 - 1e-9);

  // Another direction at the same vertex: the factorization is reused, the answer is the fresh one.
  REQUIRE(solver.set_design_element(1, solver.regular_element(v, across)) == ReSy::Error_code::OK);
  solve(second);
  CHECK(solver.number_of_factorizations() == 1);
  CHECK(second.numerator_sum() == 0);
  CHECK(honours(second, across) > 1 - 1e-9);
  CHECK(agreement(first, second, n) < 0.999); // the change did something
  Result second_reference;
  fresh(second_reference);
  CHECK(agreement(second, second_reference, n) > 1 - 1e-9);

  // Without the singular element other vertices are free: a new matrix, factorized again.
  REQUIRE(solver.remove_design_element(0) == ReSy::Error_code::OK);
  CHECK(solver.remove_design_element(5) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  Result third, third_reference;
  solve(third);
  CHECK(solver.number_of_factorizations() == 2);
  CHECK(third.numerator_sum() == 0);
  CHECK(honours(third, across) > 1 - 1e-9);
  fresh(third_reference);
  CHECK(agreement(third, third_reference, n) > 1 - 1e-9);
}

} // namespace

TEMPLATE_TEST_CASE(
    "Reflection_field_solver_3: changed constraints reuse the factorization and give the free function's field",
    "[field][facade]", cgal_test::Sm_epick, cgal_test::Sm_epeck, cgal_test::Polyhedron_epick,
    cgal_test::Polyhedron_epeck)
{
  check_resolve<TestType>();
}

TEST_CASE("Reflection_field_solver_3: solving before a mesh is bound is an error, and nothing is written",
          "[field][facade]")
{
  using Mesh = CGAL::Surface_mesh<cgal_test::Epick::Point_3>;
  ReSy::Reflection_field_solver_3<Mesh> solver;
  std::unordered_map<Mesh::Vertex_index, cgal_test::Epick::Vector_3> directions;
  CHECK(solver.solve(boost::make_assoc_property_map(directions)) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(directions.empty());
}
