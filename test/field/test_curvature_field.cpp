// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/curvature_directions.h>
#include <ReSy/field/curvature_field.h>
#include <ReSy/field/singularities.h>

#include "field_test_support.h"

#include <chrono>
#include <sstream>

using namespace field_test;

namespace {

ReSy::Vector_3d unit(const ReSy::Vector_3d& a)
{
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}

double dot3(const ReSy::Vector_3d& a, const ReSy::Vector_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// the angle (radians) between the line of `reference` and the nearest member of the field at `v`,
/// both projected into the vertex's tangent plane (a member lies in the plane of some face of the
/// star, tilted against a smooth tangent by up to half a dihedral angle: 7.5° on a 24-step meridian)
double member_error(const ReSy::Reflection_field& field, std::uint32_t v, const ReSy::Vector_3d& reference)
{
  const ReSy::Vector_3d n = ReSy::vertex_lift_normal(field.surface(), v);
  auto project = [&](const ReSy::Vector_3d& d) {
    const double t = dot3(d, n);
    return unit({d[0] - t * n[0], d[1] - t * n[1], d[2] - t * n[2]});
  };
  const ReSy::Vector_3d r = project(reference);
  double best = 10.;
  for(const auto& d : field.member_directions(v))
    best = std::min(best, std::acos(std::clamp(std::abs(dot3(project(d), r)), 0., 1.)));
  return best;
}

ReSy::Triangle_soup ellipsoid(int resolution)
{
  ReSy::Triangle_soup soup = shape("sphere", resolution);
  for(auto& p : soup.points) {
    p[1] *= 1.5;
    p[2] *= 2.;
  }
  return soup;
}

ReSy::Reflection_field curvature_field(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                       ReSy::Curvature_field_report& report,
                                       ReSy::Curvature_alignment alignment = ReSy::Curvature_alignment::AUTOMATIC)
{
  ReSy::Curvature_field_options options;
  options.field.n = n;
  options.alignment = alignment;
  ReSy::Reflection_field field;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_curvature_aligned_field(surface, options, field, report, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return field;
}

} // namespace

TEST_CASE("estimate_principal_curvatures: torus of revolution and sphere against closed forms")
{
  // Torus R = 1, r = 0.4: |k| = 1/r along meridians and |cos v/(R + r cos v)| along parallels;
  // unit sphere |k| = 1. A quadratic jet on two rings absorbs the quartic term of the surface
  // (2-3% here); a quartic jet on four rings is ten times closer.
  for(int degree : {2, 4}) {
    ReSy::Curvature_options options;
    options.degree = degree;
    const double tolerance = degree == 2 ? 0.03 : 0.005;
    const auto surface = surface_of(shape("torus", 48));
    std::vector<ReSy::Principal_curvatures> k;
    REQUIRE(ReSy::estimate_principal_curvatures(*surface, options, k) == ReSy::Error_code::OK);
    double worst_meridian = 0., worst_parallel = 0., worst_angle = 0.;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
      if(!surface->is_used_vertex(v))
        continue;
      REQUIRE(k[v].valid);
      const auto& p = surface->soup().points[v];
      const double rho = std::hypot(p[0], p[1]);
      const double cos_v = (rho - 1.) / 0.4;
      const double meridian = 1. / 0.4, parallel = std::abs(cos_v / rho);
      // The meridian curvature is the larger in magnitude everywhere on this torus.
      const double big = std::max(std::abs(k[v].k_max), std::abs(k[v].k_min));
      const double small = std::min(std::abs(k[v].k_max), std::abs(k[v].k_min));
      worst_meridian = std::max(worst_meridian, std::abs(big - meridian) / meridian);
      worst_parallel = std::max(worst_parallel, std::abs(small - parallel));
      const ReSy::Vector_3d along_parallel = unit({-p[1], p[0], 0.});
      worst_angle = std::max(worst_angle,
                             std::acos(std::min(1., std::abs(dot3(unit(k[v].d_largest_magnitude()), along_parallel)))));
    }
    INFO("degree " << degree << ": relative meridian error " << worst_meridian << ", parallel error " << worst_parallel
                   << ", direction " << 90. - worst_angle * 180 / pi << " deg");
    CHECK(worst_meridian < tolerance);
    CHECK(worst_parallel < tolerance);
    // The largest-|k| direction is the meridian, perpendicular to the parallel.
    CHECK(worst_angle > (90. - 0.5) * pi / 180);

    const auto sphere = surface_of(octahedral_sphere(4));
    REQUIRE(ReSy::estimate_principal_curvatures(*sphere, options, k) == ReSy::Error_code::OK);
    double worst = 0.;
    for(std::uint32_t v = 0; v < sphere->number_of_vertices(); ++v)
      if(sphere->is_used_vertex(v))
        worst = std::max({worst, std::abs(std::abs(k[v].k_max) - 1.), std::abs(std::abs(k[v].k_min) - 1.)});
    CHECK(worst < tolerance);
  }
}

TEST_CASE("estimate_principal_curvatures: magnitudes and direction pairs do not depend on stored orders")
{
  const auto soup = shape("klein-bottle", 24);
  const auto a = surface_of(soup);
  const auto b = surface_of(ReSy_test::randomly_reversed(soup, 0.5, 11));
  std::vector<ReSy::Principal_curvatures> ka, kb;
  REQUIRE(ReSy::estimate_principal_curvatures(*a, ReSy::Curvature_options(), ka) == ReSy::Error_code::OK);
  REQUIRE(ReSy::estimate_principal_curvatures(*b, ReSy::Curvature_options(), kb) == ReSy::Error_code::OK);
  std::size_t flipped = 0;
  for(std::uint32_t v = 0; v < a->number_of_vertices(); ++v) {
    if(!a->is_used_vertex(v))
      continue;
    REQUIRE(ka[v].valid == kb[v].valid);
    const bool same = dot3(ka[v].normal, kb[v].normal) > 0.;
    flipped += !same;
    // A flipped lift normal negates and swaps: k_max ↔ −k_min, d_max ↔ d_min.
    CHECK(std::abs((same ? kb[v].k_max : -kb[v].k_min) - ka[v].k_max) < 1e-9);
    CHECK(std::abs((same ? kb[v].d_max : kb[v].d_min)[0] * ka[v].d_max[0] +
                   (same ? kb[v].d_max : kb[v].d_min)[1] * ka[v].d_max[1] +
                   (same ? kb[v].d_max : kb[v].d_min)[2] * ka[v].d_max[2]) > 1. - 1e-9);
  }
  CHECK(flipped > 100); // the test means something
}

TEST_CASE("compute_curvature_aligned_field: a torus gets a regular cross along meridians and parallels")
{
  for(int resolution : {24, 48}) {
    const auto surface = surface_of(shape("torus", resolution));
    ReSy::Curvature_field_report report;
    const auto start = std::chrono::steady_clock::now();
    const auto field = curvature_field(surface, 4, report);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ReSy::Singularity_report singularities;
    REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
    double sum = 0., worst = 0.;
    std::size_t count = 0;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
      if(!surface->is_used_vertex(v))
        continue;
      const auto& p = surface->soup().points[v];
      const double e = member_error(field, v, unit({-p[1], p[0], 0.}));
      sum += e;
      worst = std::max(worst, e);
      ++count;
    }
    const double mean_degrees = sum / count * 180 / pi, max_degrees = worst * 180 / pi;
    std::ostringstream out;
    out << "torus " << surface->number_of_faces() << " faces: " << singularities.singularities.size()
        << " singular triangles, angle error mean " << mean_degrees << " max " << max_degrees << " deg, " << seconds
        << " s (curvature " << report.seconds_curvature << " s)";
    INFO(out.str());
    CHECK(report.failed_vertices == 0);
    CHECK(report.alignment == ReSy::Curvature_alignment::PRINCIPAL_CROSS);
    CHECK(singularities.singularities.empty());
    CHECK(singularities.numerator_sum == 0);
    // Measured: mean 0.53° / max 0.78° (2304 faces), 0.17° / 0.21° (9216 faces).
    CHECK(mean_degrees < 1.);
    CHECK(max_degrees < 2.);
  }
}

