// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/hatching.h>

#include <ReSy/render/export_edges.h>

#include "render/render_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace ReSy {

namespace {

using Vec = Point_3d;
using internal::chain_segments;
using internal::dot;
using internal::lerp;
using internal::sub;

/// Douglas-Peucker: the points of `p` needed to stay within `tolerance` of it
std::vector<std::array<double, 2>> simplified(const std::vector<std::array<double, 2>>& p, double tolerance)
{
  if(p.size() < 3)
    return p;
  std::vector<std::uint8_t> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
  while(!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double dx = p[b][0] - p[a][0], dy = p[b][1] - p[a][1], len = std::hypot(dx, dy);
    double worst = -1.;
    std::size_t at = a;
    for(std::size_t k = a + 1; k < b; ++k) {
      const double ex = p[k][0] - p[a][0], ey = p[k][1] - p[a][1];
      const double d = len > 0. ? std::abs(ex * dy - ey * dx) / len : std::hypot(ex, ey);
      if(d > worst) {
        worst = d;
        at = k;
      }
    }
    if(worst > tolerance) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<std::array<double, 2>> out;
  for(std::size_t k = 0; k < p.size(); ++k)
    if(keep[k])
      out.push_back(p[k]);
  return out;
}

std::string hex(const Color_rgba8& c)
{
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buffer;
}

} // namespace

Error_code write_svg(const std::string& path, const Vector_drawing& drawing)
{
  if(drawing.width <= 0 || drawing.height <= 0)
    return Error_code::ERROR_INVALID_ARGUMENT;
  std::FILE* file = std::fopen(path.c_str(), "w");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  bool ok = std::fprintf(file,
                         "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%d\" height=\"%d\" "
                         "viewBox=\"0 0 %d %d\">\n",
                         drawing.width, drawing.height, drawing.width, drawing.height) > 0;
  if(drawing.background[3] > 0)
    ok = ok && std::fprintf(file, "<rect width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", drawing.width, drawing.height,
                            hex(drawing.background).c_str()) > 0;
  // Consecutive strokes of one style share a group, so each polyline carries only its points.
  bool open_group = false;
  Color_rgba8 color{0, 0, 0, 0};
  double width = -1.;
  for(const Stroke& s : drawing.strokes) {
    if(!ok)
      break;
    if(s.points.size() < 2)
      continue;
    if(!open_group || s.color != color || s.width != width) {
      if(open_group)
        ok = std::fprintf(file, "</g>\n") > 0;
      color = s.color;
      width = s.width;
      open_group = true;
      ok = ok && std::fprintf(file,
                              "<g fill=\"none\" stroke=\"%s\" stroke-width=\"%.3g\"%s stroke-linecap=\"round\" "
                              "stroke-linejoin=\"round\">\n",
                              hex(color).c_str(), width,
                              color[3] < 255 ? (" stroke-opacity=\"" + std::to_string(color[3] / 255.) + "\"").c_str()
                                             : "") > 0;
    }
    ok = ok && std::fprintf(file, "<%s points=\"", s.closed ? "polygon" : "polyline") > 0;
    for(std::size_t k = 0; k < s.points.size() && ok; ++k)
      ok = std::fprintf(file, k ? " %.1f,%.1f" : "%.1f,%.1f", s.points[k][0], s.points[k][1]) > 0;
    ok = ok && std::fprintf(file, "\"/>\n") > 0;
  }
  if(open_group)
    ok = ok && std::fprintf(file, "</g>\n") > 0;
  ok = ok && std::fprintf(file, "</svg>\n") > 0;
  const bool closed = std::fclose(file) == 0;
  if(!ok || !closed) {
    std::remove(path.c_str());
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return Error_code::OK;
}

Image rasterize_drawing(const Vector_drawing& drawing, int supersampling)
{
  const int s = std::clamp(supersampling, 1, 8);
  if(drawing.width <= 0 || drawing.height <= 0)
    return Image();
  const int W = drawing.width * s, H = drawing.height * s;
  std::vector<Color_rgba8> samples(static_cast<std::size_t>(W) * H, drawing.background);
  for(const Stroke& stroke : drawing.strokes) {
    const std::size_t n = stroke.points.size();
    const std::size_t segments = stroke.closed ? n : (n > 0 ? n - 1 : 0);
    const double r = 0.5 * std::max(stroke.width, 0.05) * s;
    for(std::size_t k = 0; k < segments && n >= 2; ++k) {
      const auto& a = stroke.points[k];
      const auto& b = stroke.points[(k + 1) % n];
      const double ax = a[0] * s, ay = a[1] * s, bx = b[0] * s, by = b[1] * s;
      if(!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(bx) && std::isfinite(by)))
        continue;
      const int i0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - r))),
                i1 = std::min(W - 1, static_cast<int>(std::ceil(std::max(ax, bx) + r)));
      const int j0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - r))),
                j1 = std::min(H - 1, static_cast<int>(std::ceil(std::max(ay, by) + r)));
      const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
      for(int j = j0; j <= j1; ++j)
        for(int i = i0; i <= i1; ++i) {
          const double px = i + 0.5, py = j + 0.5;
          const double t = len2 > 0. ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0., 1.) : 0.;
          const double ex = ax + t * dx - px, ey = ay + t * dy - py;
          if(ex * ex + ey * ey <= r * r)
            samples[static_cast<std::size_t>(j) * W + i] = stroke.color;
        }
    }
  }
  Image image(drawing.width, drawing.height);
  for(int y = 0; y < drawing.height; ++y)
    for(int x = 0; x < drawing.width; ++x) {
      double acc[4] = {0., 0., 0., 0.};
      for(int dy = 0; dy < s; ++dy)
        for(int dx = 0; dx < s; ++dx) {
          const Color_rgba8& c = samples[static_cast<std::size_t>(y * s + dy) * W + x * s + dx];
          for(int k = 0; k < 3; ++k)
            acc[k] += c[k] * (c[3] / 255.);
          acc[3] += c[3] / 255.;
        }
      Color_rgba8 out;
      for(int k = 0; k < 3; ++k)
        out[k] = static_cast<std::uint8_t>(std::lround(acc[3] > 0. ? acc[k] / acc[3] : 255.));
      out[3] = static_cast<std::uint8_t>(std::lround(255. * acc[3] / (s * s)));
      image.set(x, y, out);
    }
  return image;
}

