// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>

#include "field_test_support.h"

#include <ReSy/field/connection_laplacian.h>

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <map>
#include <limits>
#include <random>

using field_test::pi;

namespace {

double circle_distance(double a, double b)
{
  double d = std::fmod(a - b, 2 * pi);
  if(d < 0)
    d += 2 * pi;
  return std::min(d, 2 * pi - d);
}

std::vector<field_test::Named_soup> surfaces_with_boundary()
{
  return {{"moebius strip", ReSy_test::moebius_strip(12), 0},
          {"moebius grid", ReSy_test::grid_surface("mobius", 16, 5), 0},
          {"cylinder grid", ReSy_test::grid_surface("cylinder", 16, 5), 0},
          {"disk grid", ReSy_test::grid_surface("disk", 6, 6), 1}};
}

} // namespace

TEST_CASE("make_field_surface: flattened fans close and face curvatures sum to 2 pi chi", "[field][nonorientable]")
{
  auto cases = field_test::closed_surfaces();
  for(auto& c : surfaces_with_boundary())
    cases.push_back(c);
  for(const auto& c : cases)
    for(double fraction : {0., 0.4}) {
      INFO(c.name << ", reversed fraction " << fraction);
      const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, fraction, 11));
      CHECK(surface->euler_characteristic() == c.euler_characteristic);
      double total = 0.;
      for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
        total += surface->face_curvature(f);
      CHECK(total == Approx(2 * pi * c.euler_characteristic).margin(1e-9));
      for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
        if(!surface->is_used_vertex(v))
          continue;
        double sum = 0.;
        for(auto it = surface->fan_begin(v); it != surface->fan_end(v); ++it) {
          CHECK(surface->fan_angle(*it) == Approx(sum).margin(1e-12));
          sum += surface->flattened_corner_angle(*it);
        }
        CHECK(sum == Approx(surface->is_boundary_vertex(v) ? pi : 2 * pi).epsilon(1e-12));
        CHECK(surface->fan_angle(*surface->fan_begin(v)) == 0.);
      }
    }
}

