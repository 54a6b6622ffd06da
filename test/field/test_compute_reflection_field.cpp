// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The CGAL facade as a CGAL user calls it: Surface_mesh and Polyhedron_3 with Epick and Epeck,
// polygon soups, and cut-open meshes with their gluing. The directions written into the user's
// maps are compared with the field's own directions, also after random renumbering and reversal of
// the stored orders; Σ of the index numerators from the output iterator is checked against N·χ.
#include <ReSy/field/compute_reflection_field.h>

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/field/curvature_directions.h>
#include <ReSy/field/singularities.h>
#include <ReSy/surface/Topology_report.h>
#include <ReSy/surface/triangulate_polygons.h>

#include "cgal_test_support.h"
#include "field_test_support.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <unordered_map>
#include <vector>

namespace {

using cgal_test::best_match;
using cgal_test::doubles;

/// the reference: the core's smoothest field on `soup`, and its singularities by triangle
struct Reference
{
  ReSy::Reflection_field field;
  ReSy::Singularity_report singularities;
};

Reference reference_of(const ReSy::Triangle_soup& soup, int n,
                       ReSy::Boundary_condition boundary = ReSy::Boundary_condition::FREE)
{
  Reference r;
  ReSy::Field_options options;
  options.n = n;
  options.boundary = boundary;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(soup), options, r.field, report) ==
          ReSy::Error_code::OK);
  REQUIRE(ReSy::compute_singularities(r.field, r.singularities) == ReSy::Error_code::OK);
  return r;
}

/// runs the mesh facade on the mesh of `stored` (a renumbered, maybe reversed copy of `clean`) and
/// compares everything it writes with the reference field of `clean`
template <typename Combo>
void check_mesh(const ReSy::Triangle_soup& clean, const cgal_test::Renumbered& stored, const Reference& ref, int n,
                long chi)
{
  using Kernel = typename Combo::Kernel;
  using Mesh = typename Combo::Mesh;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  Mesh mesh;
  cgal_test::mesh_of(stored.soup, mesh);
  const auto vertex_ordinal = cgal_test::ordinals<vertex_descriptor>(vertices(mesh));
  const auto face_ordinal = cgal_test::ordinals<face_descriptor>(faces(mesh));

  std::unordered_map<vertex_descriptor, typename Kernel::Vector_3> directions, normals;
  std::vector<ReSy::Singular_point<face_descriptor, typename Kernel::Point_3>> singular;
  ReSy::Reflection_field own;
  ReSy::Error_detail detail;
  const auto code = ReSy::compute_reflection_field(mesh, boost::make_assoc_property_map(directions),
                                                   ReSy::parameters::symmetry_order(n)
                                                       .singularity_output_iterator(std::back_inserter(singular))
                                                       .vertex_normal_map(boost::make_assoc_property_map(normals))
                                                       .reflection_field(own)
                                                       .error_detail(detail));
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  REQUIRE(directions.size() == clean.points.size());

  double worst_own = 1., worst_reference = 1., worst_unit = 0.;
  for(const vertex_descriptor v : vertices(mesh)) {
    const std::size_t i = vertex_ordinal.at(v);
    const ReSy::Vector_3d d = doubles(directions.at(v)), nv = doubles(normals.at(v));
    worst_unit = std::max({worst_unit, std::abs(cgal_test::dot(d, d) - 1), std::abs(cgal_test::dot(nv, nv) - 1),
                           std::abs(cgal_test::dot(d, nv))});
    // the field's own directions (the same vertex numbering: the mesh is read in index order)
    worst_own = std::min(worst_own, best_match(d, own.member_directions(static_cast<std::uint32_t>(i)), nv));
    // the reference field of the clean soup at the same vertex
    worst_reference = std::min(worst_reference, best_match(d, ref.field.member_directions(stored.old_vertex[i]), nv));
  }
  CHECK(worst_unit < 1e-12);
  CHECK(worst_own > 1 - 1e-12);
  CHECK(worst_reference > 1 - 1e-9);

  // Singularities: the reference's, face by face; the barycentric point is PMP's Face_location.
  long sum = 0;
  std::map<std::uint32_t, int> got, expected;
  double worst_point = 0.;
  for(const auto& s : singular) {
    sum += s.index_numerator;
    got[stored.old_face[face_ordinal.at(s.face)]] += s.index_numerator;
    const auto p = CGAL::Polygon_mesh_processing::construct_point(std::make_pair(s.face, s.barycentric), mesh);
    worst_point = std::max(worst_point, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, s.point))));
  }
  for(const auto& s : ref.singularities.singularities)
    expected[s.face] = s.index_numerator;
  CHECK(sum == n * chi); // Poincaré–Hopf on a closed surface
  CHECK(got == expected);
  CHECK(worst_point < 1e-12);
}

