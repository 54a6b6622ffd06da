// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_COVER_LAYOUT_SUPPORT_H
#define RESY_SRC_COVER_LAYOUT_SUPPORT_H

// Private to the cover layer: what the layouts share (where the layers go, the swept cylinders,
// the final check against the cover).

#include <ReSy/cover/cover_layout.h>

#include "internal/geometry.h"

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// Where layer i goes: `i · spacing` along `stack`; pieces beside the stack go `side` along `across`.
struct Layout_frame
{
  Vec3 stack{0., 0., 1.}, across{1., 0., 0.};
  double spacing = 1., side = 1.;
  Vec3 layer_offset(double layer) const { return scale(stack, layer * spacing); }
};

Layout_frame layout_frame(const Surface& base, const Cover_layout_options& options);

/// appends a face to the layout with its bookkeeping
void add_layout_face(Cover_layout& layout, const Triangle_indices& t, Cover_piece_kind piece, int layer,
                     std::uint32_t part, std::uint32_t cover_face);

/*!
 * appends a cylinder between two rings of layout vertices (`from[k]` is joined to `to[k]`, cyclic in
 * k) with `segments - 1` rings of new vertices in between; `position(k, t)` gives the point of
 * column k at t in (0, 1). Where `open_after[k]` is set, no face joins columns k and k+1 (the
 * cylinder is cut open there into strips). Returns the number of faces added.
 */
template <typename Position>
std::size_t add_cylinder(Cover_layout& layout, const std::vector<std::uint32_t>& from,
                         const std::vector<std::uint32_t>& to, int segments, Cover_piece_kind piece, std::uint32_t part,
                         const Position& position,
                         const std::vector<std::uint8_t>& open_after = std::vector<std::uint8_t>())
{
  const std::size_t m = from.size();
  std::vector<std::uint32_t> previous = from, current(m);
  std::size_t faces = 0;
  for(int s = 1; s <= segments; ++s) {
    if(s == segments)
      current = to;
    else
      for(std::size_t k = 0; k < m; ++k) {
        current[k] = static_cast<std::uint32_t>(layout.soup.points.size());
        layout.soup.points.push_back(position(k, double(s) / segments));
      }
    for(std::size_t k = 0; k < m; ++k) {
      if(!open_after.empty() && open_after[k])
        continue;
      const std::size_t l = (k + 1) % m;
      add_layout_face(layout, {previous[k], previous[l], current[l]}, piece, -1, part, Cover_layout::invalid);
      add_layout_face(layout, {previous[k], current[l], current[k]}, piece, -1, part, Cover_layout::invalid);
      faces += 2;
    }
    previous = current;
  }
  return faces;
}

/// the topology report of the layout, `matches_cover`, the self-intersections; the error when the
/// topology differs from the cover's
Error_code finish_layout(const Branched_cover& cover, const Cover_layout_options& options, Cover_layout& layout,
                         Error_detail* detail);

/// PAIRWISE (cover_tubes.cpp)
Error_code pairwise_layout(const Branched_cover& cover, const Cover_cut_graph& cut, const Cover_layout_options& options,
                           Cover_layout& layout, Error_detail* detail);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_COVER_LAYOUT_SUPPORT_H