namespace {

using Vec = Eigen::Vector3d;

Vec point(const ReSy::Triangle_soup& soup, std::uint32_t v)
{
  return Vec(soup.points[v][0], soup.points[v][1], soup.points[v][2]);
}
Vec vec(const ReSy::Vector_3d& d) { return Vec(d[0], d[1], d[2]); }

/// the 3D angle at `apex` between the edges to `a` and `b`
double corner_angle_3d(const ReSy::Triangle_soup& soup, std::uint32_t apex, std::uint32_t a, std::uint32_t b)
{
  const Vec u = point(soup, a) - point(soup, apex), w = point(soup, b) - point(soup, apex);
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

/*
 * The vertex frame of `v` rebuilt from the 3D geometry alone: the one-ring walked through the
 * soup's triangles, the angles summed from 3D corner angles and scaled so that the fan closes
 * (2π). Only the frame's choice of reference edge and of positive turning direction is read from
 * the surface, as 3D vectors (`vertex_direction()` along the reference edge and along the next one).
 * `angle[w]` is then the angle of the edge v→w in that frame.
 */
std::map<std::uint32_t, double> frame_angles_3d(const ReSy::Field_surface& surface, std::uint32_t v)
{
  const auto& soup = surface.soup();
  std::vector<std::array<std::uint32_t, 2>> wedges; // the other two corners of each triangle at v
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k)
      if(t[k] == v)
        wedges.push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  const Vec p = point(soup, v);
  auto unit_to = [&](std::uint32_t w) { return Vec((point(soup, w) - p).normalized()); };
  // Reference neighbour: the edge along vertex_direction(v, 0).
  const Vec reference = vec(surface.vertex_direction(v, 0.));
  std::uint32_t start = wedges.front()[0];
  for(const auto& w : wedges)
    for(std::uint32_t x : w)
      if(unit_to(x).dot(reference) > unit_to(start).dot(reference))
        start = x;
  REQUIRE(unit_to(start).dot(reference) > 1. - 1e-9);
  // Positive direction: towards the neighbour x of `start` for which the frame angle predicted
  // by the 3D angles, 2π θ(start, x) / Θ, gives back the direction of x.
  double cone = 0.;
  for(const auto& w : wedges)
    cone += corner_angle_3d(soup, v, w[0], w[1]);
  std::uint32_t next = ReSy::Field_surface::invalid;
  double best = std::numeric_limits<double>::infinity();
  for(const auto& w : wedges)
    for(int side = 0; side < 2; ++side)
      if(w[side] == start) {
        const std::uint32_t other = w[1 - side];
        const double psi = 2 * pi * corner_angle_3d(soup, v, start, other) / cone;
        const double miss = (vec(surface.vertex_direction(v, psi)) - unit_to(other)).norm();
        if(miss < best) {
          best = miss;
          next = other;
        }
      }
  REQUIRE(best < 1e-9);
  std::vector<std::uint32_t> ring{start};
  std::vector<double> step;
  for(std::uint32_t previous = ReSy::Field_surface::invalid, current = start; ring.size() <= wedges.size();) {
    std::uint32_t following = ReSy::Field_surface::invalid;
    for(const auto& w : wedges)
      for(int side = 0; side < 2; ++side)
        if(w[side] == current && w[1 - side] != previous && following == ReSy::Field_surface::invalid &&
           (previous != ReSy::Field_surface::invalid || w[1 - side] == next))
          following = w[1 - side];
    REQUIRE(following != ReSy::Field_surface::invalid);
    step.push_back(corner_angle_3d(soup, v, current, following));
    previous = current;
    current = following;
    ring.push_back(current);
  }
  REQUIRE(ring.back() == start); // the fan closed after visiting every triangle
  double total = 0.;
  for(double x : step)
    total += x;
  CHECK(total == Approx(cone).epsilon(1e-12));
  std::map<std::uint32_t, double> angle;
  double sum = 0.;
  for(std::size_t k = 0; k + 1 < ring.size(); ++k) {
    angle.emplace(ring[k], 2 * pi * sum / total);
    sum += step[k];
  }
  return angle;
}

/// whether every triangle at `v` has three edges of nonzero length (else its 3D angles are undefined)
bool well_shaped_star(const ReSy::Triangle_soup& soup, std::uint32_t v)
{
  for(const auto& t : soup.triangles)
    if(t[0] == v || t[1] == v || t[2] == v)
      for(int k = 0; k < 3; ++k)
        if(!((point(soup, t[k]) - point(soup, t[(k + 1) % 3])).norm() > 0.))
          return false;
  return true;
}

/// +1 if turning positively in the frame of `v` leads from the edge to `a` into the triangle (v, a, b)
int turning_into(const std::map<std::uint32_t, double>& angles, std::uint32_t a, std::uint32_t b)
{
  const double d = std::remainder(angles.at(b) - angles.at(a), 2 * pi);
  return d > 0. ? 1 : -1;
}

} // namespace

