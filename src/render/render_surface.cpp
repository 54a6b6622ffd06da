// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/render_surface.h>

#include "render/render_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ReSy {

namespace {

using Vec = Point_3d;
using internal::cross;
using internal::dot;
using internal::has_distinct_vertices;
using internal::sub;

Vec scaled(const Vec& a, double s) { return internal::scale(a, s); }
Vec normalized(const Vec& a) { return internal::unit(a); }

double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// the vertices in increasing order and the parity of the permutation from `t` to it (+1 even)
std::array<std::uint32_t, 3> sorted_vertices(const Triangle_indices& t, int& parity)
{
  std::array<std::uint32_t, 3> s = t;
  parity = 1;
  if(s[0] > s[1]) {
    std::swap(s[0], s[1]);
    parity = -parity;
  }
  if(s[1] > s[2]) {
    std::swap(s[1], s[2]);
    parity = -parity;
  }
  if(s[0] > s[1]) {
    std::swap(s[0], s[1]);
    parity = -parity;
  }
  return s;
}

/// twice the area vector of the triangle, computed in increasing vertex order so that any stored
/// order of the same triangle gives exactly the same numbers up to sign
Vec canonical_normal(const std::vector<Point_3d>& points, const std::array<std::uint32_t, 3>& s)
{
  const Vec& p0 = points[s[0]];
  return cross(sub(points[s[1]], p0), sub(points[s[2]], p0));
}

/// the bounding radius of the triangles of `soup` (pass the normalized points: squares overflow)
double soup_bounding_radius(const Triangle_soup& soup)
{
  const double inf = std::numeric_limits<double>::infinity();
  Vec lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for(const auto& t : soup.triangles)
    for(const auto v : t)
      for(int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], soup.points[v][c]);
        hi[c] = std::max(hi[c], soup.points[v][c]);
      }
  const double r = lo[0] <= hi[0] ? 0.5 * std::sqrt(dot(sub(hi, lo), sub(hi, lo))) : 0.;
  return r > 0. && std::isfinite(r) ? r : 1.;
}

/// the perspective-correct barycentric coordinates of the sample point (x, y) in the projected
/// triangle (a, b, c), clamped into it; false for a triangle seen edge-on or when all vanish
bool projected_barycentric(const Camera::Projection& a, const Camera::Projection& b, const Camera::Projection& c,
                           double x, double y, bool orthographic, std::array<double, 3>& l)
{
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if(area == 0.)
    return false;
  l[0] = ((b.x - x) * (c.y - y) - (b.y - y) * (c.x - x)) / area;
  l[1] = ((c.x - x) * (a.y - y) - (c.y - y) * (a.x - x)) / area;
  l[2] = 1. - l[0] - l[1];
  if(!orthographic) {
    l[0] /= a.depth;
    l[1] /= b.depth;
    l[2] /= c.depth;
  }
  for(double& v : l)
    v = std::max(v, 0.);
  const double sum = l[0] + l[1] + l[2];
  if(!(sum > 0.))
    return false;
  for(double& v : l)
    v /= sum;
  return true;
}

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::clamp(std::floor(v + 0.5), 0., 255.)); }

/// draws into the sample buffer; shared by edges, polylines and markers
class Overlay_painter
{
public:
  Overlay_painter(const Surface_frame& frame, std::vector<std::uint8_t>& samples, double tolerance)
    : m_frame(frame)
    , m_samples(samples)
    , m_tolerance(tolerance)
  {}

  bool visible(std::size_t sample, double depth) const { return depth <= m_frame.depth(sample) + m_tolerance; }

