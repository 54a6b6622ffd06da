// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/face_charts.h"
#include <ReSy/topology/streamlines.h>

#include "topology_test_support.h"

#include <algorithm>
#include <fstream>
#include <map>

using namespace topology_test;

namespace {

/// the member of the field at the centroid of `f` closest to the 3D direction `d`
int member_towards(const ReSy::Reflection_field& field, std::uint32_t f, const ReSy::Vector_3d& d)
{
  const auto members = field.member_directions_in_face(f, {{1. / 3, 1. / 3, 1. / 3}});
  int best = 0;
  double best_dot = -2.;
  for(std::size_t j = 0; j < members.size(); ++j) {
    const double c = members[j][0] * d[0] + members[j][1] * d[1] + members[j][2] * d[2];
    if(c > best_dot) {
      best_dot = c;
      best = static_cast<int>(j);
    }
  }
  return best;
}

/// the face of `soup` that contains the corners `a, b, c` in any order, with the barycentric
/// coordinates `w` of (a, b, c) rearranged to its stored order
std::pair<std::uint32_t, std::array<double, 3>> same_point(const ReSy::Triangle_soup& soup, std::uint32_t f,
                                                           const ReSy::Triangle_soup& other,
                                                           const std::array<double, 3>& w)
{
  const auto& t = soup.triangles[f];
  const auto& s = other.triangles[f];
  std::array<double, 3> b{};
  for(int k = 0; k < 3; ++k)
    for(int m = 0; m < 3; ++m)
      if(s[m] == t[k])
        b[m] = w[k];
  return {f, b};
}

double max_distance_to_line(const ReSy::Streamline& line, const ReSy::Point_3d& origin,
                            const ReSy::Vector_3d& direction)
{
  double worst = 0.;
  for(const auto& p : line.points) {
    const ReSy::Vector_3d w{p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    const double along = w[0] * direction[0] + w[1] * direction[1] + w[2] * direction[2];
    const ReSy::Vector_3d perp{w[0] - along * direction[0], w[1] - along * direction[1], w[2] - along * direction[2]};
    worst = std::max(worst, std::sqrt(perp[0] * perp[0] + perp[1] * perp[1] + perp[2] * perp[2]));
  }
  return worst;
}

} // namespace

TEST_CASE("Streamline_tracer: a constant field on a flat square gives a straight line from boundary to boundary")
{
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 20, 20));
  const double a = pi / 6;
  const ReSy::Vector_3d direction{std::cos(a), std::sin(a), 0.};
  for(int n : {1, 2, 4, 6}) {
    const auto field = field_from_directions(surface, n, [&](const ReSy::Point_3d&) { return direction; });
    const ReSy::Streamline_tracer tracer(field);
    const ReSy::internal::Face_charts charts(*surface);
    // The only singular triangles are at the four corners, whose quarter-disk stars the field
    // layer flattens to half-disks.
    for(const auto& s : tracer.singularities().singularities) {
      const auto c = tracer.point(s.face, {{1. / 3, 1. / 3, 1. / 3}});
      CHECK(std::min(c[0], 1. - c[0]) + std::min(c[1], 1. - c[1]) < 0.11);
    }
    // The centroid of a face near (0.5, 0.5).
    std::uint32_t seed_face = 0;
    double best = 1e9;
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f) {
      const auto p = tracer.point(f, {{1. / 3, 1. / 3, 1. / 3}});
      const double d = std::hypot(p[0] - 0.5, p[1] - 0.5);
      if(d < best) {
        best = d;
        seed_face = f;
      }
    }
    ReSy::Streamline_seed seed;
    seed.face = seed_face;
    seed.member = member_towards(field, seed_face, direction);
    ReSy::Streamline line;
    REQUIRE(tracer.trace(seed, line) == ReSy::Error_code::OK);
    INFO("N = " << n);
    CHECK(line.stop_forward == ReSy::Streamline_stop::BOUNDARY);
    CHECK(line.stop_backward == ReSy::Streamline_stop::BOUNDARY);
    const auto origin = line.points[line.seed_point];
    CHECK(max_distance_to_line(line, origin, direction) < 1e-9);
    // From boundary to boundary: x runs from 0 to 1 (the line meets the sides x = 0 and x = 1).
    CHECK(std::abs(line.points.front()[0]) < 1e-9);
    CHECK(std::abs(line.points.back()[0] - 1.) < 1e-9);
    CHECK(line.length == Approx(1. / std::cos(a)).epsilon(1e-9));
    REQUIRE(line.faces.size() + 1 == line.points.size());
    for(std::size_t i = 0; i < line.faces.size(); ++i) {
      // Both ends of every segment lie in its triangle (barycentric coordinates ≥ -1e-9).
      for(const auto& p : {line.points[i], line.points[i + 1]}) {
        const auto x = charts.to_2d(line.faces[i],
                                    {p[0] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][0],
                                     p[1] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][1],
                                     p[2] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][2]});
        const auto b = charts.to_barycentric(line.faces[i], x);
        CHECK(*std::min_element(b.begin(), b.end()) > -1e-9);
      }
    }
  }
}

