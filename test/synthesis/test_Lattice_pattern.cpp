// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/Lattice_pattern.h>

#include <ReSy/param/seamless_map.h>

#include "synthesis_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using Lattice = std::array<double, 2>;

/// every element x -> L x + t of the transition group with |t| <= 2, L = R^m D^l
struct Group_element
{
  std::array<int, 4> L;
  Lattice t;
  int det;
};

std::vector<Group_element> group(int n)
{
  std::vector<Group_element> g;
  for(int l = 0; l < 2; ++l)
    for(int m = 0; m < n; ++m)
      for(int a = -2; a <= 2; a += 2)
        for(int b = -1; b <= 1; ++b)
          g.push_back({ReSy::transition_matrix(ReSy::Dihedral_element{m, l}, n), {double(a), double(b)}, l ? -1 : 1});
  return g;
}

Lattice act(const Group_element& g, const Lattice& x)
{
  return {g.L[0] * x[0] + g.L[1] * x[1] + g.t[0], g.L[2] * x[0] + g.L[3] * x[1] + g.t[1]};
}

double color_difference(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
}

/// the largest |T(gx) − T(x)| (colour) and |h(gx) − s h(x)| (s = det for pseudo-scalars) over the group and random
/// points
std::pair<double, double> worst_violation(const ReSy::Lattice_pattern& p, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  double color = 0., height = 0.;
  for(int i = 0; i < 200; ++i) {
    const Lattice x{coordinate(rng), coordinate(rng)};
    const auto cx = p.color(x);
    const double hx = p.height(x);
    for(const auto& g : group(p.symmetry())) {
      const Lattice y = act(g, x);
      color = std::max(color, color_difference(p.color(y), cx));
      height = std::max(height, std::fabs(p.height(y) - (p.is_pseudo_scalar() ? g.det : 1) * hx));
    }
  }
  return {color, height};
}

} // namespace

