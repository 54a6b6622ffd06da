// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/cover_cut_graph.h>

#include "cover_test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

namespace {

using cover_test::counts_of;
using cover_test::cover_of;
using cover_test::cut_of;

// the cover rebuilt from the matchings renamed by the gauge: the same surface (cookbook §5.4)
std::vector<long> figures(const ReSy::Triangle_soup& soup)
{
  const cover_test::Counts k = counts_of(soup);
  return {long(k.vertices),       long(k.edges),      long(k.faces),
          k.euler_characteristic, long(k.components), long(k.orientable)};
}

std::vector<long> relabelled_figures(const ReSy::Branched_cover& cover, const ReSy::Cover_cut_graph& cut)
{
  ReSy::Branched_cover again;
  const ReSy::Face_matchings m = ReSy::relabelled_matchings(cover.base, cut);
  ReSy::Cover_options no_refinement;
  no_refinement.refine_adjacent_branch_points = false;
  REQUIRE(ReSy::compute_branched_cover(cover.base.surface, cover.base.geometry, m, again, no_refinement) ==
          ReSy::Error_code::OK);
  return figures(again.soup);
}

// the monodromy around every interior vertex, read from the jumps (layers), has gcd(k, N) cycles
void check_monodromies(const ReSy::Branched_cover& cover, const ReSy::Cover_cut_graph& cut)
{
  const ReSy::Surface& s = *cover.base.surface;
  const int n = cover.n;
  std::vector<ReSy::Surface::Oriented_corner> fan;
  for(std::uint32_t v = 0; v < s.number_of_vertices(); ++v) {
    bool closed = false;
    s.oriented_fan(*s.lifts_begin(v), fan, closed);
    if(!closed)
      continue;
    ReSy::Dihedral_element g{0, 0};
    for(std::size_t i = 0; i < fan.size(); ++i) {
      const std::uint32_t f = fan[i].corner / 3, h = fan[(i + 1) % fan.size()].corner / 3;
      std::uint32_t e = ReSy::Cover_cut_graph::invalid;
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t side = 3 * f + k, across = s.connectivity().opposite_side(side);
        if(across != ReSy::Surface::invalid && across / 3 == h &&
           (s.triangles()[f][k] == v || s.triangles()[f][(k + 1) % 3] == v))
          e = s.connectivity().edge_of_side(side);
      }
      REQUIRE(e != ReSy::Cover_cut_graph::invalid);
      const ReSy::Dihedral_element step =
          f == cover.base.matchings.edge_from[e] ? cut.jump[e] : ReSy::inverse(cut.jump[e], n);
      g = ReSy::compose(step, g, n);
    }
    std::vector<std::uint8_t> seen(n, 0);
    int cycles = 0;
    for(int j = 0; j < n; ++j)
      if(!seen[j]) {
        ++cycles;
        for(int x = j; !seen[x]; x = ReSy::apply(g, x, n))
          seen[x] = 1;
      }
    INFO("vertex " << v << ", k = " << cover.base.matchings.vertex_numerator[v]);
    REQUIRE(g.l == 0);
    REQUIRE(cycles == std::gcd(std::abs(cover.base.matchings.vertex_numerator[v]), n));
  }
}

std::size_t transpositions(const ReSy::Cover_cut_graph& cut)
{
  std::size_t t = 0;
  for(const auto& p : cut.paths)
    t += p.transpositions;
  return t;
}

} // namespace

