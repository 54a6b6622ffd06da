// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "internal/Union_find.h"
#include "repair/repair_steps.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using ReSy::Point_3d;

namespace {

double distance(const Point_3d& p, const Point_3d& q)
{
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

/// classes of "at distance <= d" by testing every pair (the definition, quadratic)
std::vector<std::uint32_t> brute_force_classes(const std::vector<Point_3d>& points, double d)
{
  ReSy::internal::Union_find uf(points.size());
  for(std::uint32_t i = 0; i < points.size(); ++i)
    for(std::uint32_t j = i + 1; j < points.size(); ++j)
      if(distance(points[i], points[j]) <= d)
        uf.unite(i, j);
  std::vector<std::uint32_t> classes;
  uf.compact(classes);
  return classes;
}

} // namespace

TEST_CASE("weld_points: exact mode merges equal coordinates only, and -0 equals +0", "[repair][weld]")
{
  const std::vector<Point_3d> points = {{0., 0., 0.}, {1e-12, 0., 0.}, {-0., 0., -0.}, {1., 2., 3.}, {1., 2., 3.}};
  std::vector<std::uint32_t> cls, rep;
  const double max_distance = ReSy::internal::weld_points(points, 0., cls, rep);
  REQUIRE(rep.size() == 3);
  CHECK(cls == std::vector<std::uint32_t>{0, 1, 0, 2, 2});
  CHECK(rep == std::vector<std::uint32_t>{0, 1, 3});
  CHECK(max_distance == 0.);
}

TEST_CASE("weld_points: a tolerance merges points 1e-12 apart, exactly at the distance too", "[repair][weld]")
{
  // Spacings that are exact in binary: 0.25 apart is within 0.25, 0.25 + 2^-40 is not.
  const std::vector<Point_3d> points = {
      {0., 0., 0.}, {0.25, 0., 0.}, {0.5 + std::ldexp(1., -40), 0., 0.}, {3., 0., 1e-12}, {3., 0., 0.}};
  std::vector<std::uint32_t> cls, rep;
  ReSy::internal::weld_points(points, 0.25, cls, rep);
  CHECK(cls == std::vector<std::uint32_t>{0, 0, 1, 2, 2});
  ReSy::internal::weld_points(points, 0., cls, rep);
  CHECK(rep.size() == 5);
}

TEST_CASE("weld_points: classes are the connected components of the closeness graph (chains merge)", "[repair][weld]")
{
  // Points 0.9 d apart on a line: each is close only to its neighbours, yet all are one class.
  std::vector<Point_3d> chain;
  for(int i = 0; i < 20; ++i)
    chain.push_back({0.9 * i, 0.3, -0.1});
  std::vector<std::uint32_t> cls, rep;
  const double max_distance = ReSy::internal::weld_points(chain, 1., cls, rep);
  CHECK(rep.size() == 1);
  CHECK(max_distance == Approx(0.9 * 19));
}

TEST_CASE("weld_points: the grid gives the brute-force classes on random clusters", "[repair][weld]")
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0., 1.), jitter(-0.02, 0.02);
  for(const double d : {0.003, 0.01, 0.03, 0.2}) {
    std::vector<Point_3d> points;
    for(int c = 0; c < 150; ++c) {
      const Point_3d centre{unit(rng), unit(rng), unit(rng)};
      for(int k = 0; k < 6; ++k)
        points.push_back({centre[0] + jitter(rng), centre[1] + jitter(rng), centre[2] + jitter(rng)});
      if(c % 10 == 0)
        points.push_back(points.back()); // exact duplicates too
    }
    std::vector<std::uint32_t> cls, rep;
    ReSy::internal::weld_points(points, d, cls, rep);
    CAPTURE(d);
    CHECK(cls == brute_force_classes(points, d));
    for(std::uint32_t c = 0; c < rep.size(); ++c)
      CHECK(cls[rep[c]] == c);
  }
}

TEST_CASE("weld_points: tiny tolerances on a large extent still find the close pairs", "[repair][weld]")
{
  // 2^30 cells per axis cap: the cells then grow beyond the distance, pairs are still tested exactly.
  const std::vector<Point_3d> points = {{0., 0., 0.}, {1e6, 1e6, 1e6}, {1e6 + 1e-9, 1e6, 1e6}, {1e6, 1e6 + 3e-9, 1e6}};
  std::vector<std::uint32_t> cls, rep;
  ReSy::internal::weld_points(points, 2e-9, cls, rep);
  CHECK(cls == std::vector<std::uint32_t>{0, 1, 1, 2});
}

TEST_CASE("pair_faces_around_edge: crossing sheets pair 0-2 and 1-3, a book leaves the odd page alone",
          "[repair][pairing]")
{
  const double pi = std::acos(-1.);
  CHECK(ReSy::internal::pair_faces_around_edge({0., pi / 2, pi, 3 * pi / 2}) == std::vector<int>{2, 3, 0, 1});
  // Crossing at 60 degrees, listed in another order: still the two flat pairs.
  CHECK(ReSy::internal::pair_faces_around_edge({pi + pi / 3, 0., pi / 3, pi}) == std::vector<int>{2, 3, 0, 1});
  CHECK(ReSy::internal::pair_faces_around_edge({0., pi / 2, pi}) == std::vector<int>{2, -1, 0});
  // A T-junction: the wall (nearly flat, 163 degrees) stays whole, the stem ends.
  CHECK(ReSy::internal::pair_faces_around_edge({0., -163.4 * pi / 180, 134.7 * pi / 180}) ==
        std::vector<int>{1, 0, -1});
  CHECK(ReSy::internal::pair_faces_around_edge({0.3, 1.}) == std::vector<int>{1, 0});
  CHECK(ReSy::internal::pair_faces_around_edge({0.3}) == std::vector<int>{-1});
}

TEST_CASE("pair_faces_around_edge: many faces on one edge pair each with the opposite one", "[repair][pairing]")
{
  const double pi = std::acos(-1.);
  for(const int m : {10, 100, 101}) {
    std::vector<double> angles;
    for(int i = 0; i < m; ++i)
      angles.push_back(2 * pi * ((i * 37) % m) / m); // shuffled positions
    const auto partner = ReSy::internal::pair_faces_around_edge(angles);
    int unpaired = 0;
    for(int i = 0; i < m; ++i) {
      if(partner[i] < 0) {
        ++unpaired;
        continue;
      }
      CHECK(partner[partner[i]] == i);
      if(m % 2 == 0) {
        // Even: every face has an exactly opposite one.
        double delta = std::fmod(std::abs(angles[i] - angles[partner[i]]), 2 * pi);
        CHECK(std::min(delta, 2 * pi - delta) == Approx(pi));
      }
    }
    CHECK(unpaired == m % 2);
  }
}