  void segment(const Camera::Projection& a, const Camera::Projection& b, double radius, const Color_rgba8& color)
  {
    if(!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)) ||
       (!m_frame.camera.orthographic && (a.depth <= 0. || b.depth <= 0.)))
      return;
    const int W = m_frame.width(), H = m_frame.height();
    const double xmin = std::min(a.x, b.x) - radius, xmax = std::max(a.x, b.x) + radius;
    const double ymin = std::min(a.y, b.y) - radius, ymax = std::max(a.y, b.y) + radius;
    if(xmax < 0. || ymax < 0. || xmin > W || ymin > H)
      return;
    const int i0 = std::max(0, static_cast<int>(std::floor(xmin - 0.5))),
              i1 = std::min(W - 1, static_cast<int>(std::ceil(xmax)));
    const int j0 = std::max(0, static_cast<int>(std::floor(ymin - 0.5))),
              j1 = std::min(H - 1, static_cast<int>(std::ceil(ymax)));
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const bool ortho = m_frame.camera.orthographic;
    for(int j = j0; j <= j1; ++j)
      for(int i = i0; i <= i1; ++i) {
        const double px = i + 0.5, py = j + 0.5;
        double t = len2 > 0. ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.;
        t = std::clamp(t, 0., 1.);
        const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
        if(ex * ex + ey * ey > radius * radius)
          continue;
        // 1/depth is affine in screen space under perspective, depth itself under parallel projection.
        const double depth = ortho ? a.depth + t * (b.depth - a.depth) : 1. / ((1. - t) / a.depth + t / b.depth);
        const std::size_t s = m_frame.index(i, j);
        if(visible(s, depth))
          put(s, color);
      }
  }

  void disk(const Camera::Projection& c, double radius, double outline, const Color_rgba8& color,
            const Color_rgba8& outline_color)
  {
    const int W = m_frame.width(), H = m_frame.height();
    if(!(std::isfinite(c.x) && std::isfinite(c.y)) || c.x < 0. || c.y < 0. || c.x >= W || c.y >= H)
      return;
    if(!m_frame.camera.orthographic && c.depth <= 0.)
      return;
    if(!visible(m_frame.index(static_cast<int>(c.x), static_cast<int>(c.y)), c.depth))
      return;
    const double r = radius + outline;
    const int i0 = std::max(0, static_cast<int>(std::floor(c.x - r))),
              i1 = std::min(W - 1, static_cast<int>(std::ceil(c.x + r)));
    const int j0 = std::max(0, static_cast<int>(std::floor(c.y - r))),
              j1 = std::min(H - 1, static_cast<int>(std::ceil(c.y + r)));
    for(int j = j0; j <= j1; ++j)
      for(int i = i0; i <= i1; ++i) {
        const double dx = i + 0.5 - c.x, dy = j + 0.5 - c.y, d2 = dx * dx + dy * dy;
        if(d2 <= radius * radius)
          put(m_frame.index(i, j), color);
        else if(d2 <= r * r)
          put(m_frame.index(i, j), outline_color);
      }
  }

private:
  void put(std::size_t s, const Color_rgba8& c)
  {
    for(int k = 0; k < 4; ++k)
      m_samples[4 * s + k] = c[k];
  }

  const Surface_frame& m_frame;
  std::vector<std::uint8_t>& m_samples;
  double m_tolerance;
};

} // namespace

Surface_renderer::Surface_renderer(const Surface& surface, const Section& section, const Render_options& options)
  : m_surface(&surface)
  , m_section(&section)
  , m_options(options)
{}

Error_code Surface_renderer::rasterize()
{
  m_start_seconds = now_seconds();
  m_rasterized = false;
  const Render_options& o = m_options;
  const Triangle_soup& soup = m_surface->soup();
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  if(!in(o.width, 1, 16384) || !in(o.height, 1, 16384) || !in(o.supersampling, 1, 8) || !in(o.line_width, 0.5, 64.) ||
     !in(o.ambient, 0., 1.) || !in(o.specular, 0., 1.) || !in(o.line_depth_tolerance, 0., 1.) ||
     !std::isfinite(o.view.azimuth_degrees) || !in(o.view.elevation_degrees, -90., 90.) ||
     !in(o.view.margin, 0., 0.45) || o.threads < 0 || m_section->size() != soup.triangles.size())
    return Error_code::ERROR_INVALID_ARGUMENT;
  if(m_surface->number_of_faces() == m_surface->number_of_repeated_vertex_faces())
    return Error_code::ERROR_EMPTY_MESH;

  m_supersampling = o.supersampling;
  while(m_supersampling > 1 &&
        static_cast<std::uint64_t>(o.width) * o.height * m_supersampling * m_supersampling > (1ull << 26))
    --m_supersampling;
  const Camera camera = fit_camera(soup, o.width, o.height, o.view).scaled(m_supersampling);
  // In camera units, like every depth: from the normalized points (both are the geometry scaled by a
  // power of two, so this is exact).
  m_radius = std::ldexp(soup_bounding_radius(Triangle_soup{m_surface->normalized_points(), soup.triangles}),
                        m_surface->scale_exponent() - camera.unit_exponent);
  const Error_code code = rasterize_surface(*m_surface, camera, m_frame, o.threads);
  if(code != Error_code::OK)
    return code;
  m_rasterized = true;
  return Error_code::OK;
}

