// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The surgery bookkeeping of math-phase2.md §4.1 on phase-1 shapes, measured by the double-cover
// topology report of the glued soups (never by the operation's own report).
#include <ReSy/design/attach_part.h>

#include <ReSy/design/canonical_parts.h>
#include <ReSy/design/self_intersection_control.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <map>

namespace {

using namespace design_test;
using ReSy::Gluing_direction;
using ReSy::Part_kind;

struct Expected
{
  long chi;
  bool orientable;
};

// sphere − disk + P: χ = 2 − 1 + χ(P)
const std::map<Part_kind, Expected> sphere_table = {
    {Part_kind::DISK, {2, true}},   {Part_kind::MOBIUS, {1, false}},       {Part_kind::CROSS_CAP, {1, false}},
    {Part_kind::HANDLE, {0, true}}, {Part_kind::CROSS_HANDLE, {0, false}}, {Part_kind::KLEIN_BOTTLE, {0, false}}};

ReSy::Topology_report attach(const ReSy::Surface& surface, const ReSy::Edge_loop& loop, Part_kind kind,
                             const ReSy::Design_options& options, ReSy::Design_report* out_report = nullptr)
{
  ReSy::Triangle_soup result;
  ReSy::Design_report report;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::attach_part(surface, loop, kind, options, result, report, &detail);
  INFO(ReSy::part_name(kind) << ": " << detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  if(out_report)
    *out_report = report;
  return ReSy::compute_topology_report(result);
}

} // namespace

TEST_CASE("attach_part: sphere minus a disk plus each part gives the bookkeeping's chi and orientability, both gluing "
          "directions",
          "[design][unit]")
{
  const int n = 12;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const ReSy::Edge_loop loop = sphere_latitude(*sphere, n, 3);
  for(const auto& [kind, expected] : sphere_table)
    for(Gluing_direction direction : {Gluing_direction::FORWARD, Gluing_direction::BACKWARD}) {
      ReSy::Design_options options;
      options.direction = direction;
      ReSy::Design_report report;
      const ReSy::Topology_report t = attach(*sphere, loop, kind, options, &report);
      INFO(ReSy::part_name(kind) << (direction == Gluing_direction::FORWARD ? " forward" : " backward"));
      CHECK(t.euler_characteristic == expected.chi);
      CHECK(is_orientable(t) == expected.orientable);
      CHECK(t.components == 1);
      CHECK(t.boundary_loops == 0);
      CHECK(t.nonmanifold_edges == 0);
      CHECK(t.nonmanifold_vertices == 0);
      CHECK(report.placement_reversed == (direction == Gluing_direction::BACKWARD));
      CHECK(report.removed_euler_characteristic == 1); // the polar cap is a disk
    }
}

TEST_CASE("attach_part: the result does not depend on the stored vertex orders", "[design][unit][nonorientable]")
{
  const int n = 10;
  const ReSy::Triangle_soup soup = shape_soup("sphere", n);
  const auto sphere = ReSy_test::surface_of(soup);
  const ReSy::Edge_loop loop = sphere_latitude(*sphere, n, 2);
  for(std::uint32_t seed : {1u, 2u, 3u}) {
    const auto reversed = ReSy_test::surface_of(ReSy_test::randomly_reversed(soup, 0.5, seed));
    for(const auto& [kind, expected] : sphere_table) {
      const ReSy::Topology_report t = attach(*reversed, loop, kind, ReSy::Design_options());
      INFO(ReSy::part_name(kind) << " seed " << seed);
      CHECK(t.euler_characteristic == expected.chi);
      CHECK(is_orientable(t) == expected.orientable);
    }
  }
}

TEST_CASE("attach_part: two cross-caps are one cross-handle (paper Fig. 14, top row, as topology)",
          "[design][unit][nonorientable]")
{
  const int n = 12;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  ReSy::Triangle_soup one;
  ReSy::Design_report report;
  REQUIRE(ReSy::attach_part(*sphere, sphere_latitude(*sphere, n, 3), Part_kind::CROSS_CAP, ReSy::Design_options(), one,
                            report) == ReSy::Error_code::OK);
  // The second cap around the south pole of the first result: its latitude row is still there.
  const auto once = ReSy_test::surface_of(one);
  const ReSy::Edge_loop south = sphere_latitude(*once, n, n - 3);
  const ReSy::Topology_report two_caps = attach(*once, south, Part_kind::CROSS_CAP, ReSy::Design_options());
  const ReSy::Topology_report cross_handle =
      attach(*sphere, sphere_latitude(*sphere, n, 3), Part_kind::CROSS_HANDLE, ReSy::Design_options());
  CHECK(two_caps.euler_characteristic == 0);
  CHECK(!is_orientable(two_caps));
  CHECK(cross_handle.euler_characteristic == 0);
  CHECK(!is_orientable(cross_handle));
  CHECK(two_caps.classification == cross_handle.classification); // both the Klein bottle
  CHECK(two_caps.classification == "Klein bottle");
}

TEST_CASE("attach_part: RP2 plus a handle is RP2 plus a cross-handle", "[design][unit][nonorientable]")
{
  const int n = 12;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  ReSy::Triangle_soup rp2;
  ReSy::Design_report report;
  REQUIRE(ReSy::attach_part(*sphere, sphere_latitude(*sphere, n, 3), Part_kind::MOBIUS, ReSy::Design_options(), rp2,
                            report) == ReSy::Error_code::OK);
  const auto projective = ReSy_test::surface_of(rp2);
  REQUIRE(ReSy::compute_topology_report(*projective).classification == "projective plane");
  const ReSy::Edge_loop south = sphere_latitude(*projective, n, n - 3);
  const ReSy::Topology_report with_handle = attach(*projective, south, Part_kind::HANDLE, ReSy::Design_options());
  const ReSy::Topology_report with_cross_handle =
      attach(*projective, south, Part_kind::CROSS_HANDLE, ReSy::Design_options());
  CHECK(with_handle.euler_characteristic == -1);
  CHECK(with_cross_handle.euler_characteristic == -1);
  CHECK(!is_orientable(with_handle));
  CHECK(!is_orientable(with_cross_handle));
  CHECK(with_handle.classification == with_cross_handle.classification);
}

TEST_CASE("attach_tube: a tube between two holes is orientable one way and not the other",
          "[design][unit][nonorientable]")
{
  const int n = 12;
  const ReSy::Triangle_soup soup = shape_soup("sphere", n);
  for(double fraction : {0., 0.5}) {
    const auto sphere = ReSy_test::surface_of(fraction > 0. ? ReSy_test::randomly_reversed(soup, fraction, 7) : soup);
    const ReSy::Edge_loop north = sphere_latitude(*sphere, n, 3), south = sphere_latitude(*sphere, n, n - 3);
    for(bool twisted : {false, true}) {
      ReSy::Design_options options;
      options.twisted = twisted;
      ReSy::Triangle_soup result;
      ReSy::Design_report report;
      ReSy::Error_detail detail;
      const auto code = ReSy::attach_tube(*sphere, north, south, options, result, report, &detail);
      INFO(detail.message << (twisted ? " twisted" : " straight") << ", reversed fraction " << fraction);
      REQUIRE(code == ReSy::Error_code::OK);
      const ReSy::Topology_report t = ReSy::compute_topology_report(result);
      CHECK(t.euler_characteristic == 0);
      CHECK(is_orientable(t) == !twisted);
      CHECK(t.classification == (twisted ? "Klein bottle" : "torus"));
    }
  }
}

TEST_CASE("attach_tube: on RP2 both tubes give the same surface", "[design][unit][nonorientable]")
{
  const int n = 12;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  ReSy::Triangle_soup rp2;
  ReSy::Design_report report;
  REQUIRE(ReSy::attach_part(*sphere, sphere_latitude(*sphere, n, 2), Part_kind::CROSS_CAP, ReSy::Design_options(), rp2,
                            report) == ReSy::Error_code::OK);
  const auto projective = ReSy_test::surface_of(rp2);
  // the south polar cap, and a small square around a vertex of the equator joined by shortest paths
  const ReSy::Edge_loop a = sphere_latitude(*projective, n, n - 2);
  std::vector<ReSy::Point_3d> corners;
  for(auto [di, dj] : {std::pair{-2, -2}, std::pair{2, -2}, std::pair{2, 2}, std::pair{-2, 2}})
    corners.push_back(ReSy::sphere_point(2. * pi * di / (2 * n), pi * (n / 2 + dj) / n));
  ReSy::Edge_loop b;
  REQUIRE(ReSy::make_loop_from_points(*projective, corners, b) == ReSy::Error_code::OK);
  ReSy::Loop_report kind;
  REQUIRE(ReSy::classify_loop(*projective, b, kind) == ReSy::Error_code::OK);
  REQUIRE(kind.separating);
  REQUIRE(kind.side_a_euler_characteristic == 1);
  for(bool twisted : {false, true}) {
    ReSy::Design_options options;
    options.twisted = twisted;
    ReSy::Triangle_soup result;
    REQUIRE(ReSy::attach_tube(*projective, a, b, options, result, report) == ReSy::Error_code::OK);
    const ReSy::Topology_report t = ReSy::compute_topology_report(result);
    CHECK(t.euler_characteristic == -1);
    CHECK(!is_orientable(t));
  }
}

TEST_CASE("attach_part: refusals", "[design][unit]")
{
  const int n = 8;
  const auto torus = ReSy_test::surface_of(shape_soup("torus", n));
  // a meridian of the torus is two-sided but does not separate
  const ReSy::Edge_loop meridian =
      grid_loop(*torus, n, [&](int j) { return ReSy::torus_point(0., 2. * pi * j / n, 1., 0.4); });
  ReSy::Triangle_soup result;
  ReSy::Design_report report;
  ReSy::Error_detail detail;
  CHECK(ReSy::attach_part(*torus, meridian, Part_kind::DISK, ReSy::Design_options(), result, report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("does not separate") != std::string::npos);
  ReSy::Design_options bad;
  bad.relaxation_step = 2.;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  CHECK(ReSy::attach_part(*sphere, sphere_latitude(*sphere, n, 2), Part_kind::DISK, bad, result, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("cut_handle: torus to sphere, and the Klein bottle along its two-sided loop to a sphere",
          "[design][unit][nonorientable]")
{
  const int n = 12;
  for(double fraction : {0., 0.5}) {
    const auto torus = ReSy_test::surface_of(ReSy_test::randomly_reversed(shape_soup("torus", n), fraction, 4));
    const ReSy::Edge_loop meridian =
        grid_loop(*torus, n, [&](int j) { return ReSy::torus_point(0., 2. * pi * j / n, 1., 0.4); });
    ReSy::Triangle_soup result;
    ReSy::Design_report report;
    ReSy::Error_detail detail;
    REQUIRE(ReSy::cut_handle(*torus, meridian, ReSy::Design_options(), result, report, &detail) ==
            ReSy::Error_code::OK);
    ReSy::Topology_report t = ReSy::compute_topology_report(result);
    CHECK(t.classification == "sphere");
    CHECK(t.euler_characteristic == 2);
    CHECK(report.self_intersecting_pairs_after == 0);

    // Which loops of the figure-8 Klein bottle exist: a column (constant u) is two-sided and does
    // not separate, so it is the one a handle removal takes; the result is orientable
    const auto klein = ReSy_test::surface_of(ReSy_test::randomly_reversed(shape_soup("klein-figure8", n), fraction, 8));
    const ReSy::Edge_loop column =
        grid_loop(*klein, n, [&](int j) { return ReSy::klein_figure8_point(2. * pi * 5 / (2 * n), 2. * pi * j / n); });
    REQUIRE(ReSy::cut_handle(*klein, column, ReSy::Design_options(), result, report, &detail) == ReSy::Error_code::OK);
    t = ReSy::compute_topology_report(result);
    CHECK(t.classification == "sphere");
    CHECK(is_orientable(t));

    // the one-sided row and the separating double row are refused with the reason
    const ReSy::Edge_loop row =
        grid_loop(*klein, 2 * n, [&](int i) { return ReSy::klein_figure8_point(2. * pi * i / (2 * n), 0.); });
    CHECK(ReSy::cut_handle(*klein, row, ReSy::Design_options(), result, report, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    CHECK(detail.message.find("one-sided") != std::string::npos);
    const ReSy::Edge_loop double_row = grid_loop(*klein, 4 * n, [&](int i) {
      return ReSy::klein_figure8_point(2. * pi * (i % (2 * n)) / (2 * n), 2. * pi * (i < 2 * n ? 2 : n - 2) / n);
    });
    CHECK(ReSy::cut_handle(*klein, double_row, ReSy::Design_options(), result, report, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    CHECK(detail.message.find("separating") != std::string::npos);
  }
}

TEST_CASE("cut_handle: a genus-2 surface loses one handle", "[design][unit]")
{
  // the meridian of the first torus of `genus` (its u = π/2 side, away from the tube)
  const int n = 8;
  const auto genus2 = ReSy_test::surface_of(shape_soup("genus", n));
  const int m = (n + 1) / 2, nv = 2 * m;
  const ReSy::Edge_loop meridian =
      grid_loop(*genus2, nv, [&](int j) { return ReSy::torus_point(pi, -pi + 2. * pi * j / nv, 1., 0.4); });
  ReSy::Loop_report kind;
  REQUIRE(ReSy::classify_loop(*genus2, meridian, kind) == ReSy::Error_code::OK);
  REQUIRE(kind.kind == ReSy::Loop_kind::TWO_SIDED_NON_SEPARATING);
  ReSy::Triangle_soup result;
  ReSy::Design_report report;
  REQUIRE(ReSy::cut_handle(*genus2, meridian, ReSy::Design_options(), result, report) == ReSy::Error_code::OK);
  CHECK(ReSy::compute_topology_report(result).classification == "torus");
}

TEST_CASE("attach_part: loops longer than a part's boundary get a ring of triangles, odd counts work too",
          "[design][unit][nonorientable]")
{
  const int n = 48; // latitude loops of 96 vertices: the parts are built with 64 and joined by a ring
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const ReSy::Edge_loop loop = sphere_latitude(*sphere, n, 6);
  for(const auto& [kind, expected] : sphere_table) {
    const ReSy::Topology_report t = attach(*sphere, loop, kind, ReSy::Design_options());
    INFO(ReSy::part_name(kind));
    CHECK(t.euler_characteristic == expected.chi);
    CHECK(is_orientable(t) == expected.orientable);
    CHECK(t.nonmanifold_edges == 0);
  }
  // an odd loop: a small square around a vertex of the equator joined by shortest paths
  const int k = 12;
  const auto small = ReSy_test::surface_of(shape_soup("sphere", k));
  std::vector<ReSy::Point_3d> corners;
  for(auto [di, dj] : {std::pair{-2, -1}, std::pair{2, -2}, std::pair{1, 2}})
    corners.push_back(ReSy::sphere_point(2. * pi * di / (2 * k), pi * (k / 2 + dj) / k));
  ReSy::Edge_loop odd;
  REQUIRE(ReSy::make_loop_from_points(*small, corners, odd) == ReSy::Error_code::OK);
  INFO("loop of " << odd.vertices.size());
  for(const auto& [kind, expected] : sphere_table) {
    if(odd.vertices.size() < 6 && kind != Part_kind::DISK)
      continue;
    const ReSy::Topology_report t = attach(*small, odd, kind, ReSy::Design_options());
    CHECK(t.euler_characteristic == expected.chi);
    CHECK(is_orientable(t) == expected.orientable);
  }
}

TEST_CASE("attach_part: with control no pair outside the allowed set, or a refusal", "[design][unit][nonorientable]")
{
  const int n = 12;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const ReSy::Edge_loop loop = sphere_latitude(*sphere, n, 3);
  for(const auto& [kind, expected] : sphere_table) {
    ReSy::Design_options options;
    options.control = true;
    ReSy::Triangle_soup result;
    ReSy::Design_report report;
    ReSy::Error_detail detail;
    const auto code = ReSy::attach_part(*sphere, loop, kind, options, result, report, &detail);
    INFO(ReSy::part_name(kind) << ": " << detail.message);
    REQUIRE(code == ReSy::Error_code::OK);
    // An embedded Moebius band with a round boundary crosses the plane of its boundary (RP² does not
    // embed in space), so as placed it meets the sphere: control flattens it until only the band meets itself.
    if(kind == Part_kind::MOBIUS)
      CHECK(report.placement_halvings > 0);
    CHECK(report.pairs_outside_allowed == 0);
    // checked from scratch: every intersecting pair lies inside the new part (the sphere's own
    // triangles keep their numbers and come first in the result)
    std::vector<ReSy::Face_pair> pairs;
    ReSy::find_intersecting_pairs(result.points, result.triangles, pairs);
    const std::size_t kept = sphere->number_of_faces() - report.removed_faces;
    for(const auto& q : pairs)
      CHECK(q.first >= kept);
    CHECK(ReSy::compute_topology_report(result).euler_characteristic == expected.chi);
  }
}