TEST_CASE("Streamline_tracer: a tracer running along mesh edges and through vertices ends at the boundary")
{
  // The field is parallel to the grid rows, and the seed lies on a row edge: the line runs along
  // edges through vertices, the degenerate case of every crossing test.
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 10, 10));
  const ReSy::Vector_3d direction{1., 0., 0.};
  const auto field = field_from_directions(surface, 4, [&](const ReSy::Point_3d&) { return direction; });
  const ReSy::Streamline_tracer tracer(field);
  const auto& soup = surface->soup();
  int traced = 0;
  for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k) {
      const auto& p = soup.points[soup.triangles[f][k]];
      const auto& q = soup.points[soup.triangles[f][(k + 1) % 3]];
      // Rows next to the corners end in the corners' singular triangles.
      if(p[1] != q[1] || p[1] < 0.15 || p[1] > 0.85)
        continue;
      std::array<double, 3> b{0., 0., 0.};
      b[k] = 0.5;
      b[(k + 1) % 3] = 0.5;
      ReSy::Streamline_seed seed;
      seed.face = f;
      seed.barycentric = b;
      seed.member = member_towards(field, f, direction);
      ReSy::Streamline line;
      REQUIRE(tracer.trace(seed, line) == ReSy::Error_code::OK);
      CHECK(line.stop_forward == ReSy::Streamline_stop::BOUNDARY);
      CHECK(line.stop_backward == ReSy::Streamline_stop::BOUNDARY);
      CHECK(line.length == Approx(1.).epsilon(1e-6));
      for(const auto& x : line.points)
        CHECK(std::abs(x[1] - p[1]) < 1e-6);
      ++traced;
    }
  CHECK(traced > 20);
}