Point_3d Surface_renderer::light_direction() const
{
  // Slightly above and left of the eye, so that every visible part gets some light.
  const Camera& c = m_frame.camera;
  return normalized({-0.3 * c.right[0] + 0.4 * c.up[0] - c.forward[0], -0.3 * c.right[1] + 0.4 * c.up[1] - c.forward[1],
                     -0.3 * c.right[2] + 0.4 * c.up[2] - c.forward[2]});
}

bool Surface_renderer::is_visible(const Point_3d& p, double radius) const
{
  if(!m_rasterized)
    return false;
  const Camera::Projection q = m_frame.camera.project(p);
  if(!(q.x >= 0. && q.y >= 0. && q.x < m_frame.width() && q.y < m_frame.height()))
    return false;
  if(!m_frame.camera.orthographic && !(q.depth > 0.))
    return false;
  // An empty sample hides nothing: points on the rim of the surface may fall just outside it.
  const double r = std::max(radius, 0.) * m_supersampling;
  const int x0 = std::max(0, static_cast<int>(std::floor(q.x - r))),
            x1 = std::min(m_frame.width() - 1, static_cast<int>(q.x + r));
  const int y0 = std::max(0, static_cast<int>(std::floor(q.y - r))),
            y1 = std::min(m_frame.height() - 1, static_cast<int>(q.y + r));
  for(int y = y0; y <= y1; ++y)
    for(int x = x0; x <= x1; ++x)
      if(q.depth <= m_frame.depth(m_frame.index(x, y)) + depth_tolerance())
        return true;
  return false;
}

bool Surface_renderer::surface_point_at(double x, double y, std::uint32_t& face,
                                        std::array<double, 3>& barycentric) const
{
  if(!m_rasterized || !(x >= 0. && y >= 0. && x < m_frame.width() && y < m_frame.height()))
    return false;
  const std::uint32_t f = m_frame.face(m_frame.index(static_cast<int>(x), static_cast<int>(y)));
  if(f == Surface_frame::no_face)
    return false;
  const Triangle_indices& t = m_surface->triangles()[f];
  std::array<double, 3> l;
  if(!projected_barycentric(m_frame.projected[t[0]], m_frame.projected[t[1]], m_frame.projected[t[2]], x, y,
                            m_frame.camera.orthographic, l))
    l = {1. / 3, 1. / 3, 1. / 3};
  face = f;
  barycentric = l;
  return true;
}

