// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Cover_connectivity.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

namespace {

long cover_euler_characteristic(const ReSy::Cover_connectivity& cover)
{
  std::size_t unglued = 0;
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h)
    unglued += cover.opposite(h) == ReSy::Cover_connectivity::invalid;
  const std::size_t edges = (cover.number_of_halfedges() + unglued) / 2;
  return static_cast<long>(cover.number_of_vertices()) - static_cast<long>(edges) +
         static_cast<long>(cover.number_of_faces());
}

} // namespace

TEST_CASE("Cover_connectivity: the cover has twice the Euler characteristic and the known lifts",
          "[unit][nonorientable]")
{
  struct Case
  {
    const char* name;
    ReSy::Triangle_soup soup;
    long chi;
    std::size_t cover_components; // 1 for a non-orientable surface, 2 for an orientable one
    std::size_t cover_boundary_loops;
  };
  std::vector<Case> cases = {{"sphere", ReSy_test::octahedron(), 2, 2, 0},
                             {"torus", ReSy_test::grid_surface("torus", 9, 6), 0, 2, 0},
                             {"moebius", ReSy_test::moebius_strip(9), 0, 1, 2},           // an annulus
                             {"klein", ReSy_test::grid_surface("klein", 10, 6), 0, 1, 0}, // a torus
                             {"rp2", ReSy_test::projective_plane_6(), 1, 1, 0}};          // a sphere
  for(const auto& c : cases)
    for(double fraction : {0., 0.4}) {
      INFO(c.name << " with " << fraction << " reversed");
      const auto soup = ReSy_test::randomly_reversed(c.soup, fraction, 7);
      const ReSy::Soup_connectivity base(soup);
      const ReSy::Cover_connectivity cover(base);
      CHECK(cover_euler_characteristic(cover) == 2 * c.chi);
      CHECK(cover.number_of_components() == c.cover_components);
      CHECK(cover.number_of_boundary_loops() == c.cover_boundary_loops);
      CHECK(cover.lifts_to_two_components(0) == (c.cover_components == 2));
    }
}

TEST_CASE("Cover_connectivity: gluing is consistent and the deck involution is fixed-point free",
          "[unit][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 8, 6), 0.5, 3);
  const ReSy::Soup_connectivity base(soup);
  const ReSy::Cover_connectivity cover(base);
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
    const std::uint32_t o = cover.opposite(h);
    REQUIRE(o != ReSy::Cover_connectivity::invalid);
    CHECK(cover.opposite(o) == h);
    // Glued halfedges run in opposite directions between the same cover vertices.
    CHECK(cover.source(o) == cover.target(h));
    CHECK(cover.target(o) == cover.source(h));
    CHECK(ReSy::Cover_connectivity::base_side(o) != ReSy::Cover_connectivity::base_side(h));
    // The partner runs over the same base edge the other way.
    CHECK(cover.base_vertex(cover.target(h)) == cover.base_vertex(cover.source(ReSy::Cover_connectivity::partner(h))));
  }
  for(std::uint32_t v = 0; v < cover.number_of_vertices(); ++v) {
    CHECK(cover.deck_vertex(v) != v);
    CHECK(cover.deck_vertex(cover.deck_vertex(v)) == v);
    CHECK(cover.base_vertex(cover.deck_vertex(v)) == cover.base_vertex(v));
  }
  // Every base vertex of a closed manifold has exactly two lifts.
  std::vector<int> lifts(soup.points.size(), 0);
  for(std::uint32_t v = 0; v < cover.number_of_vertices(); ++v)
    ++lifts[cover.base_vertex(v)];
  for(int n : lifts)
    CHECK(n == 2);
}
