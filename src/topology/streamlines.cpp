// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/streamlines.h>

#include "topology/face_charts.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <random>
#include <unordered_map>

namespace ReSy {

namespace {

constexpr double pi = 3.14159265358979323846;
using internal::Point_2d;
using internal::orientation_2;

/// parameters along an edge stay this far from its ends, so a tracer never sits on a vertex
constexpr double vertex_margin = 1e-7;
/// consecutive crossings without progress before a trace counts as stuck
constexpr int max_idle_crossings = 8;

double dot_2(const Point_2d& a, const Point_2d& b) { return a[0] * b[0] + a[1] * b[1]; }
Point_2d sub_2(const Point_2d& a, const Point_2d& b) { return {a[0] - b[0], a[1] - b[1]}; }
Point_2d add_scaled(const Point_2d& a, double t, const Point_2d& v) { return {a[0] + t * v[0], a[1] + t * v[1]}; }

bool unit_2(Point_2d& a)
{
  const double n = std::hypot(a[0], a[1]);
  if(!(n > 0.) || !std::isfinite(n))
    return false;
  a = {a[0] / n, a[1] / n};
  return true;
}

std::array<double, 3> clamp_barycentric(std::array<double, 3> b)
{
  double sum = 0.;
  for(double& x : b) {
    x = std::max(0., x);
    sum += x;
  }
  if(sum > 0.)
    for(double& x : b)
      x /= sum;
  else
    b = {{1. / 3, 1. / 3, 1. / 3}};
  return b;
}

/// How a straight move `x -> y` leaves the chart triangle.
struct Exit
{
  int side = -1;   ///< local side k (edge v_k -> v_{k+1}), -1 if y is inside
  double s = 0.;   ///< parameter of the crossing along the side
  double t = 0.;   ///< distance from x to the crossing
};

/*
 * The exit of the ray x -> y = x + remaining·v from the counter-clockwise chart triangle q. The
 * decisions are exact orientation tests on the chart coordinates: y is inside when it is left of
 * (or on) every side, and the ray leaves through the side whose tail is strictly right of the ray
 * and whose head is left of or on it (the one right-to-left side of the counter-clockwise cycle;
 * a vertex on the ray counts as left, which breaks ties consistently). The entry side (where x
 * lies) is skipped when the motion enters the triangle there, and is the exit when the motion
 * points back out. Where the crossing lies is then computed from the barycentric coordinate that
 * vanishes on the exit side (well conditioned even for a ray along the side, where intersecting
 * the two lines is not).
 */
Exit find_exit(const std::array<Point_2d, 3>& q, const std::array<Point_2d, 3>& gradient, const std::array<double, 3>& b,
               const Point_2d& x, const Point_2d& v, double remaining, int entry)
{
  Exit exit;
  const Point_2d y = add_scaled(x, remaining, v);
  // The distance to side k along the ray, from the barycentric coordinate that vanishes there.
  auto distance_to = [&](int k) {
    const int j = (k + 2) % 3;
    const double rate = dot_2(gradient[j], v);
    if(!(b[j] > 0.))
      return 0.;
    return rate < 0. ? -b[j] / rate : std::numeric_limits<double>::infinity();
  };
  auto place = [&](int k) {
    exit.side = k;
    exit.t = std::clamp(distance_to(k), 0., remaining);
    const double bk = std::max(0., b[k] + exit.t * dot_2(gradient[k], v));
    const double bk1 = std::max(0., b[(k + 1) % 3] + exit.t * dot_2(gradient[(k + 1) % 3], v));
    exit.s = bk + bk1 > 0. ? bk1 / (bk + bk1) : 0.5;
    exit.s = std::clamp(exit.s, vertex_margin, 1. - vertex_margin);
  };
  if(entry >= 0) {
    const Point_2d& a = q[entry];
    const Point_2d& c = q[(entry + 1) % 3];
    if(orientation_2(a, c, add_scaled(a, 1., v)) < 0) {
      // The field points back across the edge just crossed: leave through it where x is.
      place(entry);
      exit.t = 0.;
      return exit;
    }
  }
  bool inside = true;
  for(int k = 0; k < 3 && inside; ++k)
    if(k != entry && orientation_2(q[k], q[(k + 1) % 3], y) < 0)
      inside = false;
  if(inside)
    return exit;
  int o[3];
  for(int k = 0; k < 3; ++k)
    o[k] = orientation_2(x, y, q[k]);
  int chosen = -1;
  double best = std::numeric_limits<double>::infinity();
  for(int k = 0; k < 3; ++k)
    if(k != entry && o[k] < 0 && o[(k + 1) % 3] >= 0) {
      // Only rounding of x off its side can make two sides qualify: take the nearer crossing.
      place(k);
      if(exit.t < best) {
        best = exit.t;
        chosen = k;
      }
    }
  if(chosen < 0 || distance_to(chosen) >= remaining) {
    // The ray runs along a side line (its distance to that side is ill-conditioned, and no side
    // or only that one qualified): leave where a barycentric coordinate vanishes first, or stay.
    chosen = -1;
    best = remaining;
    for(int k = 0; k < 3; ++k) {
      if(k == entry)
        continue;
      const double t = distance_to(k);
      if(t < best) {
        best = t;
        chosen = k;
      }
    }
    if(chosen < 0)
      return Exit();
  }
  place(chosen);
  return exit;
}

} // namespace

const char* streamline_stop_name(Streamline_stop stop)
{
  switch(stop) {
  case Streamline_stop::LENGTH_LIMIT: return "LENGTH_LIMIT";
  case Streamline_stop::BOUNDARY: return "BOUNDARY";
  case Streamline_stop::SINGULAR_FACE: return "SINGULAR_FACE";
  case Streamline_stop::WEAK_FIELD: return "WEAK_FIELD";
  case Streamline_stop::SHARP_TURN: return "SHARP_TURN";
  case Streamline_stop::CLOSED: return "CLOSED";
  case Streamline_stop::STEP_LIMIT: return "STEP_LIMIT";
  case Streamline_stop::REVISITS: return "REVISITS";
  case Streamline_stop::STUCK: return "STUCK";
  case Streamline_stop::DEGENERATE_FACE: return "DEGENERATE_FACE";
  }
  return "UNKNOWN";
}

Streamline_tracer::Streamline_tracer(const Reflection_field& field, const Streamline_options& options)
  : m_field(&field), m_options(options)
{
  if(field.is_empty())
    return;
  const Field_surface& surface = field.surface();
  m_charts = std::make_unique<internal::Face_charts>(surface);
  compute_singularities(field, m_singularities);
  m_step = options.step > 0. ? options.step : 0.25 * surface.mean_edge_length();
  double area = 0.;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    area += surface.face_area(f);
  m_max_length = options.max_length > 0. ? options.max_length : 10. * std::sqrt(area);
  double sum = 0.;
  std::size_t count = 0;
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v)) {
      sum += std::norm(field.representative(v));
      ++count;
    }
  m_weak = options.weak_field * (count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.);
}