namespace {

/// What shading needs per triangle: which side of its chosen copy faces the eye, its unit normal,
/// and (smooth shading) the cover vertices of its chosen copy with their normals.
struct Shading_data
{
  std::vector<std::int8_t> front;
  std::vector<Vec> face_normal;
  std::vector<Vec> cover_normal;
  std::vector<std::array<std::uint32_t, 3>> corner_vertex; ///< per face, in increasing base-vertex order
};

Shading_data shading_data(const Surface& surface, const Section& section, const Camera& camera, bool smooth,
                          int workers)
{
  const Triangle_soup& soup = surface.soup();
  const std::size_t F = soup.triangles.size();
  Shading_data data;
  // Side of every triangle's chosen copy as seen from the eye, from the chosen vertex order.
  data.front.assign(F, 0);
  data.face_normal.assign(F, Vec{0., 0., 0.});
  internal::parallel_chunks(F, workers, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f) {
      const Triangle_indices& t = soup.triangles[f];
      if(!has_distinct_vertices(t))
        continue;
      int parity;
      const auto s = sorted_vertices(t, parity);
      const int chosen = section.is_reversed(static_cast<std::uint32_t>(f)) ? -parity : parity;
      // Normals from the normalized points (exact scaling: the same directions, no overflow).
      const Vec n = scaled(canonical_normal(surface.normalized_points(), s), chosen);
      const Vec to_eye = camera.orthographic ? scaled(camera.forward, -1.)
                                             : sub(camera.eye, camera.to_camera_units(soup.points[s[0]]));
      data.front[f] = dot(n, to_eye) > 0. ? 1 : 0;
      data.face_normal[f] = normalized(n);
    }
  });
  if(!smooth)
    return data;
  // Oriented vertex normals: one per cover vertex, accumulated over the cover's consistently
  // oriented one-ring. The two lifts of a base vertex get opposite normals, and a chosen copy
  // reads the lift it contains, so nothing is ever averaged across the seam.
  data.cover_normal = internal::cover_vertex_normals(surface);
  data.corner_vertex.assign(F, {Surface::invalid, Surface::invalid, Surface::invalid});
  for(std::uint32_t f = 0; f < F; ++f) {
    const Triangle_indices& t = soup.triangles[f];
    if(!has_distinct_vertices(t))
      continue;
    int parity;
    const auto s = sorted_vertices(t, parity);
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t j = t[0] == s[k] ? 0 : t[1] == s[k] ? 1 : 2;
      data.corner_vertex[f][k] = surface.corner_lift(3 * f + j, section.is_reversed(f));
    }
  }
  return data;
}

/// Shades the samples of a frame into RGBA bytes (two-sided colours, Lambert, ambient, highlight).
class Sample_shader
{
public:
  Sample_shader(const Surface_frame& frame, const Triangle_soup& soup, const Render_options& options,
                const Shading_data& data, const Vec& light, const std::vector<float>& intensity,
                const std::vector<Color_rgba8>& colors, const Color_rgba8& background)
    : m_frame(frame)
    , m_soup(soup)
    , m_options(options)
    , m_data(data)
    , m_light(light)
    , m_half(normalized(internal::add(light, scaled(frame.camera.forward, -1.))))
    , m_intensity(intensity)
    , m_modulated(intensity.size() == frame.keys.size())
    , m_colors(colors)
    , m_colored(colors.size() == frame.keys.size())
    , m_background(background)
  {}