/// `soup` stretched along the axes and bumped smoothly: no symmetry is left, so the smoothest field
/// is unique (up to its sign, fixed by the solver) and the same for every numbering and orientation
ReSy::Triangle_soup without_symmetry(ReSy::Triangle_soup soup)
{
  for(auto& p : soup.points) {
    const double bump =
        1 + 0.08 * std::sin(2.1 * p[0] + 0.3) * std::sin(1.7 * p[1] + 0.5) + 0.05 * std::cos(1.3 * p[2] + 0.2);
    p = {1.0 * bump * p[0], 0.8 * bump * p[1], 0.65 * bump * p[2]};
  }
  return soup;
}

template <typename Combo>
void check_closed_meshes()
{
  const std::vector<field_test::Named_soup> cases = {
      {"sphere", without_symmetry(field_test::octahedral_sphere(3)), 2},
      {"torus", without_symmetry(ReSy_test::grid_surface("torus", 16, 8)), 0},
      {"genus 2", without_symmetry(field_test::shape("genus", 10)), -2}};
  for(const auto& c : cases)
    for(int n : {1, 4}) {
      INFO(c.name << ", N = " << n);
      const Reference ref = reference_of(c.soup, n);
      check_mesh<Combo>(c.soup, cgal_test::renumbered(c.soup, 0), ref, n, c.euler_characteristic);
      check_mesh<Combo>(c.soup, cgal_test::renumbered(cgal_test::all_reversed(c.soup), 7), ref, n,
                        c.euler_characteristic);
    }
}

} // namespace

TEMPLATE_TEST_CASE(
    "compute_reflection_field: a mesh's map holds the field's directions, whatever the numbering and orientation",
    "[field][facade]", cgal_test::Sm_epick, cgal_test::Sm_epeck, cgal_test::Polyhedron_epick,
    cgal_test::Polyhedron_epeck)
{
  check_closed_meshes<TestType>();
}

