// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/grid_lines.h>
#include <ReSy/param/seamless_map.h>

#include "internal/geometry.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace ReSy {

namespace {

// floor(p / q) for q > 0
std::int64_t floor_div(std::int64_t p, std::int64_t q) { return p >= 0 ? p / q : -((-p + q - 1) / q); }

} // namespace

Error_code compute_grid_lines(const Surface& surface, const Corner_geometry& geometry, const Seamless_map& map,
                              std::vector<Grid_line_segment>& segments, Error_detail* detail)
{
  segments.clear();
  const std::size_t F = surface.number_of_faces();
  if(map.corner_numerator.size() != 3 * F || geometry.corners.size() != F)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map or the geometry does not fit the surface");
  const std::int64_t unit = std::int64_t(1) << Seamless_map::quantization_bits;
  const int families = map.n == 6 ? 3 : 2;
  for(std::uint32_t f = 0; f < F; ++f)
    for(int family = 0; family < families; ++family) {
      std::int64_t phi[3];
      for(int k = 0; k < 3; ++k) {
        const auto& x = map.corner_numerator[3 * f + k];
        phi[k] = family == 0 ? x[0] : (family == 1 ? x[1] : x[0] + x[1]);
      }
      const std::int64_t lo = std::min({phi[0], phi[1], phi[2]}), hi = std::max({phi[0], phi[1], phi[2]});
      for(std::int64_t i = floor_div(lo + unit - 1, unit); i * unit <= hi; ++i) {
        const std::int64_t level = i * unit;
        Point_3d ends[3];
        int count = 0;
        for(int k = 0; k < 3 && count < 3; ++k) {
          const int l = (k + 1) % 3;
          const std::int64_t a = phi[k], b = phi[l];
          // the crossing on side k -> l, each vertex counted on the side leaving it
          if(a == level) {
            ends[count++] = geometry.corners[f][k];
          } else if((a < level && level < b) || (b < level && level < a)) {
            const double t = static_cast<double>(level - a) / static_cast<double>(b - a);
            ends[count++] = internal::lerp(geometry.corners[f][k], geometry.corners[f][l], t);
          }
        }
        if(count != 2)
          continue; // a single vertex touched, or the whole triangle on the line (degenerate)
        // a line along a side: reported by the triangle of smaller index only
        int on_level = -1, vertices_on_level = 0;
        for(int k = 0; k < 3; ++k)
          if(phi[k] == level) {
            ++vertices_on_level;
            if(phi[(k + 1) % 3] == level)
              on_level = k;
          }
        if(vertices_on_level == 2 && on_level >= 0) {
          const std::uint32_t other =
              surface.connectivity().opposite_side(3 * f + static_cast<std::uint32_t>(on_level));
          if(other != Soup_connectivity::invalid && other / 3 < f)
            continue;
        }
        Grid_line_segment s;
        s.face = f;
        s.family = family;
        s.value = static_cast<long>(i);
        s.a = ends[0];
        s.b = ends[1];
        segments.push_back(s);
      }
    }
  return Error_code::OK;
}

Error_code write_param_obj(const std::string& path, const Surface& surface, const Seamless_map& map,
                           Error_detail* detail)
{
  const std::size_t F = surface.number_of_faces();
  if(map.corner_uv.size() != 3 * F || map.cut.section.size() != F)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the map does not fit the surface");
  const std::string temporary = path + ".resy-tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out)
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot open " + temporary + " for writing");
    out << std::setprecision(17);
    out << "# resy param: seamless integer-grid map, N = " << map.n << ", scale " << map.scale << "\n";
    out << "# one vt per corner (3f+k); uv is positive in the section orientation; section bits (1 = reversed):\n";
    for(std::size_t start = 0; start < F; start += 64) {
      out << "# section ";
      for(std::size_t f = start; f < std::min(F, start + 64); ++f)
        out << (map.cut.section.is_reversed(static_cast<std::uint32_t>(f)) ? '1' : '0');
      out << "\n";
    }
    for(const auto& p : surface.points())
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    for(const auto& uv : map.corner_uv)
      out << "vt " << uv[0] << ' ' << uv[1] << "\n";
    for(std::size_t f = 0; f < F; ++f) {
      const auto& t = surface.triangles()[f];
      out << "f";
      for(int k = 0; k < 3; ++k)
        out << ' ' << t[k] + 1 << '/' << 3 * f + k + 1;
      out << "\n";
    }
    out.flush();
    if(!out)
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "writing " + temporary + " failed");
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

} // namespace ReSy
