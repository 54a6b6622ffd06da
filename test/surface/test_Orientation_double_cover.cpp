// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Orientation_double_cover.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Topology_report.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <set>

using Cover = ReSy::Orientation_double_cover;

namespace {

std::size_t border_cycles(const Cover::Mesh& m)
{
  std::set<Cover::halfedge_descriptor> seen;
  std::size_t cycles = 0;
  for(auto h : m.halfedges()) {
    if(!m.is_border(h) || seen.count(h))
      continue;
    ++cycles;
    for(auto x = h; !seen.count(x); x = m.next(x))
      seen.insert(x);
  }
  return cycles;
}

/// the requirements of a soup that has a double cover with two copies of every face
ReSy::Surface_requirements coverable()
{
  ReSy::Surface_requirements r;
  r.allow_empty = false;
  r.allow_repeated_vertices = false;
  r.allow_nonmanifold_edges = false;
  return r;
}

/// the surface of `soup` (kept alive by the caller) and its cover as a Surface_mesh
struct Made
{
  std::shared_ptr<const ReSy::Surface> surface;
  const Cover* operator->() const { return &surface->double_cover(); }
};

Made make(const ReSy::Triangle_soup& soup)
{
  Made made;
  REQUIRE(ReSy::make_surface(soup, made.surface, coverable()) == ReSy::Error_code::OK);
  return made;
}

} // namespace

TEST_CASE("Orientation_double_cover: the cover is a valid CGAL mesh with chi(cover) = 2 chi(S)",
          "[unit][nonorientable]")
{
  struct Case
  {
    const char* name;
    ReSy::Triangle_soup soup;
    long chi;
    std::size_t cover_border_cycles;
  };
  const std::vector<Case> cases = {{"moebius", ReSy_test::moebius_strip(9), 0, 2},
                                   {"klein", ReSy_test::grid_surface("klein", 10, 6), 0, 0},
                                   {"rp2", ReSy_test::projective_plane_6(), 1, 0},
                                   {"torus", ReSy_test::grid_surface("torus", 7, 5), 0, 0},
                                   {"disk", ReSy_test::grid_surface("disk", 4, 3), 1, 2}};
  for(const auto& c : cases)
    for(std::uint32_t seed : {0u, 1u, 2u}) {
      INFO(c.name << " seed " << seed);
      const auto soup = seed == 0 ? c.soup : ReSy_test::randomly_reversed(c.soup, 0.45, seed);
      const auto cover = make(soup);
      const Cover::Mesh& m = cover->cover();
      CHECK(m.is_valid(false));
      CHECK(m.number_of_faces() == 2 * soup.triangles.size());
      const long chi = static_cast<long>(m.number_of_vertices()) - static_cast<long>(m.number_of_edges()) +
                       static_cast<long>(m.number_of_faces());
      CHECK(chi == 2 * c.chi);
      CHECK(border_cycles(m) == c.cover_border_cycles);
      // Every face of the cover is consistently oriented by construction: a halfedge and its
      // opposite run between the same vertices in opposite directions.
      for(auto h : m.halfedges())
        CHECK(m.target(m.opposite(h)) == m.source(h));
    }
}

TEST_CASE("Orientation_double_cover: property maps, lifts and the deck involution agree with the base",
          "[unit][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 8, 6), 0.5, 9);
  const auto cover = make(soup);
  const Cover::Mesh& m = cover->cover();
  const auto base_face = cover->base_face_map();
  const auto reversed = cover->reversed_map();
  const auto base_vertex = cover->base_vertex_map();
  for(auto f : m.faces()) {
    const std::uint32_t b = get(base_face, f);
    // The vertex cycle of the cover face is the stored triangle, or its reverse.
    std::vector<std::uint32_t> cycle;
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
      cycle.push_back(get(base_vertex, m.target(h)));
    const auto& t = soup.triangles[b];
    const bool forward = (cycle == std::vector<std::uint32_t>{t[1], t[2], t[0]}) ||
                         (cycle == std::vector<std::uint32_t>{t[0], t[1], t[2]}) ||
                         (cycle == std::vector<std::uint32_t>{t[2], t[0], t[1]});
    const bool backward = (cycle == std::vector<std::uint32_t>{t[0], t[2], t[1]}) ||
                          (cycle == std::vector<std::uint32_t>{t[2], t[1], t[0]}) ||
                          (cycle == std::vector<std::uint32_t>{t[1], t[0], t[2]});
    CHECK(forward != backward);
    CHECK(get(reversed, f) == backward);
    CHECK(cover->deck(f) != f);
    CHECK(get(base_face, cover->deck(f)) == b);
    CHECK(cover->lift(b, get(reversed, f)) == f);
  }
  for(auto h : m.halfedges()) {
    const auto d = cover->deck(h);
    CHECK(cover->deck(d) == h);
    CHECK(get(base_vertex, m.source(d)) == get(base_vertex, m.source(h)));
    CHECK(get(base_vertex, m.target(d)) == get(base_vertex, m.target(h)));
    CHECK(m.face(d) != m.face(h));
  }
  for(auto v : m.vertices()) {
    CHECK(cover->deck(v) != v);
    CHECK(get(base_vertex, cover->deck(v)) == get(base_vertex, v));
  }
  CHECK(cover->lifts(3).size() == 2);
}