TEST_CASE("Streamline_tracer: a triangle without area is degenerate, and lines stop where they reach it")
{
  // A flat square with a triangle of zero area glued to a side of the boundary y = 0 (its third
  // vertex is the midpoint of that side): an exact orientation test tells it from the others.
  auto soup = ReSy_test::grid_surface("disk", 8, 8);
  std::uint32_t glued = ReSy::Field_surface::invalid;
  for(std::uint32_t f = 0; f < soup.triangles.size() && glued == ReSy::Field_surface::invalid; ++f)
    for(int k = 0; k < 3; ++k) {
      const auto a = soup.triangles[f][k], b = soup.triangles[f][(k + 1) % 3];
      const auto &p = soup.points[a], &q = soup.points[b];
      if(p[1] == 0. && q[1] == 0. && std::min(p[0], q[0]) > 0.3 && std::max(p[0], q[0]) < 0.7) {
        soup.points.push_back({0.5 * (p[0] + q[0]), 0., 0.});
        glued = static_cast<std::uint32_t>(soup.triangles.size());
        soup.triangles.push_back({b, a, static_cast<std::uint32_t>(soup.points.size() - 1)});
        break;
      }
    }
  REQUIRE(glued != ReSy::Field_surface::invalid);
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(soup, surface) == ReSy::Error_code::OK);
  const auto field = field_from_directions(surface, 4, [](const ReSy::Point_3d&) {
    return ReSy::Vector_3d{1., 0., 0.};
  });
  const ReSy::Streamline_tracer tracer(field);
  for(std::uint32_t f = 0; f < glued; ++f)
    CHECK_FALSE(tracer.is_degenerate(f));
  CHECK(tracer.is_degenerate(glued));
  CHECK(tracer.is_degenerate(glued + 1)); // not a face
  std::vector<ReSy::Streamline> lines;
  ReSy::Streamline_placement placement;
  placement.lines = 400;
  REQUIRE(ReSy::trace_streamlines(field, placement, ReSy::Streamline_options(), lines) == ReSy::Error_code::OK);
  int stopped = 0;
  for(const auto& l : lines) {
    CHECK(l.seed_face != glued);
    for(const std::uint32_t f : l.faces)
      CHECK(f != glued);
    const std::pair<ReSy::Streamline_stop, ReSy::Point_3d> ends[2] = {{l.stop_forward, l.points.back()},
                                                                      {l.stop_backward, l.points.front()}};
    for(const auto& [stop, end] : ends)
      if(stop == ReSy::Streamline_stop::DEGENERATE_FACE) {
        ++stopped;
        CHECK(std::abs(end[1]) < 1e-12); // it stops on the glued side
      }
  }
  CHECK(stopped > 0);
}

TEST_CASE("Streamline_tracer: a field along the circles of a prism closes exactly")
{
  // The prism is developable (every cone angle is 2π or π), so the interpolated field is exactly
  // the horizontal direction and the line is a horizontal polygon.
  const int sides = 24;
  const auto surface = surface_of(ReSy_test::grid_surface("cylinder", sides, 6));
  const auto field = field_from_directions(surface, 4, [](const ReSy::Point_3d& p) {
    return ReSy::Vector_3d{-p[1], p[0], 0.};
  });
  const ReSy::Streamline_tracer tracer(field);
  CHECK(tracer.singularities().singularities.empty());
  for(std::uint32_t f = 0; f < surface->number_of_faces(); f += 13) {
    const auto c = tracer.point(f, {{1. / 3, 1. / 3, 1. / 3}});
    ReSy::Streamline_seed seed;
    seed.face = f;
    seed.member = member_towards(field, f, {-c[1], c[0], 0.});
    ReSy::Streamline line;
    REQUIRE(tracer.trace(seed, line) == ReSy::Error_code::OK);
    CHECK(line.stop_forward == ReSy::Streamline_stop::CLOSED);
    CHECK(line.length == Approx(2. * sides * std::sin(pi / sides)).epsilon(1e-9));
    for(const auto& p : line.points)
      CHECK(std::abs(p[2] - c[2]) < 1e-9);
    CHECK(distance(line.points.front(), line.points.back()) < 1e-12);
  }
}