TEST_CASE("compute_curvature_aligned_field: an ellipsoid has four umbilic singularities of index +1/2")
{
  // Axes 1, 1.5, 2 along x, y, z: the umbilics lie in the plane of the largest and smallest axes,
  // at (±a√((b²−a²)/(c²−a²)), 0, ±c√((c²−b²)/(c²−a²))). Around each the principal lines turn by
  // π, so the cross field has index +1/2 = 2/4 there; a vertex-based field carries at most ±1/4
  // per triangle, so each umbilic shows as a cluster of singular triangles with numerators summing to 2.
  const double a = 1., b = 1.5, c = 2.;
  const double ux = a * std::sqrt((b * b - a * a) / (c * c - a * a)),
               uz = c * std::sqrt((c * c - b * b) / (c * c - a * a));
  const auto surface = surface_of(ellipsoid(32));
  ReSy::Curvature_field_report report;
  const auto field = curvature_field(surface, 4, report);
  ReSy::Singularity_report singularities;
  REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
  CHECK(singularities.numerator_sum == 8); // N·χ
  int near_umbilics = 0;
  std::ostringstream out;
  for(double sx : {-1., 1.})
    for(double sz : {-1., 1.}) {
      const ReSy::Point_3d umbilic{sx * ux, 0., sz * uz};
      int sum = 0;
      double farthest = 0.;
      for(const auto& s : singularities.singularities) {
        const double d =
            std::sqrt((s.position[0] - umbilic[0]) * (s.position[0] - umbilic[0]) + s.position[1] * s.position[1] +
                      (s.position[2] - umbilic[2]) * (s.position[2] - umbilic[2]));
        if(d < 0.35) {
          sum += s.index_numerator;
          farthest = std::max(farthest, d);
        }
      }
      out << " umbilic (" << umbilic[0] << ", 0, " << umbilic[2] << "): numerator sum " << sum << " within " << farthest
          << ";";
      CHECK(sum == 2);
      near_umbilics += sum;
    }
  INFO(singularities.singularities.size() << " singular triangles;" << out.str());
  CHECK(near_umbilics == 8);
  for(const auto& s : singularities.singularities)
    CHECK(s.index_numerator > 0); // no spurious pairs
}

