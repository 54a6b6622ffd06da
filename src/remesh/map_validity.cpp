// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "remesh/map_validity.h"

#include <string>

namespace ReSy {
namespace internal {

namespace {

std::string to_string128(Int128 x)
{
  if(x == 0)
    return "0";
  const bool negative = x < 0;
  std::string s;
  while(x != 0) {
    const int digit = static_cast<int>(x % 10);
    s.insert(s.begin(), static_cast<char>('0' + (digit < 0 ? -digit : digit)));
    x /= 10;
  }
  return negative ? "-" + s : s;
}

bool lies_on_grid_line(int n, const Lattice_point& a, const Lattice_point& b)
{
  for(int k = 0; k < (n == 4 ? 2 : 3); ++k) {
    const std::int64_t fa = functional(k, a), fb = functional(k, b);
    if(fa == fb && floor_div(fa, lattice_unit) * lattice_unit == fa)
      return true;
  }
  return false;
}

} // namespace

bool map_fits(const Surface& surface, const Seamless_map& map)
{
  const std::size_t F = surface.number_of_faces();
  return map.corner_numerator.size() == 3 * F && map.cut.section.size() == F &&
         map.transition.size() == surface.number_of_edges();
}

Lattice_map transition_from(const Surface& surface, const Seamless_map& map, std::uint32_t e, std::uint32_t f)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::uint32_t a = connectivity.sides_begin(e)[0] / 3, b = connectivity.sides_begin(e)[1] / 3;
  const std::uint32_t from = a < b ? a : b;
  const Lattice_map m = lattice_map(map.transition[e], map.n);
  return f == from ? m : m.inverse();
}

Map_validity check_map(const Surface& surface, const Seamless_map& map)
{
  Map_validity v;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto c = section_corners(map.cut.section, f);
    const Int128 o = orient(map.corner_numerator[c[0]], map.corner_numerator[c[1]], map.corner_numerator[c[2]]);
    v.flipped += o < 0;
    v.degenerate += o == 0;
    v.orientation_sum += o;
  }
  const Soup_connectivity& connectivity = surface.connectivity();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const std::uint32_t side = connectivity.sides_begin(e)[0];
    const auto [v1, v2] = connectivity.edge_vertices(e);
    if(connectivity.is_boundary_edge(e)) {
      ++v.boundary_edges;
      const std::uint32_t f = side / 3;
      v.unaligned_boundary += !lies_on_grid_line(map.n, map.corner_numerator[corner_at(surface, f, v1)],
                                                 map.corner_numerator[corner_at(surface, f, v2)]);
      continue;
    }
    if(connectivity.edge_degree(e) != 2)
      continue; // refused earlier (non-manifold)
    const std::uint32_t f = side / 3, g = connectivity.sides_begin(e)[1] / 3;
    const Lattice_map T = transition_from(surface, map, e, f);
    bool exact = true;
    for(std::uint32_t vertex : {v1, v2}) {
      const Lattice_point image = T.apply_numerator(map.corner_numerator[corner_at(surface, f, vertex)]);
      exact = exact && image == map.corner_numerator[corner_at(surface, g, vertex)];
    }
    v.inexact_edges += !exact;
    v.wrong_handedness += (T.determinant() < 0) != map.cut.section.is_seam_edge(connectivity, e);
  }
  return v;
}

std::string expected_cells(int n, Int128 orientation_sum, long& cells)
{
  const Int128 unit = Int128(lattice_unit) * lattice_unit;
  Int128 p = orientation_sum, q = n == 4 ? 2 * unit : unit;
  const Int128 d = gcd128(p, q);
  if(d != 0) {
    p /= d;
    q /= d;
  }
  cells = q == 1 ? static_cast<long>(p) : -1;
  return q == 1 ? to_string128(p) : to_string128(p) + "/" + to_string128(q);
}

} // namespace internal
} // namespace ReSy