TEST_CASE("Streamline_tracer: a field along the parallels of a torus follows them")
{
  // On a curved mesh the interpolated field deviates from the parallels by O(h²) (the drift of
  // one turn is 0.14, 0.03, 0.009 at resolutions 16, 32, 64, whatever the step), so a line drifts
  // a little per turn; it must come back near its seed.
  const auto surface = surface_of(shape("torus", 48));
  const auto field = field_from_directions(surface, 4, [](const ReSy::Point_3d& p) {
    return ReSy::Vector_3d{-p[1], p[0], 0.};
  });
  int checked = 0;
  const ReSy::internal::Face_charts charts(*surface);
  for(std::uint32_t f = 0; f < surface->number_of_faces(); f += 397) {
    const auto c = charts.point(f, {{1. / 3, 1. / 3, 1. / 3}});
    const double rho = std::hypot(c[0], c[1]);
    ReSy::Streamline_options options;
    options.max_length = 2 * pi * rho;
    options.detect_closed = false;
    const ReSy::Streamline_tracer tracer(field, options);
    ReSy::Streamline_seed seed;
    seed.face = f;
    seed.member = member_towards(field, f, {-c[1], c[0], 0.});
    seed.both_directions = false;
    ReSy::Streamline line;
    REQUIRE(tracer.trace(seed, line) == ReSy::Error_code::OK);
    INFO("face " << f << " stop " << ReSy::streamline_stop_name(line.stop_forward));
    CHECK(line.stop_forward == ReSy::Streamline_stop::LENGTH_LIMIT);
    double z_drift = 0.;
    for(const auto& p : line.points)
      z_drift = std::max(z_drift, std::abs(p[2] - c[2]));
    CHECK(z_drift < 0.025);
    // The polyline is inscribed: one turn of the circle's length overshoots the seed a little.
    CHECK(distance(line.points.back(), c) < 0.05);
    ++checked;
  }
  CHECK(checked >= 10);
}

namespace {

/// the turn at every step of a line (radians), split by whether the step before crossed exactly
/// one edge, a seam or not, or stayed in one triangle (steps over several edges are left out)
void turns_of(const ReSy::internal::Face_charts& charts, const ReSy::Streamline& line, std::vector<double>& after_seam,
              std::vector<double>& after_edge, std::vector<double>& inside)
{
  auto chart_direction = [&](std::size_t i) {
    const std::uint32_t f = line.faces[i];
    const auto& p = line.points[i];
    const auto& q = line.points[i + 1];
    auto d = charts.to_2d(f, {q[0] - p[0], q[1] - p[1], q[2] - p[2]});
    const double n = std::hypot(d[0], d[1]);
    return std::pair<std::array<double, 2>, double>({d[0] / n, d[1] / n}, n);
  };
  bool seam = false;
  int edges = 0;
  for(std::size_t i = 1; i + 1 < line.points.size(); ++i) {
    const auto [a, la] = chart_direction(i - 1);
    const auto [b, lb] = chart_direction(i);
    if(!(la > 1e-9) || !(lb > 1e-9))
      continue;
    const std::uint32_t f = line.faces[i - 1], g = line.faces[i];
    std::array<double, 2> carried = a;
    if(f != g) {
      std::uint32_t side = ReSy::internal::Face_charts::invalid;
      for(std::uint32_t k = 0; k < 3; ++k)
        if(charts.opposite_side(3 * f + k) != ReSy::internal::Face_charts::invalid &&
           charts.opposite_side(3 * f + k) / 3 == g)
          side = 3 * f + k;
      if(side == ReSy::internal::Face_charts::invalid)
        continue; // a pass through a vertex
      seam = seam || charts.is_seam_side(side);
      ++edges;
      carried = charts.hinge(side, a);
      // Crossings happen inside a step, where the direction is carried unchanged.
      continue;
    }
    const double turn = std::acos(std::clamp(carried[0] * b[0] + carried[1] * b[1], -1., 1.));
    if(edges == 0)
      inside.push_back(turn);
    else if(edges == 1)
      (seam ? after_seam : after_edge).push_back(turn);
    seam = false;
    edges = 0;
  }
}

double mean_of(const std::vector<double>& x)
{
  double s = 0.;
  for(double v : x)
    s += v;
  return x.empty() ? 0. : s / static_cast<double>(x.size());
}

} // namespace

