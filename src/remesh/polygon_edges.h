// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_REMESH_POLYGON_EDGES_H
#define RESY_SRC_REMESH_POLYGON_EDGES_H

#include <ReSy/remesh/Polygon_soup.h>

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// an undirected edge of a polygon soup (consecutive cycle entries), smaller vertex first
struct Polygon_edge
{
  std::uint32_t a = 0, b = 0;
  std::uint32_t sides = 0;     ///< polygon sides on it
  bool seam_as_stored = false; ///< two sides traversing it in the same direction
};

/// the edges of `soup`, sorted by (a, b); sides with equal ends are skipped
/// \pre every index is below `soup.points.size()`
void polygon_edges(const Polygon_soup& soup, std::vector<Polygon_edge>& edges);

/// per point: the number of edges at it, and whether one of them is a boundary edge (one side)
void vertex_valences(const Polygon_soup& soup, const std::vector<Polygon_edge>& edges,
                     std::vector<std::uint32_t>& valence, std::vector<std::uint8_t>& on_boundary);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_REMESH_POLYGON_EDGES_H
