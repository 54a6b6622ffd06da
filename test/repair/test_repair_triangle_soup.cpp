// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "repair_test_support.h"

#include <ReSy/repair/repair_triangle_soup.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <hand_made.h>
#include <test_data.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

using ReSy::Error_code;
using ReSy::Point_3d;
using ReSy::Repair_options;
using ReSy::Repair_report;
using ReSy::Triangle_soup;
using ReSy::Tristate;
using ReSy_repair_test::boundary_edges;
using ReSy_repair_test::max_edge_degree;

namespace {

Repair_report repaired(Triangle_soup& soup, const Repair_options& options = Repair_options())
{
  Repair_report report;
  const Error_code code = ReSy::repair_triangle_soup(soup, report, options);
  REQUIRE(code == Error_code::OK);
  return report;
}

/// every triangle gets its own three points: the soup an STL export or a per-face parametrisation gives
Triangle_soup unwelded(const Triangle_soup& soup)
{
  Triangle_soup out;
  for(const auto& t : soup.triangles) {
    const auto base = static_cast<std::uint32_t>(out.points.size());
    for(std::uint32_t v : t)
      out.points.push_back(soup.points[v]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

/// the points used by the component of face `f`
std::vector<Point_3d> component_points(const Triangle_soup& soup, std::uint32_t f)
{
  const ReSy::Soup_connectivity connectivity(soup);
  std::set<std::uint32_t> used;
  for(std::uint32_t g = 0; g < soup.triangles.size(); ++g)
    if(connectivity.face_component(g) == connectivity.face_component(f))
      used.insert(soup.triangles[g].begin(), soup.triangles[g].end());
  std::vector<Point_3d> points;
  for(std::uint32_t v : used)
    points.push_back(soup.points[v]);
  return points;
}

/// with exact welding, surviving triangle i shows the points of its source triangle in the same order
void check_vertex_orders_kept(const Triangle_soup& input, const Triangle_soup& output, const Repair_report& report)
{
  REQUIRE(report.face_source.size() == output.triangles.size());
  for(std::size_t i = 0; i < output.triangles.size(); ++i) {
    const auto& in = input.triangles[report.face_source[i]];
    const auto& out = output.triangles[i];
    for(int k = 0; k < 3; ++k)
      CHECK(output.points[out[k]] == input.points[in[k]]);
  }
}

/// the double cover exists: it builds and no edge carries three or more sides
void check_has_double_cover(const Triangle_soup& soup)
{
  CHECK(max_edge_degree(soup) <= 2);
  const ReSy::Soup_connectivity connectivity(soup);
  const ReSy::Cover_connectivity cover(connectivity);
  CHECK(cover.number_of_faces() == 2 * soup.triangles.size());
}

/// the chi bookkeeping of a repair that drops and merges nothing
void check_split_bookkeeping(const Repair_report& r)
{
  CHECK(r.after.faces == r.before.faces);
  CHECK(static_cast<long>(r.after.vertices) == static_cast<long>(r.before.vertices + r.added_vertices));
  CHECK(r.after.edges == r.before.edges + r.added_edges + r.cut_edges);
  CHECK(r.after.euler_characteristic == r.before.euler_characteristic + static_cast<long>(r.added_vertices) -
                                            static_cast<long>(r.added_edges + r.cut_edges));
}

/// Two sheets crossing along the x axis from x = 0 to x = n: sheet A in the plane z = 0, sheet B in
/// y = 0, each made of two wings triangulated on the shared line vertices 0..n. Every line segment
/// is an edge with 4 faces.
Triangle_soup crossing_strips(int n)
{
  Triangle_soup soup;
  for(int i = 0; i <= n; ++i)
    soup.points.push_back({double(i), 0., 0.});
  const Point_3d wings[4] = {{0., 1., 0.}, {0., 0., 1.}, {0., -1., 0.}, {0., 0., -1.}};
  for(const auto& w : wings) {
    const auto base = static_cast<std::uint32_t>(soup.points.size());
    for(int i = 0; i <= n; ++i)
      soup.points.push_back({i + w[0], w[1], w[2]});
    for(std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
      soup.triangles.push_back({i, i + 1, base + i + 1});
      soup.triangles.push_back({i, base + i + 1, base + i});
    }
  }
  return soup;
}

bool same_topology(const ReSy::Topology_report& a, const ReSy::Topology_report& b)
{
  return a.vertices == b.vertices && a.edges == b.edges && a.faces == b.faces && a.components == b.components &&
         a.boundary_loops == b.boundary_loops && a.euler_characteristic == b.euler_characteristic &&
         a.orientable == b.orientable && a.classification == b.classification &&
         a.nonmanifold_edges == b.nonmanifold_edges && a.nonmanifold_vertices == b.nonmanifold_vertices;
}

} // namespace

TEST_CASE("repair_triangle_soup: a duplicate triangle stored reversed is dropped, the first kept", "[repair]")
{
  Triangle_soup soup = ReSy_test::octahedron();
  const auto first = soup.triangles[3];
  soup.triangles.push_back({first[0], first[2], first[1]});
  const Triangle_soup input = soup;
  const Repair_report r = repaired(soup);
  CHECK(r.dropped_duplicate_faces == 1);
  CHECK(r.before.nonmanifold_edges == 3); // a duplicate makes its 3 edges non-manifold...
  REQUIRE(soup.triangles.size() == 8);
  CHECK(soup.triangles[3] == first); // ...and the triangle kept is the first, in its stored order
  CHECK(r.after.classification == "sphere");
  CHECK(r.after.euler_characteristic == 2);
  CHECK(r.split_nonmanifold_edges == 0);
  check_vertex_orders_kept(input, soup, r);
}

TEST_CASE("repair_triangle_soup: a book of 3 triangles on one edge keeps the flat pair, the third page gets a boundary",
          "[repair]")
{
  // Edge 0-1 along x; pages towards +y (flat with -y) and +z.
  Triangle_soup soup;
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {0.5, 1., 0.}, {0.5, 0., 1.}, {0.5, -1., 0.}};
  soup.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
  const Triangle_soup input = soup;
  const Repair_report r = repaired(soup);
  CHECK(r.before.nonmanifold_edges == 1);
  CHECK(r.split_nonmanifold_edges == 1);
  CHECK(r.added_edges == 1);
  CHECK(r.unpaired_sides == 1);
  CHECK(r.after.nonmanifold_edges == 0);
  check_has_double_cover(soup);
  // The flat pair (faces 0 and 2) shares its edge; face 1 is a triangle of its own.
  std::set<std::uint32_t> a(soup.triangles[0].begin(), soup.triangles[0].end());
  std::set<std::uint32_t> c(soup.triangles[2].begin(), soup.triangles[2].end());
  std::set<std::uint32_t> b(soup.triangles[1].begin(), soup.triangles[1].end());
  std::vector<std::uint32_t> shared;
  std::set_intersection(a.begin(), a.end(), c.begin(), c.end(), std::back_inserter(shared));
  CHECK(shared.size() == 2);
  for(std::uint32_t v : b)
    CHECK(a.count(v) + c.count(v) == 0);
  CHECK(r.after.components == 2);
  CHECK(r.after.boundary_loops == 2);
  CHECK(r.after.euler_characteristic == 2); // two disks
  CHECK(r.after.classification == "2 components: 2 x disk");
  check_split_bookkeeping(r);
  check_vertex_orders_kept(input, soup, r);
}

TEST_CASE("repair_triangle_soup: two crossing sheets become two separate sheets with the edge doubled", "[repair]")
{
  for(const int n : {1, 4}) {
    Triangle_soup soup = crossing_strips(n);
    const Triangle_soup input = soup;
    const Repair_report r = repaired(soup);
    CAPTURE(n);
    CHECK(r.before.nonmanifold_edges == static_cast<std::size_t>(n));
    CHECK(r.split_nonmanifold_edges == static_cast<std::size_t>(n));
    CHECK(r.added_edges == static_cast<std::size_t>(n)); // each 4-face edge becomes 2 edges
    CHECK(r.unpaired_sides == 0);
    CHECK(r.cut_edges == 0);
    CHECK(r.split_nonmanifold_vertices == static_cast<std::size_t>(n + 1)); // every line vertex...
    CHECK(r.added_vertices == static_cast<std::size_t>(n + 1));             // ...gets one copy
    CHECK(r.after.nonmanifold_edges == 0);
    CHECK(r.after.nonmanifold_vertices == 0);
    check_has_double_cover(soup);
    CHECK(r.after.components == 2);
    CHECK(r.after.classification == "2 components: 2 x disk");
    check_split_bookkeeping(r);
    check_vertex_orders_kept(input, soup, r);
    // Each component is one plane: the sheets continue through the line, not around it.
    for(std::uint32_t f : {0u, 2u * n}) {
      const auto points = component_points(soup, f);
      CHECK(points.size() == static_cast<std::size_t>(3 * (n + 1)));
      const int zero_axis = f == 0 ? 2 : 1; // the first wing is +y (plane z = 0), the second +z (y = 0)
      for(const auto& p : points)
        CHECK(p[zero_axis] == 0.);
    }
  }
}

TEST_CASE("repair_triangle_soup: a bowtie vertex is split into 2", "[repair]")
{
  Triangle_soup soup;
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}, {-1., 0., 0.}, {-1., -1., 0.}};
  soup.triangles = {{0, 1, 2}, {0, 3, 4}};
  const Triangle_soup input = soup;
  const Repair_report r = repaired(soup);
  CHECK(r.before.nonmanifold_vertices == 1);
  CHECK(r.split_nonmanifold_vertices == 1);
  CHECK(r.added_vertices == 1);
  REQUIRE(soup.points.size() == 6);
  CHECK(soup.points[5] == soup.points[0]); // the copy is appended
  CHECK(r.vertex_source[5] == 0);
  CHECK(soup.triangles[0] == ReSy::Triangle_indices{0, 1, 2}); // the first fan keeps the index
  CHECK(soup.triangles[1] == ReSy::Triangle_indices{5, 3, 4});
  CHECK(r.after.nonmanifold_vertices == 0);
  CHECK(r.after.components == 2);
  CHECK(r.after.euler_characteristic == 2);
  check_vertex_orders_kept(input, soup, r);