TEST_CASE("Streamline_tracer: streamlines do not depend on the stored vertex orders")
{
  for(const std::string name : {"klein-bottle", "boy", "mobius"}) {
    const auto soup = shape(name, 24);
    const auto reversed_soup = ReSy_test::randomly_reversed(soup, 0.4, 7);
    const auto surface = surface_of(soup);
    const auto reversed_surface = surface_of(reversed_soup);
    const auto field = smoothest(surface, 4);
    const auto copy = transferred(field, reversed_surface);
    ReSy::Streamline_options options;
    options.max_length = 4.;
    const ReSy::Streamline_tracer tracer(field, options);
    const ReSy::Streamline_tracer reversed_tracer(copy, options);
    int compared = 0;
    for(std::uint32_t f = 0; f < surface->number_of_faces(); f += 53) {
      if(tracer.singularities().face_numerators[f] != 0)
        continue;
      const std::array<double, 3> w{{0.2, 0.3, 0.5}};
      const auto c = tracer.point(f, w);
      const auto members = field.member_directions_in_face(f, w);
      ReSy::Streamline_seed seed;
      seed.face = f;
      seed.barycentric = w;
      seed.member = 1;
      ReSy::Streamline line;
      REQUIRE(tracer.trace(seed, line) == ReSy::Error_code::OK);
      ReSy::Streamline_seed other_seed;
      other_seed.face = f;
      other_seed.barycentric = same_point(soup, f, reversed_soup, w).second;
      const auto other_members = copy.member_directions_in_face(f, other_seed.barycentric);
      double best = -2.;
      for(std::size_t j = 0; j < other_members.size(); ++j) {
        const double d = other_members[j][0] * members[1][0] + other_members[j][1] * members[1][1] +
                         other_members[j][2] * members[1][2];
        if(d > best) {
          best = d;
          other_seed.member = static_cast<int>(j);
        }
      }
      REQUIRE(best > 1. - 1e-9);
      ReSy::Streamline other;
      REQUIRE(reversed_tracer.trace(other_seed, other) == ReSy::Error_code::OK);
      INFO(name << " face " << f);
      CHECK(distance(other.points[other.seed_point], c) < 1e-12);
      CHECK(other.stop_forward == line.stop_forward);
      CHECK(other.stop_backward == line.stop_backward);
      CHECK(std::abs(other.length - line.length) < 1e-6);
      CHECK(distance(other.points.front(), line.points.front()) < 1e-6);
      CHECK(distance(other.points.back(), line.points.back()) < 1e-6);
      ++compared;
    }
    CHECK(compared > 10);
  }
}

TEST_CASE("Streamline_tracer: a streamline turns no more where it crosses an orientation seam")
{
  // Seams are made at random (40% of the triangles reversed), so edges with and without a seam
  // are alike: a step after a seam crossing must turn like a step after any other crossing. (On
  // the shapes as generated the seam follows one special curve of the parametrization, and the
  // turns there are 1.6x larger because the geometry is, not the seam: the lines are the same
  // with random seams, see the test above.)
  for(const std::string name : {"klein-bottle", "mobius", "boy"}) {
    const auto surface = surface_of(ReSy_test::randomly_reversed(shape(name, 32), 0.4, 3));
    const auto field = smoothest(surface, 4);
    std::vector<ReSy::Streamline> lines;
    ReSy::Streamline_placement placement;
    placement.lines = 150;
    REQUIRE(ReSy::trace_streamlines(field, placement, ReSy::Streamline_options(), lines) == ReSy::Error_code::OK);
    const ReSy::internal::Face_charts charts(*surface);
    std::vector<double> after_seam, after_edge, inside;
    std::size_t seam_crossings = 0;
    for(const auto& line : lines) {
      turns_of(charts, line, after_seam, after_edge, inside);
      seam_crossings += line.seam_crossings;
    }
    INFO(name << ": " << seam_crossings << " seam crossings; mean turn of a step after a seam "
              << mean_of(after_seam) * 180 / pi << " deg (" << after_seam.size() << " steps), after other edges "
              << mean_of(after_edge) * 180 / pi << " deg (" << after_edge.size() << "), inside a triangle "
              << mean_of(inside) * 180 / pi << " deg (" << inside.size() << ")");
    REQUIRE(after_seam.size() > 500);
    CHECK(mean_of(after_seam) < 1.25 * mean_of(after_edge));
    CHECK(mean_of(after_seam) > 0.8 * mean_of(after_edge));
    auto percentile = [](std::vector<double> x, double q) {
      std::sort(x.begin(), x.end());
      return x[static_cast<std::size_t>(q * static_cast<double>(x.size() - 1))];
    };
    CHECK(percentile(after_seam, 0.95) < 1.5 * percentile(after_edge, 0.95));
  }
}

