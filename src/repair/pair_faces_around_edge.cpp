// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "repair/repair_steps.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace ReSy {
namespace internal {

std::vector<int> pair_faces_around_edge(const std::vector<double>& angles)
{
  const int m = static_cast<int>(angles.size());
  const double two_pi = 2. * std::acos(-1.), pi = std::acos(-1.);
  std::vector<double> a(m);
  for(int i = 0; i < m; ++i) {
    a[i] = std::fmod(angles[i], two_pi);
    if(a[i] < 0.)
      a[i] += two_pi;
  }
  // Sort by angle (then position): pairs are numbered by angular rank, so ties follow the geometry.
  std::vector<int> by_angle(m);
  std::iota(by_angle.begin(), by_angle.end(), 0);
  std::sort(by_angle.begin(), by_angle.end(), [&](int x, int y) { return a[x] != a[y] ? a[x] < a[y] : x < y; });
  std::vector<int> partner(m, -1);

  // Hundreds of faces on one edge is hostile input, not a surface: pair each face with the one
  // half a turn further in angular order, in O(m log m) instead of the O(m^2 log m) below.
  constexpr int max_exhaustive = 64;
  if(m > max_exhaustive) {
    const int half = m / 2;
    for(int i = 0; i < half; ++i) {
      partner[by_angle[i]] = by_angle[i + half];
      partner[by_angle[i + half]] = by_angle[i];
    }
    return partner;
  }

  // Deviation from flat of every pair: pi minus the dihedral angle between the two half-planes.
  std::vector<std::tuple<double, int, int>> pairs;
  pairs.reserve(static_cast<std::size_t>(m) * (m - 1) / 2);
  for(int r = 0; r < m; ++r)
    for(int s = r + 1; s < m; ++s) {
      const double delta = a[by_angle[s]] - a[by_angle[r]]; // in [0, 2 pi)
      const double dihedral = std::min(delta, two_pi - delta);
      pairs.emplace_back(pi - dihedral, r, s);
    }
  std::sort(pairs.begin(), pairs.end());
  for(const auto& [deviation, r, s] : pairs) {
    const int i = by_angle[r], j = by_angle[s];
    if(partner[i] == -1 && partner[j] == -1) {
      partner[i] = j;
      partner[j] = i;
    }
  }
  return partner;
}

} // namespace internal
} // namespace ReSy