TEST_CASE("make_pattern: built-in patterns are invariant under p4m and p6m - pseudo-scalars change sign with det",
          "[unit][synthesis]")
{
  for(int n : {4, 6})
    for(const char* name : {"grid", "checker", "hex", "weave", "pseudo"}) {
      if(n == 4 && std::string(name) == "hex")
        continue;
      INFO(name << " N = " << n);
      ReSy::Lattice_pattern p;
      REQUIRE(ReSy::make_pattern(name, n, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
      CHECK(p.is_pseudo_scalar() == (std::string(name) == "pseudo"));
      const auto [color, height] = worst_violation(p, 11);
      // translations of up to 2 cells move the point by exact integers, so only rounding remains
      CHECK(color <= 1e-12);
      CHECK(height <= 1e-12);
      // and the patterns are not constant (the check above could not fail otherwise)
      double lo = 1., hi = -1.;
      for(int i = 0; i < 50; ++i) {
        const double h = p.height({i / 50., i / 37.});
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
      CHECK(hi - lo > 0.3);
    }
}

TEST_CASE(
    "make_pattern: a pseudo-scalar read as an invariant height would jump - the sign law is what makes it continuous",
    "[unit][synthesis]")
{
  ReSy::Lattice_pattern p;
  REQUIRE(ReSy::make_pattern("pseudo", 4, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
  double jump = 0.;
  const Group_element reflection{ReSy::transition_matrix(ReSy::Dihedral_element{0, 1}, 4), {0., 0.}, -1};
  for(int i = 0; i < 100; ++i) {
    const Lattice x{0.013 * i, 0.37 + 0.007 * i};
    jump = std::max(jump, std::fabs(p.height(act(reflection, x)) - p.height(x)));
  }
  CHECK(jump > 0.5);
}

TEST_CASE("make_pattern: unknown names - hexagons on a 4-map and bad options are refused",
          "[unit][synthesis][robustness]")
{
  ReSy::Lattice_pattern p;
  ReSy::Error_detail detail;
  CHECK(ReSy::make_pattern("hex", 4, ReSy::Pattern_options(), p, nullptr, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("4-fold") != std::string::npos);
  CHECK(ReSy::make_pattern("plaid", 4, ReSy::Pattern_options(), p) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::make_pattern("grid", 3, ReSy::Pattern_options(), p) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  ReSy::Pattern_options bad;
  bad.line_width = 0.;
  CHECK(ReSy::make_pattern("grid", 4, bad, p) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::make_pattern("image:/nonexistent/tile.png", 4, ReSy::Pattern_options(), p) ==
        ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
  CHECK(ReSy::pattern_names(4).size() + 1 == ReSy::pattern_names(6).size());
}

TEST_CASE("make_tile_pattern: a tile without symmetry is averaged over the group into an invariant one",
          "[unit][synthesis]")
{
  for(int n : {4, 6}) {
    INFO("N = " << n);
    const ReSy::Image image = synthesis_test::random_image(24, 24, 5);
    ReSy::Lattice_pattern p;
    ReSy::Tile_report report;
    REQUIRE(ReSy::make_tile_pattern(image, n, false, ReSy::Pattern_options(), p, &report) == ReSy::Error_code::OK);
    CHECK(report.group_order == 2 * n);
    CHECK(report.asymmetry > 100); // random bytes
    CHECK(report.symmetrized);
    CHECK_FALSE(report.resampled);
    // invariant at random points, between the pixels too (bilinear for N = 4, linear on the
    // triangle grid for N = 6: both commute with the group)
    const auto [color, height] = worst_violation(p, 3);
    CHECK(color <= 1e-12);
    CHECK(height <= 1e-12);
  }
}

TEST_CASE(
    "make_tile_pattern: without symmetrizing a tile that is not invariant is refused - an invariant one is taken as is",
    "[unit][synthesis][robustness]")
{
  ReSy::Pattern_options strict;
  strict.symmetrize = false;
  ReSy::Lattice_pattern p;
  ReSy::Error_detail detail;
  ReSy::Tile_report report;
  CHECK(ReSy::make_tile_pattern(synthesis_test::random_image(16, 16, 2), 4, false, strict, p, &report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("p4m") != std::string::npos);
  // a tile that depends only on the distance of (i, j) to the lattice (p4m on the pixel grid)
  ReSy::Image symmetric(16, 16);
  for(int y = 0; y < 16; ++y)
    for(int x = 0; x < 16; ++x) {
      const int j = (16 - y) % 16, di = std::min(x, 16 - x), dj = std::min(j, 16 - j);
      const auto v = static_cast<std::uint8_t>(10 * (std::min(di, dj) + 3 * std::max(di, dj)));
      symmetric.set(x, y, {v, static_cast<std::uint8_t>(255 - v), 90, 255});
    }
  REQUIRE(ReSy::make_tile_pattern(symmetric, 4, false, strict, p, &report) == ReSy::Error_code::OK);
  CHECK(report.asymmetry == 0);
  CHECK_FALSE(report.symmetrized);
  // taken as is: the colour at a pixel is the pixel's
  const auto c = p.color({3. / 16., 5. / 16.});
  const int y = (16 - 5) % 16;
  CHECK(c[0] * 255. == Approx(symmetric.at(3, y)[0]).margin(1e-9));
}

TEST_CASE(
    "make_tile_pattern: the pseudo-scalar projection changes sign under reflections - it vanishes for a symmetric tile",
    "[unit][synthesis]")
{
  for(int n : {4, 6}) {
    ReSy::Lattice_pattern p;
    REQUIRE(ReSy::make_tile_pattern(synthesis_test::random_image(20, 20, 9), n, true, ReSy::Pattern_options(), p) ==
            ReSy::Error_code::OK);
    CHECK(p.is_pseudo_scalar());
    const auto [color, height] = worst_violation(p, 4);
    CHECK(color <= 1e-12);
    CHECK(height <= 1e-12);
  }
  ReSy::Image flat(8, 8, {120, 130, 140, 255});
  ReSy::Lattice_pattern p;
  ReSy::Error_detail detail;
  CHECK(ReSy::make_tile_pattern(flat, 4, true, ReSy::Pattern_options(), p, nullptr, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("pseudo-scalar") != std::string::npos);
}

TEST_CASE("make_pattern: image tiles are read from PNG files - non-square ones are resampled", "[unit][synthesis]")
{
  const std::string path = ReSy_test::temporary_path(".png");
  REQUIRE(ReSy::write_png(path, synthesis_test::random_image(30, 20, 8)) == ReSy::Error_code::OK);
  ReSy::Lattice_pattern p;
  ReSy::Tile_report report;
  REQUIRE(ReSy::make_pattern("image:" + path, 4, ReSy::Pattern_options(), p, &report) == ReSy::Error_code::OK);
  CHECK(report.resampled);
  CHECK(report.tile_size == 30);
  CHECK(worst_violation(p, 1).first <= 1e-12);
  std::remove(path.c_str());
  const ReSy::Image tile = ReSy::pattern_tile_image(p, 32);
  CHECK(tile.width == 32);
}
