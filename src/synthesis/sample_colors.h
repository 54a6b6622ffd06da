// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_SAMPLE_COLORS_H
#define RESY_SYNTHESIS_SAMPLE_COLORS_H

// Private to the synthesis layer (include as "synthesis/sample_colors.h"): one colour per sample of
// a rasterized picture from the surface point it shows, for textures and stripes.

#include <ReSy/render/render_surface.h>

#include "render/render_support.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// `color_of(face, barycentric)` at every covered sample of `renderer.frame()` (alpha 0 elsewhere),
/// in parallel over rows; `covered` receives the number of coloured samples
template <typename Color_of>
std::vector<Color_rgba8> sample_colors(const Surface_renderer& renderer, const Color_of& color_of, std::size_t& covered)
{
  const Surface_frame& frame = renderer.frame();
  std::vector<Color_rgba8> colors(frame.keys.size(), Color_rgba8{0, 0, 0, 0});
  std::atomic<std::size_t> count{0};
  parallel_chunks(static_cast<std::size_t>(frame.height()), render_thread_count(renderer.options().threads),
                  [&](std::size_t begin, std::size_t end) {
                    std::size_t local = 0;
                    for(std::size_t y = begin; y < end; ++y)
                      for(int x = 0; x < frame.width(); ++x) {
                        std::uint32_t f;
                        std::array<double, 3> l;
                        if(!renderer.surface_point_at(x + 0.5, static_cast<double>(y) + 0.5, f, l))
                          continue;
                        colors[frame.index(x, static_cast<int>(y))] = color_of(f, l);
                        ++local;
                      }
                    count += local;
                  });
  covered = count.load();
  return colors;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_SYNTHESIS_SAMPLE_COLORS_H
