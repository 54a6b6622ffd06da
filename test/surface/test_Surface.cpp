// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Surface.h>

#include <ReSy/surface/Orientation_double_cover.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

namespace {

std::shared_ptr<const ReSy::Surface> make(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Error_detail detail;
  const auto code = ReSy::make_surface(soup, surface, ReSy::Surface_requirements(), &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return surface;
}

bool has_vertex(const ReSy::Triangle_indices& t, std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; }

/// the shared edge of two triangles through vertex v, as the other endpoint (or max if none)
std::uint32_t shared_neighbour(const ReSy::Triangle_indices& a, const ReSy::Triangle_indices& b, std::uint32_t v)
{
  for(std::uint32_t x : a)
    if(x != v && has_vertex(b, x))
      return x;
  return std::numeric_limits<std::uint32_t>::max();
}

/// the direction in which triangle t traverses the edge (u, w): +1 for u -> w, -1 for w -> u
int traversal(const ReSy::Triangle_indices& t, std::uint32_t u, std::uint32_t w)
{
  for(int k = 0; k < 3; ++k) {
    if(t[k] == u && t[(k + 1) % 3] == w)
      return 1;
    if(t[k] == w && t[(k + 1) % 3] == u)
      return -1;
  }
  return 0;
}

struct Named
{
  const char* name;
  ReSy::Triangle_soup soup;
};

std::vector<Named> surfaces()
{
  return {{"moebius", ReSy_test::moebius_strip(9)},
          {"klein", ReSy_test::grid_surface("klein", 9, 6)},
          {"rp2", ReSy_test::projective_plane_6()},
          {"torus", ReSy_test::grid_surface("torus", 7, 5)},
          {"disk", ReSy_test::grid_surface("disk", 4, 3)}};
}

} // namespace

TEST_CASE("make_surface: validates indices and coordinates, and the rest only when asked", "[unit][surface]")
{
  ReSy::Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {std::nan(""), 0, 0}};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}};
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Error_detail detail;
  // A NaN on an unused point is no error: nothing is computed from it.
  CHECK(ReSy::make_surface(soup, surface, {}, &detail) == ReSy::Error_code::OK);
  soup.triangles.push_back({0, 5, 4});
  CHECK(ReSy::make_surface(soup, surface, {}, &detail) == ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
  CHECK(detail.message.find("vertex 5") != std::string::npos);
  CHECK(surface == nullptr);
  soup.triangles.back() = {0, 6, 4};
  CHECK(ReSy::make_surface(soup, surface, {}, &detail) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(detail.message.find("triangle 2") != std::string::npos);

  // A book of three triangles and a repeated vertex: accepted by default, counted, and refused on request.
  soup.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {2, 2, 3}};
  REQUIRE(ReSy::make_surface(soup, surface, {}, &detail) == ReSy::Error_code::OK);
  CHECK(surface->number_of_nonmanifold_edges() == 1);
  CHECK(surface->number_of_repeated_vertex_faces() == 1);
  CHECK_FALSE(surface->is_manifold());
  CHECK(surface->check(ReSy::Surface_requirements::manifold(), &detail) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(detail.message.find("triangle 3") != std::string::npos);
  ReSy::Surface_requirements no_books;
  no_books.allow_nonmanifold_edges = false;
  CHECK(surface->check(no_books, &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);
  CHECK(detail.message.find("edge (0, 1) has 3 triangles") != std::string::npos);
  CHECK(ReSy::make_surface(soup, surface, no_books, &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);

  // A bowtie: one vertex, two fans.
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  soup.triangles = {{0, 1, 2}, {0, 3, 4}};
  REQUIRE(ReSy::make_surface(soup, surface) == ReSy::Error_code::OK);
  CHECK(surface->number_of_fans(0) == 2);
  CHECK(surface->number_of_fans(1) == 1);
  CHECK(surface->number_of_nonmanifold_vertices() == 1);
  CHECK(surface->check(ReSy::Surface_requirements::manifold(), &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  CHECK(detail.message.find("vertex 0 has 2 separate fans") != std::string::npos);

  ReSy::Surface_requirements not_empty;
  not_empty.allow_empty = false;
  CHECK(ReSy::make_surface(ReSy::Triangle_soup(), surface, not_empty) == ReSy::Error_code::ERROR_EMPTY_MESH);
  REQUIRE(ReSy::make_surface(ReSy::Triangle_soup(), surface) == ReSy::Error_code::OK);
  CHECK(surface->number_of_faces() == 0);
}

TEST_CASE("Surface: corner lifts, the face across a side and the deck involution agree with the soup",
          "[unit][surface][nonorientable]")
{
  for(const auto& s : surfaces())
    for(std::uint32_t seed : {0u, 1u, 2u}) {
      INFO(s.name << " seed " << seed);
      const auto soup = seed == 0 ? s.soup : ReSy_test::randomly_reversed(s.soup, 0.45, seed);
      const auto surface = make(soup);
      const auto& cover = surface->cover_connectivity();
      const std::uint32_t F = static_cast<std::uint32_t>(soup.triangles.size());
      for(std::uint32_t c = 0; c < 3 * F; ++c)
        for(bool reversed : {false, true}) {
          const std::uint32_t w = surface->corner_lift(c, reversed);
          CHECK(cover.base_vertex(w) == surface->corner_vertex(c));
          // The incoming halfedge of the corner in that copy ends at it.
          CHECK(ReSy::Surface::head_corner(ReSy::Surface::incoming_halfedge(c, reversed)) == c);
          // The two copies of a corner are the two lifts of the same fan: the deck swaps them.
          CHECK(surface->deck_vertex(w) == surface->corner_lift(c, !reversed));
        }
      for(std::uint32_t side = 0; side < 3 * F; ++side) {
        const auto across = surface->across(side);
        if(across.side == ReSy::Surface::invalid)
          continue;
        const auto& t = soup.triangles[side / 3];
        const auto& u = soup.triangles[across.side / 3];
        const std::uint32_t a = t[side % 3], b = t[(side % 3 + 1) % 3];
        // The neighbour is on the same edge, and the flip bit says whether it runs the same way.
        CHECK(traversal(u, a, b) != 0);
        CHECK(across.seam_as_stored == (traversal(u, a, b) == traversal(t, a, b)));
        CHECK(surface->across(across.side).side == side);
      }
      for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
        const std::uint32_t d = surface->deck_halfedge(h);
        if(cover.opposite(h) == ReSy::Surface::invalid)
          continue;
        CHECK(surface->deck_halfedge(d) == h);
        CHECK(cover.base_vertex(cover.target(d)) == cover.base_vertex(cover.target(h)));
        CHECK(cover.base_vertex(cover.source(d)) == cover.base_vertex(cover.source(h)));
        // d runs between the same base vertices in the other copy layer, on the other side of the edge.
        CHECK(ReSy::Cover_connectivity::base_face(d) != ReSy::Cover_connectivity::base_face(h));
        CHECK(ReSy::Cover_connectivity::is_reversed(d) !=
              (ReSy::Cover_connectivity::is_reversed(h) !=
               surface->across(ReSy::Cover_connectivity::base_side(h)).seam_as_stored));
      }
      for(std::uint32_t v = 0; v < soup.points.size(); ++v) {
        CHECK(surface->number_of_fans(v) == 1);
        for(auto it = surface->lifts_begin(v); it != surface->lifts_end(v); ++it)
          CHECK(cover.base_vertex(*it) == v);
      }
    }
}

TEST_CASE("Surface: the oriented fan of a lift is the consistently oriented one-ring", "[unit][surface][nonorientable]")
{
  for(const auto& s : surfaces())
    for(std::uint32_t seed : {0u, 3u}) {
      INFO(s.name << " seed " << seed);
      const auto soup = seed == 0 ? s.soup : ReSy_test::randomly_reversed(s.soup, 0.5, seed);
      const auto surface = make(soup);
      const auto& cover = surface->cover_connectivity();
      std::vector<ReSy::Surface::Oriented_corner> fan;
      for(std::uint32_t w = 0; w < cover.number_of_vertices(); ++w) {
        const std::uint32_t v = cover.base_vertex(w);
        bool closed = false;
        surface->oriented_fan(w, fan, closed);
        std::size_t faces_at_v = 0, boundary_edges_at_v = 0;
        for(const auto& t : soup.triangles)
          faces_at_v += has_vertex(t, v);
        for(std::uint32_t e = 0; e < surface->connectivity().number_of_edges(); ++e) {
          const auto [a, b] = surface->connectivity().edge_vertices(e);
          boundary_edges_at_v += (a == v || b == v) && surface->connectivity().is_boundary_edge(e);
        }
        CHECK(fan.size() == faces_at_v);
        CHECK(closed == (boundary_edges_at_v == 0));
        for(std::size_t i = 0; i < fan.size(); ++i) {
          CHECK(surface->corner_vertex(fan[i].corner) == v);
          CHECK(surface->corner_lift(fan[i].corner, fan[i].reversed) == w);
          if(i + 1 == fan.size() && !closed)
            break;
          // Consecutive faces share an edge at v, and the fan sees them with orientations that agree
          // across it: the stored orders of both, corrected by the fan's flags, traverse it oppositely.
          const auto& a = soup.triangles[fan[i].corner / 3];
          const auto& b = soup.triangles[fan[(i + 1) % fan.size()].corner / 3];
          const std::uint32_t x = shared_neighbour(a, b, v);
          REQUIRE(x != std::numeric_limits<std::uint32_t>::max());
          const int da = traversal(a, v, x) * (fan[i].reversed ? -1 : 1);
          const int db = traversal(b, v, x) * (fan[(i + 1) % fan.size()].reversed ? -1 : 1);
          CHECK(da == -db);
        }
      }
    }
}

TEST_CASE("Surface: the same cover under random renumbering of vertices and faces", "[unit][surface][nonorientable]")
{
  for(const auto& s : surfaces()) {
    INFO(s.name);
    const auto reference = make(s.soup);
    std::mt19937 rng(7);
    std::vector<std::uint32_t> vertex_map(s.soup.points.size()), face_order(s.soup.triangles.size());
    std::iota(vertex_map.begin(), vertex_map.end(), 0u);
    std::iota(face_order.begin(), face_order.end(), 0u);
    std::shuffle(vertex_map.begin(), vertex_map.end(), rng);
    std::shuffle(face_order.begin(), face_order.end(), rng);
    ReSy::Triangle_soup renumbered;
    renumbered.points.resize(s.soup.points.size());
    for(std::size_t v = 0; v < s.soup.points.size(); ++v)
      renumbered.points[vertex_map[v]] = s.soup.points[v];
    for(std::uint32_t f : face_order) {
      const auto& t = s.soup.triangles[f];
      renumbered.triangles.push_back({vertex_map[t[0]], vertex_map[t[1]], vertex_map[t[2]]});
    }
    const auto surface = make(renumbered);
    CHECK(surface->cover_connectivity().number_of_vertices() == reference->cover_connectivity().number_of_vertices());
    CHECK(surface->cover_connectivity().number_of_components() ==
          reference->cover_connectivity().number_of_components());
    CHECK(surface->cover_connectivity().number_of_boundary_loops() ==
          reference->cover_connectivity().number_of_boundary_loops());
    CHECK(surface->number_of_edges() == reference->number_of_edges());
    for(std::size_t v = 0; v < s.soup.points.size(); ++v)
      CHECK(surface->number_of_fans(vertex_map[v]) == reference->number_of_fans(static_cast<std::uint32_t>(v)));
    CHECK(surface->scale_exponent() == reference->scale_exponent());
  }
}

TEST_CASE("Surface: normalized points are an exact power-of-two scaling with the largest extent between 1 and 2",
          "[unit][surface]")
{
  const auto base = ReSy_test::grid_surface("klein", 6, 4);
  for(double factor : {1e-150, 1e-60, 3e-7, 1., 5.5, 1e39, 1e60, 1e150}) {
    INFO("factor " << factor);
    ReSy::Triangle_soup soup = base;
    for(auto& p : soup.points)
      for(double& x : p)
        x *= factor;
    const auto surface = make(soup);
    const auto& box = surface->bounding_box();
    const double extent = std::max({box[3] - box[0], box[4] - box[1], box[5] - box[2]});
    const double normalized = std::ldexp(extent, -surface->scale_exponent());
    CHECK(normalized >= 1.);
    CHECK(normalized < 2.);
    for(std::size_t v = 0; v < soup.points.size(); ++v)
      for(int i = 0; i < 3; ++i) {
        const double x = surface->normalized_points()[v][i];
        CHECK(surface->to_stored_length(x) == soup.points[v][i]); // exact both ways
      }
    CHECK(surface->to_stored_length(1., 2) == std::ldexp(1., 2 * surface->scale_exponent()));
  }
}

TEST_CASE("Surface: the cover mesh has two faces per triangle and none for a repeated vertex", "[unit][surface]")
{
  ReSy::Triangle_soup soup = ReSy_test::grid_surface("klein", 5, 4);
  const std::size_t F = soup.triangles.size();
  soup.triangles.push_back({0, 0, 1});
  const auto surface = make(soup);
  const auto& cover = surface->double_cover();
  CHECK(cover.cover().is_valid(false));
  CHECK(cover.cover().number_of_faces() == 2 * F);
  const long chi = static_cast<long>(cover.cover().number_of_vertices()) -
                   static_cast<long>(cover.cover().number_of_edges()) +
                   static_cast<long>(cover.cover().number_of_faces());
  CHECK(chi == 0); // a torus covers the Klein bottle
  CHECK(cover.cover().is_removed(cover.lift(static_cast<std::uint32_t>(F), false)));
  // The partner of a halfedge is the other copy's halfedge over the same base side.
  const auto partner = cover.partner_map();
  const auto side = cover.base_side_map();
  for(auto h : cover.cover().halfedges()) {
    CHECK(get(side, get(partner, h)) == get(side, h));
    CHECK(get(partner, get(partner, h)) == h);
  }
}
