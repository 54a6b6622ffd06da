// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/streamlines.h>

#include "field/surface_walker.h"
#include "internal/geometry.h"
#include "topology/polyline_obj.h"

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>

namespace ReSy {

namespace {

using internal::clamp_barycentric;
using internal::pi;
using internal::Point_2d;
using internal::Walk_event;
using internal::Walk_exit;
using internal::Walker_position;

/// consecutive crossings without progress before a trace counts as stuck
constexpr int max_idle_crossings = 8;

using internal::add_scaled;
using internal::dot_2;

Point_2d sub_2(const Point_2d& a, const Point_2d& b) { return {a[0] - b[0], a[1] - b[1]}; }

} // namespace

struct Streamline_tracer::Walk
{
  internal::Face_charts charts;
  internal::Surface_walker walker;
  explicit Walk(const Field_surface& surface)
    : charts(surface)
    , walker(charts)
  {}
};

/// One trace from a seed (`trace_from()`): the walker and what the stop tests need.
struct Streamline_tracer::Trace
{
  const Streamline_tracer& tracer;
  const internal::Face_charts& charts;
  const internal::Surface_walker& walker;
  const Streamline_options& options;
  Streamline& line;
  const int sign;
  Walker_position at;
  Point_2d d; ///< the member followed (its chart vector in `at.face`)
  Point_2d seed_x{}, seed_motion{};
  std::uint32_t seed_face = 0;
  double length = 0.;
  int idle = 0;
  int crossings = 0;
  std::unordered_map<std::uint32_t, int> visits;
  double cos_turn = 0., close_tolerance = 0.;

  Trace(const Streamline_tracer& t, std::uint32_t face, const std::array<double, 3>& b, const Point_2d& direction,
        int s, Streamline& out)
    : tracer(t)
    , charts(t.m_walk->charts)
    , walker(t.m_walk->walker)
    , options(t.m_options)
    , line(out)
    , sign(s)
    , at(walker.position(face, b))
    , d(direction)
  {}

  void push(std::uint32_t face, const std::array<double, 3>& b)
  {
    line.points.push_back(charts.point(face, b));
    line.faces.push_back(face);
  }

  /// Closing test on a straight piece x -> y of the seed face: passes within the tolerance of the
  /// seed, in the seed's direction, after a real excursion. Returns the fraction of the piece up
  /// to the point nearest to the seed, or a negative number.
  double closes(const Point_2d& from, const Point_2d& to, const Point_2d& motion, double travelled) const
  {
    if(!options.detect_closed || at.face != seed_face || travelled < 4. * tracer.m_step)
      return -1.;
    if(dot_2(motion, seed_motion) < std::cos(pi / 6))
      return -1.;
    const Point_2d segment = sub_2(to, from);
    const double length2 = dot_2(segment, segment);
    const double t = length2 > 0. ? std::clamp(dot_2(sub_2(seed_x, from), segment) / length2, 0., 1.) : 0.;
    const Point_2d nearest = add_scaled(from, t, segment);
    return std::hypot(nearest[0] - seed_x[0], nearest[1] - seed_x[1]) <= close_tolerance ? t : -1.;
  }

  Streamline_stop close_line(double piece)
  {
    line.length += piece;
    line.points.push_back(charts.point(seed_face, charts.to_barycentric(seed_face, seed_x)));
    line.faces.push_back(at.face);
    return Streamline_stop::CLOSED;
  }

  /// the direction of step `steps` of length `h` (midpoint rule), or false with `stop` set
  bool next_direction(int steps, bool leave_straight, double h, Point_2d& direction, Streamline_stop& stop) const
  {
    if(steps == 0 && leave_straight) {
      direction = d;
      return true;
    }
    Point_2d d1;
    if(!tracer.closest_member(at.face, at.barycentric, d, d1)) {
      stop = Streamline_stop::WEAK_FIELD;
      return false;
    }
    const Point_2d xm = add_scaled(at.x, 0.5 * h * sign, d1);
    Point_2d d2;
    if(!tracer.closest_member(at.face, charts.to_barycentric(at.face, xm), d1, d2))
      d2 = d1;
    if(steps > 0 && dot_2(d, d2) < cos_turn) {
      stop = Streamline_stop::SHARP_TURN;
      return false;
    }
    direction = d2;
    return true;
  }

  /// the checks after crossing `side` (of the face left) by `travelled`; false with `stop` set
  bool entered(std::uint32_t side, double travelled, Streamline_stop& stop)
  {
    if(++crossings > options.max_crossings)
      stop = Streamline_stop::STEP_LIMIT;
    else if((idle = travelled > 1e-9 * tracer.m_step ? 0 : idle + 1) > max_idle_crossings)
      stop = Streamline_stop::STUCK;
    else {
      ++line.edge_crossings;
      line.seam_crossings += charts.is_seam_side(side, 3 * at.face + static_cast<std::uint32_t>(at.entry)) ? 1 : 0;
      if(++visits[at.face] > options.max_face_visits)
        stop = Streamline_stop::REVISITS;
      else if(!charts.is_proper(at.face))
        stop = Streamline_stop::DEGENERATE_FACE;
      else if(options.stop_at_singular_faces && tracer.m_singularities.face_numerators[at.face] != 0)
        stop = Streamline_stop::SINGULAR_FACE;
      else
        return true;
    }
    return false;
  }

