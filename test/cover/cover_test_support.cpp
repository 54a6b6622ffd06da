// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "cover_test_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/surface/Topology_report.h>

#include "param_test_support.h"
#include "surface_of.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

namespace cover_test {

namespace {

constexpr double pi = 3.14159265358979323846;

double dot(const ReSy::Vector_3d& a, const ReSy::Vector_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// the angle of the 3D direction `d` in the face frame of triangle `f` of `geometry`
double frame_angle(const ReSy::Corner_geometry& geometry, std::uint32_t f, const ReSy::Vector_3d& d)
{
  const ReSy::Vector_3d e1 = ReSy::face_frame_direction(geometry, f, 0.),
                        e2 = ReSy::face_frame_direction(geometry, f, pi / 2);
  return std::atan2(dot(d, e2), dot(d, e1));
}

// stereographic projection from the north pole of the unit sphere and its inverse
std::complex<double> to_plane(const ReSy::Point_3d& x) { return {x[0] / (1. - x[2]), x[1] / (1. - x[2])}; }
ReSy::Point_3d to_sphere(std::complex<double> w)
{
  const double r2 = std::norm(w);
  return {2 * w.real() / (r2 + 1), 2 * w.imag() / (r2 + 1), (r2 - 1) / (r2 + 1)};
}

} // namespace

Field_case field_case(const std::string& name, const std::shared_ptr<const ReSy::Surface>& surface,
                      const ReSy::Corner_geometry& geometry, int n,
                      const std::function<ReSy::Vector_3d(std::uint32_t)>& direction)
{
  Field_case c;
  c.name = name;
  c.surface = surface;
  c.geometry = geometry;
  std::vector<std::complex<double>> values(surface->number_of_faces());
  for(std::uint32_t f = 0; f < values.size(); ++f)
    values[f] = std::polar(1., n * frame_angle(geometry, f, direction(f)));
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_face_matchings(*surface, geometry, n, values, c.matchings, &detail);
  INFO(name << ": " << detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return c;
}

namespace {

// the sphere field whose N-th power is the stereographic image of the plane field prod (w - p_i)/|w - p_i|,
// p_i the images of `cones` (each of index 1/N; the index at the north pole is 2 - #cones/N)
Field_case sphere_field(const std::string& name, int n, const ReSy::Triangle_soup& soup,
                        const std::vector<std::uint32_t>& cones)
{
  const auto surface = ReSy_test::surface_of(soup);
  std::vector<std::complex<double>> zeros;
  for(std::uint32_t v : cones)
    zeros.push_back(to_plane(soup.points[v]));
  const ReSy::Corner_geometry geometry = ReSy::corner_geometry(*surface);
  auto direction = [&](std::uint32_t f) {
    const auto& t = soup.triangles[f];
    ReSy::Point_3d x{0., 0., 0.};
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d)
        x[d] += soup.points[t[k]][d] / 3.;
    const double r = std::sqrt(dot(x, x));
    for(double& c : x)
      c /= r;
    const std::complex<double> w = to_plane(x);
    std::complex<double> power = 1.;
    for(const auto& p : zeros)
      power *= (w - p) / std::abs(w - p);
    const double angle = std::arg(power) / n;
    const double eps = 1e-6 * (1. + std::abs(w));
    const ReSy::Point_3d y = to_sphere(w + eps * std::polar(1., angle));
    const ReSy::Point_3d z = to_sphere(w);
    return ReSy::Vector_3d{y[0] - z[0], y[1] - z[1], y[2] - z[2]};
  };
  Field_case c = field_case(name, surface, geometry, n, direction);
  std::vector<std::uint32_t> expected = cones;
  std::sort(expected.begin(), expected.end());
  REQUIRE(std::adjacent_find(expected.begin(), expected.end()) == expected.end());
  REQUIRE(c.matchings.cones == expected);
  for(std::uint32_t v : cones)
    REQUIRE(c.matchings.vertex_numerator[v] == 1);
  return c;
}

std::uint32_t nearest_vertex(const ReSy::Triangle_soup& soup, const ReSy::Point_3d& target)
{
  std::uint32_t best = 0;
  double best_d = 1e300;
  for(std::uint32_t v = 0; v < soup.points.size(); ++v) {
    const auto& p = soup.points[v];
    const double d = (p[0] - target[0]) * (p[0] - target[0]) + (p[1] - target[1]) * (p[1] - target[1]) +
                     (p[2] - target[2]) * (p[2] - target[2]);
    if(d < best_d) {
      best_d = d;
      best = v;
    }
  }
  return best;
}

std::vector<std::uint32_t> two_groups(const ReSy::Triangle_soup& soup, int n)
{
  // N cone points per hemisphere, spread over 100 degrees of longitude
  std::vector<std::uint32_t> cones;
  for(double latitude : {-35., 35.})
    for(int i = 0; i < n; ++i) {
      const double phi = pi / 180. * (10. + 100. * i / std::max(1, n - 1) + (latitude > 0 ? 180. : 0.));
      const double theta = pi / 180. * latitude;
      cones.push_back(
          nearest_vertex(soup, {std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)}));
    }
  return cones;
}

} // namespace

Field_case sphere_with_two_groups(int n, int resolution, double reversed, std::uint32_t seed)
{
  const ReSy::Triangle_soup soup =
      ReSy_test::randomly_reversed(param_test::shape("sphere", resolution), reversed, seed);
  return sphere_field("sphere N=" + std::to_string(n), n, soup, two_groups(soup, n));
}

Field_case sphere_with_adjacent_cones(int n, int resolution)
{
  const ReSy::Triangle_soup soup = param_test::shape("sphere", resolution);
  std::vector<std::uint32_t> cones = two_groups(soup, n);
  // move the second cone next to the first: the first's neighbour with the largest index that is no cone
  std::uint32_t neighbour = 0;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k)
      if(t[k] == cones[0])
        for(int d = 1; d < 3; ++d)
          if(std::find(cones.begin(), cones.end(), t[(k + d) % 3]) == cones.end())
            neighbour = std::max(neighbour, t[(k + d) % 3]);
  cones[1] = neighbour;
  return sphere_field("sphere with adjacent cones", n, soup, cones);
}

