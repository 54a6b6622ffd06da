// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_REMESH_LATTICE_CELLS_H
#define RESY_SRC_REMESH_LATTICE_CELLS_H

// Exact integer arithmetic on the cells of the integer grid (private to the remesh layer).
//
// Points of the parameter plane are lattice coordinates times 2^20 (`Seamless_map::corner_numerator`,
// |x| <= 2^40), so differences fit 42 bits, orientations 85 bits (__int128), and every decision below
// is exact. A grid cell is named by the sum of its corners in integer lattice coordinates, which is
// unique and which an affine lattice map carries along (`L s + corners · t`):
//   N = 4: the unit square [i, i+1] x [j, j+1], corner sum (4i + 2, 4j + 2);
//   N = 6: in the coordinates (a, b) of a + bω the unit square is cut by a + b = i + j + 1 into the
//          lower triangle (i,j),(i+1,j),(i,j+1), corner sum (3i+1, 3j+1), and the upper triangle
//          (i+1,j),(i+1,j+1),(i,j+1), corner sum (3i+2, 3j+2). Their sides lie on the three families
//          a, b, a + b ∈ Z (the triangle grid of Z[ω]); a + bω preserves orientation.
// Open cells are intersections of open slabs lo < φ(x) < hi of the lattice functionals φ = a, b
// (and a + b for N = 6).

#include <ReSy/param/seamless_map.h>

#include <array>
#include <cstdint>