std::vector<Surface_curve> silhouette_curves(const Surface_renderer& renderer)
{
  const Soup_connectivity& connectivity = renderer.connectivity();
  const Triangle_soup& soup = renderer.surface().soup();
  const Camera& camera = renderer.frame().camera;
  const auto normals = internal::oriented_corner_normals(renderer.surface(), renderer.section());
  const std::size_t E = connectivity.number_of_edges();
  std::vector<Vec> crossing(E, Vec{0., 0., 0.});
  std::vector<std::uint8_t> has_crossing(E, 0);
  std::vector<std::array<std::uint32_t, 2>> segments;
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle_indices& t = soup.triangles[f];
    if(!internal::has_distinct_vertices(t))
      continue;
    double g[3];
    for(int k = 0; k < 3; ++k)
      g[k] = camera.orthographic ? dot(normals[f][k], camera.forward)
                                 : dot(normals[f][k], sub(camera.to_camera_units(soup.points[t[k]]), camera.eye));
    std::uint32_t ends[2];
    int found = 0;
    for(int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      if((g[k] > 0.) == (g[l] > 0.))
        continue;
      const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
      if(!has_crossing[e]) {
        // The zero of g on the edge; both triangles of the edge find the same point (their
        // corner normals agree, or are both negated across a seam).
        crossing[e] = lerp(soup.points[t[k]], soup.points[t[l]], g[k] / (g[k] - g[l]));
        has_crossing[e] = 1;
      }
      if(found < 2)
        ends[found] = e;
      ++found;
    }
    if(found == 2)
      segments.push_back({ends[0], ends[1]});
  }
  std::vector<Surface_curve> curves;
  for(const auto& chain : chain_segments(E, segments)) {
    Surface_curve c;
    for(const std::uint32_t e : chain)
      c.push_back(crossing[e]);
    curves.push_back(std::move(c));
  }
  return curves;
}

