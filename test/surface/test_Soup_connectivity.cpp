// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Soup_connectivity.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

TEST_CASE("Soup_connectivity: edges, sides and seams as stored match a map built in the test", "[unit][surface]")
{
  for(std::uint32_t seed : {0u, 5u}) {
    const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 7, 5), 0.4, seed);
    const ReSy::Soup_connectivity c(soup);
    // Independent edge table: unordered vertex pairs -> the directed sides on them.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::uint32_t, std::uint32_t>>> sides;
    for(std::uint32_t f = 0; f < soup.triangles.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t a = soup.triangles[f][k], b = soup.triangles[f][(k + 1) % 3];
        sides[std::make_pair(std::min(a, b), std::max(a, b))].push_back({a, b});
      }
    REQUIRE(c.number_of_edges() == sides.size());
    // chi of the Klein bottle grid: V - E + F = 0.
    CHECK(static_cast<long>(soup.points.size()) - static_cast<long>(c.number_of_edges()) +
              static_cast<long>(soup.triangles.size()) ==
          0);
    for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
      const auto ends = c.edge_vertices(e);
      CHECK(ends.first < ends.second);
      const auto& s = sides.at(ends);
      CHECK(c.edge_degree(e) == s.size());
      CHECK(c.is_seam_as_stored(e) == (s.size() == 2 && s[0] == s[1]));
    }
    for(std::uint32_t side = 0; side < 3 * soup.triangles.size(); ++side) {
      const std::uint32_t e = c.edge_of_side(side);
      const auto ends = c.edge_vertices(e);
      const std::uint32_t tail = c.side_tail(side), head = c.side_head(side);
      CHECK(std::make_pair(std::min(tail, head), std::max(tail, head)) == ends);
      const std::uint32_t o = c.opposite_side(side);
      REQUIRE(o != ReSy::Soup_connectivity::invalid); // closed surface
      CHECK(c.edge_of_side(o) == e);
      CHECK(c.opposite_side(o) == side);
    }
    CHECK(c.number_of_components() == 1);
  }
}

TEST_CASE("Soup_connectivity: boundary, non-manifold edges, repeated vertices and components", "[unit][surface]")
{
  ReSy::Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 6, 7}, {5, 5, 6}};
  const ReSy::Soup_connectivity c(soup);
  std::size_t boundary = 0, nonmanifold = 0;
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
    boundary += c.is_boundary_edge(e);
    nonmanifold += !c.is_manifold_edge(e);
  }
  CHECK(nonmanifold == 1);  // (0, 1) has three triangles
  CHECK(boundary == 6 + 3); // the book's six outer edges and the lone triangle's three
  CHECK(c.is_degenerate_indexing(4));
  CHECK(c.face_component(4) == ReSy::Soup_connectivity::invalid);
  CHECK(c.edge_of_side(12) == ReSy::Soup_connectivity::invalid);
  CHECK(c.number_of_components() == 2);
  CHECK(c.face_component(0) == c.face_component(2));
  CHECK(c.face_component(0) != c.face_component(3));
  CHECK(c.opposite_side(0) == ReSy::Soup_connectivity::invalid); // no single opposite on a book edge
}
