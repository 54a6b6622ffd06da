// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_FIELD_FIELD_TEST_SUPPORT_H
#define RESY_TEST_FIELD_FIELD_TEST_SUPPORT_H

#include <ReSy/field/Field_surface.h>
#include <ReSy/shapes/generate_shape.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <memory>
#include <string>
#include <vector>

namespace field_test {

constexpr double pi = 3.14159265358979323846;

inline std::shared_ptr<const ReSy::Field_surface> surface_of(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::make_field_surface(soup, surface, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return surface;
}

inline ReSy::Triangle_soup shape(const std::string& name, int resolution)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = resolution;
  REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
  return soup;
}

/// a sphere from a subdivided octahedron projected to the unit sphere (consistently ordered)
inline ReSy::Triangle_soup octahedral_sphere(int levels)
{
  ReSy::Triangle_soup soup = ReSy_test::octahedron();
  for(int level = 0; level < levels; ++level) {
    std::vector<ReSy::Triangle_indices> triangles;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    auto middle = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if(it != midpoint.end())
        return it->second;
      const auto& p = soup.points[a];
      const auto& q = soup.points[b];
      soup.points.push_back({0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])});
      const auto id = static_cast<std::uint32_t>(soup.points.size() - 1);
      midpoint[key] = id;
      return id;
    };
    for(const auto& t : soup.triangles) {
      const std::uint32_t a = middle(t[0], t[1]), b = middle(t[1], t[2]), c = middle(t[2], t[0]);
      triangles.push_back({t[0], a, c});
      triangles.push_back({a, t[1], b});
      triangles.push_back({c, b, t[2]});
      triangles.push_back({a, b, c});
    }
    soup.triangles = triangles;
  }
  for(auto& p : soup.points) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& x : p)
      x /= r;
  }
  return soup;
}

struct Named_soup
{
  std::string name;
  ReSy::Triangle_soup soup;
  long euler_characteristic;
};

/// the closed test surfaces of the field tests, with their textbook χ
inline std::vector<Named_soup> closed_surfaces()
{
  return {{"octahedron", ReSy_test::octahedron(), 2},
          {"sphere", octahedral_sphere(3), 2},
          {"torus grid", ReSy_test::grid_surface("torus", 16, 10), 0},
          {"klein grid", ReSy_test::grid_surface("klein", 16, 10), 0},
          {"rp2 6-vertex", ReSy_test::projective_plane_6(), 1},
          {"boy", shape("boy", 16), 1},
          {"klein-bottle", shape("klein-bottle", 16), 0},
          {"genus", shape("genus", 12), -2},
          {"cross-cap", shape("cross-cap", 16), 1}};
}

/// `soup` with its vertices and triangles renumbered at random and a third of the triangles reversed;
/// `old_of_new[v']` is the original index of new vertex v'
inline ReSy::Triangle_soup restored(const ReSy::Triangle_soup& soup, std::uint32_t seed,
                                    std::vector<std::uint32_t>& old_of_new)
{
  std::mt19937 rng(seed);
  old_of_new.resize(soup.points.size());
  for(std::uint32_t v = 0; v < old_of_new.size(); ++v)
    old_of_new[v] = v;
  std::shuffle(old_of_new.begin(), old_of_new.end(), rng);
  std::vector<std::uint32_t> new_of_old(old_of_new.size());
  ReSy::Triangle_soup out;
  for(std::uint32_t v = 0; v < old_of_new.size(); ++v) {
    new_of_old[old_of_new[v]] = v;
    out.points.push_back(soup.points[old_of_new[v]]);
  }
  std::vector<std::uint32_t> faces(soup.triangles.size());
  for(std::uint32_t f = 0; f < faces.size(); ++f)
    faces[f] = f;
  std::shuffle(faces.begin(), faces.end(), rng);
  std::bernoulli_distribution coin(1. / 3);
  for(std::uint32_t f : faces) {
    auto t = soup.triangles[f];
    if(coin(rng))
      std::swap(t[1], t[2]);
    out.triangles.push_back({new_of_old[t[0]], new_of_old[t[1]], new_of_old[t[2]]});
  }
  return out;
}

/// `soup` with every coordinate multiplied by `factor`
inline ReSy::Triangle_soup scaled(ReSy::Triangle_soup soup, double factor)
{
  for(auto& p : soup.points)
    for(double& x : p)
      x *= factor;
  return soup;
}

} // namespace field_test

#endif // RESY_TEST_FIELD_FIELD_TEST_SUPPORT_H
