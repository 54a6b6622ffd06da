// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/field_drawing.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace ReSy {

namespace {

using Vec = Point_3d;

Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec mul(const Vec& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
Vec unit(const Vec& a)
{
  const double n = norm(a);
  return n > 0. ? mul(a, 1. / n) : a;
}

constexpr double pi = 3.14159265358979323846;

/// world length of one output pixel at `p` (the pixel footprint)
double footprint(const Camera& camera, int supersampling, const Point_3d& p)
{
  const double depth = camera.orthographic ? 1. : std::max(dot(sub(p, camera.eye), camera.forward), 1e-300);
  return depth * supersampling / camera.scale;
}

std::uint32_t hash3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed)
{
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4full ^
                    static_cast<std::uint64_t>(z) * 0x165667b19e3779f9ull ^ (static_cast<std::uint64_t>(seed) << 17);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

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

Point_3d Surface_tracer::position(const Surface_point& p) const
{
  const Triangle_soup& soup = m_surface->soup();
  const auto& t = soup.triangles[p.face];
  Vec q{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    q = add(q, mul(soup.points[t[k]], p.barycentric[k]));
  return q;
}

Point_3d Surface_tracer::tangential(std::uint32_t face, const Point_3d& d) const
{
  const Triangle_soup& soup = m_surface->soup();
  const auto& t = soup.triangles[face];
  const Vec n = unit(cross(sub(soup.points[t[1]], soup.points[t[0]]), sub(soup.points[t[2]], soup.points[t[0]])));
  return sub(d, mul(n, dot(d, n)));
}

bool Surface_tracer::move(Surface_point& p, Point_3d& direction, double distance) const
{
  const Triangle_soup& soup = m_surface->soup();
  double remaining = distance;
  for(int crossing = 0; crossing < 256; ++crossing) {
    const auto& t = soup.triangles[p.face];
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return false;
    const Vec& p0 = soup.points[t[0]];
    const Vec e1 = sub(soup.points[t[1]], p0), e2 = sub(soup.points[t[2]], p0);
    const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
    if(!(det > 1e-24 * g11 * g22))
      return false;
    // The in-plane part of the direction in barycentric rates, at unit speed.
    const double r1 = dot(direction, e1), r2 = dot(direction, e2);
    double b1 = (g22 * r1 - g12 * r2) / det, b2 = (g11 * r2 - g12 * r1) / det;
    const Vec in_plane = add(mul(e1, b1), mul(e2, b2));
    const double speed = norm(in_plane);
    if(!(speed > 0.))
      return false;
    b1 /= speed;
    b2 /= speed;
    direction = mul(in_plane, 1. / speed);
    const double rate[3] = {-b1 - b2, b1, b2};
    double exit = std::numeric_limits<double>::infinity();
    int k_exit = -1;
    for(int k = 0; k < 3; ++k)
      if(rate[k] < 0.) {
        const double s = std::max(0., -p.barycentric[k] / rate[k]);
        if(s < exit) {
          exit = s;
          k_exit = k;
        }
      }
    if(remaining <= exit) {
      for(int k = 0; k < 3; ++k)
        p.barycentric[k] = std::max(0., p.barycentric[k] + remaining * rate[k]);
      const double sum = p.barycentric[0] + p.barycentric[1] + p.barycentric[2];
      for(double& b : p.barycentric)
        b /= sum;
      return true;
    }
    // Walk to the edge opposite vertex k_exit, then into the neighbour across it.
    std::array<double, 3> b;
    for(int k = 0; k < 3; ++k)
      b[k] = std::max(0., p.barycentric[k] + exit * rate[k]);
    b[k_exit] = 0.;
    remaining -= exit;
    const int ka = (k_exit + 1) % 3, kb = (k_exit + 2) % 3;
    const std::uint32_t side = 3 * p.face + static_cast<std::uint32_t>(ka); // side v_ka -> v_kb
    const std::uint32_t other = m_surface->connectivity().opposite_side(side);
    if(other == Soup_connectivity::invalid) {
      p.barycentric = b;
      return false;
    }
    const std::uint32_t g = other / 3;
    const auto& u = soup.triangles[g];
    const std::uint32_t A = t[ka], B = t[kb];
    std::array<double, 3> bg{0., 0., 0.};
    int kg = -1;
    for(int k = 0; k < 3; ++k) {
      if(u[k] == A)
        bg[k] = b[ka];
      else if(u[k] == B)
        bg[k] = b[kb];
      else
        kg = k;
    }
    const double sum = bg[0] + bg[1] + bg[2];
    if(kg < 0 || !(sum > 0.))
      return false;
    for(double& x : bg)
      x /= sum;
    const Vec& pa = soup.points[A];
    const Vec e = unit(sub(soup.points[B], pa));
    const Vec to_edge = sub(pa, soup.points[t[k_exit]]), to_apex = sub(soup.points[u[kg]], pa);
    const Vec out_f = unit(sub(to_edge, mul(e, dot(to_edge, e)))), in_g = unit(sub(to_apex, mul(e, dot(to_apex, e))));
    direction = add(mul(e, dot(direction, e)), mul(in_g, std::max(dot(direction, out_f), 1e-9)));
    p.face = g;
    p.barycentric = bg;
  }
  return false;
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
  Streamline_placer(const Surface_renderer& renderer, const Tangent_directions& field, const Streamline_options& options)
    : m_renderer(renderer), m_field(field), m_tracer(renderer.surface()), m_options(options),
      m_camera(renderer.frame().camera), m_s(renderer.supersampling())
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
    std::vector<Surface_point> seeds;
    std::vector<Vec> seed_directions;
    int scan = 0;
    const int scan_columns = std::max(1, static_cast<int>(m_width / m_separation));
    const int scan_rows = std::max(1, static_cast<int>(m_height / m_separation));
    std::vector<Vec> dirs;
    while(m_lines.size() < m_options.max_lines) {
      if(!queue.empty()) {
        const std::uint32_t parent = queue.front();
        queue.pop_front();
        const std::vector<std::uint32_t> ids = m_line_samples[parent]; // copied: try_line() appends lines
        const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(m_separation / (2. * m_step))));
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
    const Triangle_soup& soup = m_renderer.connectivity().soup();
    const auto& t = soup.triangles[p.face];
    const Vec n = unit(cross(sub(soup.points[t[1]], soup.points[t[0]]), sub(soup.points[t[2]], soup.points[t[0]])));
    const Vec q = m_tracer.position(p);
    const Vec to_eye = m_camera.orthographic ? mul(m_camera.forward, -1.) : sub(m_camera.eye, q);
    const double side = dot(n, to_eye) >= 0. ? 1. : -1.;
    return std::clamp(side * dot(n, m_light), 0., 1.);
  }

  double spacing(double t) const { return m_separation * (1. + std::max(0., m_options.tone_spread) * t); }

  std::size_t cell_of(double x, double y) const
  {
    const int i = std::clamp(static_cast<int>(x / m_cell), 0, m_columns - 1), j = std::clamp(static_cast<int>(y / m_cell), 0, m_rows - 1);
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
  void trace(Surface_point p, Vec d, double sign, std::uint32_t line, std::vector<Line_sample>& out, std::vector<Vec>& points)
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
      if(x < 0. || y < 0. || x >= m_width || y >= m_height || too_close(x, y, tx, ty, gap * m_options.test_ratio, line, sign * arc))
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
    const double length = (forward.size() > 1 ? forward.back().arc : 0.) - (backward.size() > 1 ? backward.back().arc : 0.);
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
  Streamline_options m_options;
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
                                                 const Streamline_options& options)
{
  if(renderer.frame().keys.empty() || field.symmetry() < 1)
    return {};
  Streamline_placer placer(renderer, field, options);
  return placer.run();
}

// ---- line integral convolution ------------------------------------------------------------

Error_code compute_lic(const Surface_renderer& renderer, const Tangent_directions& field, const Lic_options& options,
                       std::vector<float>& intensity)
{
  const Surface_frame& frame = renderer.frame();
  if(frame.keys.empty() || field.symmetry() < 1 || !(options.kernel_length >= 1. && options.kernel_length <= 200.) ||
     !(options.noise_scale >= 0.25 && options.noise_scale <= 20.) || !(options.contrast >= 0. && options.contrast <= 1.))
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Camera& camera = frame.camera;
  // The convolution runs on output pixels (the centre sample of each), one pixel per step; the
  // samples of a pixel share its value. The noise has pixel scale, so finer steps add nothing.
  const int s = renderer.supersampling(), W = frame.width() / s, H = frame.height() / s;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  const int F = std::max(1, line_families(field.symmetry()));
  const Surface_tracer tracer(renderer.surface());
  const int workers = internal::render_thread_count(renderer.options().threads);
  const auto sample_of = [&](int i, int j) { return frame.index(i * s + s / 2, j * s + s / 2); };

  // Noise cells of about `noise_scale` output pixels at the depth of the picture's centre.
  const Vec centre = add(camera.eye, mul(camera.forward, 4. * renderer.bounding_radius()));
  const double cell = options.noise_scale * footprint(camera, s, centre);
  std::vector<float> noise(n, 0.5f), vx(n * F, 0.f), vy(n * F, 0.f), depth(n, 0.f);
  std::vector<std::uint8_t> valid(n, 0);
  internal::parallel_chunks(static_cast<std::size_t>(H), workers, [&](std::size_t row_begin, std::size_t row_end) {
    std::vector<Vec> dirs;
    for(std::size_t j = row_begin; j < row_end; ++j)
      for(int i = 0; i < W; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * W + i;
        Surface_point p;
        if(!renderer.surface_point_at(i * s + s / 2 + 0.5, static_cast<double>(j * s + s / 2) + 0.5, p.face, p.barycentric))
          continue;
        const Vec q = tracer.position(p);
        depth[k] = static_cast<float>(frame.depth(sample_of(i, static_cast<int>(j))));
        noise[k] = static_cast<float>(hash3(static_cast<std::int64_t>(std::floor(q[0] / cell)), static_cast<std::int64_t>(std::floor(q[1] / cell)),
                                            static_cast<std::int64_t>(std::floor(q[2] / cell)), options.seed) /
                                      4294967296.0);
        if(!field.directions(p.face, p.barycentric, dirs) || static_cast<int>(dirs.size()) < F)
          continue;
        const Camera::Projection q0 = camera.project(q);
        const double h = footprint(camera, s, q);
        bool any = false;
        for(int f = 0; f < F; ++f) {
          const Camera::Projection q1 = camera.project(add(q, mul(unit(dirs[f]), h)));
          const double dx = q1.x - q0.x, dy = q1.y - q0.y, l = std::hypot(dx, dy);
          if(l > 1e-6) {
            vx[k * F + f] = static_cast<float>(dx / l);
            vy[k * F + f] = static_cast<float>(dy / l);
            any = true;
          }
        }
        valid[k] = any ? 1 : 0;
      }
  });

  std::vector<float> pixel_intensity(n, 1.f);
  const int steps = static_cast<int>(std::lround(options.kernel_length));
  const double jump = 0.02 * renderer.bounding_radius();
  internal::parallel_chunks(static_cast<std::size_t>(H), workers, [&](std::size_t row_begin, std::size_t row_end) {
    for(std::size_t j = row_begin; j < row_end; ++j)
      for(int i = 0; i < W; ++i) {
        const std::size_t k0 = static_cast<std::size_t>(j) * W + i;
        if(!valid[k0])
          continue;
        double blend = 0.;
        for(int f = 0; f < F; ++f) {
          if(vx[k0 * F + f] == 0.f && vy[k0 * F + f] == 0.f)
            continue;
          double sum = noise[k0];
          int count = 1;
          for(const double sign : {1., -1.}) {
            double x = i + 0.5, y = static_cast<double>(j) + 0.5;
            double dx = sign * vx[k0 * F + f], dy = sign * vy[k0 * F + f];
            double d = depth[k0];
            for(int step = 0; step < steps; ++step) {
              x += dx;
              y += dy;
              if(!(x >= 0. && y >= 0. && x < W && y < H))
                break;
              const std::size_t k = static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x);
              if(!valid[k] || std::abs(depth[k] - d) > jump)
                break; // a silhouette, the background or a point without direction
              // The line through this pixel closest to the way we came (either sign): no combing.
              double best = 0., bx = 0., by = 0.;
              for(int g = 0; g < F; ++g) {
                const double a = vx[k * F + g] * dx + vy[k * F + g] * dy;
                if(std::abs(a) > std::abs(best)) {
                  best = a;
                  bx = vx[k * F + g];
                  by = vy[k * F + g];
                }
              }
              if(std::abs(best) < 0.5)
                break;
              dx = best > 0. ? bx : -bx;
              dy = best > 0. ? by : -by;
              d = depth[k];
              sum += noise[k];
              ++count;
            }
          }
          // Normalized: the mean of `count` uniform values has standard deviation 0.2887 / sqrt(count).
          blend += (sum / count - 0.5) * std::sqrt(static_cast<double>(count)) / 0.28867513;
        }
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