  /// shades rows [row_begin, row_end) into `samples`, counting covered and front samples
  void shade_rows(std::size_t row_begin, std::size_t row_end, std::uint8_t* samples, std::size_t& covered,
                  std::size_t& fronts) const
  {
    for(std::size_t j = row_begin; j < row_end; ++j)
      for(int i = 0; i < m_frame.width(); ++i) {
        const std::size_t sample = m_frame.index(i, static_cast<int>(j));
        std::uint8_t* out = samples + 4 * sample;
        const std::uint32_t f = m_frame.face(sample);
        if(f == Surface_frame::no_face) {
          for(int k = 0; k < 4; ++k)
            out[k] = m_background[k];
          continue;
        }
        ++covered;
        fronts += m_data.front[f];
        shade(sample, f, i + 0.5, static_cast<double>(j) + 0.5, out);
      }
  }

private:
  /// the smooth normal at sample coordinates (px, py) of face `f`, or the face normal
  Vec normal_at(std::uint32_t f, double px, double py) const
  {
    Vec n = m_data.face_normal[f];
    if(!m_options.smooth_shading)
      return n;
    int parity;
    const auto s = sorted_vertices(m_soup.triangles[f], parity);
    std::array<double, 3> l;
    if(!projected_barycentric(m_frame.projected[s[0]], m_frame.projected[s[1]], m_frame.projected[s[2]], px, py,
                              m_frame.camera.orthographic, l))
      return n;
    Vec m{0., 0., 0.};
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d)
        m[d] += l[k] * m_data.cover_normal[m_data.corner_vertex[f][k]][d];
    if(dot(m, m) > 1e-12)
      n = normalized(m);
    return n;
  }

  void shade(std::size_t sample, std::uint32_t f, double px, double py, std::uint8_t* out) const
  {
    Vec n = normal_at(f, px, py);
    if(!m_data.front[f])
      n = scaled(n, -1.);
    const double diffuse = std::max(0., dot(n, m_light));
    const double h1 = std::max(0., dot(n, m_half)), h2 = h1 * h1, h4 = h2 * h2, h8 = h4 * h4, h32 = h8 * h8 * h8 * h8;
    const double highlight = m_options.specular * h32 * h8; // exponent 40
    double factor = m_options.ambient + (1. - m_options.ambient) * diffuse;
    if(m_modulated)
      factor *= std::clamp(static_cast<double>(m_intensity[sample]), 0., 2.);
    const Color_rgba8& side = m_data.front[f] ? m_options.front_color : m_options.back_color;
    const Color_rgba8& base = m_colored && m_colors[sample][3] != 0 ? m_colors[sample] : side;
    for(int k = 0; k < 3; ++k)
      out[k] = to_byte(base[k] * factor + 255. * highlight);
    out[3] = 255;
  }

  const Surface_frame& m_frame;
  const Triangle_soup& m_soup;
  const Render_options& m_options;
  const Shading_data& m_data;
  Vec m_light, m_half;
  const std::vector<float>& m_intensity;
  bool m_modulated;
  const std::vector<Color_rgba8>& m_colors;
  bool m_colored;
  Color_rgba8 m_background;
};

/// runs `job(t, begin, end)` for `workers` bands of `rows` rows, the last one on this thread
template <typename Job>
void run_row_bands(std::size_t rows, int workers, const Job& job)
{
  std::vector<std::thread> threads;
  for(int t = 0; t < workers; ++t) {
    const std::size_t begin = rows * t / workers, end = rows * (t + 1) / workers;
    auto band = [&job, t, begin, end] { job(t, begin, end); };
    if(t + 1 == workers) {
      band();
      continue;
    }
    try {
      threads.emplace_back(band);
    } catch(const std::system_error&) {
      band();
    }
  }
  for(auto& t : threads)
    t.join();
}

/// Box filter of the samples down to the output size, averaging premultiplied colour.
Image downsample(const Surface_frame& frame, const std::vector<std::uint8_t>& samples, int width, int height, int s,
                 const Color_rgba8& background, int workers)
{
  Image result(width, height);
  internal::parallel_chunks(static_cast<std::size_t>(height), workers, [&](std::size_t row_begin, std::size_t row_end) {
    for(std::size_t y = row_begin; y < row_end; ++y)
      for(int x = 0; x < width; ++x) {
        double acc[4] = {0., 0., 0., 0.};
        for(int dy = 0; dy < s; ++dy)
          for(int dx = 0; dx < s; ++dx) {
            const std::uint8_t* p = samples.data() + 4 * frame.index(x * s + dx, static_cast<int>(y) * s + dy);
            const double alpha = p[3];
            for(int k = 0; k < 3; ++k)
              acc[k] += p[k] * alpha;
            acc[3] += alpha;
          }
        Color_rgba8 c;
        for(int k = 0; k < 3; ++k)
          c[k] = acc[3] > 0. ? to_byte(acc[k] / acc[3]) : background[k];
        c[3] = to_byte(acc[3] / (s * s));
        result.set(x, static_cast<int>(y), c);
      }
  });
  return result;
}

struct Edge_counts
{
  std::size_t seams = 0, boundary = 0, nonmanifold = 0;
};

/// What `draw_overlays()` draws over the shaded samples.
struct Overlays
{
  const std::vector<Render_polyline>& polylines;
  const std::vector<Render_marker>& markers;
  int supersampling;
  double depth_tolerance;
};