  Triangle_soup kept = input;
  Repair_options options;
  options.split_nonmanifold_vertices = false;
  const Repair_report k = repaired(kept, options);
  CHECK(k.is_unchanged());
  CHECK(kept.triangles == input.triangles);
}

TEST_CASE("repair_triangle_soup: exact welding keeps points 1e-12 apart, a tolerance merges them", "[repair]")
{
  // A unit square of two triangles whose diagonal points are stored twice, 1e-12 apart.
  Triangle_soup soup;
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}, {0., 1., 0.}, {1., 1. + 1e-12, 0.}, {1e-12, 0., 0.}};
  soup.triangles = {{0, 1, 2}, {5, 4, 3}};
  Triangle_soup exact = soup;
  const Repair_report e = repaired(exact);
  CHECK(e.merged_points == 0);
  CHECK(e.after.components == 2);
  CHECK(exact.triangles == soup.triangles);

  Triangle_soup welded = soup;
  Repair_options options;
  options.weld_tolerance = 1e-9;
  const Repair_report w = repaired(welded, options);
  CHECK(w.merged_points == 2);
  CHECK(w.weld_distance == Approx(1e-9 * std::sqrt(2.)));
  CHECK(w.max_merge_distance == Approx(1e-12).epsilon(1e-3));
  CHECK(w.after.components == 1);
  CHECK(w.after.classification == "disk");
  CHECK(w.after.vertices == 4);
  CHECK(w.topology_changed);
  CHECK(w.topology_change == "2 components: 2 x disk -> disk");
  // The merged points take the coordinates of the first point of their class.
  CHECK(welded.points.size() == 4);
  CHECK(welded.triangles[1] == ReSy::Triangle_indices{0, 2, 3});
  CHECK(w.vertex_source == std::vector<std::uint32_t>{0, 1, 2, 3});
}