Streamline_tracer::~Streamline_tracer() = default;

bool Streamline_tracer::closest_member(std::uint32_t face, const std::array<double, 3>& b, const std::array<double, 2>& d,
                                       std::array<double, 2>& member) const
{
  const std::complex<double> u = m_field->face_representative(face, b);
  const double modulus = std::abs(u);
  if(!(modulus > m_weak) || !std::isfinite(modulus))
    return false;
  const int n = m_field->symmetry();
  const double theta0 = std::arg(u) / n;
  const double phi = std::atan2(d[1], d[0]);
  const double j = std::round((phi - theta0) * n / (2 * pi));
  const double theta = theta0 + 2 * pi * j / n;
  member = {std::cos(theta), std::sin(theta)};
  return true;
}

Streamline_stop Streamline_tracer::trace_from(std::uint32_t face, const std::array<double, 3>& barycentric,
                                              std::array<double, 2> d, int sign, bool leave_straight, Streamline& line) const
{
  if(!m_charts || face >= m_charts->number_of_faces())
    return Streamline_stop::DEGENERATE_FACE;
  const internal::Face_charts& charts = *m_charts;
  const auto& numerators = m_singularities.face_numerators;
  std::uint32_t f = face;
  std::array<double, 3> b = barycentric;
  Point_2d x = charts.to_chart(f, b);
  if(!unit_2(d))
    return Streamline_stop::WEAK_FIELD;
  const Point_2d seed_x = x;
  const Point_2d seed_motion{sign * d[0], sign * d[1]};
  const std::uint32_t seed_face = face;
  int entry = -1;
  double length = 0.;
  int idle = 0;
  int crossings = 0;
  std::unordered_map<std::uint32_t, int> visits;
  visits[f] = 1;
  const double cos_turn = std::cos(m_options.max_turn_degrees * pi / 180.);
  const double close_tolerance = 0.3 * m_step;
  auto push = [&](std::uint32_t in_face, const std::array<double, 3>& at) {
    line.points.push_back(charts.point(in_face, at));
    line.faces.push_back(in_face);
  };
  // Closing test on a straight piece x -> y of the seed face: passes within the tolerance of the
  // seed, in the seed's direction, after a real excursion. Returns the fraction of the piece up to
  // the point nearest to the seed, or a negative number.
  auto closes = [&](const Point_2d& from, const Point_2d& to, const Point_2d& motion, double travelled) {
    if(!m_options.detect_closed || f != seed_face || travelled < 4. * m_step)
      return -1.;
    if(dot_2(motion, seed_motion) < std::cos(pi / 6))
      return -1.;
    const Point_2d segment = sub_2(to, from);
    const double length2 = dot_2(segment, segment);
    const double t = length2 > 0. ? std::clamp(dot_2(sub_2(seed_x, from), segment) / length2, 0., 1.) : 0.;
    const Point_2d nearest = add_scaled(from, t, segment);
    return std::hypot(nearest[0] - seed_x[0], nearest[1] - seed_x[1]) <= close_tolerance ? t : -1.;
  };
  auto close_line = [&](double piece) {
    line.length += piece;
    line.points.push_back(charts.point(seed_face, charts.to_barycentric(seed_face, seed_x)));
    line.faces.push_back(f);
    return Streamline_stop::CLOSED;
  };

  if(!charts.is_proper(f))
    return Streamline_stop::DEGENERATE_FACE;
  for(int steps = 0;; ++steps) {
    if(steps >= m_options.max_steps)
      return Streamline_stop::STEP_LIMIT;
    if(length >= m_max_length * (1. - 1e-12))
      return Streamline_stop::LENGTH_LIMIT;
    const double h = std::min(m_step, m_max_length - length);
    Point_2d direction;
    if(steps == 0 && leave_straight)
      direction = d;
    else {
      Point_2d d1;
      if(!closest_member(f, b, d, d1))
        return Streamline_stop::WEAK_FIELD;
      const Point_2d xm = add_scaled(x, 0.5 * h * sign, d1);
      Point_2d d2;
      if(!closest_member(f, charts.to_barycentric(f, xm), d1, d2))
        d2 = d1;
      if(steps > 0 && dot_2(d, d2) < cos_turn)
        return Streamline_stop::SHARP_TURN;
      direction = d2;
    }
    d = direction;
    double remaining = h;
    while(true) {
      const Point_2d v{sign * d[0], sign * d[1]};
      const std::array<Point_2d, 3> q{{charts.corner(f, 0), charts.corner(f, 1), charts.corner(f, 2)}};
      const Exit exit = find_exit(q, charts.barycentric_gradients(f), charts.to_barycentric(f, x), x, v, remaining, entry);
      if(exit.side < 0) {
        const Point_2d y = add_scaled(x, remaining, v);
        if(const double closed = closes(x, y, v, length + remaining); closed >= 0.)
          return close_line(closed * remaining);
        length += remaining;
        line.length += remaining;
        x = y;
        b = clamp_barycentric(charts.to_barycentric(f, y));
        push(f, b);
        break;
      }
      // Cross side exit.side of f at parameter s.
      const int k = exit.side;
      std::array<double, 3> on_edge{0., 0., 0.};
      on_edge[k] = 1. - exit.s;
      on_edge[(k + 1) % 3] = exit.s;
      const Point_2d crossing = charts.to_chart(f, on_edge);
      // The arc length is what the polyline really covers (the crossing is clamped off the vertices).
      const double travelled = std::min(remaining, std::hypot(crossing[0] - x[0], crossing[1] - x[1]));
      if(const double closed = closes(x, crossing, v, length + travelled); closed >= 0.)
        return close_line(closed * travelled);
      remaining -= travelled;
      length += travelled;
      line.length += travelled;
      push(f, on_edge);
      const std::uint32_t side = 3 * f + static_cast<std::uint32_t>(k);
      const std::uint32_t other = charts.opposite_side(side);
      if(other == internal::Face_charts::invalid)
        return Streamline_stop::BOUNDARY;
      if(++crossings > m_options.max_crossings)
        return Streamline_stop::STEP_LIMIT;
      idle = travelled > 1e-9 * m_step ? 0 : idle + 1;
      if(idle > max_idle_crossings)
        return Streamline_stop::STUCK;
      ++line.edge_crossings;
      line.seam_crossings += charts.is_seam_side(side) ? 1 : 0;
      Point_2d carried = charts.hinge(side, d);
      if(!unit_2(carried))
        return Streamline_stop::STUCK;
      d = carried;
      b = charts.across(side, exit.s);
      f = other / 3;
      entry = static_cast<int>(other % 3);
      x = charts.to_chart(f, b);
      if(++visits[f] > m_options.max_face_visits)
        return Streamline_stop::REVISITS;
      if(!charts.is_proper(f))
        return Streamline_stop::DEGENERATE_FACE;
      if(m_options.stop_at_singular_faces && numerators[f] != 0)
        return Streamline_stop::SINGULAR_FACE;
      if(remaining <= 0.)
        break;
    }
    // The entry side stays known until the tracer moves into the interior.
    if(entry >= 0 && b[(entry + 2) % 3] > 0.)
      entry = -1;
  }
}