TEST_CASE("make_field_surface: the transport is the rotation between vertex frames rebuilt from 3D geometry",
          "[field][nonorientable]")
{
  for(const auto& c : field_test::closed_surfaces()) {
    INFO(c.name);
    const auto soup = ReSy_test::randomly_reversed(c.soup, 0.5, 5);
    const auto surface = field_test::surface_of(soup);
    // Stars with a zero-length edge (the cross-cap's pinch) have no 3D angles to compare with.
    std::vector<std::map<std::uint32_t, double>> frames(surface->number_of_vertices());
    std::size_t skipped = 0;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
      if(surface->is_used_vertex(v) && well_shaped_star(soup, v))
        frames[v] = frame_angles_3d(*surface, v);
    std::vector<int> seen(surface->number_of_edges(), 0);
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = surface->edge_of_side(3 * f + k);
        const auto [i, j] = surface->edge_vertices(e);
        ++seen[e];
        if(frames[i].empty() || frames[j].empty()) {
          ++skipped;
          continue;
        }
        const std::uint32_t third = soup.triangles[f][0] + soup.triangles[f][1] + soup.triangles[f][2] - i - j;
        // Unfolded, the triangle (i, j, third) turns one way at i (from j to third) and the same
        // way at j from third to i; the frames have the same handedness iff both turn alike.
        const int at_i = turning_into(frames[i], j, third), at_j = -turning_into(frames[j], i, third);
        const bool flip = at_i != at_j;
        CHECK(flip == surface->edge_flips(e));
        // The transport keeps the angle to the edge (mirrored across a flip): ψ − φ_ij at i equals
        // ±(T(ψ) − φ_ji − π) at j, so T(ψ) = κ ± ψ with κ as below.
        const double phi_ij = frames[i].at(j), phi_ji = frames[j].at(i);
        const double kappa = flip ? pi + phi_ji + phi_ij : pi + phi_ji - phi_ij;
        CHECK(circle_distance(kappa, surface->edge_transport_angle(e)) < 1e-9);
        // transport_along_edge for N = 1 and N = 4 maps a direction ψ at i to κ ± ψ at j, and back.
        for(double psi : {0.3, 2.1}) {
          const double image = flip ? kappa - psi : kappa + psi;
          for(int n : {1, 4}) {
            const std::complex<double> there = ReSy::transport_along_edge(*surface, e, n, i, std::polar(1., n * psi));
            CHECK(std::abs(there - std::polar(1., n * image)) < 1e-9);
            CHECK(std::abs(ReSy::transport_along_edge(*surface, e, n, j, there) - std::polar(1., n * psi)) < 1e-9);
          }
        }
      }
    for(int s : seen)
      CHECK(s == 2);
    CHECK(skipped <= surface->number_of_edges() / 20);
  }
}

TEST_CASE("make_field_surface: handedness flips form a cocycle, absent on consistent orientable meshes",
          "[field][nonorientable]")
{
  for(const auto& c : field_test::closed_surfaces()) {
    INFO(c.name);
    const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, 0.4, 2));
    std::size_t flips = 0;
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f) {
      int around = 0;
      for(std::uint32_t k = 0; k < 3; ++k)
        around += surface->edge_flips(surface->edge_of_side(3 * f + k));
      CHECK(around % 2 == 0); // going round a triangle never changes the handedness
    }
    for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e)
      flips += surface->edge_flips(e);
    const bool orientable = c.name == "octahedron" || c.name == "sphere" || c.name == "torus grid" || c.name == "genus";
    if(!orientable)
      CHECK(flips > 0);
  }
  // Stored consistently, an orientable mesh is an ordinary N-RoSy setting: no flip at all.
  for(const auto& soup :
      {ReSy_test::octahedron(), ReSy_test::grid_surface("torus", 12, 8), field_test::octahedral_sphere(2)})
  {
    const auto surface = field_test::surface_of(soup);
    for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e)
      CHECK_FALSE(surface->edge_flips(e));
    for(std::uint32_t c = 0; c < 3 * surface->number_of_faces(); ++c)
      CHECK(surface->corner_orientation(c) == 1);
  }
}

TEST_CASE("vertex_angle_of_direction: inverts vertex_direction", "[field]")
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0., 2 * pi);
  for(const auto& soup :
      {ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 12, 8), 0.5, 1),
       ReSy_test::randomly_reversed(ReSy_test::grid_surface("mobius", 12, 4), 0.5, 1), field_test::shape("boy", 12)})
  {
    const auto surface = field_test::surface_of(soup);
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
      for(int trial = 0; trial < 4; ++trial) {
        const double psi = angle(rng);
        const ReSy::Vector_3d d = surface->vertex_direction(v, psi);
        CHECK(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) == Approx(1.).epsilon(1e-12));
        CHECK(circle_distance(surface->vertex_angle_of_direction(v, d), psi) < 1e-9);
      }
  }
}