TEST_CASE("repair_triangle_soup: weld first, then judge: a fully unwelded Klein bottle is rejoined", "[repair]")
{
  // Odd grid sizes: with an even nv the figure-8 immersion puts two grid nodes at the same point
  // up to rounding, which only a tolerance would merge.
  const Triangle_soup klein = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 9, 7), 0.5, 3);
  Triangle_soup soup = unwelded(klein);
  const Triangle_soup input = soup;
  const Repair_report r = repaired(soup);
  CHECK(r.before.components == klein.triangles.size()); // every triangle on its own
  CHECK(r.merged_points == 3 * klein.triangles.size() - klein.points.size());
  CHECK(r.after.classification == "Klein bottle");
  CHECK(r.after.euler_characteristic == 0);
  CHECK(r.after.orientable == Tristate::NO);
  CHECK(r.after.boundary_loops == 0);
  CHECK(r.topology_change == std::to_string(klein.triangles.size()) +
                                 " components: " + std::to_string(klein.triangles.size()) + " x disk -> Klein bottle");
  check_vertex_orders_kept(input, soup, r);
}

TEST_CASE("repair_triangle_soup: noisy soups are cleaned and every surviving vertex order is kept", "[repair]")
{
  for(const char* kind : {"torus", "mobius", "klein"}) {
    const Triangle_soup clean = ReSy_test::randomly_reversed(ReSy_test::grid_surface(kind, 11, 5), 0.4, 11);
    const ReSy::Topology_report expected = ReSy::compute_topology_report(clean);
    Triangle_soup soup = unwelded(clean);
    const std::size_t welded_away = soup.points.size() - clean.points.size();
    // Duplicates (stored reversed and rotated), a repeated index, three exactly collinear points.
    std::size_t duplicates = 0;
    const std::size_t faces = soup.triangles.size();
    for(std::size_t f = 0; f < faces; f += 7, ++duplicates) {
      const auto t = soup.triangles[f];
      soup.triangles.push_back(f % 2 ? ReSy::Triangle_indices{t[2], t[1], t[0]}
                                     : ReSy::Triangle_indices{t[1], t[2], t[0]});
    }
    soup.triangles.push_back({0, 0, 1});
    const auto line = static_cast<std::uint32_t>(soup.points.size());
    soup.points.push_back({10., 10., 10.});
    soup.points.push_back({11., 10., 10.});
    soup.points.push_back({13., 10., 10.});
    soup.triangles.push_back({line, line + 2, line + 1});
    const Triangle_soup input = soup;

    const Repair_report r = repaired(soup);
    CAPTURE(kind);
    CHECK(r.merged_points == welded_away);
    CHECK(r.dropped_duplicate_faces == duplicates);
    CHECK(r.dropped_degenerate_faces == 2);
    CHECK(r.dropped_zero_area_faces == 1);
    CHECK(r.collapsed_faces == 0);
    CHECK(r.split_nonmanifold_edges == 0);
    CHECK(r.added_vertices == 0);
    CHECK(soup.triangles.size() == clean.triangles.size());
    CHECK(r.after.euler_characteristic == expected.euler_characteristic);
    CHECK(r.after.orientable == expected.orientable);
    CHECK(r.after.boundary_loops == expected.boundary_loops);
    CHECK(r.after.classification == expected.classification);
    CHECK(r.after.unreferenced_vertices == 3); // the collinear points stay unless asked
    check_vertex_orders_kept(input, soup, r);

    Triangle_soup compact = input;
    Repair_options options;
    options.drop_unreferenced_vertices = true;
    const Repair_report c = repaired(compact, options);
    CHECK(c.dropped_unreferenced_vertices == 3);
    CHECK(compact.points.size() == clean.points.size());
    CHECK(c.after.unreferenced_vertices == 0);
    CHECK(c.after.classification == expected.classification);
    check_vertex_orders_kept(input, compact, c);
  }
}