TEST_CASE("trace_streamlines: lines of one family do not cross")
{
  // Integral curves of one line family are disjoint away from singularities; check every pair of
  // segments of the same family in the same triangle with exact orientation tests. Triangles
  // within two vertex rings of a singular one, or where the representative is below 2% of its
  // RMS (near-zeros of the smoothest field), are left out: the field turns fast there, and
  // neither the tracer nor the family of a segment is accurate (a few crossings occur there on
  // the Klein bottle, between nearly parallel lines that all run into one singular triangle).
  for(const std::string name : {"sphere", "klein-bottle"}) {
    const auto surface = surface_of(shape(name, 24));
    const auto field = smoothest(surface, 4);
    std::vector<ReSy::Streamline> lines;
    ReSy::Streamline_placement placement;
    placement.lines = 120;
    REQUIRE(ReSy::trace_streamlines(field, placement, ReSy::Streamline_options(), lines) == ReSy::Error_code::OK);
    const ReSy::internal::Face_charts charts(*surface);
    struct Piece
    {
      std::size_t line;
      std::size_t index;
      std::array<double, 2> a, b;
      int family;
    };
    std::map<std::uint32_t, std::vector<Piece>> by_face;
    const int n = field.symmetry();
    const auto report = singularities_of(field);
    std::vector<char> near_singular_vertex(surface->number_of_vertices(), 0);
    for(const auto& s : report.singularities)
      for(std::uint32_t v : surface->soup().triangles[s.face])
        near_singular_vertex[v] = 1;
    {
      std::vector<char> grown = near_singular_vertex;
      for(const auto& t : surface->soup().triangles)
        if(near_singular_vertex[t[0]] || near_singular_vertex[t[1]] || near_singular_vertex[t[2]])
          grown[t[0]] = grown[t[1]] = grown[t[2]] = 1;
      near_singular_vertex = grown;
    }
    for(std::size_t l = 0; l < lines.size(); ++l)
      for(std::size_t i = 0; i + 1 < lines[l].points.size(); ++i) {
        const std::uint32_t f = lines[l].faces[i];
        const auto& t = surface->soup().triangles[f];
        if(near_singular_vertex[t[0]] || near_singular_vertex[t[1]] || near_singular_vertex[t[2]] ||
           std::abs(field.face_representative(f, {{1. / 3, 1. / 3, 1. / 3}})) < 0.02)
          continue;
        const auto& o = surface->soup().points[t[0]];
        const auto& p = lines[l].points[i];
        const auto& q = lines[l].points[i + 1];
        const auto a = charts.to_2d(f, {p[0] - o[0], p[1] - o[1], p[2] - o[2]});
        const auto b = charts.to_2d(f, {q[0] - o[0], q[1] - o[1], q[2] - o[2]});
        if(std::hypot(b[0] - a[0], b[1] - a[1]) < 1e-12)
          continue;
        const double theta0 = std::arg(field.face_representative(f, {{1. / 3, 1. / 3, 1. / 3}})) / n;
        const double phi = std::atan2(b[1] - a[1], b[0] - a[0]);
        const long j = std::lround((phi - theta0) * n / (2 * pi));
        by_face[f].push_back({l, i, a, b, static_cast<int>(((j % n) + n) % n % (n / 2))});
      }
    std::size_t pairs = 0, crossings = 0;
    for(const auto& [f, pieces] : by_face)
      for(std::size_t x = 0; x < pieces.size(); ++x)
        for(std::size_t y = x + 1; y < pieces.size(); ++y) {
          const Piece& p = pieces[x];
          const Piece& q = pieces[y];
          if(p.family != q.family || (p.line == q.line && (p.index + 1 >= q.index && q.index + 1 >= p.index)))
            continue;
          ++pairs;
          using ReSy::internal::orientation_2;
          const int o1 = orientation_2(p.a, p.b, q.a), o2 = orientation_2(p.a, p.b, q.b);
          const int o3 = orientation_2(q.a, q.b, p.a), o4 = orientation_2(q.a, q.b, p.b);
          if(o1 * o2 < 0 && o3 * o4 < 0)
            ++crossings;
        }
    INFO(name << ": " << lines.size() << " lines, " << pairs << " same-family segment pairs in common triangles");
    CHECK(pairs > 1000);
    CHECK(crossings == 0);
  }
}