/// draws the selected edge classes, then the polylines and markers, into the samples (in sample
/// units); returns how many edges each class has
Edge_counts draw_overlays(const Surface& surface, const Section& section, const Surface_frame& frame,
                          const Render_options& o, const Overlays& overlays, std::vector<std::uint8_t>& samples)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const Camera& camera = frame.camera;
  const int supersampling = overlays.supersampling;
  Overlay_painter painter(frame, samples, overlays.depth_tolerance);
  const double radius = 0.5 * o.line_width * supersampling;
  const auto draw_edges = [&](int kind, const Color_rgba8& color, bool draw) {
    std::size_t count = 0;
    for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
      const std::uint32_t degree = connectivity.edge_degree(e);
      const bool selected = kind == 0 ? degree == 1 : kind == 1 ? degree >= 3 : section.is_seam_edge(connectivity, e);
      if(!selected)
        continue;
      ++count;
      if(draw) {
        const auto [u, v] = connectivity.edge_vertices(e);
        painter.segment(frame.projected[u], frame.projected[v], radius, color);
      }
    }
    return count;
  };
  Edge_counts counts;
  counts.boundary = draw_edges(0, o.boundary_color, o.draw_boundary);
  counts.nonmanifold = draw_edges(1, o.nonmanifold_color, o.draw_nonmanifold);
  counts.seams = draw_edges(2, o.seam_color, o.draw_seams);
  for(const Render_polyline& line : overlays.polylines) {
    const std::size_t n = line.points.size();
    const std::size_t segments = line.closed ? n : (n > 0 ? n - 1 : 0);
    for(std::size_t k = 0; k < segments && n >= 2; ++k)
      painter.segment(camera.project(line.points[k]), camera.project(line.points[(k + 1) % n]),
                      0.5 * std::clamp(line.width, 0.1, 64.) * supersampling, line.color);
  }
  for(const Render_marker& marker : overlays.markers)
    painter.disk(camera.project(marker.position), std::clamp(marker.radius, 0., 256.) * supersampling,
                 std::clamp(marker.outline_width, 0., 64.) * supersampling, marker.color, marker.outline);
  return counts;
}

} // namespace

Error_code Surface_renderer::finish(Image& image, Render_report* report)
{
  if(!m_rasterized)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Render_options& o = m_options;
  const Surface_frame& frame = m_frame;
  const int workers = internal::render_thread_count(o.threads);
  const Shading_data data = shading_data(*m_surface, *m_section, frame.camera, o.smooth_shading, workers);
  const Color_rgba8 background = o.transparent_background
                                     ? Color_rgba8{o.background[0], o.background[1], o.background[2], 0}
                                     : Color_rgba8{o.background[0], o.background[1], o.background[2], 255};
  const Sample_shader shader(frame, m_surface->soup(), o, data, light_direction(), m_intensity, m_colors, background);
  std::vector<std::uint8_t> samples(4 * static_cast<std::size_t>(frame.width()) * frame.height());
  std::vector<std::size_t> covered_count(static_cast<std::size_t>(workers), 0),
      front_count(static_cast<std::size_t>(workers), 0);
  run_row_bands(static_cast<std::size_t>(frame.height()), workers, [&](int t, std::size_t begin, std::size_t end) {
    shader.shade_rows(begin, end, samples.data(), covered_count[t], front_count[t]);
  });
  const Edge_counts edges = draw_overlays(*m_surface, *m_section, frame, o,
                                          {m_polylines, m_markers, m_supersampling, depth_tolerance()}, samples);
  image = downsample(frame, samples, o.width, o.height, m_supersampling, background, workers);

  if(report != nullptr) {
    std::size_t covered = 0, fronts = 0;
    for(int t = 0; t < workers; ++t) {
      covered += covered_count[t];
      fronts += front_count[t];
    }
    report->width = o.width;
    report->height = o.height;
    report->supersampling = m_supersampling;
    report->triangles = m_surface->number_of_faces() - m_surface->number_of_repeated_vertex_faces();
    report->visible_triangles = frame.visible_faces;
    report->seam_edges = edges.seams;
    report->boundary_edges = edges.boundary;
    report->nonmanifold_edges = edges.nonmanifold;
    report->covered_fraction = static_cast<double>(covered) / static_cast<double>(frame.keys.size());
    report->front_fraction = covered > 0 ? static_cast<double>(fronts) / static_cast<double>(covered) : 0.;
    report->seconds = now_seconds() - m_start_seconds;
  }
  return Error_code::OK;
}