namespace ReSy {
namespace internal {

__extension__ typedef __int128 Int128;

using Lattice_point = std::array<std::int64_t, 2>;
constexpr std::int64_t lattice_unit = std::int64_t(1) << Seamless_map::quantization_bits;

inline Int128 orient(const Lattice_point& p, const Lattice_point& q, const Lattice_point& r)
{
  return Int128(q[0] - p[0]) * Int128(r[1] - p[1]) - Int128(q[1] - p[1]) * Int128(r[0] - p[0]);
}

/// floor(p / q) for q > 0
inline std::int64_t floor_div(std::int64_t p, std::int64_t q) { return p >= 0 ? p / q : -((-p + q - 1) / q); }

inline Int128 abs128(Int128 x) { return x < 0 ? -x : x; }
inline Int128 gcd128(Int128 a, Int128 b)
{
  a = abs128(a);
  b = abs128(b);
  while(b != 0) {
    const Int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

/// the lattice functional `k` (0: a, 1: b, 2: a + b)
inline std::int64_t functional(int k, const Lattice_point& x) { return k == 0 ? x[0] : (k == 1 ? x[1] : x[0] + x[1]); }

/// the grid of N = 4 (squares) or N = 6 (triangles)
struct Grid_shape
{
  int n = 4;
  int corners() const { return n == 4 ? 4 : 3; }
  int functionals() const { return n == 4 ? 2 : 3; }
};

/// a grid cell named by the sum of its corners (integer lattice coordinates)
struct Cell
{
  std::int64_t s0 = 0, s1 = 0;
  friend bool operator==(const Cell& a, const Cell& b) { return a.s0 == b.s0 && a.s1 == b.s1; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// the cell with lower corner (i, j) (N = 6: `upper` picks the upper triangle)
inline Cell make_cell(const Grid_shape& g, std::int64_t i, std::int64_t j, bool upper)
{
  if(g.n == 4)
    return {4 * i + 2, 4 * j + 2};
  return upper ? Cell{3 * i + 2, 3 * j + 2} : Cell{3 * i + 1, 3 * j + 1};
}

/// true if `c` names a cell (its corner sum has the right residues)
inline bool is_cell(const Grid_shape& g, const Cell& c)
{
  const std::int64_t m = g.n == 4 ? 4 : 3;
  const std::int64_t r0 = c.s0 - m * floor_div(c.s0, m), r1 = c.s1 - m * floor_div(c.s1, m);
  return g.n == 4 ? (r0 == 2 && r1 == 2) : (r0 == r1 && r0 != 0);
}

/// the corners of `c` in integer lattice coordinates, counter-clockwise; returns their number
inline int cell_corners(const Grid_shape& g, const Cell& c, std::array<Lattice_point, 4>& out)
{
  if(g.n == 4) {
    const std::int64_t i = (c.s0 - 2) / 4, j = (c.s1 - 2) / 4;
    out = {{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
    return 4;
  }
  const bool upper = c.s0 - 3 * floor_div(c.s0, 3) == 2;
  const std::int64_t i = floor_div(c.s0, 3), j = floor_div(c.s1, 3);
  if(upper)
    out = {{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}, {0, 0}}};
  else
    out = {{{i, j}, {i + 1, j}, {i, j + 1}, {0, 0}}};
  return 3;
}

/// the open cell as slabs: `lo[k] < φ_k(x) < hi[k]` in integer lattice units, k < g.functionals()
inline void cell_slabs(const Grid_shape& g, const Cell& c, std::int64_t lo[3], std::int64_t hi[3])
{
  std::array<Lattice_point, 4> p;
  const int m = cell_corners(g, c, p);
  for(int k = 0; k < g.functionals(); ++k) {
    lo[k] = hi[k] = functional(k, p[0]);
    for(int i = 1; i < m; ++i) {
      const std::int64_t v = functional(k, p[i]);
      lo[k] = v < lo[k] ? v : lo[k];
      hi[k] = v > hi[k] ? v : hi[k];
    }
  }
}

/// An affine lattice map `x ↦ L x + t` (t in integer lattice units).
struct Lattice_map
{
  std::array<std::int64_t, 4> linear{{1, 0, 0, 1}};
  std::array<std::int64_t, 2> translation{{0, 0}};

  std::int64_t determinant() const { return linear[0] * linear[3] - linear[1] * linear[2]; }
  Lattice_point linear_part(const Lattice_point& x) const
  {
    return {linear[0] * x[0] + linear[1] * x[1], linear[2] * x[0] + linear[3] * x[1]};
  }
  /// on an integer lattice point
  Lattice_point apply(const Lattice_point& x) const
  {
    const Lattice_point y = linear_part(x);
    return {y[0] + translation[0], y[1] + translation[1]};
  }
  /// on a point in units of 2^-20
  Lattice_point apply_numerator(const Lattice_point& x) const
  {
    const Lattice_point y = linear_part(x);
    return {y[0] + translation[0] * lattice_unit, y[1] + translation[1] * lattice_unit};
  }
  /// on a cell (its corner sum)
  Cell apply(const Grid_shape& g, const Cell& c) const
  {
    const Lattice_point y = linear_part({c.s0, c.s1});
    return {y[0] + g.corners() * translation[0], y[1] + g.corners() * translation[1]};
  }
  /// the inverse (det L = ±1)
  Lattice_map inverse() const
  {
    const std::int64_t d = determinant();
    Lattice_map m;
    m.linear = {d * linear[3], -d * linear[1], -d * linear[2], d * linear[0]};
    const Lattice_point t = m.linear_part({translation[0], translation[1]});
    m.translation = {-t[0], -t[1]};
    return m;
  }
};

/// the map of a `Grid_transition`
inline Lattice_map lattice_map(const Grid_transition& t, int n)
{
  const std::array<int, 4> L = transition_matrix(t.linear, n);
  Lattice_map m;
  m.linear = {L[0], L[1], L[2], L[3]};
  m.translation = {t.translation[0], t.translation[1]};
  return m;
}

/// a fraction p/q with q > 0
struct Fraction
{
  std::int64_t p = 0, q = 1;
};
inline bool less(const Fraction& a, const Fraction& b) { return Int128(a.p) * b.q < Int128(b.p) * a.q; }

/*!
 * true if the open segment `a`–`b` (points in units of 2^-20) meets the open cell `c`: clips the
 * parameter interval (0, 1) by every slab, exactly.
 */
inline bool segment_meets_open_cell(const Grid_shape& g, const Cell& c, const Lattice_point& a, const Lattice_point& b)
{
  std::int64_t lo[3], hi[3];
  cell_slabs(g, c, lo, hi);
  Fraction t_lo{0, 1}, t_hi{1, 1};
  for(int k = 0; k < g.functionals(); ++k) {
    const std::int64_t alpha = functional(k, a), delta = functional(k, b) - alpha;
    for(int side = 0; side < 2; ++side) {
      // side 0: alpha + t delta > lo; side 1: alpha + t delta < hi; as s (alpha - level) + t s delta > 0
      const std::int64_t s = side == 0 ? 1 : -1;
      const std::int64_t d0 = s * (alpha - (side == 0 ? lo[k] : hi[k]) * lattice_unit), d1 = s * delta;
      if(d1 == 0) {
        if(d0 <= 0)
          return false;
        continue;
      }
      // d0 + t d1 > 0: t > -d0/d1 if d1 > 0, t < d0/(-d1) if d1 < 0
      if(d1 > 0) {
        const Fraction bound{-d0, d1};
        if(less(t_lo, bound))
          t_lo = bound;
      } else {
        const Fraction bound{d0, -d1};
        if(less(bound, t_hi))
          t_hi = bound;
      }
    }
  }
  return less(t_lo, t_hi);
}

/*!
 * true if the open cell `c` meets the open triangle `u` (counter-clockwise, points in units of
 * 2^-20): no separating line parallel to a side of either (the separating axis theorem for convex
 * polygons, with touching counted as separated).
 */
inline bool cell_meets_open_triangle(const Grid_shape& g, const Cell& c, const Lattice_point u[3])
{
  std::int64_t lo[3], hi[3];
  cell_slabs(g, c, lo, hi);
  for(int k = 0; k < g.functionals(); ++k) {
    std::int64_t tmin = functional(k, u[0]), tmax = tmin;
    for(int i = 1; i < 3; ++i) {
      const std::int64_t v = functional(k, u[i]);
      tmin = v < tmin ? v : tmin;
      tmax = v > tmax ? v : tmax;
    }
    if(tmax <= lo[k] * lattice_unit || tmin >= hi[k] * lattice_unit)
      return false;
  }
  std::array<Lattice_point, 4> p;
  const int m = cell_corners(g, c, p);
  for(int s = 0; s < 3; ++s) {
    bool outside = true;
    for(int i = 0; i < m && outside; ++i)
      outside = orient(u[s], u[(s + 1) % 3], {p[i][0] * lattice_unit, p[i][1] * lattice_unit}) <= 0;
    if(outside)
      return false;
  }
  return true;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_REMESH_LATTICE_CELLS_H
