// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_IMAGE_H
#define RESY_RENDER_IMAGE_H

#include <ReSy/Error_code.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// an 8-bit RGBA colour (alpha 255 = opaque)
using Color_rgba8 = std::array<std::uint8_t, 4>;

/*!
 * \ingroup PkgReSyClasses
 * A raster image, 8-bit RGBA, rows stored top to bottom, four bytes per pixel.
 */
struct Image
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels; ///< `4 * width * height` bytes, row-major, top row first

  Image() = default;
  Image(int w, int h, const Color_rgba8& fill = {255, 255, 255, 255})
    : width(w)
    , height(h)
    , pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4)
  {
    for(std::size_t i = 0; i < pixels.size(); i += 4)
      for(int c = 0; c < 4; ++c)
        pixels[i + c] = fill[c];
  }

  bool empty() const { return width <= 0 || height <= 0; }
  /// the colour at column `x`, row `y` (0,0 = top left)
  Color_rgba8 at(int x, int y) const
  {
    const std::uint8_t* p = pixels.data() + 4 * (static_cast<std::size_t>(y) * width + x);
    return {p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, const Color_rgba8& c)
  {
    std::uint8_t* p = pixels.data() + 4 * (static_cast<std::size_t>(y) * width + x);
    for(int k = 0; k < 4; ++k)
      p[k] = c[k];
  }
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `image` to `path` as an 8-bit PNG, RGB when every pixel is opaque and RGBA otherwise
 * (libpng, no time stamp, so the same image gives the same bytes; without libpng a minimal
 * uncompressed RGBA encoder).
 * \returns `Error_code::OK`, `ERROR_INVALID_ARGUMENT` for an empty image or a pixel buffer of the
 * wrong size, or `ERROR_CANNOT_WRITE_FILE` (a partly written file is removed)
 */
Error_code write_png(const std::string& path, const Image& image);

/*!
 * \ingroup PkgReSyFunctions
 * reads an 8-bit (or 16-bit, reduced) PNG of any colour type into RGBA; used by tests and tools
 * to inspect written pictures.
 * \returns `Error_code::OK`, `ERROR_CANNOT_OPEN_FILE` or `ERROR_MALFORMED_FILE`
 */
Error_code read_png(const std::string& path, Image& image);

} // namespace ReSy

#endif // RESY_RENDER_IMAGE_H
