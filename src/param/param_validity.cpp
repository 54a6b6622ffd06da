// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "param/param_validity.h"

#include <gmpxx.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <set>
#include <tuple>

namespace ReSy {
namespace internal {

namespace {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

using Lattice_point = std::array<std::int64_t, 2>;

Int128 orient(const Lattice_point& p, const Lattice_point& q, const Lattice_point& r)
{
  return Int128(q[0] - p[0]) * Int128(r[1] - p[1]) - Int128(q[1] - p[1]) * Int128(r[0] - p[0]);
}

Lattice_point mat_apply(const Mat2i& m, const Lattice_point& x)
{
  return {m[0] * x[0] + m[1] * x[1], m[2] * x[0] + m[3] * x[1]};
}

// the three corners of f in the section order
std::array<std::uint32_t, 3> section_corners(const Seamless_map& map, std::uint32_t f)
{
  return map.cut.section.is_reversed(f) ? std::array<std::uint32_t, 3>{3 * f, 3 * f + 2, 3 * f + 1}
                                        : std::array<std::uint32_t, 3>{3 * f, 3 * f + 1, 3 * f + 2};
}

Int128 gcd128(Int128 a, Int128 b)
{
  if(a < 0)
    a = -a;
  if(b < 0)
    b = -b;
  while(b != 0) {
    const Int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

mpz_class to_mpz(Int128 x)
{
  const bool negative = x < 0;
  const UInt128 u = negative ? static_cast<UInt128>(-(x + 1)) + 1u : static_cast<UInt128>(x);
  mpz_class hi(static_cast<unsigned long>(static_cast<std::uint64_t>(u >> 64)));
  mpz_class lo(static_cast<unsigned long>(static_cast<std::uint64_t>(u)));
  mpz_class out = (hi << 64) + lo;
  return negative ? mpz_class(-out) : out;
}

// Lattice points on the surface, deduplicated orientation-free (math-phase2.md §2.1): at a vertex,
// on an edge at the exact barycentric weight of its larger vertex, or inside a face.
std::size_t count_grid_points(const Surface& surface, const Seamless_map& map)
{
  std::set<std::uint32_t> at_vertices;
  std::set<std::tuple<std::uint32_t, Int128, Int128>> on_edges;
  std::size_t inside = 0;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto c = section_corners(map, f);
    const Lattice_point u[3] = {map.corner_numerator[c[0]], map.corner_numerator[c[1]], map.corner_numerator[c[2]]};
    const Int128 total = orient(u[0], u[1], u[2]);
    if(total == 0)
      continue;
    const int sign = total > 0 ? 1 : -1;
    std::int64_t lo[2], hi[2];
    for(int d = 0; d < 2; ++d) {
      const std::int64_t a = std::min({u[0][d], u[1][d], u[2][d]}), b = std::max({u[0][d], u[1][d], u[2][d]});
      lo[d] = a >= 0 ? (a + quantization_unit - 1) / quantization_unit : -((-a) / quantization_unit);
      hi[d] = b >= 0 ? b / quantization_unit : -((-b + quantization_unit - 1) / quantization_unit);
    }
    for(std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for(std::int64_t y = lo[1]; y <= hi[1]; ++y) {
        const Lattice_point p{x * quantization_unit, y * quantization_unit};
        Int128 o[3];
        int zeros = 0;
        bool out = false;
        for(int k = 0; k < 3; ++k) {
          o[k] = sign * orient(u[(k + 1) % 3], u[(k + 2) % 3], p);
          out = out || o[k] < 0;
          zeros += o[k] == 0 ? 1 : 0;
        }
        if(out)
          continue;
        if(zeros == 2) {
          for(int k = 0; k < 3; ++k)
            if(o[k] != 0)
              at_vertices.insert(surface.corner_vertex(c[k]));
        } else if(zeros == 1) {
          int k = 0;
          while(o[k] != 0)
            ++k;
          const std::uint32_t ca = c[(k + 1) % 3], cb = c[(k + 2) % 3];
          const std::uint32_t a = surface.corner_vertex(ca), b = surface.corner_vertex(cb);
          // the weight of the larger vertex: the orientation opposite to it over the sum
          const Int128 num = a > b ? o[(k + 1) % 3] : o[(k + 2) % 3];
          const Int128 den = o[(k + 1) % 3] + o[(k + 2) % 3];
          const Int128 g = gcd128(num, den);
          const std::uint32_t ka = ca % 3, kb = cb % 3;
          const std::uint32_t side = 3 * f + ((ka + 1) % 3 == kb ? ka : kb);
          on_edges.emplace(surface.connectivity().edge_of_side(side), num / g, den / g);
        } else {
          ++inside;
        }
      }
  }
  return at_vertices.size() + on_edges.size() + inside;
}

} // namespace

namespace {

// corner values and transitions, then the exact seamless error over both ends of every edge
void corners_and_transitions(const Surface& surface, const Face_matchings& m, const Param_system& system,
                             const std::vector<std::int64_t>& z, Seamless_map& map)
{
  const std::size_t F = surface.number_of_faces();
  map.corner_numerator.assign(3 * F, {0, 0});
  map.corner_uv.assign(3 * F, {0., 0.});
  const double unit = static_cast<double>(quantization_unit);
  for(std::size_t c = 0; c < 3 * F; ++c) {
    Lattice_point x{0, 0};
    for(std::uint32_t i = system.corner_offset[c]; i < system.corner_offset[c + 1]; ++i) {
      const Expression_term& t = system.terms[i];
      const Lattice_point y = mat_apply(t.matrix, {z[2 * t.block], z[2 * t.block + 1]});
      x = {x[0] + y[0], x[1] + y[1]};
    }
    map.corner_numerator[c] = x;
    const double a = static_cast<double>(x[0]) / unit, b = static_cast<double>(x[1]) / unit;
    map.corner_uv[c] =
        m.n == 6 ? std::array<double, 2>{a + 0.5 * b, 0.5 * std::sqrt(3.) * b} : std::array<double, 2>{a, b};
  }
  const Soup_connectivity& connectivity = surface.connectivity();
  map.transition.assign(surface.number_of_edges(), Grid_transition());
  std::int64_t error = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    Grid_transition& tr = map.transition[e];
    if(map.cut.is_cut[e]) {
      const std::uint32_t b = system.edge_branch[e];
      const Dihedral_element& g = system.branch_transition[b];
      const Lattice_point t{z[2 * (system.vertex_blocks + b)] / quantization_unit,
                            z[2 * (system.vertex_blocks + b) + 1] / quantization_unit};
      tr.linear = map.cut.transition[e];
      if(system.edge_parity[e]) {
        const Lattice_point back = mat_apply(lattice_matrix(inverse(g, m.n), m.n), t);
        tr.translation = {-back[0], -back[1]};
      } else {
        tr.translation = {t[0], t[1]};
      }
    }
    const Mat2i L = lattice_matrix(tr.linear, m.n);
    std::uint32_t side_from = connectivity.sides_begin(e)[0], side_to = connectivity.sides_begin(e)[1];
    if(side_from / 3 != m.edge_from[e])
      std::swap(side_from, side_to);
    for(std::uint32_t end = 0; end < 2; ++end) {
      const std::uint32_t v = end == 0 ? connectivity.side_tail(side_from) : connectivity.side_head(side_from);
      const std::uint32_t f = side_from / 3, g = side_to / 3;
      const auto& tf = surface.triangles()[f];
      const auto& tg = surface.triangles()[g];
      const std::uint32_t cf = 3 * f + static_cast<std::uint32_t>(tf[0] == v ? 0 : (tf[1] == v ? 1 : 2));
      const std::uint32_t cg = 3 * g + static_cast<std::uint32_t>(tg[0] == v ? 0 : (tg[1] == v ? 1 : 2));
      const Lattice_point image = mat_apply(L, map.corner_numerator[cf]);
      for(int d = 0; d < 2; ++d)
        error = std::max<std::int64_t>(
            error, std::abs(image[d] + tr.translation[d] * quantization_unit - map.corner_numerator[cg][d]));
    }
  }
  map.report.seamless_error = static_cast<double>(error) / unit;
}

// flips, degenerate triangles, exact area, distortion
void triangle_quality(const Surface& surface, const Param_charts& charts, Seamless_map& map)
{
  Param_report& r = map.report;
  r.flipped_triangles = r.degenerate_triangles = 0;
  const std::size_t F = surface.number_of_faces();
  mpz_class total = 0;
  std::vector<double> conformal(F, 1.), area(F, 0.);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto c = section_corners(map, f);
    const Int128 o = orient(map.corner_numerator[c[0]], map.corner_numerator[c[1]], map.corner_numerator[c[2]]);
    r.flipped_triangles += o < 0 ? 1 : 0;
    r.degenerate_triangles += o == 0 ? 1 : 0;
    total += to_mpz(o);
    // Jacobian of chart -> plane, in the section chart (y mirrored for a reversed face)
    const double flip = map.cut.section.is_reversed(f) ? -1. : 1.;
    double q[2][2], p[2][2];
    for(int k = 0; k < 2; ++k) {
      const auto& a = charts.corner(f, 0);
      const auto& b = charts.corner(f, k + 1);
      q[0][k] = b[0] - a[0];
      q[1][k] = flip * (b[1] - a[1]);
      const std::uint32_t c0 = 3 * f, ck = 3 * f + static_cast<std::uint32_t>(k + 1);
      p[0][k] = map.corner_uv[ck][0] - map.corner_uv[c0][0];
      p[1][k] = map.corner_uv[ck][1] - map.corner_uv[c0][1];
    }
    const double dq = q[0][0] * q[1][1] - q[0][1] * q[1][0];
    if(!(std::abs(dq) > 0.))
      continue;
    // J = P Q^-1
    const double qi[2][2] = {{q[1][1] / dq, -q[0][1] / dq}, {-q[1][0] / dq, q[0][0] / dq}};
    double j[2][2];
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b)
        j[a][b] = p[a][0] * qi[0][b] + p[a][1] * qi[1][b];
    const double frob = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
    const double det = std::abs(j[0][0] * j[1][1] - j[0][1] * j[1][0]);
    const double root = std::sqrt(std::max(0., frob * frob - 4. * det * det));
    const double s1 = std::sqrt(0.5 * (frob + root)), s2 = std::sqrt(std::max(0., 0.5 * (frob - root)));
    conformal[f] = s2 > 0. ? s1 / s2 : std::numeric_limits<double>::infinity();
    area[f] = s1 * s2;
  }
  // total / 2 in units of 2^-40
  const mpq_class exact(total, mpz_class(2) << (2 * Seamless_map::quantization_bits));
  mpq_class reduced = exact;
  reduced.canonicalize();
  r.uv_area = reduced.get_d();
  r.uv_area_exact = reduced.get_str();
  r.grid_cells =
      reduced.get_den() == 1 ? (map.n == 6 ? 2 * reduced.get_num().get_si() : reduced.get_num().get_si()) : -1;
  double mean = 0.;
  for(double a : area)
    mean += a;
  mean = F > 0 ? mean / static_cast<double>(F) : 0.;
  r.max_conformal_distortion = F > 0 ? *std::max_element(conformal.begin(), conformal.end()) : 0.;
  r.min_area_ratio = mean > 0. ? *std::min_element(area.begin(), area.end()) / mean : 0.;
  r.max_area_ratio = mean > 0. ? *std::max_element(area.begin(), area.end()) / mean : 0.;
}

// vertices whose uv angle sum (signed corner angles in the section orientation) is not 2π(1 − k/N):
// there the map folds or winds around the vertex more than once, even without flipped triangles
std::size_t winding_vertices(const Surface& surface, const Face_matchings& m, const Seamless_map& map)
{
  std::vector<double> sum(surface.number_of_vertices(), 0.);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto c = section_corners(map, f);
    for(int k = 0; k < 3; ++k) {
      const auto& p = map.corner_uv[c[k]];
      const auto& a = map.corner_uv[c[(k + 1) % 3]];
      const auto& b = map.corner_uv[c[(k + 2) % 3]];
      const double ax = a[0] - p[0], ay = a[1] - p[1], bx = b[0] - p[0], by = b[1] - p[1];
      sum[surface.corner_vertex(c[k])] += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
  }
  constexpr double two_pi = 6.283185307179586;
  std::size_t count = 0;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.number_of_fans(v) > 0)
      count += std::abs(sum[v] - two_pi * (1. - static_cast<double>(m.vertex_numerator[v]) / m.n)) > 1e-6 ? 1 : 0;
  return count;
}

} // namespace

void finish_exact_map(const Surface& surface, const Param_charts& charts, const Face_matchings& matchings,
                      const Param_system& system, const std::vector<std::int64_t>& z, Seamless_map& map)
{
  corners_and_transitions(surface, matchings, system, z, map);
  triangle_quality(surface, charts, map);
  map.report.grid_points = count_grid_points(surface, map);
  map.report.winding_vertices = winding_vertices(surface, matchings, map);
}

} // namespace internal
} // namespace ReSy
