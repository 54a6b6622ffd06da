// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Render benchmark: a figure-8 Klein bottle with about 1,000,000 triangles at 1024 x 1024, seams
// drawn, timed stage by stage, with the peak resident memory; then evenly spaced streamlines of an
// analytic cross field (the x axis projected into each triangle and its quarter turns), which
// times the surface tracer.
//   bench_render [resolution=500] [size=1024] [threads=0] [supersampling=2] [out.png]
#include <ReSy/render/field_drawing.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/shapes/generate_shape.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double peak_megabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.;
}

/// the x axis projected into each triangle's plane, and its quarter turns (N = 4)
class Projected_axis : public ReSy::Tangent_directions
{
public:
  explicit Projected_axis(const ReSy::Surface& surface)
    : m_surface(&surface)
  {}
  int symmetry() const override { return 4; }
  bool directions(std::uint32_t face, const std::array<double, 3>&, std::vector<ReSy::Point_3d>& out) const override
  {
    const auto& t = m_surface->triangles()[face];
    const auto& p = m_surface->points();
    const ReSy::Point_3d u{p[t[1]][0] - p[t[0]][0], p[t[1]][1] - p[t[0]][1], p[t[1]][2] - p[t[0]][2]};
    const ReSy::Point_3d w{p[t[2]][0] - p[t[0]][0], p[t[2]][1] - p[t[0]][1], p[t[2]][2] - p[t[0]][2]};
    ReSy::Point_3d n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(!(length > 0.))
      return false;
    for(double& x : n)
      x /= length;
    ReSy::Point_3d d{1. - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if(!(l > 0.1))
      return false;
    for(double& x : d)
      x /= l;
    const ReSy::Point_3d e{n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2], n[0] * d[1] - n[1] * d[0]};
    out = {d, e, {-d[0], -d[1], -d[2]}, {-e[0], -e[1], -e[2]}};
    return true;
  }

private:
  const ReSy::Surface* m_surface;
};

} // namespace

int main(int argc, char** argv)
{
  const int resolution = argc > 1 ? std::atoi(argv[1]) : 500;
  const int size = argc > 2 ? std::atoi(argv[2]) : 1024;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const int supersampling = argc > 4 ? std::atoi(argv[4]) : 2;
  const std::string out = argc > 5 ? argv[5] : "";

  auto t = std::chrono::steady_clock::now();
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options shape;
  shape.resolution = resolution;
  if(ReSy::generate_shape("klein-figure8", soup, info, shape) != ReSy::Error_code::OK)
    return 1;
  std::printf("mesh: klein-figure8, %zu triangles, %zu points (generated in %.3f s, peak %.0f MB)\n",
              soup.triangles.size(), soup.points.size(), seconds_since(t), peak_megabytes());

  const auto total = std::chrono::steady_clock::now();
  t = std::chrono::steady_clock::now();
  std::shared_ptr<const ReSy::Surface> surface;
  if(ReSy::make_surface(soup, surface) != ReSy::Error_code::OK)
    return 1;
  std::printf("connectivity      %7.3f s\n", seconds_since(t));
  t = std::chrono::steady_clock::now();
  const ReSy::Section section = ReSy::display_section(*surface);
  std::printf("display section   %7.3f s\n", seconds_since(t));

  ReSy::Render_options options;
  options.width = options.height = size;
  options.draw_seams = true;
  options.threads = threads;
  options.supersampling = supersampling;
  ReSy::Surface_renderer renderer(*surface, section, options);
  t = std::chrono::steady_clock::now();
  if(renderer.rasterize() != ReSy::Error_code::OK)
    return 1;
  std::printf("rasterize         %7.3f s\n", seconds_since(t));
  t = std::chrono::steady_clock::now();
  ReSy::Image image;
  ReSy::Render_report report;
  if(renderer.finish(image, &report) != ReSy::Error_code::OK)
    return 1;
  std::printf("shade+lines+down  %7.3f s\n", seconds_since(t));
  double png = 0.;
  if(!out.empty()) {
    t = std::chrono::steady_clock::now();
    if(ReSy::write_png(out, image) != ReSy::Error_code::OK)
      return 1;
    png = seconds_since(t);
    std::printf("write PNG         %7.3f s\n", png);
  }
  const double drawing = seconds_since(total);
  t = std::chrono::steady_clock::now();
  const Projected_axis field(*surface);
  ReSy::Screen_streamline_options placement;
  placement.separation = 8.;
  const auto lines = ReSy::place_streamlines(renderer, field, placement);
  std::size_t points = 0;
  for(const auto& line : lines)
    points += line.points.size();
  std::printf("streamlines       %7.3f s  (%zu lines, %zu points, separation 8 px)\n", seconds_since(t), lines.size(),
              points);
  std::printf("picture total     %7.3f s  (%dx%d, supersampling %d, %zu visible triangles, %zu seam edges, surface on "
              "%.1f%%)\n",
              drawing, report.width, report.height, report.supersampling, report.visible_triangles, report.seam_edges,
              100. * report.covered_fraction);
  std::printf("peak memory       %7.0f MB\n", peak_megabytes());
  return 0;
}