TEMPLATE_TEST_CASE("compute_reflection_field: a polygon soup goes in as it is, non-orientable and randomly reversed",
                   "[field][facade][nonorientable]", cgal_test::Epick, cgal_test::Epeck)
{
  using Kernel = TestType;
  using Vector_3 = typename Kernel::Vector_3;
  struct Case
  {
    std::string name;
    ReSy::Triangle_soup soup;
    long chi;
    ReSy::Boundary_condition boundary;
  };
  const std::vector<Case> cases = {
      {"klein", ReSy_test::grid_surface("klein", 16, 8), 0, ReSy::Boundary_condition::FREE},
      {"rp2", ReSy_test::projective_plane_6(), 1, ReSy::Boundary_condition::FREE},
      {"boy", field_test::shape("boy", 12), 1, ReSy::Boundary_condition::FREE},
      {"moebius", ReSy_test::grid_surface("mobius", 24, 4), 0, ReSy::Boundary_condition::ALIGNED}};
  for(const auto& c : cases)
    for(int n : {2, 4}) {
      INFO(c.name << ", N = " << n);
      const Reference ref = reference_of(c.soup, n, c.boundary);
      const auto stored = cgal_test::renumbered(ReSy_test::randomly_reversed(c.soup, 0.5, 5), 11);
      const auto points = cgal_test::points_of<typename Kernel::Point_3>(stored.soup);
      const auto polygons = cgal_test::polygons_of(stored.soup);
      std::vector<Vector_3> directions(points.size()), normals(points.size());
      std::vector<ReSy::Singular_point<std::size_t, typename Kernel::Point_3>> singular;
      ReSy::Singularity_report report;
      ReSy::Reflection_field own;
      REQUIRE(ReSy::compute_reflection_field(points, polygons, CGAL::make_property_map(directions),
                                             ReSy::parameters::symmetry_order(n)
                                                 .boundary_condition(c.boundary)
                                                 .vertex_normal_map(CGAL::make_property_map(normals))
                                                 .singularity_output_iterator(std::back_inserter(singular))
                                                 .singularity_report(report)
                                                 .reflection_field(own)) == ReSy::Error_code::OK);
      double worst_own = 1., worst_reference = 1., worst_lift = 1.;
      const auto& surface = own.surface();
      for(std::uint32_t i = 0; i < points.size(); ++i) {
        const auto d = doubles(directions[i]), nv = doubles(normals[i]);
        worst_own = std::min(worst_own, best_match(d, own.member_directions(i), nv));
        worst_reference =
            std::min(worst_reference, best_match(d, ref.field.member_directions(stored.old_vertex[i]), nv));
        // the normal is the lift normal: the fan oriented as the first triangle containing the point is stored
        worst_lift = std::min(worst_lift, cgal_test::dot(nv, ReSy::vertex_lift_normal(surface, i)));
      }
      CHECK(worst_own > 1 - 1e-12);
      CHECK(worst_reference > 1 - 1e-9);
      CHECK(worst_lift > 1 - 1e-12);
      long sum = 0;
      for(const auto& s : singular)
        sum += s.index_numerator;
      CHECK(sum == report.numerator_sum);
      CHECK(report.euler_characteristic == c.chi);
      CHECK(report.boundary_turning_sum == 0); // closed, or aligned with the boundary
      CHECK(sum == n * c.chi);                 // Poincaré–Hopf
      CHECK(singular.size() == ref.singularities.singularities.size());
    }
}

TEST_CASE("compute_reflection_field: a quad Moebius band read with CGAL::IO::read_polygon_soup is split as ReSy's "
          "reader splits it",
          "[field][facade][nonorientable]")
{
  using Kernel = cgal_test::Epick;
  // A Möbius band of quads, one of them a pentagon (a vertex on an edge), written as OFF.
  const int nu = 20;
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  const double pi = std::acos(-1.);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < 2; ++j) {
      const double u = 2 * pi * i / nu, s = j == 0 ? -1. : 1., r = 1 + 0.4 * s * std::cos(u / 2);
      points.emplace_back(r * std::cos(u), r * std::sin(u), 0.4 * s * std::sin(u / 2));
    }
  for(int i = 0; i < nu; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    const std::size_t c = i + 1 < nu ? 2 * (i + 1) + 1 : 0, d = i + 1 < nu ? 2 * (i + 1) : 1; // the flip at the end
    polygons.push_back({a, d, c, b});
  }
  const std::string path = ReSy_test::temporary_path(".off");
  REQUIRE(CGAL::IO::write_polygon_soup(path, points, polygons));
  std::vector<Kernel::Point_3> read_points;
  std::vector<std::vector<std::size_t>> read_polygons;
  REQUIRE(CGAL::IO::read_polygon_soup(path, read_points, read_polygons));

  std::vector<Kernel::Vector_3> directions(read_points.size());
  std::vector<ReSy::Singular_point<std::size_t, Kernel::Point_3>> singular;
  ReSy::Reflection_field own;
  REQUIRE(ReSy::compute_reflection_field(read_points, read_polygons, CGAL::make_property_map(directions),
                                         ReSy::parameters::boundary_condition(ReSy::Boundary_condition::ALIGNED)
                                             .singularity_output_iterator(std::back_inserter(singular))
                                             .reflection_field(own)) == ReSy::Error_code::OK);
  // The triangles are those of ReSy's reader and of triangulate_polygons().
  ReSy::Triangle_soup read;
  ReSy::Read_report read_report;
  REQUIRE(ReSy::read_triangle_soup(path, read, read_report) == ReSy::Error_code::OK);
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> polygon_of;
  REQUIRE(ReSy::triangulate_polygons(read_points, read_polygons, triangles, polygon_of) == ReSy::Error_code::OK);
  REQUIRE(own.surface().soup().triangles.size() == read.triangles.size());
  REQUIRE(triangles.size() == read.triangles.size());
  for(std::size_t t = 0; t < read.triangles.size(); ++t) {
    CHECK(own.surface().soup().triangles[t] == read.triangles[t]);
    CHECK(triangles[t] == std::array<std::size_t, 3>{read.triangles[t][0], read.triangles[t][1], read.triangles[t][2]});
    CHECK(polygon_of[t] == t / 2);
  }
  long sum = 0;
  for(const auto& s : singular)
    sum += s.index_numerator;
  CHECK(sum == 0); // N·χ with χ = 0 and the aligned boundary
  CHECK(ReSy::compute_topology_report(own.surface().surface()).classification == "Moebius band");
}