Field_case hemicube_cross_field(int k, double jitter, double reversed, std::uint32_t seed)
{
  const param_test::Quotient_surface q = param_test::hemicube_rp2(k, jitter, reversed, seed);
  Field_case c;
  c.name = "hemicube RP2";
  c.surface = param_test::surface_of(q);
  c.geometry = q.geometry;
  ReSy::Error_detail detail;
  const ReSy::Error_code code =
      ReSy::compute_face_matchings(*c.surface, q.geometry, 4, q.face_values, c.matchings, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  REQUIRE(c.matchings.cones == q.cones);
  return c;
}

Field_case flat_klein_field(int n, const ReSy::Vector_3d& direction, double reversed, std::uint32_t seed)
{
  const param_test::Quotient_surface q = param_test::flat_klein(8, 6, 5.3, 3.7, 0.4, reversed, seed);
  return field_case("flat Klein bottle", param_test::surface_of(q), q.geometry, n,
                    [&](std::uint32_t) { return direction; });
}

Field_case flat_torus_turning_field(int n, int turns, double reversed, std::uint32_t seed)
{
  const int nx = 6, ny = 4;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coin(0., 1.);
  ReSy::Triangle_soup soup;
  ReSy::Corner_geometry geometry;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nx) * ny + (j % ny)); };
  soup.points.resize(nx * ny);
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j)
      soup.points[id(i, j)] = {double(i), double(j), 0.};
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j) {
      const int q[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      for(const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        ReSy::Triangle_indices tri{};
        std::array<ReSy::Point_3d, 3> corners{};
        for(int k = 0; k < 3; ++k) {
          tri[k] = id(q[t[k]][0], q[t[k]][1]);
          corners[k] = {double(q[t[k]][0]), double(q[t[k]][1]), 0.};
        }
        if(coin(rng) < reversed) {
          std::swap(tri[1], tri[2]);
          std::swap(corners[1], corners[2]);
        }
        soup.triangles.push_back(tri);
        geometry.corners.push_back(corners);
      }
    }
  const auto surface = ReSy_test::surface_of(soup);
  return field_case("flat torus", surface, geometry, n, [&](std::uint32_t f) {
    const double x = (geometry.corners[f][0][0] + geometry.corners[f][1][0] + geometry.corners[f][2][0]) / 3.;
    const double angle = turns * (2 * pi / n) * x / nx;
    return ReSy::Vector_3d{std::cos(angle), std::sin(angle), 0.};
  });
}

Field_case smoothest_on_shape(const std::string& name, int resolution, int n, double reversed, std::uint32_t seed)
{
  const ReSy::Triangle_soup soup = ReSy_test::randomly_reversed(param_test::shape(name, resolution), reversed, seed);
  std::shared_ptr<const ReSy::Field_surface> fs;
  REQUIRE(ReSy::make_field_surface(soup, fs) == ReSy::Error_code::OK);
  ReSy::Field_options options;
  options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(fs, options, field, report) == ReSy::Error_code::OK);
  Field_case c;
  c.name = name;
  c.surface = fs->surface_pointer();
  c.geometry = ReSy::corner_geometry(*c.surface);
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_face_matchings(*fs, field, c.matchings, &detail);
  INFO(name << ": " << detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return c;
}

ReSy::Branched_cover cover_of(const Field_case& c, const ReSy::Cover_options& options)
{
  ReSy::Branched_cover cover;
  ReSy::Error_detail detail;
  const ReSy::Error_code code =
      ReSy::compute_branched_cover(c.surface, c.geometry, c.matchings, cover, options, &detail);
  INFO(c.name << ": " << detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return cover;
}

ReSy::Cover_cut_graph cut_of(const ReSy::Branched_cover& cover, bool polygonal)
{
  ReSy::Cover_cut_graph cut;
  ReSy::Cover_cut_options options;
  options.polygonal = polygonal;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_cover_cut_graph(cover.base, cut, options, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return cut;
}

Counts counts_of(const ReSy::Triangle_soup& soup)
{
  const ReSy::Topology_report r = ReSy::compute_topology_report(soup);
  Counts c;
  c.vertices = r.vertices;
  c.edges = r.edges;
  c.faces = r.faces;
  c.components = r.components;
  c.euler_characteristic = r.euler_characteristic;
  c.orientable = r.orientable == ReSy::Tristate::YES;
  c.nonmanifold_edges = r.nonmanifold_edges;
  c.nonmanifold_vertices = r.nonmanifold_vertices;
  c.boundary_loops = r.boundary_loops;
  return c;
}

} // namespace cover_test
