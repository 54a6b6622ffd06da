// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_REPAIR_REPAIR_TEST_SUPPORT_H
#define RESY_TEST_REPAIR_REPAIR_TEST_SUPPORT_H

#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <algorithm>
#include <cstdint>
#include <random>

namespace ReSy_repair_test {

/// the largest number of triangle sides on one edge of `soup`
inline std::uint32_t max_edge_degree(const ReSy::Triangle_soup& soup)
{
  const ReSy::Soup_connectivity connectivity(soup);
  std::uint32_t m = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    m = std::max(m, connectivity.edge_degree(e));
  return m;
}

/// number of edges of `soup` with exactly one side
inline std::size_t boundary_edges(const ReSy::Triangle_soup& soup)
{
  const ReSy::Soup_connectivity connectivity(soup);
  std::size_t n = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    n += connectivity.is_boundary_edge(e);
  return n;
}

/// `soup` with its triangles in a random order (vertex orders untouched)
inline ReSy::Triangle_soup shuffled_triangles(const ReSy::Triangle_soup& soup, std::uint32_t seed)
{
  ReSy::Triangle_soup out = soup;
  std::mt19937 rng(seed);
  std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
  return out;
}

/// `soup` with its points renumbered at random (the same surface, other indices)
inline ReSy::Triangle_soup shuffled_points(const ReSy::Triangle_soup& soup, std::uint32_t seed)
{
  std::vector<std::uint32_t> perm(soup.points.size());
  for(std::uint32_t i = 0; i < perm.size(); ++i)
    perm[i] = i;
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  ReSy::Triangle_soup out;
  out.points.resize(soup.points.size());
  for(std::uint32_t i = 0; i < perm.size(); ++i)
    out.points[perm[i]] = soup.points[i];
  out.triangles = soup.triangles;
  for(auto& t : out.triangles)
    for(auto& v : t)
      v = perm[v];
  return out;
}

} // namespace ReSy_repair_test

#endif // RESY_TEST_REPAIR_REPAIR_TEST_SUPPORT_H