TEST_CASE("repair_triangle_soup: random reordering of the input does not change the topology after", "[repair]")
{
  // Crossing sheets, a book, a bowtie and a noisy Moebius band in one soup.
  Triangle_soup soup = crossing_strips(3);
  auto append = [&](const Triangle_soup& part, double shift) {
    const auto base = static_cast<std::uint32_t>(soup.points.size());
    for(const auto& p : part.points)
      soup.points.push_back({p[0] + shift, p[1], p[2]});
    for(const auto& t : part.triangles)
      soup.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  };
  Triangle_soup book;
  book.points = {{0., 0., 0.}, {1., 0., 0.}, {0.5, 1., 0.}, {0.5, 0., 1.}, {0.5, -1., 0.}, {0.5, 0.7, -0.7}};
  book.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}, {0, 5, 1}};
  append(book, 10.);
  Triangle_soup bowtie;
  bowtie.points = {{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}, {-1., 0., 0.}, {-1., -1., 0.}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  append(bowtie, 20.);
  Triangle_soup band = unwelded(ReSy_test::moebius_strip(9));
  band.triangles.push_back(band.triangles[4]);
  append(band, 30.);

  Triangle_soup reference = soup;
  const Repair_report expected = repaired(reference);
  CHECK(expected.after.nonmanifold_edges == 0);
  CHECK(expected.after.nonmanifold_vertices == 0);
  for(std::uint32_t seed = 1; seed <= 8; ++seed) {
    Triangle_soup shuffled =
        ReSy_repair_test::shuffled_triangles(seed % 2 ? soup : ReSy_repair_test::shuffled_points(soup, seed), seed);
    const Repair_report r = repaired(shuffled);
    CAPTURE(seed);
    CHECK(same_topology(r.after, expected.after));
    CHECK(r.split_nonmanifold_edges == expected.split_nonmanifold_edges);
    CHECK(r.added_vertices == expected.added_vertices);
    CHECK(r.merged_points == expected.merged_points);
    CHECK(r.dropped_duplicate_faces == expected.dropped_duplicate_faces);
  }
}