TEST_CASE("compute_cover_cut_graph: two groups of N cones on the sphere, linear and polygonal", "[unit]")
{
  for(int n : {2, 3, 4, 6})
    for(double reversed : {0., 0.45}) {
      INFO("N = " << n << ", reversed " << reversed);
      const auto c = cover_test::sphere_with_two_groups(n, 24, reversed, 3);
      const ReSy::Branched_cover cover = cover_of(c);
      const std::vector<long> reference = figures(cover.soup);

      const ReSy::Cover_cut_graph linear = cut_of(cover, false);
      REQUIRE(linear.groups.size() == 2);
      CHECK(linear.ungrouped.empty());
      CHECK(linear.generator_loops == 0);
      CHECK(linear.paths.size() == std::size_t(2 * (n - 1)));
      for(const auto& g : linear.groups) {
        CHECK(g.kind == (n == 2 ? ReSy::Cover_group_kind::PAIR : ReSy::Cover_group_kind::CHAIN));
        CHECK(g.cones.size() == std::size_t(n));
        CHECK(g.paths.size() == std::size_t(n - 1));
      }
      // the linear graph: the path p_t -> p_{t+1} carries a rotation by t (cycle length N / gcd(t, N))
      std::vector<std::size_t> longest;
      for(const auto& p : linear.paths)
        longest.push_back(p.longest_cycle);
      std::sort(longest.begin(), longest.end());
      std::vector<std::size_t> expected;
      for(int g = 0; g < 2; ++g)
        for(int t = 1; t < n; ++t)
          expected.push_back(std::size_t(n / std::gcd(t, n)));
      std::sort(expected.begin(), expected.end());
      CHECK(longest == expected);
      check_monodromies(cover, linear);
      CHECK(relabelled_figures(cover, linear) == reference);

      const ReSy::Cover_cut_graph polygonal = cut_of(cover, true);
      CHECK(polygonal.notes.empty());
      CHECK(polygonal.all_involutions());
      for(const auto& g : polygonal.groups) {
        CHECK(g.polygon);
        std::size_t tubes = 0;
        for(std::uint32_t p : g.paths)
          tubes += polygonal.paths[p].transpositions;
        CHECK(tubes == std::size_t(n * (n - 1) / 2));
        // N = 2: the closing path carries s = identity and drops out
        CHECK(g.paths.size() == std::size_t(n == 2 ? 1 : n));
      }
      // every transposition is one tube and lowers chi by 2: what Riemann-Hurwitz asks for
      CHECK(2 * long(transpositions(polygonal)) == cover.riemann_hurwitz.branching);
      check_monodromies(cover, polygonal);
      // the section flip is a gauge change: the same cover
      CHECK(relabelled_figures(cover, polygonal) == reference);
    }
}

TEST_CASE("compute_cover_cut_graph: hemicube RP2 cross field", "[unit][nonorientable]")
{
  for(double reversed : {0., 0.45}) {
    const auto c = cover_test::hemicube_cross_field(4, 0.3, reversed, 2);
    const ReSy::Branched_cover cover = cover_of(c);
    for(bool polygonal : {false, true}) {
      INFO("reversed " << reversed << ", polygonal " << polygonal);
      const ReSy::Cover_cut_graph cut = cut_of(cover, polygonal);
      REQUIRE(cut.groups.size() == 1);
      CHECK(cut.groups[0].kind == ReSy::Cover_group_kind::CHAIN);
      CHECK(cut.groups[0].cones.size() == 4);
      CHECK(cut.generator_loops == 1); // 2 - chi(RP2)
      check_monodromies(cover, cut);
      CHECK(relabelled_figures(cover, cut) == figures(cover.soup));
      if(polygonal) {
        CHECK(cut.groups[0].polygon);
        CHECK(cut.all_involutions());
      }
    }
  }
}

TEST_CASE("compute_cover_cut_graph: flat Klein bottle loops carry the glide's permutation", "[unit][nonorientable]")
{
  struct Case
  {
    int n;
    ReSy::Vector_3d direction;
    std::size_t transpositions, fixed; // over the essential loops
  };
  for(const Case& k : {Case{2, {0., 1., 0.}, 1, 0}, Case{2, {1., 0., 0.}, 0, 0}, Case{4, {1., 0., 0.}, 1, 2},
                       Case{3, {1., 0., 0.}, 1, 1}})
    for(double reversed : {0., 0.4}) {
      INFO("N = " << k.n << ", reversed " << reversed);
      const auto c = cover_test::flat_klein_field(k.n, k.direction, reversed, 8);
      const ReSy::Branched_cover cover = cover_of(c);
      const ReSy::Cover_cut_graph cut = cut_of(cover, false);
      CHECK(cut.groups.empty());
      CHECK(cut.generator_loops == 2); // 2 - chi(Klein bottle)
      check_monodromies(cover, cut);
      CHECK(relabelled_figures(cover, cut) == figures(cover.soup));
      if(k.transpositions == 0)
        CHECK(cut.paths.empty());
      for(const auto& p : cut.paths) {
        CHECK(p.kind == ReSy::Cover_path_kind::LOOP);
        CHECK(p.is_involution());
        CHECK(p.transpositions == k.transpositions);
        CHECK(p.fixed_sheets == k.fixed);
      }
    }
}