Error_code Streamline_tracer::trace(const Streamline_seed& seed, Streamline& line) const
{
  line = Streamline();
  if(m_field->is_empty() || seed.face >= m_field->surface().number_of_faces())
    return Error_code::ERROR_INVALID_ARGUMENT;
  for(double x : seed.barycentric)
    if(!std::isfinite(x) || x < -1e-12)
      return Error_code::ERROR_INVALID_ARGUMENT;
  const std::array<double, 3> b = clamp_barycentric(seed.barycentric);
  const int n = m_field->symmetry();
  line.seed_face = seed.face;
  line.member = ((seed.member % n) + n) % n;
  line.family = line.member % streamline_families(n);
  line.points.push_back(m_charts->point(seed.face, b));
  const std::complex<double> u = m_field->face_representative(seed.face, b);
  if(!(std::abs(u) > m_weak)) {
    line.stop_backward = line.stop_forward = Streamline_stop::WEAK_FIELD;
    return Error_code::OK;
  }
  const double theta = std::arg(u) / n + 2 * pi * line.member / n;
  const std::array<double, 2> d{std::cos(theta), std::sin(theta)};
  Streamline forward;
  forward.points.push_back(line.points.front());
  line.stop_forward = trace_from(seed.face, b, d, +1, false, forward);
  Streamline backward;
  backward.points.push_back(line.points.front());
  if(seed.both_directions && line.stop_forward != Streamline_stop::CLOSED)
    line.stop_backward = trace_from(seed.face, b, d, -1, false, backward);
  else
    line.stop_backward = line.stop_forward == Streamline_stop::CLOSED ? Streamline_stop::CLOSED : Streamline_stop::LENGTH_LIMIT;
  line.points.assign(backward.points.rbegin(), backward.points.rend());
  line.faces.assign(backward.faces.rbegin(), backward.faces.rend());
  line.seed_point = line.points.size() - 1;
  line.points.insert(line.points.end(), forward.points.begin() + 1, forward.points.end());
  line.faces.insert(line.faces.end(), forward.faces.begin(), forward.faces.end());
  line.length = forward.length + backward.length;
  line.seam_crossings = forward.seam_crossings + backward.seam_crossings;
  line.edge_crossings = forward.edge_crossings + backward.edge_crossings;
  return Error_code::OK;
}

