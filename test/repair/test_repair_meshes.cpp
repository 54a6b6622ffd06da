// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// repair_triangle_soup on meshes written by others (../shared/data/SOURCES.md). They are read
// with CGAL's polygon-soup reader, an implementation independent of ReSy's, so that this layer's
// tests need only this layer.
#include "repair_test_support.h"

#include <ReSy/repair/repair_triangle_soup.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <test_data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <catch2/catch.hpp>

#include <set>

using ReSy::Error_code;
using ReSy::Repair_options;
using ReSy::Repair_report;
using ReSy::Triangle_soup;
using ReSy::Tristate;

namespace {

/// reads `path` as stored; polygons are split into fans, which keeps their vertex order
Triangle_soup read_soup(const std::string& path)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  REQUIRE(CGAL::IO::read_polygon_soup(path, points, polygons));
  Triangle_soup soup;
  for(const auto& p : points)
    soup.points.push_back({p.x(), p.y(), p.z()});
  for(const auto& polygon : polygons)
    for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
      soup.triangles.push_back({static_cast<std::uint32_t>(polygon[0]), static_cast<std::uint32_t>(polygon[k]),
                                static_cast<std::uint32_t>(polygon[k + 1])});
  return soup;
}

Repair_report repaired(Triangle_soup& soup, const Repair_options& options = Repair_options())
{
  Repair_report report;
  const Error_code code = ReSy::repair_triangle_soup(soup, report, options);
  REQUIRE(code == Error_code::OK);
  return report;
}

void check_vertex_orders_kept(const Triangle_soup& input, const Triangle_soup& output, const Repair_report& report)
{
  REQUIRE(report.face_source.size() == output.triangles.size());
  for(std::size_t i = 0; i < output.triangles.size(); ++i)
    for(int k = 0; k < 3; ++k)
      CHECK(output.points[output.triangles[i][k]] == input.points[input.triangles[report.face_source[i]][k]]);
}

} // namespace

TEST_CASE("repair_triangle_soup: vcglib kleine.ply, a Klein bottle whose neck meets the wall in shared edges",
          "[repair][external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "vcglib_kleine_nonmanifold.ply");
  const Triangle_soup input = read_soup(path);
  REQUIRE(input.points.size() == 255);
  REQUIRE(input.triangles.size() == 520);

  // Diagnosis: the 8 edges of the circle where the neck joins the body carry 3 faces each (the
  // body wall on both sides and the end of the neck: a T-junction, not a crossing).
  const ReSy::Topology_report before = ReSy::compute_topology_report(input);
  CHECK(before.nonmanifold_edges == 8);
  CHECK(before.nonmanifold_vertices == 8);
  CHECK(before.orientable == Tristate::UNKNOWN);
  CHECK(before.euler_characteristic == -1);
  std::set<std::uint32_t> circle; // vertices of the non-manifold edges
  {
    const ReSy::Soup_connectivity connectivity(input);
    for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
      if(!connectivity.is_manifold_edge(e)) {
        CHECK(connectivity.edge_degree(e) == 3);
        circle.insert(connectivity.edge_vertices(e).first);
        circle.insert(connectivity.edge_vertices(e).second);
      }
  }
  CHECK(circle.size() == 8);

  Triangle_soup soup = input;
  const Repair_report r = repaired(soup);
  CHECK(r.before.nonmanifold_edges == 8);
  CHECK(r.after.nonmanifold_edges == 0);
  CHECK(r.after.nonmanifold_vertices == 0);
  CHECK(ReSy_repair_test::max_edge_degree(soup) <= 2);
  const ReSy::Soup_connectivity connectivity(soup);
  const ReSy::Cover_connectivity cover(connectivity);
  CHECK(cover.number_of_faces() == 2 * soup.triangles.size());

  // 3 faces per edge: the flat pair (the wall) stays joined, the neck's face keeps its own edge.
  CHECK(r.split_nonmanifold_edges == 8);
  CHECK(r.added_edges == 8);
  CHECK(r.unpaired_sides == 8);
  CHECK(r.cut_edges == 0);
  // Every circle vertex has two fans after the split (the wall's and the neck's).
  CHECK(r.split_nonmanifold_vertices == 8);
  CHECK(r.added_vertices == 8);
  CHECK(r.merged_points + r.dropped_degenerate_faces + r.dropped_duplicate_faces == 0);
  CHECK(r.after.euler_characteristic ==
        r.before.euler_characteristic + static_cast<long>(r.added_vertices) - static_cast<long>(r.added_edges));
  CHECK(r.after.vertices == 255 + 8);
  CHECK(r.after.edges == r.before.edges + 8);

  // What comes out: a Klein bottle with its neck cut at the wall, i.e. minus a disk. The boundary
  // is the circle (8 edges on copies of the 8 circle vertices); capping it gives a Klein bottle.
  CHECK(r.after.components == 1);
  CHECK(r.after.orientable == Tristate::NO);
  CHECK(r.after.boundary_loops == 1);
  CHECK(r.after.euler_characteristic == -1);
  CHECK(r.after.classification == "non-orientable genus 2 with 1 boundary loop");
  CHECK(ReSy::classify_surface(r.after.euler_characteristic + 1, false, 0) == "Klein bottle");
  CHECK(ReSy_repair_test::boundary_edges(soup) == 8);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.is_boundary_edge(e)) {
      CHECK(circle.count(r.vertex_source[connectivity.edge_vertices(e).first]) == 1);
      CHECK(circle.count(r.vertex_source[connectivity.edge_vertices(e).second]) == 1);
    }
  CHECK(r.topology_changed);
  CHECK(r.topology_change == r.before.classification + " -> non-orientable genus 2 with 1 boundary loop");
  check_vertex_orders_kept(input, soup, r);

  // The same surface whatever the order of the triangles.
  for(std::uint32_t seed = 1; seed <= 4; ++seed) {
    Triangle_soup shuffled = ReSy_repair_test::shuffled_triangles(input, seed);
    const Repair_report s = repaired(shuffled);
    CHECK(s.after.classification == r.after.classification);
    CHECK(s.after.euler_characteristic == r.after.euler_characteristic);
    CHECK(s.after.boundary_loops == r.after.boundary_loops);
    CHECK(s.after.vertices == r.after.vertices);
  }
}