TEST_CASE("compute_cover_cut_graph: the annulus trick makes a loop's rotation of order 4 an involution", "[unit]")
{
  for(double reversed : {0., 0.5}) {
    const auto c = cover_test::flat_torus_turning_field(4, 1, reversed, 6);
    REQUIRE(c.matchings.cones.empty());
    const ReSy::Branched_cover cover = cover_of(c);
    CHECK(cover.topology.euler_characteristic == 0);
    CHECK(cover.topology.components == 1);
    CHECK(cover.topology.orientable == ReSy::Tristate::YES);
    const ReSy::Cover_cut_graph linear = cut_of(cover, false);
    REQUIRE(linear.paths.size() == 1);
    CHECK(linear.paths[0].closed);
    CHECK_FALSE(linear.paths[0].one_sided);
    CHECK(linear.paths[0].longest_cycle == 4);
    const ReSy::Cover_cut_graph polygonal = cut_of(cover, true);
    CHECK(polygonal.notes.empty());
    CHECK(polygonal.all_involutions());
    REQUIRE(polygonal.paths.size() == 2);
    std::size_t parallel = 0;
    for(const auto& p : polygonal.paths)
      parallel += p.kind == ReSy::Cover_path_kind::PARALLEL ? 1 : 0;
    CHECK(parallel == 1);
    check_monodromies(cover, polygonal);
    CHECK(relabelled_figures(cover, polygonal) == figures(cover.soup));
  }
}

TEST_CASE("compute_cover_cut_graph: random re-orientation changes no count", "[unit][nonorientable]")
{
  auto counts = [](const ReSy::Cover_cut_graph& cut) {
    std::vector<std::size_t> out{cut.groups.size(), cut.paths.size(), cut.generator_loops, cut.ungrouped.size()};
    std::vector<std::size_t> t;
    for(const auto& p : cut.paths)
      t.push_back(p.transpositions * 100 + p.fixed_sheets * 10 + p.longest_cycle);
    std::sort(t.begin(), t.end());
    out.insert(out.end(), t.begin(), t.end());
    return out;
  };
  for(bool polygonal : {false, true}) {
    CHECK(counts(cut_of(cover_of(cover_test::sphere_with_two_groups(3, 20, 0., 2)), polygonal)) ==
          counts(cut_of(cover_of(cover_test::sphere_with_two_groups(3, 20, 0.5, 5)), polygonal)));
    CHECK(counts(cut_of(cover_of(cover_test::flat_klein_field(4, {1., 0., 0.}, 0., 2)), polygonal)) ==
          counts(cut_of(cover_of(cover_test::flat_klein_field(4, {1., 0., 0.}, 0.5, 2)), polygonal)));
  }
}

TEST_CASE("compute_cover_cut_graph: phase-1 shapes with smoothest fields", "[unit]")
{
  for(const char* name : {"torus", "klein-figure8", "sphere", "boy"})
    for(int n : {2, 3, 4}) {
      INFO(name << ", N = " << n);
      const auto c = cover_test::smoothest_on_shape(name, 12, n, 0.3, 1);
      const ReSy::Branched_cover cover = cover_of(c);
      for(bool polygonal : {false, true}) {
        const ReSy::Cover_cut_graph cut = cut_of(cover, polygonal);
        check_monodromies(cover, cut);
        CHECK(relabelled_figures(cover, cut) == figures(cover.soup));
        std::size_t cones = 0;
        for(const auto& g : cut.groups)
          cones += g.cones.size();
        CHECK(cones == cover.riemann_hurwitz.branch_points);
      }
    }
}
