// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/cover_layout.h>

#include "cover_test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

namespace {

using cover_test::counts_of;
using cover_test::cover_of;
using cover_test::cut_of;

ReSy::Cover_layout layout_of(const ReSy::Branched_cover& cover, const ReSy::Cover_cut_graph& cut,
                             ReSy::Cover_layout_kind kind, bool self_intersections = false)
{
  ReSy::Cover_layout_options options;
  options.kind = kind;
  options.count_self_intersections = self_intersections;
  options.offset = 0.05;
  ReSy::Cover_layout layout;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_cover_layout(cover, cut, options, layout, &detail);
  INFO(detail.message);
  for(const auto& note : cut.notes)
    INFO("note: " << note);
  REQUIRE(code == ReSy::Error_code::OK);
  return layout;
}

// the layout, read again as a soup glued by index, is the cover: same chi, components, orientability
void check_same_surface(const ReSy::Branched_cover& cover, const ReSy::Cover_layout& layout)
{
  const cover_test::Counts a = counts_of(layout.soup), b = counts_of(cover.soup);
  CHECK(layout.matches_cover);
  CHECK(a.euler_characteristic == b.euler_characteristic);
  CHECK(a.components == b.components);
  CHECK(a.orientable == b.orientable);
  CHECK(a.boundary_loops == b.boundary_loops);
  CHECK(a.nonmanifold_edges == 0);
  CHECK(a.nonmanifold_vertices == 0);
  CHECK(layout.face_piece.size() == layout.soup.triangles.size());
  // every cover face is placed exactly once
  std::vector<int> placed(cover.number_of_faces(), 0);
  for(std::uint32_t c : layout.cover_face)
    if(c != ReSy::Cover_layout::invalid)
      ++placed[c];
  CHECK(std::count(placed.begin(), placed.end(), 1) == std::ptrdiff_t(cover.number_of_faces()));
}

} // namespace

TEST_CASE("compute_cover_layout: all layouts of the sphere covers glue to the cover", "[unit]")
{
  for(int n : {2, 3, 4, 6}) {
    INFO("N = " << n);
    const auto c = cover_test::sphere_with_two_groups(n, 24, 0.3, 5);
    const ReSy::Branched_cover cover = cover_of(c);
    const ReSy::Cover_cut_graph linear = cut_of(cover, false), polygonal = cut_of(cover, true);

    const ReSy::Cover_layout coincident = layout_of(cover, linear, ReSy::Cover_layout_kind::COINCIDENT);
    check_same_surface(cover, coincident);
    CHECK(counts_of(coincident.soup).vertices == counts_of(cover.soup).vertices);

    const ReSy::Cover_layout docking = layout_of(cover, linear, ReSy::Cover_layout_kind::DOCKING);
    check_same_surface(cover, docking);
    // one piece per group: N = 2 a tube (annulus), N >= 3 a station of genus (N-1)(N-2)/2 with N holes
    if(n == 2) {
      CHECK(docking.tubes.size() == 2);
      CHECK(docking.stations.empty());
    } else {
      CHECK(docking.tubes.empty());
      REQUIRE(docking.stations.size() == 2);
      for(const auto& s : docking.stations) {
        CHECK(s.holes == std::size_t(n));
        CHECK(s.orientable);
        CHECK(s.genus == (n - 1) * (n - 2) / 2);
        CHECK(s.layers.size() == std::size_t(n));
      }
    }

    const ReSy::Cover_layout pairwise = layout_of(cover, polygonal, ReSy::Cover_layout_kind::PAIRWISE);
    check_same_surface(cover, pairwise);
    CHECK(pairwise.stations.empty());
    CHECK(pairwise.tubes.size() == std::size_t(2 * n * (n - 1) / 2));
    for(const auto& p : polygonal.paths)
      CHECK(p.is_involution());
  }
}

