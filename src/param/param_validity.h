// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_PARAM_PARAM_VALIDITY_H
#define RESY_SRC_PARAM_PARAM_VALIDITY_H

#include <ReSy/param/seamless_map.h>

#include "param/param_charts.h"
#include "param/param_system.h"

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// the scale of the quantization: `2^Seamless_map::quantization_bits`
constexpr std::int64_t quantization_unit = std::int64_t(1) << Seamless_map::quantization_bits;

/*!
 * fills `map.corner_numerator`, `corner_uv` and `transition` from the block values (`block_numerator`:
 * two per block, in units of 2^-20, integers times 2^20 for the integer blocks), then the exact
 * report entries: seamless error, flips, degenerate triangles, uv area, grid points, distortion.
 */
void finish_exact_map(const Surface& surface, const Param_charts& charts, const Face_matchings& matchings,
                      const Param_system& system, const std::vector<std::int64_t>& block_numerator, Seamless_map& map);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_PARAM_PARAM_VALIDITY_H