TEST_CASE("repair_triangle_soup: repairing a clean mesh changes nothing", "[repair]")
{
  const Triangle_soup meshes[] = {ReSy_test::octahedron(), ReSy_test::moebius_strip(7), ReSy_test::projective_plane_6(),
                                  ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 8, 5), 0.5, 1),
                                  ReSy_test::grid_surface("disk", 4, 3)};
  for(const auto& mesh : meshes) {
    for(const double tolerance : {0., 1e-6}) {
      Triangle_soup soup = mesh;
      soup.points.push_back({5., 5., 5.}); // an unreferenced point is kept too
      const Triangle_soup input = soup;
      Repair_options options;
      options.weld_tolerance = tolerance;
      const Repair_report r = repaired(soup, options);
      CHECK(r.is_unchanged());
      CHECK(r.dropped_degenerate_faces + r.merged_points + r.added_vertices + r.added_edges + r.unpaired_sides == 0);
      CHECK_FALSE(r.topology_changed);
      CHECK(r.topology_change.empty());
      CHECK(soup.points == input.points);
      CHECK(soup.triangles == input.triangles);
      CHECK(same_topology(r.before, r.after));
    }
  }
}

TEST_CASE("repair_triangle_soup: two pairs that would share both endpoints are cut apart", "[repair]")
{
  // Four faces on edge ab, pairs (f1, f2) flat in z = 0 and (g1, g2) flat in y = 0, and faces that
  // join the pairs around a and around b: a sphere with the edge ab doubled, which a soup cannot
  // store (two edges between the same two vertices). The repair cuts one pair off at a.
  Triangle_soup soup;
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {0.5, 1., 0.}, {0.5, -1., 0.}, {0.5, 0., 1.}, {0.5, 0., -1.}};
  const std::uint32_t a = 0, b = 1, x1 = 2, x2 = 3, x3 = 4, x4 = 5;
  soup.triangles = {{a, b, x1}, {b, a, x2}, {a, b, x3}, {b, a, x4}, {a, x3, x1}, {a, x2, x4}, {b, x1, x3}, {b, x4, x2}};
  const Triangle_soup input = soup;
  const Repair_report r = repaired(soup);
  CHECK(r.before.euler_characteristic == 3);
  CHECK(r.split_nonmanifold_edges == 1);
  CHECK(r.added_edges == 1);
  CHECK(r.cut_edges == 2);
  CHECK(r.added_vertices == 1);
  check_has_double_cover(soup);
  check_split_bookkeeping(r);
  // The doubled sphere (chi 2) cut open along a path of two edges is a disk.
  CHECK(r.after.classification == "disk");
  CHECK(r.after.euler_characteristic == 1);
  CHECK(boundary_edges(soup) == 4);
  check_vertex_orders_kept(input, soup, r);
}