TEST_CASE("repair_triangle_soup: mesh_handler's unwelded Klein bottle is a disk until welded", "[repair][external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "mesh_handler_klein_bottle_unwelded.obj");
  RESY_REQUIRE_EXTERNAL_MESH(twin_path, "mesh_handler_klein_bottle_welded.off");
  const Triangle_soup input = read_soup(path);
  const ReSy::Topology_report twin = ReSy::compute_topology_report(read_soup(twin_path));
  REQUIRE(input.points.size() == 1225);

  const ReSy::Topology_report stored = ReSy::compute_topology_report(input);
  CHECK(stored.euler_characteristic == 1);
  CHECK(stored.orientable == Tristate::YES);
  CHECK(stored.boundary_loops == 1);
  CHECK(stored.classification == "disk");

  // The twin is the textbook Klein bottle...
  CHECK(twin.classification == "Klein bottle");
  for(const double tolerance : {1e-6, 0.}) {
    Triangle_soup soup = input;
    Repair_options options;
    options.weld_tolerance = tolerance;
    const Repair_report r = repaired(soup, options);
    CAPTURE(tolerance);
    // ...and welding gives it back, with the same counts. The seam copies in the file differ only
    // in the sign of zero ("-0.00000" against "0.00000"), so exact welding finds them too.
    CHECK(r.merged_points == 1225 - 1156);
    CHECK(r.max_merge_distance == 0.);
    CHECK(r.dropped_degenerate_faces == 0);
    CHECK(r.after.vertices == twin.vertices);
    CHECK(r.after.faces == twin.faces);
    CHECK(r.after.edges == twin.edges);
    CHECK(r.after.euler_characteristic == 0);
    CHECK(r.after.orientable == Tristate::NO);
    CHECK(r.after.boundary_loops == 0);
    CHECK(r.after.classification == "Klein bottle");
    CHECK(r.topology_changed);
    CHECK(r.topology_change == "disk -> Klein bottle");
    check_vertex_orders_kept(input, soup, r);
  }

  Triangle_soup welded = read_soup(twin_path);
  const Triangle_soup welded_input = welded;
  const Repair_report w = repaired(welded);
  CHECK(w.is_unchanged());
  CHECK(welded.triangles == welded_input.triangles);
}

TEST_CASE("repair_triangle_soup: Toggle's open Klein tube stays an annulus", "[repair][external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "toggle_klein_open_tube.obj");
  const Triangle_soup input = read_soup(path);
  // The trap: the tube's two ends come within 0.0047 of each other but are not joined. Welding must
  // not join them at the default tolerance, nor at 1e-6 of the diagonal.
  for(const double tolerance : {0., 1e-6}) {
    Triangle_soup soup = input;
    Repair_options options;
    options.weld_tolerance = tolerance;
    const Repair_report r = repaired(soup, options);
    CAPTURE(tolerance);
    CHECK(r.is_unchanged());
    CHECK(r.after.euler_characteristic == 0);
    CHECK(r.after.orientable == Tristate::YES);
    CHECK(r.after.boundary_loops == 2);
    CHECK(r.after.classification == "annulus");
    CHECK_FALSE(r.topology_changed);
    CHECK(soup.triangles == input.triangles);
  }
}
