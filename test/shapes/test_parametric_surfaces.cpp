// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/parametric_surfaces.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>

namespace {

const double pi = std::acos(-1.);

double distance(const ReSy::Point_3d& a, const ReSy::Point_3d& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double dot(const ReSy::Point_3d& a, const ReSy::Point_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

} // namespace

// The identification rules of the generators are properties of the formulas: check them at
// random parameters, independently of any grid.
TEST_CASE("klein_bottle_point: the ends of the bottle meet reflected", "[unit][shapes]")
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0., 2. * pi);
  for(int k = 0; k < 200; ++k) {
    const double v = angle(rng);
    CHECK(distance(ReSy::klein_bottle_point(pi, v), ReSy::klein_bottle_point(0., pi - v)) < 1e-14);
    // and not without the reflection (except where v = π - v)
    if(std::abs(std::sin(v - 0.5 * pi)) > 0.1)
      CHECK(distance(ReSy::klein_bottle_point(pi, v), ReSy::klein_bottle_point(0., v)) > 1e-3);
  }
}

TEST_CASE("klein_figure8_point: (2π, v) meets (0, -v)", "[unit][shapes]")
{
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(0., 2. * pi);
  for(int k = 0; k < 200; ++k) {
    const double u = angle(rng), v = angle(rng);
    CHECK(distance(ReSy::klein_figure8_point(2. * pi, v), ReSy::klein_figure8_point(0., -v)) < 1e-14);
    CHECK(distance(ReSy::klein_figure8_point(u, 2. * pi + v), ReSy::klein_figure8_point(u, v)) < 1e-14);
    // the double circle: v = 0 and v = π meet
    CHECK(distance(ReSy::klein_figure8_point(u, 0.), ReSy::klein_figure8_point(u, pi)) < 1e-14);
  }
}

TEST_CASE("mobius_point: (2π, v) meets (0, -v)", "[unit][shapes]")
{
  for(double v = -1.; v <= 1.; v += 0.125)
    CHECK(distance(ReSy::mobius_point(2. * pi, v), ReSy::mobius_point(0., -v)) < 1e-15);
}

TEST_CASE("boy_apery_point: the square closes up as a projective plane", "[unit][shapes]")
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(0., pi);
  for(int k = 0; k < 200; ++k) {
    const double u = angle(rng), v = angle(rng);
    CHECK(distance(ReSy::boy_apery_point(pi, v), ReSy::boy_apery_point(0., v)) < 1e-14);
    CHECK(distance(ReSy::boy_apery_point(u, pi), ReSy::boy_apery_point(pi - u, 0.)) < 1e-14);
    CHECK(distance(ReSy::boy_apery_point(0.5 * pi, v), {0., 0., 0.}) < 1e-15);
  }
}

TEST_CASE("boy_bryant_kusner_point: invariant under w -> -1/conj(w)", "[unit][shapes]")
{
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> angle(0., 2. * pi), radius(0.05, 1.);
  for(int k = 0; k < 500; ++k) {
    const std::complex<double> w = std::polar(radius(rng), angle(rng));
    const auto a = ReSy::boy_bryant_kusner_point(w);
    const auto b = ReSy::boy_bryant_kusner_point(-1. / std::conj(w));
    CHECK(distance(a, b) < 1e-12 * (1. + std::sqrt(dot(a, a))));
  }
  // the three poles of the denominator, w³ = (3 - √5)/2, map to the origin (the triple point)
  const double r = std::cbrt((3. - std::sqrt(5.)) / 2.);
  for(int k = 0; k < 3; ++k) {
    const auto p = ReSy::boy_bryant_kusner_point(std::polar(r, 2. * pi * k / 3.));
    CHECK(std::sqrt(dot(p, p)) < 1e-12);
    const auto q = ReSy::boy_bryant_kusner_point(std::polar(r * (1. + 1e-9), 2. * pi * k / 3.));
    CHECK(std::sqrt(dot(q, q)) < 1e-6);
  }
}

TEST_CASE("roman_point and cross_cap_point: even maps of the sphere", "[unit][shapes]")
{
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for(int k = 0; k < 200; ++k) {
    ReSy::Point_3d p = {g(rng), g(rng), g(rng)};
    const double l = std::sqrt(dot(p, p));
    for(auto& c : p)
      c /= l;
    const ReSy::Point_3d m = {-p[0], -p[1], -p[2]};
    CHECK(distance(ReSy::roman_point(p), ReSy::roman_point(m)) == 0.);
    CHECK(distance(ReSy::cross_cap_point(p), ReSy::cross_cap_point(m)) == 0.);
  }
}

TEST_CASE("torus_knot_frame: a periodic orthonormal frame along the knot", "[unit][shapes]")
{
  for(const auto& [p, q] : std::vector<std::pair<int, int>>{{2, 3}, {3, 5}, {1, 4}}) {
    const double R = 2., r = 0.8;
    for(int k = 0; k < 100; ++k) {
      const double t = 2. * pi * k / 100.;
      const auto f = ReSy::torus_knot_frame(p, q, R, r, t);
      const auto g = ReSy::torus_knot_frame(p, q, R, r, t + 2. * pi);
      CHECK(distance(f.point, g.point) < 1e-13);
      CHECK(distance(f.normal, g.normal) < 1e-13);
      CHECK(distance(f.binormal, g.binormal) < 1e-13);
      CHECK(dot(f.tangent, f.tangent) == Approx(1.).margin(1e-14));
      CHECK(dot(f.normal, f.normal) == Approx(1.).margin(1e-14));
      CHECK(dot(f.binormal, f.binormal) == Approx(1.).margin(1e-14));
      CHECK(std::abs(dot(f.tangent, f.normal)) < 1e-14);
      CHECK(std::abs(dot(f.tangent, f.binormal)) < 1e-14);
      CHECK(std::abs(dot(f.normal, f.binormal)) < 1e-14);
      // the point lies on the torus, and the tangent is the derivative's direction
      CHECK(std::hypot(std::hypot(f.point[0], f.point[1]) - R, f.point[2]) == Approx(r).margin(1e-14));
      const double h = 1e-6;
      const auto a = ReSy::torus_knot_frame(p, q, R, r, t - h).point,
                 b = ReSy::torus_knot_frame(p, q, R, r, t + h).point;
      ReSy::Point_3d d = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      CHECK(dot(d, f.tangent) / std::sqrt(dot(d, d)) == Approx(1.).margin(1e-8));
    }
  }
}