TEST_CASE("compute_cover_layout: hemicube RP2 and flat Klein bottle layouts glue to the cover", "[unit][nonorientable]")
{
  std::vector<cover_test::Field_case> cases{
      cover_test::hemicube_cross_field(4, 0.3, 0.4, 1),      cover_test::flat_klein_field(2, {0., 1., 0.}, 0.4, 2),
      cover_test::flat_klein_field(2, {1., 0., 0.}, 0.4, 2), cover_test::flat_klein_field(4, {1., 0., 0.}, 0.4, 2),
      cover_test::flat_klein_field(3, {1., 0., 0.}, 0.4, 2), cover_test::flat_torus_turning_field(4, 1, 0.4, 3)};
  for(const auto& c : cases) {
    INFO(c.name << ", N = " << c.matchings.n);
    const ReSy::Branched_cover cover = cover_of(c);
    const ReSy::Cover_cut_graph linear = cut_of(cover, false), polygonal = cut_of(cover, true);
    check_same_surface(cover, layout_of(cover, linear, ReSy::Cover_layout_kind::COINCIDENT));
    check_same_surface(cover, layout_of(cover, linear, ReSy::Cover_layout_kind::DOCKING));
    const ReSy::Cover_layout pairwise = layout_of(cover, polygonal, ReSy::Cover_layout_kind::PAIRWISE);
    check_same_surface(cover, pairwise);
    CHECK(pairwise.stations.empty());
  }
}

TEST_CASE("compute_cover_layout: pairwise refuses a cut graph with a jump of order > 2", "[unit]")
{
  const auto c = cover_test::sphere_with_two_groups(3, 20, 0., 1);
  const ReSy::Branched_cover cover = cover_of(c);
  const ReSy::Cover_cut_graph linear = cut_of(cover, false);
  ReSy::Cover_layout_options options;
  options.kind = ReSy::Cover_layout_kind::PAIRWISE;
  ReSy::Cover_layout layout;
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_cover_layout(cover, linear, options, layout, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("involution") != std::string::npos);
  options.tube_segments = 0;
  CHECK(ReSy::compute_cover_layout(cover, cut_of(cover, true), options, layout, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("compute_cover_layout: random re-orientation of the input changes no figure of the layouts",
          "[unit][nonorientable]")
{
  auto figures = [](const cover_test::Field_case& c) {
    const ReSy::Branched_cover cover = cover_of(c);
    const ReSy::Cover_cut_graph linear = cut_of(cover, false), polygonal = cut_of(cover, true);
    const ReSy::Cover_layout docking = layout_of(cover, linear, ReSy::Cover_layout_kind::DOCKING);
    const ReSy::Cover_layout pairwise = layout_of(cover, polygonal, ReSy::Cover_layout_kind::PAIRWISE);
    std::vector<long> out{
        long(docking.tubes.size()),     long(docking.stations.size()),         long(docking.openings),
        long(docking.sealed_openings),  long(pairwise.tubes.size()),           long(pairwise.openings),
        long(pairwise.sealed_openings), docking.topology.euler_characteristic, pairwise.topology.euler_characteristic};
    std::vector<long> stations;
    for(const auto& s : docking.stations)
      stations.push_back(long(s.holes) * 1000 + s.genus);
    std::sort(stations.begin(), stations.end());
    out.insert(out.end(), stations.begin(), stations.end());
    return out;
  };
  CHECK(figures(cover_test::sphere_with_two_groups(4, 20, 0., 1)) ==
        figures(cover_test::sphere_with_two_groups(4, 20, 0.5, 7)));
  CHECK(figures(cover_test::hemicube_cross_field(4, 0.3, 0., 3)) ==
        figures(cover_test::hemicube_cross_field(4, 0.3, 0.5, 3)));
  CHECK(figures(cover_test::flat_klein_field(3, {1., 0., 0.}, 0., 4)) ==
        figures(cover_test::flat_klein_field(3, {1., 0., 0.}, 0.5, 4)));
}

TEST_CASE("compute_cover_layout: surfaces with boundary (paths that end on the boundary open the tubes into strips)",
          "[unit][nonorientable]")
{
  for(const char* name : {"mobius", "cylinder", "disk", "cross-handle"})
    for(int n : {2, 3, 4}) {
      INFO(name << ", N = " << n);
      const auto c = cover_test::smoothest_on_shape(name, 12, n, 0.3, 2);
      const ReSy::Branched_cover cover = cover_of(c);
      CHECK(cover.riemann_hurwitz.holds);
      CHECK(cover.topology.boundary_loops > 0);
      const ReSy::Cover_cut_graph linear = cut_of(cover, false), polygonal = cut_of(cover, true);
      check_same_surface(cover, layout_of(cover, linear, ReSy::Cover_layout_kind::COINCIDENT));
      check_same_surface(cover, layout_of(cover, linear, ReSy::Cover_layout_kind::DOCKING));
      REQUIRE(polygonal.all_involutions());
      check_same_surface(cover, layout_of(cover, polygonal, ReSy::Cover_layout_kind::PAIRWISE));
    }
}