Error_code trace_streamlines(const Reflection_field& field, const Streamline_placement& placement,
                             const Streamline_options& options, std::vector<Streamline>& lines)
{
  lines.clear();
  if(field.is_empty() || field.symmetry() < 1)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Streamline_tracer tracer(field, options);
  const Field_surface& surface = field.surface();
  const internal::Face_charts& charts = tracer.charts();
  const int n = field.symmetry();
  const int families = streamline_families(n);
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  // A triangle remembers which families have crossed it (families beyond 64 are not tracked).
  std::vector<std::uint64_t> occupied(F, 0);
  auto family_in_face = [&](std::uint32_t f, const Point_2d& motion) {
    const std::complex<double> u = field.face_representative(f, {{1. / 3, 1. / 3, 1. / 3}});
    const double theta0 = std::arg(u) / n;
    const double phi = std::atan2(motion[1], motion[0]);
    // For odd N a backward segment runs against its member: use whichever of ±motion is closer.
    double best = 1e300;
    int family = 0;
    for(const double a : {phi, phi + pi}) {
      const double x = (a - theta0) * n / (2 * pi);
      const double j = std::round(x);
      if(std::abs(x - j) < best) {
        best = std::abs(x - j);
        const long m = ((static_cast<long>(j) % n) + n) % n;
        family = static_cast<int>(m % families);
      }
      if(n % 2 == 0)
        break;
    }
    return family;
  };
  std::vector<std::uint32_t> order(F);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(placement.seed);
  std::shuffle(order.begin(), order.end(), rng);
  const auto& numerators = tracer.singularities().face_numerators;
  for(std::uint32_t f : order) {
    if(lines.size() >= placement.lines)
      break;
    if(numerators[f] != 0 || !charts.is_proper(f))
      continue;
    for(int family = 0; family < families && lines.size() < placement.lines; ++family) {
      if(family < 64 && (occupied[f] >> family & 1u))
        continue;
      Streamline_seed seed;
      seed.face = f;
      seed.member = family;
      Streamline line;
      if(tracer.trace(seed, line) != Error_code::OK || line.points.size() < 2)
        continue;
      for(std::size_t i = 0; i + 1 < line.points.size(); ++i) {
        const std::uint32_t g = line.faces[i];
        Vector_3d delta{line.points[i + 1][0] - line.points[i][0], line.points[i + 1][1] - line.points[i][1],
                        line.points[i + 1][2] - line.points[i][2]};
        Point_2d motion = charts.to_2d(g, delta);
        if(!unit_2(motion))
          continue;
        const int fam = family_in_face(g, motion);
        if(fam < 64)
          occupied[g] |= std::uint64_t(1) << fam;
      }
      if(family < 64)
        occupied[f] |= std::uint64_t(1) << family;
      lines.push_back(std::move(line));
    }
  }
  return Error_code::OK;
}

Error_code write_streamlines_obj(const std::string& path, const std::vector<Streamline>& lines)
{
  std::ofstream out(path);
  if(!out)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  out << "# ReSy streamlines: " << lines.size() << " polylines\n" << std::setprecision(10);
  for(const Streamline& line : lines)
    for(const Point_3d& p : line.points)
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  std::size_t base = 1;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    const Streamline& line = lines[i];
    out << "# line " << i << " family " << line.family << " member " << line.member << " length " << line.length
        << " stops " << streamline_stop_name(line.stop_backward) << ' ' << streamline_stop_name(line.stop_forward) << '\n';
    if(line.points.size() >= 2) {
      out << 'l';
      for(std::size_t k = 0; k < line.points.size(); ++k)
        out << ' ' << base + k;
      out << '\n';
    }
    base += line.points.size();
  }
  out.close();
  return out ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

} // namespace ReSy