TEST_CASE("Reflection_field: bringing a vertex value into a face maps the corner bisector to the bisector",
          "[field][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 10, 6), 0.5, 9);
  const auto surface = field_test::surface_of(soup);
  for(int n : {1, 3}) {
    ReSy::Reflection_field field(surface, n);
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t c = 3 * f + k, v = soup.triangles[f][k];
        const double psi = surface->fan_angle(c) + 0.5 * surface->flattened_corner_angle(c);
        field.set_representative(v, ReSy::power_of_angle(psi, n));
        // 3D bisector of the corner, from positions only.
        const auto& p = soup.points[v];
        ReSy::Vector_3d a, b;
        for(int d = 0; d < 3; ++d) {
          a[d] = soup.points[soup.triangles[f][(k + 1) % 3]][d] - p[d];
          b[d] = soup.points[soup.triangles[f][(k + 2) % 3]][d] - p[d];
        }
        const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
        ReSy::Vector_3d bisector{a[0] / la + b[0] / lb, a[1] / la + b[1] / lb, a[2] / la + b[2] / lb};
        const double theta = std::arg(field.vertex_value_in_face(f, k)) / n;
        // One of the N face directions is the bisector.
        double best = 0.;
        const double lbis =
            std::sqrt(bisector[0] * bisector[0] + bisector[1] * bisector[1] + bisector[2] * bisector[2]);
        for(int j = 0; j < n; ++j) {
          const auto d = surface->face_direction(f, theta + 2 * pi * j / n);
          best = std::max(best, (d[0] * bisector[0] + d[1] * bisector[1] + d[2] * bisector[2]) / lbis);
        }
        CHECK(best == Approx(1.).epsilon(1e-12));
      }
  }
}

TEST_CASE("make_field_surface: refuses input without a double cover or a tangent plane", "[field][robustness]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  ReSy::Triangle_soup fin;
  fin.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
  CHECK(ReSy::make_field_surface(fin, surface, &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);
  CHECK(detail.message.find("edge (0, 1)") != std::string::npos);
  CHECK_FALSE(surface);

  ReSy::Triangle_soup bowtie;
  bowtie.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  CHECK(ReSy::make_field_surface(bowtie, surface, &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  CHECK(detail.message.find("vertex 0") != std::string::npos);

  ReSy::Triangle_soup bad = ReSy_test::octahedron();
  CHECK(ReSy::make_field_surface(ReSy::Triangle_soup(), surface) == ReSy::Error_code::ERROR_EMPTY_MESH);
  bad.triangles[0][1] = 99;
  CHECK(ReSy::make_field_surface(bad, surface) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  bad = ReSy_test::octahedron();
  bad.triangles[0][1] = bad.triangles[0][0];
  CHECK(ReSy::make_field_surface(bad, surface) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  bad = ReSy_test::octahedron();
  bad.points[2][1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(ReSy::make_field_surface(bad, surface) == ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
}

TEST_CASE("make_field_surface: degenerate triangles give finite frames", "[field][robustness]")
{
  // A zero-length edge and a collinear triangle inside an otherwise fine disk.
  ReSy::Triangle_soup soup = ReSy_test::grid_surface("disk", 4, 4);
  soup.points[6] = soup.points[7];                                                             // zero-length edge
  soup.points[12] = {0.5 * (soup.points[11][0] + soup.points[13][0]), soup.points[11][1], 0.}; // flatten
  const auto surface = field_test::surface_of(soup);
  for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f) {
    CHECK(std::isfinite(surface->face_curvature(f)));
    for(int k = 0; k < 3; ++k)
      CHECK(std::isfinite(surface->vertex_to_face_angle(3 * f + k)));
  }
  for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e) {
    CHECK(std::isfinite(surface->edge_transport_angle(e)));
    CHECK(surface->edge_cotan_weight(e) >= ReSy::Field_surface::min_edge_weight);
    CHECK(surface->edge_cotan_weight(e) <= ReSy::Field_surface::max_edge_weight);
  }
}