TEST_CASE("trace_streamlines: every line ends, lies on the surface and is written as OBJ")
{
  // A field of random representatives (white noise) on a sphere: singular triangles everywhere.
  const auto surface = surface_of(shape("sphere", 16));
  ReSy::Reflection_field noise(surface, 4);
  std::uint32_t state = 12345;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
    state = state * 1664525u + 1013904223u;
    noise.set_representative(v, std::polar(1., 2 * pi * (state >> 8) / double(1u << 24)));
  }
  for(const ReSy::Reflection_field* field : {&noise}) {
    std::vector<ReSy::Streamline> lines;
    ReSy::Streamline_placement placement;
    placement.lines = 300;
    ReSy::Streamline_options options;
    options.stop_at_singular_faces = false; // let the tracers run into the zeros
    options.max_turn_degrees = 89.;
    REQUIRE(ReSy::trace_streamlines(*field, placement, options, lines) == ReSy::Error_code::OK);
    CHECK(lines.size() > 20);
    const ReSy::internal::Face_charts charts(*surface);
    std::map<std::string, int> stops;
    for(const auto& line : lines) {
      REQUIRE(line.faces.size() + 1 == line.points.size());
      ++stops[ReSy::streamline_stop_name(line.stop_forward)];
      ++stops[ReSy::streamline_stop_name(line.stop_backward)];
      for(std::size_t i = 0; i < line.faces.size(); ++i)
        for(const auto& p : {line.points[i], line.points[i + 1]}) {
          const auto& o = surface->soup().points[surface->soup().triangles[line.faces[i]][0]];
          const auto b = charts.to_barycentric(line.faces[i],
                                               charts.to_2d(line.faces[i], {p[0] - o[0], p[1] - o[1], p[2] - o[2]}));
          CHECK(*std::min_element(b.begin(), b.end()) > -1e-9);
        }
    }
    std::string summary;
    for(const auto& [name, count] : stops)
      summary += name + " " + std::to_string(count) + ", ";
    INFO(summary);
    CHECK(stops.count("UNKNOWN") == 0);
    const std::string path = ReSy_test::temporary_path(".obj");
    REQUIRE(ReSy::write_streamlines_obj(path, lines) == ReSy::Error_code::OK);
    std::ifstream in(path);
    std::size_t v = 0, l = 0, expected_v = 0, expected_l = 0;
    for(std::string record; in >> record;) {
      v += record == "v";
      l += record == "l";
      std::string rest;
      std::getline(in, rest);
    }
    for(const auto& line : lines) {
      expected_v += line.points.size();
      expected_l += line.points.size() >= 2;
    }
    CHECK(v == expected_v);
    CHECK(l == expected_l);
  }
}