Error_code render_surface(const Surface& surface, const Section& section, const Render_options& options, Image& image,
                          Render_report* report)
{
  Surface_renderer renderer(surface, section, options);
  const Error_code code = renderer.rasterize();
  if(code != Error_code::OK)
    return code;
  return renderer.finish(image, report);
}

namespace internal {

std::vector<Point_3d> cover_vertex_normals(const Surface& surface)
{
  // Oriented vertex normals: one per cover vertex, accumulated over the cover's consistently
  // oriented one-ring. A chosen copy reads the lift it contains, so nothing is ever averaged across
  // the seam.
  const Triangle_soup& soup = surface.soup();
  std::vector<Vec> cover_normal(surface.cover_connectivity().number_of_vertices(), Vec{0., 0., 0.});
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle_indices& t = soup.triangles[f];
    if(!has_distinct_vertices(t))
      continue;
    int parity;
    const auto sorted = sorted_vertices(t, parity);
    const Vec n = scaled(canonical_normal(surface.normalized_points(), sorted), parity); // normal of the stored order
    for(std::uint32_t j = 0; j < 3; ++j)
      for(int c = 0; c < 3; ++c) {
        cover_normal[surface.corner_lift(3 * f + j, false)][c] += n[c];
        cover_normal[surface.corner_lift(3 * f + j, true)][c] -= n[c];
      }
  }
  for(auto& n : cover_normal)
    n = normalized(n);
  return cover_normal;
}

std::vector<std::array<Point_3d, 3>> oriented_corner_normals(const Surface& surface, const Section& section)
{
  const Triangle_soup& soup = surface.soup();
  const std::size_t F = soup.triangles.size();
  const std::vector<Vec> cover_normal = cover_vertex_normals(surface);
  std::vector<std::array<Point_3d, 3>> out(F, {Vec{0., 0., 0.}, Vec{0., 0., 0.}, Vec{0., 0., 0.}});
  for(std::uint32_t f = 0; f < F; ++f) {
    if(!has_distinct_vertices(soup.triangles[f]))
      continue;
    for(std::uint32_t j = 0; j < 3; ++j)
      out[f][j] = cover_normal[surface.corner_lift(3 * f + j, section.is_reversed(f))];
  }
  return out;
}

} // namespace internal

Section display_section(const Surface& surface)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  Section section;
  orient_with_few_seams(connectivity, section);
  const Triangle_soup& soup = surface.soup();
  const std::size_t F = soup.triangles.size(), C = connectivity.number_of_components();
  // Enclosed volume of each closed, seam-free, manifold component in the chosen orientation.
  std::vector<double> volume(C, 0.);
  std::vector<std::uint8_t> closed(C, 1);
  for(std::uint32_t f = 0; f < F; ++f) {
    const std::uint32_t c = connectivity.face_component(f);
    if(c == Soup_connectivity::invalid)
      continue;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
      if(connectivity.edge_degree(e) != 2 || section.is_seam_edge(connectivity, e))
        closed[c] = 0;
    }
    Triangle_indices t = soup.triangles[f];
    if(section.is_reversed(f))
      std::swap(t[1], t[2]);
    const auto& q = surface.normalized_points(); // a product of three coordinates: keep it in range
    volume[c] += dot(q[t[0]], cross(q[t[1]], q[t[2]]));
  }
  for(std::uint32_t f = 0; f < F; ++f) {
    const std::uint32_t c = connectivity.face_component(f);
    if(c != Soup_connectivity::invalid && closed[c] && volume[c] < 0.)
      section.flip(f);
  }
  return section;
}

} // namespace ReSy
