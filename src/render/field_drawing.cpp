// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/field_drawing.h>

#include "field/surface_walker.h"
#include "render/render_support.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace ReSy {

namespace {

using Vec = Point_3d;
using internal::add;
using internal::cross;
using internal::dot;
using internal::footprint;
using internal::pi;
using internal::sub;
using internal::unit;

Vec mul(const Vec& a, double s) { return internal::scale(a, s); }

/// edge crossings of one `Surface_tracer::move()` before it gives up (a path circling a vertex)
constexpr int max_crossings = 256;

} // namespace

std::vector<Render_marker> singularity_markers(const std::vector<Marked_singularity>& singularities,
                                               const Singularity_marker_options& options)
{
  std::vector<Render_marker> markers;
  for(const auto& s : singularities) {
    if(s.index_numerator == 0)
      continue;
    Render_marker m;
    m.position = s.position;
    m.color = s.index_numerator > 0 ? options.positive : options.negative;
    m.radius = options.radius * std::sqrt(static_cast<double>(std::abs(s.index_numerator)));
    m.outline = options.outline;
    m.outline_width = options.outline_width;
    markers.push_back(m);
  }
  return markers;
}

// ---- tracing on the surface ----------------------------------------------------------------

struct Surface_tracer::Walk
{
  internal::Face_charts charts;
  internal::Surface_walker walker;
  explicit Walk(const Surface& surface)
    : charts(surface)
    , walker(charts)
  {}
};

Surface_tracer::Surface_tracer(const Surface& surface)
  : m_surface(&surface)
  , m_walk(std::make_unique<const Walk>(surface))
{}
Surface_tracer::~Surface_tracer() = default;
Surface_tracer::Surface_tracer(Surface_tracer&&) noexcept = default;
Surface_tracer& Surface_tracer::operator=(Surface_tracer&&) noexcept = default;

Point_3d Surface_tracer::position(const Surface_point& p) const
{
  return internal::point_on(m_surface->soup(), p.face, p.barycentric);
}

Point_3d Surface_tracer::tangential(std::uint32_t face, const Point_3d& d) const
{
  const internal::Face_charts& charts = m_walk->charts;
  return charts.to_3d(face, charts.to_2d(face, d));
}

bool Surface_tracer::move(Surface_point& p, Point_3d& direction, double distance) const
{
  const internal::Face_charts& charts = m_walk->charts;
  if(p.face >= charts.number_of_faces())
    return false;
  internal::Point_2d d = charts.to_2d(p.face, direction);
  if(!internal::normalize_2(d))
    return false;
  internal::Walker_position at = m_walk->walker.position(p.face, p.barycentric);
  const internal::Walk_event event = m_walk->walker.move(at, d, distance, max_crossings);
  p.face = at.face;
  p.barycentric = at.barycentric;
  direction = charts.to_3d(at.face, d);
  return event == internal::Walk_event::MOVED;
}

// ---- evenly spaced streamlines ------------------------------------------------------------

namespace {

struct Line_sample
{
  double x, y, tx, ty; // output pixels, unit screen tangent
  double arc;          // signed arc length from the seed of its line, output pixels
  double spacing;      // the local separation
  std::uint32_t line;
};

class Streamline_placer
{
public:
  Streamline_placer(const Surface_renderer& renderer, const Tangent_directions& field,
                    const Screen_streamline_options& options)
    : m_renderer(renderer)
    , m_field(field)
    , m_tracer(renderer.surface())
    , m_options(options)
    , m_camera(renderer.frame().camera)
    , m_s(renderer.supersampling())
  {
    m_separation = std::max(options.separation, 1.);
    m_step = options.step > 0. ? options.step : m_separation / 5.;
    m_min_length = options.min_length > 0. ? options.min_length : 2. * m_separation;
    m_families = std::max(1, line_families(field.symmetry()));
    m_family_cos = std::cos(pi / (2. * m_families));
    m_width = m_camera.width / static_cast<double>(m_s);
    m_height = m_camera.height / static_cast<double>(m_s);
    m_cell = m_separation;
    m_columns = static_cast<int>(std::ceil(m_width / m_cell)) + 1;
    m_rows = static_cast<int>(std::ceil(m_height / m_cell)) + 1;
    m_cells.resize(static_cast<std::size_t>(m_columns) * m_rows);
    m_light = renderer.light_direction();
  }

