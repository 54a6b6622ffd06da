// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The generic facade, with a std::vector-backed map and with a CGAL::Surface_mesh vertex property
// map (the one translation unit of the field tests that includes Surface_mesh).
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/field/singularities.h>

#include "field_test_support.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <complex>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

std::vector<Point> points_of(const ReSy::Triangle_soup& soup)
{
  std::vector<Point> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  return points;
}

} // namespace

TEST_CASE("compute_reflection_field: writes the core's values into a vector-backed property map", "[field][facade]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 12, 8), 0.4, 3);
  const std::vector<Point> points = points_of(soup);
  std::vector<std::vector<std::size_t>> triangles;
  for(const auto& t : soup.triangles)
    triangles.push_back({t[0], t[1], t[2]});
  ReSy::Field_options options;
  const std::vector<ReSy::Design_element> elements = {
      ReSy::Design_element::singular(ReSy::Surface_location::in_face(20, {0.3, 0.3, 0.4}), 1)};
  std::vector<std::complex<double>> values(points.size(), std::complex<double>(-7., -7.));
  ReSy::Field_report report;
  ReSy::Reflection_field field;
  REQUIRE(ReSy::compute_reflection_field(points, triangles, CGAL::make_property_map(values), options, elements, &report,
                                         &field) == ReSy::Error_code::OK);
  // The same as the core called directly.
  ReSy::Reflection_field direct;
  ReSy::Field_report direct_report;
  REQUIRE(ReSy::compute_designed_field(field_test::surface_of(soup), elements, options, direct, direct_report) ==
          ReSy::Error_code::OK);
  CHECK(values == direct.representatives());
  CHECK(report.energy == direct_report.energy);
  ReSy::Singularity_report s;
  REQUIRE(ReSy::compute_singularities(field, s) == ReSy::Error_code::OK);
  CHECK(s.numerator_sum == 0);

  // Smoothest (no elements), and errors come back as codes.
  REQUIRE(ReSy::compute_reflection_field(points, triangles, CGAL::make_property_map(values)) == ReSy::Error_code::OK);
  triangles.push_back({0, 1});
  CHECK(ReSy::compute_reflection_field(points, triangles, CGAL::make_property_map(values)) ==
        ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  triangles.back() = {0, 1, 9999};
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_reflection_field(points, triangles, CGAL::make_property_map(values), options, {}, nullptr,
                                       nullptr, &detail) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(detail.message.find("9999") != std::string::npos);
}

TEST_CASE("compute_reflection_field: works on a CGAL::Surface_mesh with a vertex property map", "[field][facade]")
{
  const auto soup = field_test::octahedral_sphere(3);
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  for(const auto& p : soup.points)
    vertices.push_back(mesh.add_vertex(Point(p[0], p[1], p[2])));
  for(const auto& t : soup.triangles)
    REQUIRE(mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) != Mesh::null_face());
  auto field_map = mesh.add_property_map<Mesh::Vertex_index, std::complex<double>>("v:resy_field").first;
  ReSy::Field_options options;
  options.n = 4;
  const std::vector<ReSy::Design_element> elements = {
      ReSy::Design_element::singular(ReSy::Surface_location::in_face(5, {0.3, 0.3, 0.4}), 4),
      ReSy::Design_element::regular(ReSy::Surface_location::in_face(300, {0.3, 0.3, 0.4}), {0., 0., 1.})};
  ReSy::Reflection_field field;
  REQUIRE(ReSy::compute_reflection_field(mesh, field_map, options, elements, nullptr, &field) == ReSy::Error_code::OK);
  ReSy::Reflection_field direct;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_designed_field(field_test::surface_of(soup), elements, options, direct, report) ==
          ReSy::Error_code::OK);
  for(std::size_t v = 0; v < vertices.size(); ++v)
    CHECK(field_map[vertices[v]] == direct.representative(static_cast<std::uint32_t>(v)));
  ReSy::Singularity_report s;
  REQUIRE(ReSy::compute_singularities(field, s) == ReSy::Error_code::OK);
  CHECK(s.numerator_sum == 8); // Poincaré–Hopf on the sphere, N = 4
}