namespace {

/// the cut-open figure-8 Klein bottle of `grid_surface("klein", nu, nv)`: the cylinder of its
/// columns 0..nu (periodic in v), consistently oriented, and the map from cylinder points to the
/// Klein bottle's (the column nu is the column 0 read backwards)
struct Cut_klein
{
  ReSy::Triangle_soup cylinder;
  std::vector<std::uint32_t> klein_point;
};

Cut_klein cut_klein(int nu, int nv)
{
  const ReSy::Triangle_soup klein = ReSy_test::grid_surface("klein", nu, nv);
  Cut_klein c;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * nv + (j % nv)); };
  for(int i = 0; i <= nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const std::uint32_t k =
          i < nu ? static_cast<std::uint32_t>(i * nv + j) : static_cast<std::uint32_t>((nv - j) % nv);
      c.cylinder.points.push_back(klein.points[k]);
      c.klein_point.push_back(k);
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), cc = id(i + 1, j + 1), d = id(i, j + 1);
      c.cylinder.triangles.push_back({a, b, cc});
      c.cylinder.triangles.push_back({a, cc, d});
    }
  return c;
}

/// the gluing of a cut-open mesh whose vertex i is the point `target_of[i]` of the closed surface:
/// every border halfedge is glued to the border halfedge over the same edge, with a flip where the
/// two run the same way (as a user derives it from the identification of the vertices)
template <typename Mesh, typename GluedMap, typename SeamMap>
void glue_by_identification(const Mesh& mesh, const std::vector<std::uint32_t>& target_of, GluedMap& glued,
                            SeamMap& seam)
{
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  const auto ordinal = cgal_test::ordinals<vertex_descriptor>(vertices(mesh));
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<halfedge_descriptor>> border_over;
  for(const halfedge_descriptor h : halfedges(mesh))
    if(is_border(h, mesh)) {
      const std::uint32_t a = target_of[ordinal.at(source(h, mesh))], b = target_of[ordinal.at(target(h, mesh))];
      border_over[std::minmax(a, b)].push_back(h);
    }
  for(const auto& [edge, pair] : border_over) {
    (void)edge;
    REQUIRE(pair.size() == 2);
    const bool same_way = target_of[ordinal.at(source(pair[0], mesh))] == target_of[ordinal.at(source(pair[1], mesh))];
    glued[pair[0]] = pair[1];
    glued[pair[1]] = pair[0];
    seam[CGAL::edge(pair[0], mesh)] = same_way;
    seam[CGAL::edge(pair[1], mesh)] = same_way;
  }
}

