// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_DESIGN_LOOP_ANALYSIS_H
#define RESY_SRC_DESIGN_LOOP_ANALYSIS_H

// Private to the design layer: a checked loop's lift to the orientation double cover, the two arcs
// of triangles at each of its vertices, and the components left by cutting along it.

#include <ReSy/design/Edge_loop.h>
#include <ReSy/surface/Surface.h>

#include "design/design_graph.h"

#include <cstdint>
#include <vector>

namespace ReSy {
namespace design_internal {

struct Loop_analysis
{
  std::size_t m = 0; ///< loop vertices
  bool two_sided = false;
  bool separating = false;
  /// cover halfedges of the lift, from the lift of vertex 0 in copy 0 of its first face: m of them
  /// for a two-sided loop, 2m for a one-sided one
  std::vector<std::uint32_t> lift;
  /// per loop vertex i: the base faces left and right of the lift at its i-th vertex (i < m)
  std::vector<std::vector<std::uint32_t>> left, right;
  /// per face: 0 side a, 1 side b, 2 neither (see `Loop_cut::face_side`)
  std::vector<std::uint8_t> face_side;
  /// true when side a is the side left of the lift (two-sided loops)
  bool a_is_left = true;
  std::size_t side_faces[2] = {0, 0};
};

/// analyses a loop that `check_loop()` accepted
void analyze_loop(const Surface& surface, const Edge_loop& loop, Loop_analysis& analysis);

/// V - E + F of the faces marked in `faces` (edges and vertices they use)
long euler_characteristic_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces);

} // namespace design_internal
} // namespace ReSy

#endif // RESY_SRC_DESIGN_LOOP_ANALYSIS_H