std::vector<Surface_curve> edge_curves(const Surface& surface, const std::vector<std::uint32_t>& edges)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<Surface_curve> curves;
  for(const auto& chain : chain_edges(surface, edges)) {
    Surface_curve c;
    for(const std::uint32_t v : chain)
      c.push_back(connectivity.soup().points[v]);
    curves.push_back(std::move(c));
  }
  return curves;
}

std::vector<Screen_streamline> visible_parts(const Surface_renderer& renderer, const std::vector<Surface_curve>& curves,
                                             double step, double radius)
{
  const Camera& camera = renderer.frame().camera;
  const double s = renderer.supersampling();
  step = std::max(step, 0.1);
  std::vector<Screen_streamline> parts;
  Screen_streamline current;
  const auto close = [&] {
    if(current.points.size() >= 2)
      parts.push_back(std::move(current));
    current = Screen_streamline();
  };
  const auto visit = [&](const Vec& p) {
    if(!renderer.is_visible(p, radius)) {
      close();
      return;
    }
    const Camera::Projection q = camera.project(p);
    current.points.push_back(p);
    current.pixels.push_back({q.x / s, q.y / s});
  };
  for(const Surface_curve& curve : curves) {
    if(curve.empty())
      continue;
    visit(curve.front());
    for(std::size_t k = 1; k < curve.size(); ++k) {
      const Camera::Projection a = camera.project(curve[k - 1]), b = camera.project(curve[k]);
      const double length = std::hypot(b.x - a.x, b.y - a.y) / s;
      const int n = std::clamp(static_cast<int>(std::ceil(length / step)), 1, 100000);
      for(int i = 1; i <= n; ++i)
        visit(lerp(curve[k - 1], curve[k], static_cast<double>(i) / n));
    }
    close();
  }
  return parts;
}

Error_code hatch_surface(const Surface_renderer& renderer, const Tangent_directions& field,
                         const Hatching_options& options, Vector_drawing& drawing, Hatching_report* report)
{
  const auto start = std::chrono::steady_clock::now();
  const auto in = [](double v) { return v >= 0.05 && v <= 20.; };
  if(renderer.frame().keys.empty() || !in(options.hatch_width) || !in(options.outline_width) || !in(options.seam_width))
    return Error_code::ERROR_INVALID_ARGUMENT;
  Vector_drawing out;
  out.width = renderer.options().width;
  out.height = renderer.options().height;
  Hatching_report r;
  const auto add = [&](std::vector<Screen_streamline>&& lines, const Color_rgba8& color, double width) {
    std::size_t n = 0;
    for(auto& line : lines) {
      Stroke stroke;
      stroke.points = simplified(line.pixels, 0.1); // a tenth of a pixel: invisible, and far smaller files
      stroke.color = color;
      stroke.width = width;
      out.strokes.push_back(std::move(stroke));
      ++n;
    }
    return n;
  };
  auto hatches = place_streamlines(renderer, field, options.lines);
  for(const auto& h : hatches)
    r.hatch_points += h.pixels.size();
  r.hatch_lines = add(std::move(hatches), {0, 0, 0, 255}, options.hatch_width);
  const Surface& surface = renderer.surface();
  if(options.draw_seams)
    add(visible_parts(renderer, edge_curves(surface, select_edges(surface, renderer.section(), Edge_class::SEAM))),
        options.seam_color, options.seam_width);
  if(options.draw_silhouettes) {
    const auto curves = silhouette_curves(renderer);
    r.silhouette_curves = curves.size();
    r.outline_strokes += add(visible_parts(renderer, curves), {0, 0, 0, 255}, options.outline_width);
  }
  if(options.draw_boundary)
    r.outline_strokes += add(
        visible_parts(renderer, edge_curves(surface, select_edges(surface, renderer.section(), Edge_class::BOUNDARY))),
        {0, 0, 0, 255}, options.outline_width);
  drawing = std::move(out);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(report != nullptr)
    *report = r;
  return Error_code::OK;
}

} // namespace ReSy