  std::vector<Screen_streamline> run()
  {
    std::deque<std::uint32_t> queue;
    int scan = 0;
    const int scan_columns = std::max(1, static_cast<int>(m_width / m_separation));
    const int scan_rows = std::max(1, static_cast<int>(m_height / m_separation));
    std::vector<Vec> dirs;
    while(m_lines.size() < m_options.max_lines) {
      if(!queue.empty()) {
        const std::uint32_t parent = queue.front();
        queue.pop_front();
        const std::vector<std::uint32_t> ids = m_line_samples[parent]; // copied: try_line() appends lines
        const std::size_t every =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(m_separation / (2. * m_step))));
        for(std::size_t k = 0; k < ids.size(); k += every) {
          const Line_sample s = m_samples[ids[k]];
          for(const double side : {1., -1.}) {
            const double cx = s.x - side * s.ty * s.spacing, cy = s.y + side * s.tx * s.spacing;
            Surface_point p;
            Vec d;
            if(!seed_at(cx, cy, s.tx, s.ty, p, d))
              continue;
            if(try_line(p, d))
              queue.push_back(static_cast<std::uint32_t>(m_lines.size() - 1));
          }
        }
        continue;
      }
      if(scan >= scan_columns * scan_rows)
        break;
      const double x = (scan % scan_columns + 0.5) * m_separation, y = (scan / scan_columns + 0.5) * m_separation;
      ++scan;
      Surface_point p;
      if(!m_renderer.surface_point_at(x * m_s, y * m_s, p.face, p.barycentric) ||
         !m_field.directions(p.face, p.barycentric, dirs) || dirs.empty())
        continue;
      const std::size_t families = std::min<std::size_t>(dirs.size(), static_cast<std::size_t>(m_families));
      const std::vector<Vec> candidates(dirs.begin(), dirs.begin() + families);
      for(const Vec& d : candidates)
        if(try_line(p, unit(d)))
          queue.push_back(static_cast<std::uint32_t>(m_lines.size() - 1));
    }
    return std::move(m_lines);
  }

