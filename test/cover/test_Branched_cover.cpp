// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/Branched_cover.h>

#include "cover_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <set>

namespace {

using cover_test::Counts;
using cover_test::counts_of;
using cover_test::cover_of;

// what every cover must satisfy: Riemann–Hurwitz, the lift counts, a closed manifold soup with N
// faces and N edges per base face and edge
void check_cover(const cover_test::Field_case& c, const ReSy::Branched_cover& cover)
{
  INFO(c.name << ", N = " << cover.n);
  const Counts k = counts_of(cover.soup);
  const ReSy::Surface& base = *cover.base.surface;
  CHECK(cover.riemann_hurwitz.holds);
  CHECK(cover.riemann_hurwitz.lifts_hold);
  CHECK(cover.riemann_hurwitz.measured == k.euler_characteristic);
  CHECK(k.euler_characteristic ==
        cover.n * cover.base.matchings.euler_characteristic - cover.riemann_hurwitz.branching);
  CHECK(k.faces == cover.n * base.number_of_faces());
  CHECK(k.edges == cover.n * base.number_of_edges());
  CHECK(k.nonmanifold_edges == 0);
  CHECK(k.nonmanifold_vertices == 0);
  CHECK(cover.base_face.size() == k.faces);
  CHECK(cover.sheet.size() == k.faces);
  CHECK(cover.base_vertex.size() == cover.soup.points.size());
  for(std::uint32_t f = 0; f < cover.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i)
      REQUIRE(cover.base_vertex[cover.soup.triangles[f][i]] == base.triangles()[cover.base_face[f]][i]);
}

} // namespace

TEST_CASE("compute_branched_cover: sphere with two groups of N cones of index 1/N has chi = 0, -6, -16, -48", "[unit]")
{
  const std::pair<int, long> cases[] = {{2, 0}, {3, -6}, {4, -16}, {6, -48}};
  for(const auto& nc : cases)
    for(double reversed : {0., 0.45}) {
      const auto c = cover_test::sphere_with_two_groups(nc.first, 24, reversed, 7);
      const ReSy::Branched_cover cover = cover_of(c);
      check_cover(c, cover);
      INFO("N = " << nc.first << ", reversed " << reversed);
      CHECK(cover.riemann_hurwitz.predicted == nc.second);
      CHECK(cover.riemann_hurwitz.branching == 2 * nc.first * (nc.first - 1));
      CHECK(cover.riemann_hurwitz.branch_points == static_cast<std::size_t>(2 * nc.first));
      CHECK(cover.topology.euler_characteristic == nc.second);
      CHECK(cover.topology.components == 1);
      CHECK(cover.topology.orientable == ReSy::Tristate::YES);
      CHECK(cover.topology.boundary_loops == 0);
    }
}

TEST_CASE("compute_branched_cover: hemicube RP2 cross field gives a connected non-orientable chi = -8 cover",
          "[unit][nonorientable]")
{
  for(std::uint32_t seed : {1u, 2u, 3u})
    for(double reversed : {0., 0.45}) {
      const auto c = cover_test::hemicube_cross_field(4, 0.3, reversed, seed);
      REQUIRE(c.matchings.cones.size() == 4);
      const ReSy::Branched_cover cover = cover_of(c);
      check_cover(c, cover);
      CHECK(cover.riemann_hurwitz.predicted == -8);
      CHECK(cover.topology.euler_characteristic == -8);
      CHECK(cover.topology.components == 1);
      CHECK(cover.topology.orientable == ReSy::Tristate::NO);
    }
}

TEST_CASE("compute_branched_cover: flat Klein bottle covers (Fig. 12: the vertical line field gives a torus)",
          "[unit][nonorientable]")
{
  struct Case
  {
    int n;
    ReSy::Vector_3d direction;
    std::size_t components;
    bool orientable;
    const char* classification;
  };
  const Case cases[] = {{2, {0., 1., 0.}, 1, true, "torus"},
                        {2, {1., 0., 0.}, 2, false, nullptr},
                        {4, {1., 0., 0.}, 3, false, nullptr},
                        {3, {1., 0., 0.}, 2, false, nullptr}};
  for(const Case& k : cases)
    for(double reversed : {0., 0.4}) {
      const auto c = cover_test::flat_klein_field(k.n, k.direction, reversed, 11);
      INFO("N = " << k.n << ", direction (" << k.direction[0] << ", " << k.direction[1] << "), reversed " << reversed);
      REQUIRE(c.matchings.cones.empty());
      const ReSy::Branched_cover cover = cover_of(c);
      check_cover(c, cover);
      CHECK(cover.riemann_hurwitz.branching == 0);
      CHECK(cover.topology.euler_characteristic == 0);
      CHECK(cover.topology.components == k.components);
      CHECK((cover.topology.orientable == ReSy::Tristate::YES) == k.orientable);
      if(k.classification)
        CHECK(cover.topology.classification == k.classification);
      if(k.n == 2 && !k.orientable)
        for(const auto& component : cover.topology.component_reports)
          CHECK(component.classification == "Klein bottle");
    }
}