  /// moves by `h` along the member; true when the step is done, false with `stop` set
  bool walk(double h, Streamline_stop& stop)
  {
    double remaining = h;
    while(true) {
      const Point_2d v{sign * d[0], sign * d[1]};
      const Walk_exit exit = walker.exit(at, v, remaining);
      if(exit.side < 0) {
        const Point_2d y = add_scaled(at.x, remaining, v);
        if(const double closed = closes(at.x, y, v, length + remaining); closed >= 0.) {
          stop = close_line(closed * remaining);
          return false;
        }
        length += remaining;
        line.length += remaining;
        walker.advance(at, v, remaining);
        push(at.face, at.barycentric);
        return true;
      }
      if(const double closed = closes(at.x, exit.crossing, v, length + exit.travelled); closed >= 0.) {
        stop = close_line(closed * exit.travelled);
        return false;
      }
      remaining -= exit.travelled;
      length += exit.travelled;
      line.length += exit.travelled;
      push(at.face, exit.on_edge);
      const std::uint32_t side = 3 * at.face + static_cast<std::uint32_t>(exit.side);
      const Walk_event event = walker.cross(at, exit, d);
      if(event != Walk_event::MOVED) {
        stop = event == Walk_event::BOUNDARY ? Streamline_stop::BOUNDARY : Streamline_stop::STUCK;
        return false;
      }
      if(!entered(side, exit.travelled, stop))
        return false;
      if(remaining <= 0.)
        return true;
    }
  }

  Streamline_stop run(bool leave_straight)
  {
    if(!internal::normalize_2(d))
      return Streamline_stop::WEAK_FIELD;
    seed_x = at.x;
    seed_motion = {sign * d[0], sign * d[1]};
    seed_face = at.face;
    visits[at.face] = 1;
    cos_turn = std::cos(options.max_turn_degrees * pi / 180.);
    close_tolerance = 0.3 * tracer.m_step;
    if(!charts.is_proper(at.face))
      return Streamline_stop::DEGENERATE_FACE;
    for(int steps = 0;; ++steps) {
      if(steps >= options.max_steps)
        return Streamline_stop::STEP_LIMIT;
      if(length >= tracer.m_max_length * (1. - 1e-12))
        return Streamline_stop::LENGTH_LIMIT;
      const double h = std::min(tracer.m_step, tracer.m_max_length - length);
      Streamline_stop stop = Streamline_stop::LENGTH_LIMIT;
      if(!next_direction(steps, leave_straight, h, d, stop) || !walk(h, stop))
        return stop;
      // The entry side stays known until the tracer moves into the interior.
      internal::Surface_walker::settle(at);
    }
  }
};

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
  : m_field(&field)
  , m_options(options)
{
  if(field.is_empty())
    return;
  const Field_surface& surface = field.surface();
  m_walk = std::make_unique<const Walk>(surface);
  [[maybe_unused]] const Error_code code = compute_singularities(field, m_singularities); // not empty (above)
  CGAL_assertion(code == Error_code::OK);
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

bool Streamline_tracer::closest_member(std::uint32_t face, const std::array<double, 3>& b,
                                       const std::array<double, 2>& d, std::array<double, 2>& member) const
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
                                              std::array<double, 2> d, int sign, bool leave_straight,
                                              Streamline& line) const
{
  if(!m_walk || face >= m_walk->charts.number_of_faces())
    return Streamline_stop::DEGENERATE_FACE;
  Trace trace(*this, face, barycentric, d, sign, line);
  return trace.run(leave_straight);
}

Point_3d Streamline_tracer::point(std::uint32_t face, const std::array<double, 3>& b) const
{
  if(!m_walk || face >= m_walk->charts.number_of_faces())
    return {0., 0., 0.};
  return m_walk->charts.point(face, b);
}

bool Streamline_tracer::is_degenerate(std::uint32_t face) const
{
  return !m_walk || face >= m_walk->charts.number_of_faces() || !m_walk->charts.is_proper(face);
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
  line.points.push_back(point(seed.face, b));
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
    line.stop_backward =
        line.stop_forward == Streamline_stop::CLOSED ? Streamline_stop::CLOSED : Streamline_stop::LENGTH_LIMIT;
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
    if(numerators[f] != 0 || tracer.is_degenerate(f))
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
        const Vector_3d delta = internal::sub(line.points[i + 1], line.points[i]);
        // The chart vector of the segment (the face frame of the field surface).
        Point_2d motion{internal::dot(delta, surface.face_e1(g)), internal::dot(delta, surface.face_e2(g))};
        if(!internal::normalize_2(motion))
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

Error_code write_streamlines_obj(const std::string& path, const std::vector<Streamline>& lines, bool segments)
{
  return internal::write_polylines_obj(
      path, "ReSy streamlines: " + std::to_string(lines.size()) + " polylines", lines.size(),
      [&](std::size_t i) -> const std::vector<Point_3d>& { return lines[i].points; },
      [&](std::size_t i, std::ostream& out) {
        const Streamline& line = lines[i];
        out << "# line " << i << " family " << line.family << " member " << line.member << " length " << line.length
            << " stops " << streamline_stop_name(line.stop_backward) << ' ' << streamline_stop_name(line.stop_forward)
            << '\n';
      },
      segments);
}

} // namespace ReSy
