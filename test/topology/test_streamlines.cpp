// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/internal/face_charts.h>
#include <ReSy/topology/streamlines.h>

#include "topology_test_support.h"

#include <algorithm>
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
                                                           const ReSy::Triangle_soup& other, const std::array<double, 3>& w)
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

double max_distance_to_line(const ReSy::Streamline& line, const ReSy::Point_3d& origin, const ReSy::Vector_3d& direction)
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
    // The only singular triangles are at the four corners, whose quarter-disk stars the field
    // layer flattens to half-disks.
    for(const auto& s : tracer.singularities().singularities) {
      const auto c = tracer.charts().point(s.face, {{1. / 3, 1. / 3, 1. / 3}});
      CHECK(std::min(c[0], 1. - c[0]) + std::min(c[1], 1. - c[1]) < 0.11);
    }
    // The centroid of a face near (0.5, 0.5).
    std::uint32_t seed_face = 0;
    double best = 1e9;
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f) {
      const auto p = tracer.charts().point(f, {{1. / 3, 1. / 3, 1. / 3}});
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
        const auto x = tracer.charts().to_2d(line.faces[i], {p[0] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][0],
                                                             p[1] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][1],
                                                             p[2] - surface->soup().points[surface->soup().triangles[line.faces[i]][0]][2]});
        const auto b = tracer.charts().to_barycentric(line.faces[i], x);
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
    const auto c = tracer.charts().point(f, {{1. / 3, 1. / 3, 1. / 3}});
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
