// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/extract_grid_mesh.h>

#include "remesh/lattice_cells.h"
#include "remesh/map_validity.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ReSy {

namespace {

using namespace internal;

const double sqrt3 = std::sqrt(3.);

// the exact lattice numerators of a point of the plane, or false if it is not on the 2^-20 grid
bool lattice_numerators(int n, const std::array<double, 2>& uv, Lattice_point& x)
{
  const double unit = static_cast<double>(lattice_unit), limit = std::ldexp(1., 40);
  if(!std::isfinite(uv[0]) || !std::isfinite(uv[1]))
    return false;
  if(n == 4) {
    const double a = uv[0] * unit, b = uv[1] * unit;
    if(a != std::floor(a) || b != std::floor(b) || std::abs(a) > limit || std::abs(b) > limit)
      return false;
    x = {static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)};
    return true;
  }
  // (a + b/2, b √3/2): b from the second coordinate, then a; both rounded to the grid and checked
  const double b = std::round(uv[1] * 2. / sqrt3 * unit), a = std::round((uv[0] * unit - b / 2.));
  if(std::abs(a) > limit || std::abs(b) > limit)
    return false;
  const double x0 = (a + b / 2.) / unit, y0 = b * sqrt3 / 2. / unit;
  const double tolerance = 1e-9 * std::max({1., std::abs(uv[0]), std::abs(uv[1])});
  if(std::abs(x0 - uv[0]) > tolerance || std::abs(y0 - uv[1]) > tolerance)
    return false;
  x = {static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)};
  return true;
}

// the element of D_N ⋉ Z^2 of the given handedness that maps the edge's corner values in `f` to those
// in `g`; false if there is none
bool find_transition(int n, int l, const Lattice_point& f1, const Lattice_point& f2, const Lattice_point& g1,
                     const Lattice_point& g2, Grid_transition& out)
{
  for(int m = 0; m < n; ++m) {
    Grid_transition t;
    t.linear = {m, l};
    Lattice_map T = lattice_map(t, n);
    const Lattice_point image1 = T.linear_part(f1), image2 = T.linear_part(f2);
    const std::int64_t t0 = g1[0] - image1[0], t1 = g1[1] - image1[1];
    if(t0 % lattice_unit != 0 || t1 % lattice_unit != 0 || g2[0] - image2[0] != t0 || g2[1] - image2[1] != t1)
      continue;
    t.translation = {t0 / lattice_unit, t1 / lattice_unit};
    out = t;
    return true;
  }
  return false;
}

} // namespace

Error_code seamless_map_from_corners(const Surface& surface, int n, double scale, const Section& section,
                                     const std::vector<std::array<double, 2>>& corner_uv, Seamless_map& map,
                                     Error_detail* detail)
{
  map = Seamless_map();
  const std::size_t F = surface.number_of_faces();
  if(n != 4 && n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "maps are read back for N = 4 or N = 6, not N = " + std::to_string(n));
  if(corner_uv.size() != 3 * F || section.size() != F)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the corner values or the section do not fit the surface");
  if(const Error_code e = surface.check(Surface_requirements::manifold(), detail); e != Error_code::OK)
    return e;
  map.n = map.cut.n = n;
  map.scale = scale;
  map.cut.section = section;
  map.corner_uv = corner_uv;
  map.corner_numerator.resize(3 * F);
  std::size_t off_grid = 0;
  for(std::size_t c = 0; c < 3 * F; ++c)
    off_grid += !lattice_numerators(n, corner_uv[c], map.corner_numerator[c]);
  if(off_grid > 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::to_string(off_grid) +
                              " corner values are not exact multiples of 2^-20 in lattice coordinates");
  const Soup_connectivity& connectivity = surface.connectivity();
  map.transition.assign(connectivity.number_of_edges(), Grid_transition());
  std::size_t missing = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    const std::uint32_t a = connectivity.sides_begin(e)[0] / 3, b = connectivity.sides_begin(e)[1] / 3;
    const std::uint32_t f = a < b ? a : b, g = a < b ? b : a;
    const auto [v1, v2] = connectivity.edge_vertices(e);
    const int l = section.is_seam_edge(connectivity, e) ? 1 : 0;
    const auto& X = map.corner_numerator;
    if(!find_transition(n, l, X[corner_at(surface, f, v1)], X[corner_at(surface, f, v2)], X[corner_at(surface, g, v1)],
                        X[corner_at(surface, g, v2)], map.transition[e]))
      ++missing;
  }
  const Map_validity validity = check_map(surface, map);
  Param_report& r = map.report;
  r.n = n;
  r.scale = scale;
  r.faces = F;
  r.seam_edges = r.reflection_transitions = section.number_of_seam_edges(connectivity);
  r.flipped_triangles = validity.flipped;
  r.degenerate_triangles = validity.degenerate;
  long cells = -1, lattice_area = -1;
  r.uv_area_exact = expected_cells(4, validity.orientation_sum, lattice_area); // the lattice area, in lattice units
  r.uv_area = static_cast<double>(validity.orientation_sum) /
              (2. * static_cast<double>(lattice_unit) * static_cast<double>(lattice_unit));
  expected_cells(n, validity.orientation_sum, cells);
  r.grid_cells = cells;
  r.seamless_error = missing > 0 ? 1. : 0.;
  r.constraint_residual = missing > 0 ? 1 : 0;
  if(missing > 0)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        std::to_string(missing) +
            " edges have no exact transition between their two triangles' values: the map is not seamless");
  return Error_code::OK;
}

} // namespace ReSy
