// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_REMESH_MAP_VALIDITY_H
#define RESY_SRC_REMESH_MAP_VALIDITY_H

#include <ReSy/param/seamless_map.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "remesh/lattice_cells.h"

#include <array>
#include <cstdint>
#include <string>

namespace ReSy {
namespace internal {

/// the corners of `f` in the section order (0, 1, 2, or 0, 2, 1 for a reversed face)
inline std::array<std::uint32_t, 3> section_corners(const Section& section, std::uint32_t f)
{
  return section.is_reversed(f) ? std::array<std::uint32_t, 3>{3 * f, 3 * f + 2, 3 * f + 1}
                                : std::array<std::uint32_t, 3>{3 * f, 3 * f + 1, 3 * f + 2};
}

/// the corner of face `f` at vertex `v` (3f+k), or `Surface::invalid`
inline std::uint32_t corner_at(const Surface& surface, std::uint32_t f, std::uint32_t v)
{
  const auto& t = surface.triangles()[f];
  for(std::uint32_t k = 0; k < 3; ++k)
    if(t[k] == v)
      return 3 * f + k;
  return Surface::invalid;
}

/// What `check_map()` found, exactly.
struct Map_validity
{
  std::size_t flipped = 0;            ///< uv triangles of negative orientation in the section order
  std::size_t degenerate = 0;         ///< of zero orientation
  std::size_t inexact_edges = 0;      ///< interior edges where the transition does not map the corner values
  std::size_t wrong_handedness = 0;   ///< interior edges with det L = −1 off the section's seam or +1 on it
  std::size_t unaligned_boundary = 0; ///< boundary edges that lie on no grid line
  std::size_t boundary_edges = 0;
  Int128 orientation_sum = 0; ///< Σ orient (twice the uv area in units of 2^-40)
};

/// the exact checks of a map before extraction (sizes must fit: see `map_fits()`)
Map_validity check_map(const Surface& surface, const Seamless_map& map);

/// true if the map's arrays fit the surface
bool map_fits(const Surface& surface, const Seamless_map& map);

/// the transition of edge `e` read from face `f` towards the other face
Lattice_map transition_from(const Surface& surface, const Seamless_map& map, std::uint32_t e, std::uint32_t f);

/// the cells the uv area promises (N = 4: Σ orient / 2^41; N = 6: Σ orient / 2^40) as "p" or "p/q";
/// `cells` is set to p when q = 1, else −1
std::string expected_cells(int n, Int128 orientation_sum, long& cells);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_REMESH_MAP_VALIDITY_H
