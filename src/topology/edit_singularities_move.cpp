// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Moving a singularity of index ±1/N to a chosen point.
#include "topology/edit_singularities_internal.h"

#include "internal/geometry.h"

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ReSy {

namespace {

using namespace internal::edit;

/// the closest point of triangle `f` to `p`, as barycentric coordinates (Ericson's regions)
std::array<double, 3> closest_point(const Field_surface& surface, std::uint32_t f, const Point_3d& p, double& distance)
{
  const auto& t = surface.soup().triangles[f];
  const Point_3d& a = surface.soup().points[t[0]];
  const Point_3d& b = surface.soup().points[t[1]];
  const Point_3d& c = surface.soup().points[t[2]];
  auto sub = [](const Point_3d& x, const Point_3d& y) { return Point_3d{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  auto dot = [](const Point_3d& x, const Point_3d& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const Point_3d ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  std::array<double, 3> w{1., 0., 0.};
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Point_3d bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Point_3d cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if(d1 <= 0. && d2 <= 0.)
    w = {1., 0., 0.};
  else if(d3 >= 0. && d4 <= d3)
    w = {0., 1., 0.};
  else if(d6 >= 0. && d5 <= d6)
    w = {0., 0., 1.};
  else if(vc <= 0. && d1 >= 0. && d3 <= 0.) {
    const double s = d1 / (d1 - d3);
    w = {1. - s, s, 0.};
  } else if(vb <= 0. && d2 >= 0. && d6 <= 0.) {
    const double s = d2 / (d2 - d6);
    w = {1. - s, 0., s};
  } else if(va <= 0. && (d4 - d3) >= 0. && (d5 - d6) >= 0.) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    w = {0., 1. - s, s};
  } else {
    const double denominator = va + vb + vc;
    if(denominator > 0.)
      w = {va / denominator, vb / denominator, vc / denominator};
    else
      w = {1. / 3, 1. / 3, 1. / 3};
  }
  Point_3d q{0., 0., 0.};
  for(int d = 0; d < 3; ++d)
    q[d] = w[0] * a[d] + w[1] * b[d] + w[2] * c[d];
  distance = internal::distance(p, q);
  return w;
}

/// the triangle of the surface point nearest to `target`, and its barycentric coordinates kept
/// strictly inside (where the index is that of the element)
void nearest_target(const Field_surface& surface, const Point_3d& target, std::uint32_t& target_face,
                    std::array<double, 3>& target_b)
{
  // The target triangle: the surface point nearest to `target`.
  double best = std::numeric_limits<double>::infinity();
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    double d = 0.;
    const auto w = closest_point(surface, f, target, d);
    if(d < best) {
      best = d;
      target_face = f;
      target_b = w;
    }
  }
  // Keep the zero strictly inside its triangle, where the index is that of the element.
  for(double& x : target_b)
    x = std::max(x, 1e-3);
  {
    const double sum = target_b[0] + target_b[1] + target_b[2];
    for(double& x : target_b)
      x /= sum;
  }
}

/// the re-solve of one region for `move_singularity()`: `done` when the zero landed in `target_face`
Error_code try_move(const Edit_context& context, const Singularity& s, std::uint32_t target_face,
                    const std::array<double, 3>& target_b, const Edit_options& options,
                    const std::vector<std::uint8_t>& in, Reflection_field& result, Edit_report& report, bool& done)
{
  const Reflection_field& field = *context.field;
  const Field_surface& surface = field.surface();
  const std::unordered_map<std::uint32_t, int> wanted{{target_face, s.index_numerator}};
  const std::vector<std::uint8_t> interior = interior_vertices(surface, in);
  for(std::uint32_t v : surface.soup().triangles[target_face])
    if(!interior[v])
      return Error_code::OK; // the exact zero needs free corners: grow
  std::vector<std::uint8_t> free;
  Reflection_field candidate;
  std::string why;
  const Region_request request{in, report.region_faces, wanted, target_face, target_b, options.weights};
  if(const Error_code e = resolve_region(field, context.singularities, request, free, candidate, why);
     e != Error_code::OK)
    return e;
  report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
  if(candidate.is_empty()) {
    report.reason = why + " (" + std::to_string(report.rings) + " rings)";
    return Error_code::OK;
  }
  Singularity_report after;
  [[maybe_unused]] const Error_code code = compute_singularities(candidate, after); // not empty (above)
  CGAL_assertion(code == Error_code::OK);
  for(std::uint32_t f : report.region_faces)
    if(after.face_numerators[f] != (f == target_face ? s.index_numerator : 0))
      return Error_code::OK;
  result = std::move(candidate);
  report.reason = "moved the singularity to triangle " + std::to_string(target_face) + " in a disk of " +
                  std::to_string(report.region_faces.size()) + " triangles (" + std::to_string(report.rings) +
                  " rings)";
  done = true;
  return Error_code::OK;
}

} // namespace

Error_code move_singularity(const Reflection_field& field, std::size_t index, const Point_3d& target,
                            const Edit_options& options, Reflection_field& result, Edit_report& report)
{
  const auto start = Clock::now();
  report = Edit_report();
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  result = field;
  const Edit_context context(field);
  const Field_surface& surface = field.surface();
  const auto& list = context.singularities.singularities;
  const int n = field.symmetry();
  report.singularities_before = report.singularities_after = list.size();
  report.numerator_sum_before = report.numerator_sum_after = context.singularities.numerator_sum;
  if(index >= list.size()) {
    report.reason = "the field has " + std::to_string(list.size()) + " singularities";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Singularity& s = list[index];
  if(std::abs(s.index_numerator) != 1) {
    report.reason =
        "only singularities of index ±1/N can be moved (this one is " + fraction(s.index_numerator, n) + ")";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  for(double x : target)
    if(!std::isfinite(x)) {
      report.reason = "the target is not a finite point";
      return Error_code::ERROR_INVALID_ARGUMENT;
    }
  if(options.initial_rings < 0 || options.max_rings < options.initial_rings) {
    report.reason = "the rings must satisfy 0 <= initial_rings <= max_rings";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  std::uint32_t target_face = 0;
  std::array<double, 3> target_b{1. / 3, 1. / 3, 1. / 3};
  nearest_target(surface, target, target_face, target_b);
  report.target_face = target_face;
  const auto& numerators = context.singularities.face_numerators;
  if(target_face != s.face && numerators[target_face] != 0) {
    report.reason = "the target lies in another singular triangle (" + std::to_string(target_face) + ")";
    return Error_code::OK;
  }
  std::vector<std::uint8_t> blocked(surface.number_of_faces(), 0);
  for(const Singularity& other : list)
    blocked[other.face] = other.face != s.face;
  const std::vector<std::uint32_t> path = dual_path(context.charts, context.centroids, s.face, target_face, blocked);
  if(path.empty()) {
    report.reason = "no path of triangles joins the singularity to the target without passing another one";
    return Error_code::OK;
  }
  report.reason = "a singularity other than the moved one remained in the region after " +
                  std::to_string(options.max_rings) + " rings";
  const Error_code code = grow_and_try(
      context, path, {s.face}, options, false, report, [&](const std::vector<std::uint8_t>& in, bool& done) {
        return try_move(context, s, target_face, target_b, options, in, result, report, done);
      });
  finish(result, report, start);
  return code;
}

} // namespace ReSy
