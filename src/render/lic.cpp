// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Image-space line integral convolution of a direction field (`compute_lic()` of field_drawing.h).
#include <ReSy/render/field_drawing.h>

#include "field/face_charts.h"
#include "render/render_support.h"

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {

using internal::add;
using internal::footprint;
using internal::unit;

std::uint32_t hash3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed)
{
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull ^
                    static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4full ^
                    static_cast<std::uint64_t>(z) * 0x165667b19e3779f9ull ^ (static_cast<std::uint64_t>(seed) << 17);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

/// Per output pixel (the centre sample of each): surface noise, depth, and the unit screen
/// tangents of the F line families (zero where a family has no screen direction).
struct Screen_field
{
  int width = 0, height = 0, families = 1;
  std::vector<float> noise, vx, vy, depth;
  std::vector<std::uint8_t> valid;
};

Screen_field sample_screen_field(const Surface_renderer& renderer, const Tangent_directions& field,
                                 const Lic_options& options, int workers)
{
  const Surface_frame& frame = renderer.frame();
  const Camera& camera = frame.camera;
  const int s = renderer.supersampling();
  Screen_field out;
  out.width = frame.width() / s;
  out.height = frame.height() / s;
  out.families = std::max(1, line_families(field.symmetry()));
  const int W = out.width, F = out.families;
  const std::size_t n = static_cast<std::size_t>(W) * out.height;
  out.noise.assign(n, 0.5f);
  out.vx.assign(n * F, 0.f);
  out.vy.assign(n * F, 0.f);
  out.depth.assign(n, 0.f);
  out.valid.assign(n, 0);
  // Noise cells of about `noise_scale` output pixels at the depth of the picture's centre.
  const Point_3d centre_in_units = add(camera.eye, internal::scale(camera.forward, 4. * renderer.bounding_radius()));
  const Point_3d centre{camera.to_world_length(centre_in_units[0]), camera.to_world_length(centre_in_units[1]),
                        camera.to_world_length(centre_in_units[2])};
  const double cell = options.noise_scale * footprint(camera, s, centre);
  const Triangle_soup& soup = renderer.surface().soup();
  internal::parallel_chunks(
      static_cast<std::size_t>(out.height), workers, [&](std::size_t row_begin, std::size_t row_end) {
        std::vector<Point_3d> dirs;
        for(std::size_t j = row_begin; j < row_end; ++j)
          for(int i = 0; i < W; ++i) {
            const std::size_t k = static_cast<std::size_t>(j) * W + i;
            Surface_point p;
            if(!renderer.surface_point_at(i * s + s / 2 + 0.5, static_cast<double>(j * s + s / 2) + 0.5, p.face,
                                          p.barycentric))
              continue;
            const Point_3d q = internal::point_on(soup, p.face, p.barycentric);
            out.depth[k] = static_cast<float>(frame.depth(frame.index(i * s + s / 2, static_cast<int>(j) * s + s / 2)));
            out.noise[k] = static_cast<float>(hash3(static_cast<std::int64_t>(std::floor(q[0] / cell)),
                                                    static_cast<std::int64_t>(std::floor(q[1] / cell)),
                                                    static_cast<std::int64_t>(std::floor(q[2] / cell)), options.seed) /
                                              4294967296.0);
            if(!field.directions(p.face, p.barycentric, dirs) || static_cast<int>(dirs.size()) < F)
              continue;
            const Camera::Projection q0 = camera.project(q);
            const double h = footprint(camera, s, q);
            bool any = false;
            for(int f = 0; f < F; ++f) {
              const Camera::Projection q1 = camera.project(add(q, internal::scale(unit(dirs[f]), h)));
              const double dx = q1.x - q0.x, dy = q1.y - q0.y, l = std::hypot(dx, dy);
              if(l > 1e-6) {
                out.vx[k * F + f] = static_cast<float>(dx / l);
                out.vy[k * F + f] = static_cast<float>(dy / l);
                any = true;
              }
            }
            out.valid[k] = any ? 1 : 0;
          }
      });
  return out;
}

/// the normalized mean of the noise along the screen streamline of family `f` through pixel
/// (i, j), `steps` pixels each way (0 for a family without direction there)
double convolve(const Screen_field& field, int i, int j, int f, int steps, double jump)
{
  const int W = field.width, H = field.height, F = field.families;
  const std::size_t k0 = static_cast<std::size_t>(j) * W + i;
  if(field.vx[k0 * F + f] == 0.f && field.vy[k0 * F + f] == 0.f)
    return 0.;
  double sum = field.noise[k0];
  int count = 1;
  for(const double sign : {1., -1.}) {
    double x = i + 0.5, y = static_cast<double>(j) + 0.5;
    double dx = sign * field.vx[k0 * F + f], dy = sign * field.vy[k0 * F + f];
    double d = field.depth[k0];
    for(int step = 0; step < steps; ++step) {
      x += dx;
      y += dy;
      if(!(x >= 0. && y >= 0. && x < W && y < H))
        break;
      const std::size_t k = static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x);
      if(!field.valid[k] || std::abs(field.depth[k] - d) > jump)
        break; // a silhouette, the background or a point without direction
      // The line through this pixel closest to the way we came (either sign): no combing.
      double best = 0., bx = 0., by = 0.;
      for(int g = 0; g < F; ++g) {
        const double a = field.vx[k * F + g] * dx + field.vy[k * F + g] * dy;
        if(std::abs(a) > std::abs(best)) {
          best = a;
          bx = field.vx[k * F + g];
          by = field.vy[k * F + g];
        }
      }
      if(std::abs(best) < 0.5)
        break;
      dx = best > 0. ? bx : -bx;
      dy = best > 0. ? by : -by;
      d = field.depth[k];
      sum += field.noise[k];
      ++count;
    }
  }
  // Normalized: the mean of `count` uniform values has standard deviation 0.2887 / sqrt(count).
  return (sum / count - 0.5) * std::sqrt(static_cast<double>(count)) / 0.28867513;
}

} // namespace

