// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Point welding: exact merging by sorting, then tolerance merging on a grid with exact distance
// tests. The only translation unit of the repair layer that includes a CGAL kernel.
#include "repair/repair_steps.h"

#include "internal/Union_find.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace ReSy {
namespace internal {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

using Cell_key = std::array<std::int32_t, 3>;

struct Cell
{
  Cell_key key;
  std::uint32_t begin, end; // range in the cell-sorted point list
};

std::uint64_t row_key(std::int64_t x, std::int64_t y)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

} // namespace

namespace {

/// unites exactly equal points (one sort: a million copies of one point stay linear) and returns
/// the smallest index of every distinct position; sorting copies rather than indices keeps the
/// comparisons in cache (3x faster on 3M shuffled points)
std::vector<std::uint32_t> merge_equal_points(const std::vector<Point_3d>& points, Union_find& classes)
{
  const std::size_t n = points.size();
  std::vector<std::pair<Point_3d, std::uint32_t>> sorted(n);
  for(std::uint32_t p = 0; p < n; ++p)
    sorted[p] = {points[p], p};
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> unique_points;
  for(std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while(j < n && sorted[j].first == sorted[i].first) {
      classes.unite(sorted[i].second, sorted[j].second);
      ++j;
    }
    unique_points.push_back(sorted[i].second);
    i = j;
  }
  return unique_points;
}

/// The points binned into cubic cells of about half the weld distance, cells sorted by (x, y, z),
/// and the (x, y) rows of cells as contiguous ranges.
struct Weld_grid
{
  std::vector<std::pair<Cell_key, std::uint32_t>> keyed; // (cell, point), sorted
  std::vector<Cell> cells;
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> rows;
  bool cell_is_close = false; // a cell's diagonal is shorter than the distance
  std::int64_t reach = 2;     // close points lie at most this many cells apart per axis

  Weld_grid(const std::vector<Point_3d>& points, const std::vector<std::uint32_t>& unique_points, double distance)
  {
    std::array<double, 3> lo{points[unique_points[0]]}, hi = lo;
    for(std::uint32_t p : unique_points)
      for(int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], points[p][i]);
        hi[i] = std::max(hi[i], points[p][i]);
      }
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    // Cells of about half the distance: a cell's diagonal (0.87 x distance) is then shorter than the
    // distance, so points sharing a cell merge without a test, and close points lie at most 2 cells
    // apart per axis. The 1 + 1e-6 factor covers the rounding of the cell coordinates (at most 2^30
    // cells per axis keep that rounding below 1e-6 of a cell).
    const double max_cells = 1073741824.; // 2^30
    double cell = distance * (1. + 1e-6) / 2.;
    cell = std::max(cell, extent / max_cells);
    cell_is_close = cell * 1.7320508075688774 * (1. + 1e-9) < distance;
    reach = cell >= distance * (1. + 1e-6) ? 1 : 2;
    keyed.reserve(unique_points.size());
    for(std::uint32_t p : unique_points) {
      Cell_key key;
      for(int i = 0; i < 3; ++i)
        key[i] = static_cast<std::int32_t>(std::min(std::floor((points[p][i] - lo[i]) / cell), max_cells + 1.));
      keyed.emplace_back(key, p);
    }
    std::sort(keyed.begin(), keyed.end());
    for(std::uint32_t i = 0; i < keyed.size();) {
      std::uint32_t j = i + 1;
      while(j < keyed.size() && keyed[j].first == keyed[i].first)
        ++j;
      cells.push_back({keyed[i].first, i, j});
      i = j;
    }
    rows.reserve(cells.size());
    for(std::uint32_t c = 0; c < cells.size(); ++c) {
      auto [it, inserted] = rows.emplace(row_key(cells[c].key[0], cells[c].key[1]), std::make_pair(c, c + 1));
      if(!inserted)
        it->second.second = c + 1;
    }
  }
  std::uint32_t point_at(std::uint32_t i) const { return keyed[i].second; }
};

/// unites the points within `distance` (exact comparison of squared distances), cell by cell
void merge_close_points(const std::vector<Point_3d>& points, const Weld_grid& grid, double distance,
                        Union_find& classes)
{
  const Kernel::FT squared_distance = distance * distance;
  auto close = [&](std::uint32_t a, std::uint32_t b) {
    const Kernel::Point_3 p(points[a][0], points[a][1], points[a][2]), q(points[b][0], points[b][1], points[b][2]);
    return CGAL::compare_squared_distance(p, q, squared_distance) != CGAL::LARGER;
  };
  // Merges cells c and d (d may be c): with cells that are single classes one close pair suffices.
  auto merge_cells = [&](const Cell& c, const Cell& d, bool same) {
    for(std::uint32_t i = c.begin; i < c.end; ++i)
      for(std::uint32_t j = same ? i + 1 : d.begin; j < d.end; ++j) {
        const std::uint32_t a = grid.point_at(i), b = grid.point_at(j);
        if(classes.find(a) == classes.find(b))
          continue;
        if(close(a, b)) {
          classes.unite(a, b);
          if(grid.cell_is_close)
            return;
        }
      }
  };
  for(const Cell& c : grid.cells) {
    if(grid.cell_is_close)
      for(std::uint32_t i = c.begin + 1; i < c.end; ++i)
        classes.unite(grid.point_at(c.begin), grid.point_at(i));
    else
      merge_cells(c, c, true);
  }
  const std::int64_t reach = grid.reach;
  for(const Cell& c : grid.cells)
    for(std::int64_t dx = 0; dx <= reach; ++dx)
      for(std::int64_t dy = -reach; dy <= reach; ++dy) {
        if(dx == 0 && dy < 0)
          continue; // each pair of cells once: the half-neighbourhood
        const auto row = grid.rows.find(row_key(c.key[0] + dx, c.key[1] + dy));
        if(row == grid.rows.end())
          continue;
        const std::int64_t z_from = dx == 0 && dy == 0 ? c.key[2] + 1 : c.key[2] - reach;
        const auto row_begin = grid.cells.begin() + row->second.first,
                   row_end = grid.cells.begin() + row->second.second;
        auto first =
            std::lower_bound(row_begin, row_end, z_from, [](const Cell& x, std::int64_t z) { return x.key[2] < z; });
        for(auto d = first; d != row_end && d->key[2] <= c.key[2] + reach; ++d) {
          if(grid.cell_is_close && classes.find(grid.point_at(c.begin)) == classes.find(grid.point_at(d->begin)))
            continue;
          merge_cells(c, *d, false);
        }
      }
}

} // namespace

double weld_points(const std::vector<Point_3d>& points, double distance, std::vector<std::uint32_t>& point_class,
                   std::vector<std::uint32_t>& representative)
{
  const std::size_t n = points.size();
  Union_find classes(n);
  const std::vector<std::uint32_t> unique_points = merge_equal_points(points, classes);
  if(distance > 0. && unique_points.size() > 1)
    merge_close_points(points, Weld_grid(points, unique_points, distance), distance, classes);

  const std::size_t k = classes.compact(point_class);
  representative.assign(k, ~0u);
  for(std::uint32_t p = 0; p < n; ++p)
    if(representative[point_class[p]] == ~0u)
      representative[point_class[p]] = p;
  double max_distance = 0.;
  for(std::uint32_t p = 0; p < n; ++p) {
    const Point_3d& a = points[p];
    const Point_3d& b = points[representative[point_class[p]]];
    max_distance = std::max(max_distance, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                                    (a[2] - b[2]) * (a[2] - b[2])));
  }
  return max_distance;
}

} // namespace internal
} // namespace ReSy
