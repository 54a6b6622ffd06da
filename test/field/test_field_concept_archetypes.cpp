// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Archetypes of the concepts of the CGAL facade (doc/Concepts/): ReflectionFieldTraits_3,
// ReflectionDirectionMap and SingularityOutputIterator. Each archetype has only what its concept
// promises, so these instantiations fail to compile if the facade asks for more.
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/surface/triangulate_polygons.h>

#include "cgal_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <map>
#include <vector>

namespace archetype {

/// ReflectionFieldTraits_3: number, point and vector types, coordinate access, construction
struct Traits
{
  using FT = double;
  struct Point_3
  {
    double c[3];
  };
  struct Vector_3
  {
    double c[3];
  };
  struct Compute_coordinate
  {
    int i;
    FT operator()(const Point_3& p) const { return p.c[i]; }
    FT operator()(const Vector_3& v) const { return v.c[i]; }
  };
  struct Construct_point_3
  {
    Point_3 operator()(const FT& x, const FT& y, const FT& z) const { return {{x, y, z}}; }
  };
  struct Construct_vector_3
  {
    Vector_3 operator()(const FT& x, const FT& y, const FT& z) const { return {{x, y, z}}; }
  };
  using Compute_x_3 = Compute_coordinate;
  using Compute_y_3 = Compute_coordinate;
  using Compute_z_3 = Compute_coordinate;

  Compute_x_3 compute_x_3_object() const { return {0}; }
  Compute_y_3 compute_y_3_object() const { return {1}; }
  Compute_z_3 compute_z_3_object() const { return {2}; }
  Construct_point_3 construct_point_3_object() const { return {}; }
  Construct_vector_3 construct_vector_3_object() const { return {}; }
};

/// ReflectionDirectionMap: a writable property map to `Traits::Vector_3`
template <typename Key>
struct Direction_map
{
  using key_type = Key;
  using value_type = Traits::Vector_3;
  using reference = void;
  using category = boost::writable_property_map_tag;
  std::map<Key, Traits::Vector_3>* values;
  friend void put(const Direction_map& map, const key_type& k, const value_type& d) { (*map.values)[k] = d; }
};

/// SingularityOutputIterator: an output iterator of `ReSy::Singular_point<Face, Traits::Point_3>`
template <typename Face>
struct Singularity_output
{
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = void;
  std::vector<ReSy::Singular_point<Face, Traits::Point_3>>* out;
  Singularity_output& operator*() { return *this; }
  Singularity_output& operator++() { return *this; }
  Singularity_output operator++(int) { return *this; }
  Singularity_output& operator=(const ReSy::Singular_point<Face, Traits::Point_3>& s)
  {
    out->push_back(s);
    return *this;
  }
};

ReSy::Vector_3d doubles(const Traits::Vector_3& v) { return {v.c[0], v.c[1], v.c[2]}; }

} // namespace archetype

TEST_CASE("compute_reflection_field: the archetypes of its concepts are enough, on a soup and on a mesh",
          "[field][facade][concept]")
{
  const int n = 4;
  const ReSy::Triangle_soup klein = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 16, 8), 0.5, 11);
  std::vector<archetype::Traits::Point_3> points;
  for(const auto& p : klein.points)
    points.push_back({{p[0], p[1], p[2]}});
  const auto polygons = cgal_test::polygons_of(klein);

  // The same soup in Epick: the reference (the field is computed in double either way).
  const auto epick_points = cgal_test::points_of<cgal_test::Epick::Point_3>(klein);
  std::vector<cgal_test::Epick::Vector_3> epick_directions(points.size());
  std::vector<ReSy::Singular_point<std::size_t, cgal_test::Epick::Point_3>> epick_singular;
  REQUIRE(ReSy::compute_reflection_field(epick_points, polygons, CGAL::make_property_map(epick_directions),
                                         ReSy::parameters::symmetry_order(n).singularity_output_iterator(
                                             std::back_inserter(epick_singular))) == ReSy::Error_code::OK);

  std::map<std::size_t, archetype::Traits::Vector_3> directions, normals;
  std::vector<ReSy::Singular_point<std::size_t, archetype::Traits::Point_3>> singular;
  REQUIRE(ReSy::compute_reflection_field(points, polygons, archetype::Direction_map<std::size_t>{&directions},
                                         ReSy::parameters::geom_traits(archetype::Traits())
                                             .symmetry_order(n)
                                             .vertex_normal_map(archetype::Direction_map<std::size_t>{&normals})
                                             .singularity_output_iterator(archetype::Singularity_output<std::size_t>{
                                                 &singular})) == ReSy::Error_code::OK);
  REQUIRE(directions.size() == points.size());
  double worst = 0.;
  for(const auto& [i, d] : directions) {
    const ReSy::Vector_3d a = archetype::doubles(d), b = cgal_test::doubles(epick_directions[i]),
                          nv = archetype::doubles(normals.at(i));
    worst = std::max(
        {worst, std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2]), std::abs(cgal_test::dot(a, nv))});
  }
  CHECK(worst < 1e-12);
  REQUIRE(singular.size() == epick_singular.size());
  long sum = 0;
  for(std::size_t k = 0; k < singular.size(); ++k) {
    CHECK(singular[k].face == epick_singular[k].face);
    CHECK(singular[k].index_numerator == epick_singular[k].index_numerator);
    CHECK(singular[k].point.c[0] == Approx(CGAL::to_double(epick_singular[k].point.x())).margin(1e-12));
    sum += singular[k].index_numerator;
  }
  CHECK(sum == 0); // Poincaré–Hopf on the Klein bottle: N·χ = 0

  // triangulate_polygons takes the same traits
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> polygon_of;
  CHECK(ReSy::triangulate_polygons(points, polygons, triangles, polygon_of,
                                   ReSy::parameters::geom_traits(archetype::Traits())) == ReSy::Error_code::OK);
  CHECK(triangles.size() == polygons.size());

  // A mesh whose points are read through a vertex_point_map of archetype points.
  using Mesh = CGAL::Surface_mesh<cgal_test::Epick::Point_3>;
  Mesh mesh;
  cgal_test::mesh_of(ReSy_test::grid_surface("torus", 16, 8), mesh);
  auto archetype_points =
      mesh.add_property_map<Mesh::Vertex_index, archetype::Traits::Point_3>("v:archetype_point").first;
  for(const auto v : vertices(mesh))
    archetype_points[v] = {{mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()}};
  std::map<Mesh::Vertex_index, archetype::Traits::Vector_3> mesh_directions;
  std::vector<ReSy::Singular_point<Mesh::Face_index, archetype::Traits::Point_3>> mesh_singular;
  REQUIRE(ReSy::compute_reflection_field(
              mesh, archetype::Direction_map<Mesh::Vertex_index>{&mesh_directions},
              ReSy::parameters::vertex_point_map(archetype_points)
                  .geom_traits(archetype::Traits())
                  .singularity_output_iterator(archetype::Singularity_output<Mesh::Face_index>{&mesh_singular})) ==
          ReSy::Error_code::OK);
  CHECK(mesh_directions.size() == num_vertices(mesh));
  sum = 0;
  for(const auto& s : mesh_singular)
    sum += s.index_numerator;
  CHECK(sum == 0); // the torus: N·χ = 0
  for(const auto& [v, d] : mesh_directions)
    CHECK(std::abs(cgal_test::dot(archetype::doubles(d), archetype::doubles(d)) - 1) < 1e-12);
}