TEST_CASE("repair_triangle_soup: hostile edges with many faces end up manifold", "[repair]")
{
  for(const int pages : {5, 7, 70, 101}) {
    Triangle_soup soup;
    soup.points = {{0., 0., 0.}, {0., 0., 1.}};
    const double pi = std::acos(-1.);
    for(int i = 0; i < pages; ++i) {
      const double u = 2 * pi * ((i * 13) % pages) / pages;
      soup.points.push_back({std::cos(u), std::sin(u), 0.5});
      soup.triangles.push_back({0, 1, static_cast<std::uint32_t>(i + 2)});
    }
    const Repair_report r = repaired(soup);
    CAPTURE(pages);
    check_has_double_cover(soup);
    CHECK(r.unpaired_sides == static_cast<std::size_t>(pages % 2));
    CHECK(r.added_edges == static_cast<std::size_t>((pages + 1) / 2 - 1));
    CHECK(r.after.components == static_cast<std::size_t>((pages + 1) / 2));
    check_split_bookkeeping(r);
  }
}

TEST_CASE("repair_triangle_soup: switched-off steps are not run", "[repair]")
{
  Triangle_soup soup = crossing_strips(2);
  soup.triangles.push_back(soup.triangles[0]);
  Repair_options options;
  options.split_nonmanifold_edges = false;
  options.drop_duplicate_faces = false;
  Triangle_soup kept = soup;
  const Repair_report r = repaired(kept, options);
  CHECK(r.is_unchanged());
  CHECK(kept.triangles == soup.triangles);
  CHECK(r.after.nonmanifold_edges == 4); // the 2 line edges and 2 more edges of the duplicate
}