private:
  bool project(const Vec& q, double& x, double& y) const
  {
    const Camera::Projection c = m_camera.project(q);
    x = c.x / m_s;
    y = c.y / m_s;
    return std::isfinite(x) && std::isfinite(y);
  }

  /// the unit screen tangent of the 3D direction `d` at `q`
  bool screen_tangent(const Vec& q, const Vec& d, double& tx, double& ty) const
  {
    double x0, y0, x1, y1;
    const double h = footprint(m_camera, m_s, q);
    if(!project(q, x0, y0) || !project(add(q, mul(d, h)), x1, y1))
      return false;
    const double l = std::hypot(x1 - x0, y1 - y0);
    if(!(l > 1e-3))
      return false;
    tx = (x1 - x0) / l;
    ty = (y1 - y0) / l;
    return true;
  }

  double tone(const Surface_point& p) const
  {
    const Surface& surface = m_renderer.surface();
    const auto& t = surface.triangles()[p.face];
    const auto& points = surface.normalized_points(); // exact scaling: the same normal, no overflow
    const Vec n = unit(internal::triangle_normal(points[t[0]], points[t[1]], points[t[2]]));
    const Vec q = m_camera.to_camera_units(m_tracer.position(p));
    const Vec to_eye = m_camera.orthographic ? mul(m_camera.forward, -1.) : sub(m_camera.eye, q);
    const double side = dot(n, to_eye) >= 0. ? 1. : -1.;
    return std::clamp(side * dot(n, m_light), 0., 1.);
  }

  double spacing(double t) const { return m_separation * (1. + std::max(0., m_options.tone_spread) * t); }

  std::size_t cell_of(double x, double y) const
  {
    const int i = std::clamp(static_cast<int>(x / m_cell), 0, m_columns - 1),
              j = std::clamp(static_cast<int>(y / m_cell), 0, m_rows - 1);
    return static_cast<std::size_t>(j) * m_columns + i;
  }

  /// true if a sample of the same family (other line, or this line further than a few steps away) is within `distance`
  bool too_close(double x, double y, double tx, double ty, double distance, std::uint32_t line, double arc) const
  {
    const int reach = static_cast<int>(std::ceil(distance / m_cell));
    const int ci = static_cast<int>(x / m_cell), cj = static_cast<int>(y / m_cell);
    const double window = 2.5 * distance + 2. * m_step;
    for(int j = std::max(0, cj - reach); j <= std::min(m_rows - 1, cj + reach); ++j)
      for(int i = std::max(0, ci - reach); i <= std::min(m_columns - 1, ci + reach); ++i)
        for(const std::uint32_t id : m_cells[static_cast<std::size_t>(j) * m_columns + i]) {
          const Line_sample& s = m_samples[id];
          if(s.line == line && std::abs(s.arc - arc) < window)
            continue;
          if(std::abs(s.tx * tx + s.ty * ty) < m_family_cos)
            continue;
          const double dx = s.x - x, dy = s.y - y;
          if(dx * dx + dy * dy < distance * distance)
            return true;
        }
    return false;
  }

  /// a seed at output pixel (x, y) whose screen tangent is closest to (tx, ty)
  bool seed_at(double x, double y, double tx, double ty, Surface_point& p, Vec& d) const
  {
    if(!(x >= 0. && y >= 0. && x < m_width && y < m_height))
      return false;
    if(!m_renderer.surface_point_at(x * m_s, y * m_s, p.face, p.barycentric))
      return false;
    std::vector<Vec> dirs;
    if(!m_field.directions(p.face, p.barycentric, dirs) || dirs.empty())
      return false;
    const Vec q = m_tracer.position(p);
    double best = -1.;
    for(const Vec& c : dirs) {
      double sx, sy;
      if(!screen_tangent(q, c, sx, sy))
        continue;
      const double a = std::abs(sx * tx + sy * ty);
      if(a > best) {
        best = a;
        d = unit(c);
      }
    }
    return best >= 0.;
  }

  void insert(const Line_sample& s)
  {
    const std::uint32_t id = static_cast<std::uint32_t>(m_samples.size());
    m_samples.push_back(s);
    m_cells[cell_of(s.x, s.y)].push_back(id);
  }

  /// traces from `p` along `d` (sign +1) or `-d` (sign −1), appending accepted samples
  void trace(Surface_point p, Vec d, double sign, std::uint32_t line, std::vector<Line_sample>& out,
             std::vector<Vec>& points)
  {
    Vec dir = mul(d, sign);
    double arc = 0., px = out.empty() ? 0. : out.front().x, py = out.empty() ? 0. : out.front().y;
    if(!out.empty()) {
      px = out.front().x;
      py = out.front().y;
    }
    std::vector<Vec> dirs;
    int grazing = 0;
    for(int step = 0; step < m_options.max_steps; ++step) {
      if(!m_field.directions(p.face, p.barycentric, dirs) || dirs.empty())
        return;
      double best = -2.;
      Vec next = dir;
      for(const Vec& c : dirs) {
        const Vec cu = unit(c);
        const double a = dot(cu, dir);
        if(std::abs(a) > best) {
          best = std::abs(a);
          next = a >= 0. ? cu : mul(cu, -1.);
        }
      }
      if(best < 0.5)
        return; // turns by more than 60 degrees: a singularity is near
      const Vec here = m_tracer.position(p);
      if(!m_tracer.move(p, next, m_step * footprint(m_camera, m_s, here)))
        return;
      dir = unit(next);
      const Vec q = m_tracer.position(p);
      if(!m_renderer.is_visible(q))
        return;
      double x, y;
      if(!project(q, x, y))
        return;
      const double moved = std::hypot(x - px, y - py);
      if(moved < 0.2 * m_step) {
        if(++grazing > 10)
          return; // running along the view direction: a silhouette
      } else
        grazing = 0;
      if(!(moved > 0.))
        continue;
      arc += moved;
      const double t = tone(p);
      if(t > m_options.highlight)
        return;
      const double gap = spacing(t);
      const double tx = (x - px) / moved * sign, ty = (y - py) / moved * sign;
      if(x < 0. || y < 0. || x >= m_width || y >= m_height ||
         too_close(x, y, tx, ty, gap * m_options.test_ratio, line, sign * arc))
        return;
      const Line_sample s{x, y, tx, ty, sign * arc, gap, line};
      insert(s);
      out.push_back(s);
      points.push_back(q);
      px = x;
      py = y;
    }
  }

  bool try_line(const Surface_point& seed, const Vec& d)
  {
    const Vec q = m_tracer.position(seed);
    double x, y, tx, ty;
    if(!project(q, x, y) || !screen_tangent(q, d, tx, ty))
      return false;
    const double t = tone(seed);
    if(t > m_options.highlight)
      return false;
    const double gap = spacing(t);
    const std::uint32_t line = static_cast<std::uint32_t>(m_lines.size());
    if(too_close(x, y, tx, ty, gap, std::numeric_limits<std::uint32_t>::max(), 0.))
      return false;
    const std::size_t first_sample = m_samples.size();
    const Line_sample s{x, y, tx, ty, 0., gap, line};
    insert(s);
    std::vector<Line_sample> forward{s}, backward{s};
    std::vector<Vec> forward_points{q}, backward_points;
    trace(seed, d, 1., line, forward, forward_points);
    trace(seed, d, -1., line, backward, backward_points);
    const double length =
        (forward.size() > 1 ? forward.back().arc : 0.) - (backward.size() > 1 ? backward.back().arc : 0.);
    if(length < m_min_length) {
      // Remove this line's samples: they are the last entries of their cells.
      for(std::size_t id = m_samples.size(); id-- > first_sample;)
        m_cells[cell_of(m_samples[id].x, m_samples[id].y)].pop_back();
      m_samples.resize(first_sample);
      return false;
    }
    Screen_streamline line_out;
    std::vector<std::uint32_t> ids;
    for(std::size_t k = backward.size(); k-- > 1;) {
      line_out.points.push_back(backward_points[k - 1]);
      line_out.pixels.push_back({backward[k].x, backward[k].y});
    }
    for(std::size_t k = 0; k < forward.size(); ++k) {
      line_out.points.push_back(forward_points[k]);
      line_out.pixels.push_back({forward[k].x, forward[k].y});
    }
    for(std::size_t id = first_sample; id < m_samples.size(); ++id)
      ids.push_back(static_cast<std::uint32_t>(id));
    m_lines.push_back(std::move(line_out));
    m_line_samples.push_back(std::move(ids));
    return true;
  }

  const Surface_renderer& m_renderer;
  const Tangent_directions& m_field;
  Surface_tracer m_tracer;
  Screen_streamline_options m_options;
  const Camera& m_camera;
  int m_s;
  double m_separation = 10., m_step = 2., m_min_length = 20., m_family_cos = 0.;
  int m_families = 1;
  double m_width = 0., m_height = 0., m_cell = 10.;
  int m_columns = 1, m_rows = 1;
  Vec m_light{0., 0., 1.};
  std::vector<Line_sample> m_samples;
  std::vector<std::vector<std::uint32_t>> m_cells;
  std::vector<Screen_streamline> m_lines;
  std::vector<std::vector<std::uint32_t>> m_line_samples;
};

} // namespace

std::vector<Screen_streamline> place_streamlines(const Surface_renderer& renderer, const Tangent_directions& field,
                                                 const Screen_streamline_options& options)
{
  if(renderer.frame().keys.empty() || field.symmetry() < 1)
    return {};
  Streamline_placer placer(renderer, field, options);
  return placer.run();
}

} // namespace ReSy