TEST_CASE("Orientation_double_cover: the one-ring of a base vertex is consistently oriented", "[unit][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 8, 6), 0.5, 4);
  const auto cover = make(soup);
  const auto& c = cover.surface->connectivity();
  for(std::uint32_t v = 0; v < soup.points.size(); ++v) {
    const auto ring = cover->oriented_one_ring(v);
    REQUIRE(ring.size() == 6); // grid vertices have valence 6
    std::set<std::uint32_t> faces;
    for(std::size_t i = 0; i < ring.size(); ++i) {
      faces.insert(ring[i].face);
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % ring.size()];
      // Consecutive faces share an edge at v, and their orientations as seen by the fan agree
      // across it: the two copies are adjacent in the cover.
      std::uint32_t shared = ReSy::Soup_connectivity::invalid;
      for(std::uint32_t k = 0; k < 3; ++k)
        for(std::uint32_t l = 0; l < 3; ++l)
          if(c.edge_of_side(3 * a.face + k) == c.edge_of_side(3 * b.face + l))
            shared = c.edge_of_side(3 * a.face + k);
      REQUIRE(shared != ReSy::Soup_connectivity::invalid);
      CHECK(c.is_seam_as_stored(shared) == (a.reversed != b.reversed));
    }
    CHECK(faces.size() == 6);
  }
}

TEST_CASE("Orientation_double_cover: seam editing moves the seam by the region boundary, not the cover",
          "[unit][nonorientable]")
{
  const auto soup = ReSy_test::grid_surface("klein", 10, 6);
  const auto cover = make(soup);
  const auto& c = cover.surface->connectivity();
  const std::size_t vertices = cover->cover().number_of_vertices();
  ReSy::Section section(soup.triangles.size());
  std::vector<bool> before(c.number_of_edges());
  std::size_t seams = 0;
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e)
    seams += before[e] = section.is_seam_edge(c, e);
  CHECK(seams == 6); // the grid's identification column
  const std::vector<std::uint32_t> region = {0, 1, 7, 20, 21};
  section.flip(region);
  // The boundary of the region, found here from the triangles' vertex sets: edges shared by one
  // face inside and one outside.
  std::set<std::uint32_t> inside(region.begin(), region.end());
  std::size_t changed = 0;
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
    const auto [a, b] = c.edge_vertices(e);
    int in = 0, total = 0;
    for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
      const auto& t = soup.triangles[f];
      const bool has_a = t[0] == a || t[1] == a || t[2] == a, has_b = t[0] == b || t[1] == b || t[2] == b;
      if(has_a && has_b) {
        ++total;
        in += inside.count(f) ? 1 : 0;
      }
    }
    REQUIRE(total == 2);
    const bool on_boundary = in == 1;
    CHECK(section.is_seam_edge(c, e) == (before[e] != on_boundary));
    changed += on_boundary;
  }
  CHECK(changed > 0);
  CHECK(cover->cover().number_of_vertices() == vertices);
  CHECK(cover->lift(0, section) == cover->lift(0, true));
  CHECK(cover->lift(2, section) == cover->lift(2, false));
}

TEST_CASE("Orientation_double_cover: the surface refuses input without a double cover", "[unit]")
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Triangle_soup soup;
  CHECK(ReSy::make_surface(soup, surface, coverable()) == ReSy::Error_code::ERROR_EMPTY_MESH);
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  CHECK(ReSy::make_surface(soup, surface, coverable()) == ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);
  CHECK(surface == nullptr);
  soup.triangles = {{0, 1, 1}};
  CHECK(ReSy::make_surface(soup, surface, coverable()) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  soup.triangles = {{0, 1, 7}};
  CHECK(ReSy::make_surface(soup, surface, coverable()) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
}