TEST_CASE("compute_curvature_aligned_field: Klein bottle and Boy's surface keep Poincare-Hopf, and the field does not "
          "depend on stored orders")
{
  for(const std::string name : {"klein-bottle", "boy"}) {
    const auto soup = shape(name, 32);
    for(int n : {4, 6}) {
      const auto surface = surface_of(soup);
      ReSy::Curvature_field_report report;
      const auto field = curvature_field(surface, n, report);
      ReSy::Singularity_report singularities;
      REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
      INFO(name << " N = " << n << ": " << singularities.singularities.size() << " singular triangles");
      CHECK(singularities.numerator_sum == n * surface->euler_characteristic());
      CHECK(singularities.inexact_faces == 0);
      // The same surface stored with random orders: the same directions in 3D.
      const auto reversed = surface_of(ReSy_test::randomly_reversed(soup, 0.4, 5));
      ReSy::Curvature_field_report other_report;
      const auto other = curvature_field(reversed, n, other_report);
      double worst = 0.;
      for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
        if(surface->is_used_vertex(v) && std::abs(field.representative(v)) > 1e-3)
          worst = std::max(worst, member_error(other, v, field.member_directions(v)[0]));
      CHECK(worst < 1e-6);
      ReSy::Singularity_report other_singularities;
      REQUIRE(ReSy::compute_singularities(other, other_singularities) == ReSy::Error_code::OK);
      CHECK(other_singularities.face_numerators == singularities.face_numerators);
    }
  }
}

TEST_CASE("compute_curvature_aligned_field: a 6-field follows the direction of largest curvature magnitude")
{
  const auto surface = surface_of(shape("torus", 32));
  ReSy::Curvature_field_report report;
  const auto field = curvature_field(surface, 6, report);
  CHECK(report.alignment == ReSy::Curvature_alignment::LARGEST_MAGNITUDE);
  ReSy::Singularity_report singularities;
  REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
  CHECK(singularities.singularities.empty());
  double sum = 0.;
  std::size_t count = 0;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
    if(!surface->is_used_vertex(v))
      continue;
    const auto& p = surface->soup().points[v];
    const double rho = std::hypot(p[0], p[1]);
    // The meridian direction at p: d/dv of the torus point.
    const double cos_v = (rho - 1.) / 0.4, sin_v = p[2] / 0.4;
    const ReSy::Vector_3d meridian = unit({-sin_v * p[0] / rho, -sin_v * p[1] / rho, cos_v});
    sum += member_error(field, v, meridian);
    ++count;
  }
  INFO("mean angle to the meridian " << sum / count * 180 / pi << " deg");
  CHECK(sum / count * 180 / pi < 1.); // measured 0.29°
}

TEST_CASE("compute_curvature_aligned_field: refuses alignments that N cannot represent")
{
  const auto surface = surface_of(shape("torus", 8));
  ReSy::Curvature_field_options options;
  ReSy::Reflection_field field;
  ReSy::Curvature_field_report report;
  options.field.n = 3;
  CHECK(ReSy::compute_curvature_aligned_field(surface, options, field, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options.field.n = 6;
  options.alignment = ReSy::Curvature_alignment::PRINCIPAL_CROSS;
  CHECK(ReSy::compute_curvature_aligned_field(surface, options, field, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options.field.n = 4;
  options.alignment_weight = 0.;
  CHECK(ReSy::compute_curvature_aligned_field(surface, options, field, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options.alignment_weight = 1.;
  options.curvature.degree = 7;
  CHECK(ReSy::compute_curvature_aligned_field(surface, options, field, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
