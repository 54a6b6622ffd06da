// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "hand_made.h"

#include <cmath>

namespace ReSy_test {

ReSy::Triangle_soup moebius_strip(int n)
{
  // Bottom vertices b_i = i, top vertices t_i = n + i, for i < n; after a half twist b_n is t_0
  // and t_n is b_0: the last edge is glued reversed.
  ReSy::Triangle_soup soup;
  const double pi = std::acos(-1.);
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < n; ++i) {
      const double u = 2 * pi * i / n, s = side == 0 ? -0.3 : 0.3, r = 1 + s * std::cos(u / 2);
      soup.points.push_back({r * std::cos(u), r * std::sin(u), s * std::sin(u / 2)});
    }
  auto b = [&](int i) { return static_cast<std::uint32_t>(i < n ? i : n); };
  auto t = [&](int i) { return static_cast<std::uint32_t>(i < n ? n + i : 0); };
  for(int i = 0; i < n; ++i) {
    const std::uint32_t b1 = i + 1 < n ? b(i + 1) : static_cast<std::uint32_t>(n); // t_0
    const std::uint32_t t1 = i + 1 < n ? t(i + 1) : 0u;                            // b_0
    soup.triangles.push_back({b(i), b1, t(i)});
    soup.triangles.push_back({t(i), b1, t1});
  }
  return soup;
}

ReSy::Triangle_soup projective_plane_6()
{
  ReSy::Triangle_soup soup;
  soup.points = {{0., 0., 1.}, {1., 0.1, 0.}, {0.3, 1., 0.2}, {-0.8, 0.6, -0.1}, {-0.7, -0.7, 0.3}, {0.4, -0.9, -0.2}};
  soup.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                    {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  return soup;
}

ReSy::Triangle_soup octahedron()
{
  ReSy::Triangle_soup soup;
  soup.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  soup.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return soup;
}

ReSy::Triangle_soup outward_uv_sphere(int nu, int nv)
{
  ReSy::Triangle_soup soup;
  const double pi = std::acos(-1.);
  soup.points.push_back({0., 0., 1.});
  for(int j = 1; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double t = pi * j / nv, p = 2 * pi * i / nu;
      soup.points.push_back({std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
    }
  soup.points.push_back({0., 0., -1.});
  const auto ring = [&](int j, int i) { return static_cast<std::uint32_t>(1 + (j - 1) * nu + (i % nu)); };
  const std::uint32_t south = static_cast<std::uint32_t>(soup.points.size() - 1);
  for(int i = 0; i < nu; ++i) {
    soup.triangles.push_back({0, ring(1, i), ring(1, i + 1)});
    for(int j = 1; j + 1 < nv; ++j) {
      soup.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      soup.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
    soup.triangles.push_back({ring(nv - 1, i), south, ring(nv - 1, i + 1)});
  }
  return soup;
}

} // namespace ReSy_test