TEST_CASE("repair_triangle_soup: bad input gives an error code and leaves the soup alone", "[repair]")
{
  Repair_report report;
  Triangle_soup empty;
  CHECK(ReSy::repair_triangle_soup(empty, report) == Error_code::ERROR_EMPTY_MESH);

  Triangle_soup only_points;
  only_points.points = {{0., 0., 0.}, {1., 0., 0.}};
  CHECK(ReSy::repair_triangle_soup(only_points, report) == Error_code::ERROR_EMPTY_MESH);

  Triangle_soup degenerate;
  degenerate.points = {{0., 0., 0.}, {1., 0., 0.}, {2., 0., 0.}, {0., 0., 0.}};
  degenerate.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}, {2, 1, 0}};
  const Triangle_soup input = degenerate;
  CHECK(ReSy::repair_triangle_soup(degenerate, report) == Error_code::ERROR_EMPTY_MESH);
  CHECK(degenerate.points == input.points);
  CHECK(degenerate.triangles == input.triangles);
  CHECK(report.before.degenerate_faces == 4);

  Triangle_soup out_of_range = ReSy_test::octahedron();
  out_of_range.triangles[2][1] = static_cast<std::uint32_t>(out_of_range.points.size());
  CHECK(ReSy::repair_triangle_soup(out_of_range, report) == Error_code::ERROR_INDEX_OUT_OF_RANGE);

  Triangle_soup not_finite = ReSy_test::octahedron();
  not_finite.points[1][2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(ReSy::repair_triangle_soup(not_finite, report) == Error_code::ERROR_NON_FINITE_COORDINATE);
  not_finite.points[1][2] = std::numeric_limits<double>::infinity();
  CHECK(ReSy::repair_triangle_soup(not_finite, report) == Error_code::ERROR_NON_FINITE_COORDINATE);

  Triangle_soup fine = ReSy_test::octahedron();
  Repair_options options;
  options.weld_tolerance = -1e-6;
  CHECK(ReSy::repair_triangle_soup(fine, report, options) == Error_code::ERROR_INVALID_ARGUMENT);
  options.weld_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK(ReSy::repair_triangle_soup(fine, report, options) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(fine.triangles == ReSy_test::octahedron().triangles);
}

TEST_CASE("repair_triangle_soup: a weld tolerance that reaches the edges collapses triangles, and says so", "[repair]")
{
  // A 6 x 6 grid over the unit square (edges 1/6, diagonal sqrt 2) whose second column is moved
  // to x = 0.001: welding at 0.001 x sqrt 2 merges it into the first and collapses the 12
  // triangles between them; the rest is still a disk.
  Triangle_soup soup = ReSy_test::grid_surface("disk", 6, 6);
  for(int j = 0; j <= 6; ++j)
    soup.points[7 + j][0] = 0.001;
  Triangle_soup thin = soup;
  Repair_options options;
  options.weld_tolerance = 0.001;
  const Repair_report r = repaired(thin, options);
  CHECK(r.merged_points == 7);
  CHECK(r.collapsed_faces == 12);
  CHECK(r.dropped_degenerate_faces == 12);
  CHECK(r.max_merge_distance == Approx(0.001));
  CHECK(r.max_merge_distance <= r.weld_distance);
  CHECK(r.after.classification == "disk");
  CHECK_FALSE(r.topology_changed);

  // At 0.2 (0.28 absolute) chains merge columns 0-1 into one point and columns 2-6 (1/6 apart)
  // into another: the moved column is 0.332 from column 2. Every triangle collapses.
  Triangle_soup all = soup;
  options.weld_tolerance = 0.2;
  Repair_report chained;
  CHECK(ReSy::repair_triangle_soup(all, chained, options) == Error_code::ERROR_EMPTY_MESH);
  CHECK(chained.collapsed_faces == 72);
  CHECK(chained.merged_points == 47);
  CHECK(chained.max_merge_distance > chained.weld_distance);
  CHECK(all.triangles == soup.triangles);
}

TEST_CASE("describe_topology_change: names both surfaces, or the numbers when the names agree", "[repair]")
{
  ReSy::Topology_report a, b;
  a.classification = b.classification = "disk";
  CHECK(ReSy::describe_topology_change(a, b).empty());
  b.classification = "Klein bottle";
  CHECK(ReSy::describe_topology_change(a, b) == "disk -> Klein bottle");
  b.classification = "disk";
  b.euler_characteristic = 3;
  CHECK(ReSy::describe_topology_change(a, b).find("chi 0 -> 3") != std::string::npos);
}

TEST_CASE("repair_triangle_soup: random tangles of triangles always come out with a double cover", "[repair]")
{
  // Few points, many random triangles: edges with up to dozens of faces, duplicates, bowties,
  // pairs that would share both endpoints. Whatever comes in, every edge ends with at most 2 faces,
  // every vertex with one fan, and the vertex orders of the kept triangles are those stored.
  std::mt19937 rng(2026);
  for(int trial = 0; trial < 300; ++trial) {
    std::uniform_int_distribution<int> points_count(4, 14), faces_count(1, 120);
    Triangle_soup soup;
    const int n = points_count(rng);
    std::uniform_real_distribution<double> coordinate(-1., 1.);
    for(int i = 0; i < n; ++i)
      soup.points.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
    std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(n - 1));
    const int F = faces_count(rng);
    for(int f = 0; f < F; ++f)
      soup.triangles.push_back({vertex(rng), vertex(rng), vertex(rng)});
    const Triangle_soup input = soup;
    Repair_report r;
    const Error_code code = ReSy::repair_triangle_soup(soup, r);
    CAPTURE(trial);
    if(code == Error_code::ERROR_EMPTY_MESH) {
      CHECK(soup.triangles == input.triangles); // only when every triangle had a repeated index
      continue;
    }
    REQUIRE(code == Error_code::OK);
    check_has_double_cover(soup);
    CHECK(r.after.nonmanifold_edges == 0);
    CHECK(r.after.nonmanifold_vertices == 0);
    CHECK(r.after.faces + r.dropped_degenerate_faces + r.dropped_duplicate_faces == input.triangles.size());
    CHECK(soup.points.size() == input.points.size() + r.added_vertices);
    check_vertex_orders_kept(input, soup, r);
    // Splitting only adds vertices and edges: V - E changes by what the report says.
    Triangle_soup cleaned;
    cleaned.points = input.points;
    for(std::uint32_t f : r.face_source)
      cleaned.triangles.push_back(input.triangles[f]);
    const ReSy::Topology_report middle = ReSy::compute_topology_report(cleaned);
    CHECK(r.after.vertices == middle.vertices + r.added_vertices);
    CHECK(r.after.edges == middle.edges + r.added_edges + r.cut_edges);
  }
}