Error_code compute_lic(const Surface_renderer& renderer, const Tangent_directions& field, const Lic_options& options,
                       std::vector<float>& intensity)
{
  const Surface_frame& frame = renderer.frame();
  if(frame.keys.empty() || field.symmetry() < 1 || !(options.kernel_length >= 1. && options.kernel_length <= 200.) ||
     !(options.noise_scale >= 0.25 && options.noise_scale <= 20.) ||
     !(options.contrast >= 0. && options.contrast <= 1.))
    return Error_code::ERROR_INVALID_ARGUMENT;
  // The convolution runs on output pixels (the centre sample of each), one pixel per step; the
  // samples of a pixel share its value. The noise has pixel scale, so finer steps add nothing.
  const int workers = internal::render_thread_count(renderer.options().threads);
  const Screen_field screen = sample_screen_field(renderer, field, options, workers);
  const int s = renderer.supersampling(), W = screen.width, H = screen.height, F = screen.families;
  std::vector<float> pixel_intensity(static_cast<std::size_t>(W) * H, 1.f);
  const int steps = static_cast<int>(std::lround(options.kernel_length));
  const double jump = 0.02 * renderer.bounding_radius();
  internal::parallel_chunks(static_cast<std::size_t>(H), workers, [&](std::size_t row_begin, std::size_t row_end) {
    for(std::size_t j = row_begin; j < row_end; ++j)
      for(int i = 0; i < W; ++i) {
        const std::size_t k0 = static_cast<std::size_t>(j) * W + i;
        if(!screen.valid[k0])
          continue;
        double blend = 0.;
        for(int f = 0; f < F; ++f)
          blend += convolve(screen, i, static_cast<int>(j), f, steps, jump);
        const double v = blend / std::sqrt(static_cast<double>(F)); // the contrast fix of the blend
        pixel_intensity[k0] = static_cast<float>(1. + options.contrast * std::clamp(v / 2.5, -1., 1.));
      }
  });
  intensity.assign(frame.keys.size(), 1.f);
  for(int y = 0; y < frame.height(); ++y)
    for(int x = 0; x < frame.width(); ++x)
      if(x / s < W && y / s < H)
        intensity[frame.index(x, y)] = pixel_intensity[static_cast<std::size_t>(y / s) * W + x / s];
  return Error_code::OK;
}

} // namespace ReSy