template <typename Combo>
void check_glued_klein()
{
  using Kernel = typename Combo::Kernel;
  using Mesh = typename Combo::Mesh;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  using edge_descriptor = typename boost::graph_traits<Mesh>::edge_descriptor;
  const int nu = 16, nv = 8, n = 4;
  const Cut_klein cut = cut_klein(nu, nv);
  Mesh mesh;
  cgal_test::mesh_of(cut.cylinder, mesh);
  std::unordered_map<halfedge_descriptor, halfedge_descriptor> glued;
  std::unordered_map<edge_descriptor, bool> seam;
  glue_by_identification(mesh, cut.klein_point, glued, seam);
  for(const halfedge_descriptor h : halfedges(mesh))
    glued.emplace(h, boost::graph_traits<Mesh>::null_halfedge());
  std::size_t flips = 0;
  for(const auto& [e, flip] : seam) {
    (void)e;
    flips += flip;
  }
  CHECK(flips == static_cast<std::size_t>(2 * nv)); // both ends of the cylinder: all glued with a flip

  std::unordered_map<vertex_descriptor, typename Kernel::Vector_3> directions, normals;
  std::vector<ReSy::Singular_point<typename boost::graph_traits<Mesh>::face_descriptor, typename Kernel::Point_3>>
      singular;
  ReSy::Reflection_field own;
  ReSy::Error_detail detail;
  const auto code =
      ReSy::compute_reflection_field(mesh, boost::make_assoc_property_map(glued), boost::make_assoc_property_map(seam),
                                     boost::make_assoc_property_map(directions),
                                     ReSy::parameters::symmetry_order(n)
                                         .vertex_normal_map(boost::make_assoc_property_map(normals))
                                         .singularity_output_iterator(std::back_inserter(singular))
                                         .reflection_field(own)
                                         .error_detail(detail));
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  const ReSy::Topology_report topology = ReSy::compute_topology_report(own.surface().surface());
  CHECK(topology.classification == "Klein bottle");
  CHECK(topology.euler_characteristic == 0);
  CHECK(topology.boundary_loops == 0);
  long sum = 0;
  for(const auto& s : singular)
    sum += s.index_numerator;
  CHECK(sum == n * topology.euler_characteristic);

  // The same field as on the Klein bottle soup itself, vertex by vertex; normals follow the cylinder.
  const Reference ref = reference_of(ReSy_test::grid_surface("klein", nu, nv), n);
  const auto ordinal = cgal_test::ordinals<vertex_descriptor>(vertices(mesh));
  double worst = 1.;
  for(const vertex_descriptor v : vertices(mesh)) {
    const auto d = doubles(directions.at(v)), nv_ = doubles(normals.at(v));
    worst = std::min(worst, best_match(d, ref.field.member_directions(cut.klein_point[ordinal.at(v)]), nv_));
  }
  CHECK(worst > 1 - 1e-9);
  // across the flipped seam the two copies of a glued vertex get opposite normals
  std::vector<vertex_descriptor> by_ordinal(ordinal.size());
  for(const auto& [v, i] : ordinal)
    by_ordinal[i] = v;
  for(int j = 1; j < nv; ++j) {
    const auto a = by_ordinal[static_cast<std::size_t>(nu * nv + j)], b = by_ordinal[static_cast<std::size_t>(nv - j)];
    CHECK(cgal_test::dot(doubles(normals.at(a)), doubles(normals.at(b))) == Approx(-1.).margin(1e-12));
    CHECK(cgal_test::dot(doubles(directions.at(a)), doubles(directions.at(b))) == Approx(1.).margin(1e-12));
  }
}

} // namespace

TEMPLATE_TEST_CASE("compute_reflection_field: a cylinder glued with a flip is the Klein bottle",
                   "[field][facade][nonorientable]", cgal_test::Sm_epick, cgal_test::Sm_epeck,
                   cgal_test::Polyhedron_epick, cgal_test::Polyhedron_epeck)
{
  check_glued_klein<TestType>();
}