TEST_CASE("compute_branched_cover: the lifted vector of the Fig. 12 torus is continuous across every cover edge",
          "[unit]")
{
  // flat Klein bottle [0, 5.3] x [0, 3.7]: (x, 3.7) ~ (x, 0) keeps vectors, (5.3, y) ~ (0, 3.7 - y) mirrors y
  const auto c = cover_test::flat_klein_field(2, {0., 1., 0.}, 0.4, 5);
  const ReSy::Branched_cover cover = cover_of(c);
  const ReSy::Surface& s = *cover.surface;
  std::size_t glide = 0, checked = 0;
  for(std::uint32_t e = 0; e < s.number_of_edges(); ++e) {
    REQUIRE(s.connectivity().edge_degree(e) == 2);
    const std::uint32_t a = s.connectivity().sides_begin(e)[0], b = s.connectivity().sides_begin(e)[1];
    const std::uint32_t fa = cover.base_face[a / 3], fb = cover.base_face[b / 3];
    // where the edge's first vertex sits in the two unfolded triangles
    const std::uint32_t v = s.connectivity().edge_vertices(e).first, bv = cover.base_vertex[v];
    auto position = [&](std::uint32_t f) {
      for(int k = 0; k < 3; ++k)
        if(cover.base.surface->triangles()[f][k] == bv)
          return cover.base.geometry.corners[f][k];
      return ReSy::Point_3d{1e9, 1e9, 1e9};
    };
    const ReSy::Point_3d pa = position(fa), pb = position(fb);
    const bool mirrored = std::abs(std::abs(pa[0] - pb[0]) - 5.3) < 1e-9;
    glide += mirrored ? 1 : 0;
    const ReSy::Vector_3d da = cover.direction[a / 3], db = cover.direction[b / 3];
    CHECK(std::abs(da[0] - db[0]) < 1e-9);
    CHECK(std::abs(da[1] - (mirrored ? -db[1] : db[1])) < 1e-9);
    ++checked;
  }
  CHECK(checked == s.number_of_edges());
  CHECK(glide == 2 * 6); // N = 2 cover edges over each of the 6 base edges of the glide
}

TEST_CASE("compute_branched_cover: Riemann-Hurwitz on every phase-1 shape for N = 1..6", "[unit]")
{
  for(const char* name : {"torus", "klein-figure8", "sphere", "cross-cap", "boy"})
    for(int n = 1; n <= 6; ++n) {
      const auto c = cover_test::smoothest_on_shape(name, 12, n, 0.3, 4);
      const ReSy::Branched_cover cover = cover_of(c);
      check_cover(c, cover);
      if(n == 1) {
        // the 1-fold cover is the surface itself
        const Counts base = counts_of(c.surface->soup());
        const Counts k = counts_of(cover.soup);
        CHECK(k.euler_characteristic == base.euler_characteristic);
        CHECK(k.components == base.components);
        CHECK(k.orientable == base.orientable);
      }
    }
}

TEST_CASE("compute_branched_cover: random re-orientation of the input changes no figure", "[unit][nonorientable]")
{
  auto figures = [](const ReSy::Branched_cover& cover) {
    const Counts k = counts_of(cover.soup);
    return std::vector<long>{long(k.vertices),
                             long(k.edges),
                             long(k.faces),
                             long(k.components),
                             k.euler_characteristic,
                             long(k.orientable),
                             cover.riemann_hurwitz.branching,
                             long(cover.base.split_edges)};
  };
  for(int n : {3, 4})
    CHECK(figures(cover_of(cover_test::sphere_with_two_groups(n, 20, 0., 1))) ==
          figures(cover_of(cover_test::sphere_with_two_groups(n, 20, 0.5, 9))));
  for(int n : {2, 3, 4})
    CHECK(figures(cover_of(cover_test::flat_klein_field(n, {1., 0., 0.}, 0., 3))) ==
          figures(cover_of(cover_test::flat_klein_field(n, {1., 0., 0.}, 0.5, 3))));
  CHECK(figures(cover_of(cover_test::hemicube_cross_field(4, 0.3, 0., 2))) ==
        figures(cover_of(cover_test::hemicube_cross_field(4, 0.3, 0.5, 2))));
}

TEST_CASE("compute_branched_cover: two branch points on one edge are refined, or refused with the reason", "[unit]")
{
  const auto c = cover_test::sphere_with_adjacent_cones(2, 16);
  ReSy::Cover_options no_refinement;
  no_refinement.refine_adjacent_branch_points = false;
  ReSy::Branched_cover cover;
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_branched_cover(c.surface, c.geometry, c.matchings, cover, no_refinement, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("share edge") != std::string::npos);

  const ReSy::Branched_cover refined = cover_of(c);
  check_cover(c, refined);
  CHECK(refined.base.split_edges == 1);
  CHECK(refined.base.surface->number_of_faces() == c.surface->number_of_faces() + 2);
  CHECK(refined.base.surface->number_of_vertices() == c.surface->number_of_vertices() + 1);
  CHECK(refined.base.matchings.cones == c.matchings.cones);
  CHECK(refined.topology.euler_characteristic == 2 * 2 - 4);
  CHECK(refined.topology.components == 1);
  CHECK(refined.topology.orientable == ReSy::Tristate::YES);
  // every input face is still covered by its children
  std::vector<int> children(c.surface->number_of_faces(), 0);
  for(std::uint32_t f : refined.base.input_face)
    ++children[f];
  CHECK(std::accumulate(children.begin(), children.end(), 0) == int(refined.base.surface->number_of_faces()));
}

TEST_CASE("compute_branched_cover: refuses matchings of another surface", "[unit]")
{
  const auto c = cover_test::flat_klein_field(2, {0., 1., 0.}, 0., 1);
  const auto other = cover_test::hemicube_cross_field(4, 0.3, 0., 1);
  ReSy::Branched_cover cover;
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_branched_cover(c.surface, c.geometry, other.matchings, cover, ReSy::Cover_options(), &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::compute_branched_cover(c.surface, other.geometry, c.matchings, cover, ReSy::Cover_options(), &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