TEST_CASE("compute_reflection_field: two hemispheres glued without flips are a sphere", "[field][facade]")
{
  using Mesh = CGAL::Surface_mesh<cgal_test::Epick::Point_3>;
  using halfedge_descriptor = Mesh::Halfedge_index;
  // Cut the octahedral sphere along its equator: the equator's points get a second copy used by the southern faces.
  const ReSy::Triangle_soup sphere = field_test::octahedral_sphere(3);
  ReSy::Triangle_soup cut = sphere;
  std::vector<std::uint32_t> target_of(sphere.points.size());
  std::iota(target_of.begin(), target_of.end(), 0u);
  std::map<std::uint32_t, std::uint32_t> south_copy;
  for(auto& t : cut.triangles) {
    const double z = sphere.points[t[0]][2] + sphere.points[t[1]][2] + sphere.points[t[2]][2];
    if(z > 0)
      continue;
    for(auto& v : t)
      if(std::abs(sphere.points[v][2]) < 1e-12) {
        const auto [it, inserted] = south_copy.emplace(v, static_cast<std::uint32_t>(cut.points.size()));
        if(inserted) {
          cut.points.push_back(sphere.points[v]);
          target_of.push_back(v);
        }
        v = it->second;
      }
  }
  Mesh mesh;
  cgal_test::mesh_of(cut, mesh);
  auto glued = mesh.add_property_map<halfedge_descriptor, halfedge_descriptor>("h:glued", Mesh::null_halfedge()).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  glue_by_identification(mesh, target_of, glued, seam);
  std::vector<ReSy::Singular_point<Mesh::Face_index, cgal_test::Epick::Point_3>> singular;
  auto directions = mesh.add_property_map<Mesh::Vertex_index, cgal_test::Epick::Vector_3>("v:direction").first;
  REQUIRE(ReSy::compute_reflection_field(mesh, glued, seam, directions,
                                         ReSy::parameters::singularity_output_iterator(std::back_inserter(singular))) ==
          ReSy::Error_code::OK);
  long sum = 0;
  for(const auto& s : singular)
    sum += s.index_numerator;
  CHECK(sum == 4 * 2); // the sphere's N·χ, although the cut mesh is two disks
  // Without the gluing the same mesh is two disks: Σk = N·χ + boundary turning, χ = 2 as well but
  // with two boundary loops the free boundary turns the field.
  ReSy::Singularity_report disks;
  REQUIRE(ReSy::compute_reflection_field(mesh, directions, ReSy::parameters::singularity_report(disks)) ==
          ReSy::Error_code::OK);
  CHECK(disks.euler_characteristic == 2);
  CHECK(disks.numerator_sum == 4 * 2 + disks.boundary_turning_sum);
}

TEST_CASE("compute_reflection_field: input errors come back as codes with a detail", "[field][facade]")
{
  using Kernel = cgal_test::Epick;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  std::vector<Kernel::Point_3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Kernel::Vector_3> directions(points.size());
  ReSy::Error_detail detail;
  auto np = ReSy::parameters::error_detail(detail);
  CHECK(ReSy::compute_reflection_field(points, std::vector<std::vector<int>>{{0, 1, 9}},
                                       CGAL::make_property_map(directions),
                                       np) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(detail.message.find("9") != std::string::npos);
  CHECK(ReSy::compute_reflection_field(points, std::vector<std::vector<int>>{{0, 1}},
                                       CGAL::make_property_map(directions),
                                       np) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(ReSy::compute_reflection_field(points, std::vector<std::vector<int>>{{0, 1, 2, 1}},
                                       CGAL::make_property_map(directions),
                                       np) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(ReSy::compute_reflection_field(
            points, std::vector<std::vector<int>>{{0, 1, 2}}, CGAL::make_property_map(directions),
            ReSy::parameters::symmetry_order(0).error_detail(detail)) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);

  // A quad mesh is refused with a hint, not silently split.
  Mesh quad;
  const auto v = [&](int i) { return quad.add_vertex(points[static_cast<std::size_t>(i)]); };
  const auto a = v(0), b = v(1), c = v(2), d = v(3);
  quad.add_face(a, b, c, d);
  auto map = quad.add_property_map<Mesh::Vertex_index, Kernel::Vector_3>("v:d").first;
  CHECK(ReSy::compute_reflection_field(quad, map, np) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(detail.message.find("triangulate") != std::string::npos);

  // A gluing at a halfedge that is not on the border is refused.
  Mesh strip;
  cgal_test::mesh_of(ReSy_test::grid_surface("disk", 3, 1), strip);
  auto glued =
      strip.add_property_map<Mesh::Halfedge_index, Mesh::Halfedge_index>("h:glued", Mesh::null_halfedge()).first;
  const auto interior = *std::find_if(strip.halfedges_begin(), strip.halfedges_end(),
                                      [&](Mesh::Halfedge_index h) { return !strip.is_border(strip.edge(h)); });
  glued[interior] = strip.opposite(interior);
  auto strip_map = strip.add_property_map<Mesh::Vertex_index, Kernel::Vector_3>("v:d").first;
  CHECK(ReSy::compute_reflection_field(strip, glued, CGAL::Constant_property_map<Mesh::Edge_index, bool>(false),
                                       strip_map, np) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("border") != std::string::npos);
}
