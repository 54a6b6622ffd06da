// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/links.h>

#include <ReSy/design/self_intersection_control.h>
#include <ReSy/shapes/parametric_surfaces.h>

#include "internal/geometry.h"

#include <algorithm>
#include <cmath>

namespace ReSy {

using internal::Vec3;

Point_3d Placement_transform::apply(const Point_3d& x) const
{
  Point_3d p = x;
  for(int axis = 0; axis < 3; ++axis) {
    const double a = rotation_degrees[axis] * internal::pi / 180., c = std::cos(a), s = std::sin(a);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const double pi_ = p[i], pj = p[j];
    p[i] = c * pi_ - s * pj;
    p[j] = s * pi_ + c * pj;
  }
  return internal::add(internal::scale(p, scale), translation);
}

double gauss_linking_integral(const std::vector<Point_3d>& a, const std::vector<Point_3d>& b)
{
  double total = 0.;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 &a0 = a[i], &a1 = a[(i + 1) % a.size()];
    for(std::size_t j = 0; j < b.size(); ++j) {
      const Vec3 &b0 = b[j], &b1 = b[(j + 1) % b.size()];
      const Vec3 r[4] = {internal::sub(b0, a0), internal::sub(b1, a0), internal::sub(b1, a1), internal::sub(b0, a1)};
      Vec3 n[4];
      bool degenerate = false;
      for(int k = 0; k < 4; ++k) {
        n[k] = internal::cross(r[k], r[(k + 1) % 4]);
        degenerate = degenerate || !internal::normalize(n[k]);
      }
      if(degenerate)
        continue;
      double omega = 0.;
      for(int k = 0; k < 4; ++k)
        omega += std::asin(std::clamp(internal::dot(n[k], n[(k + 1) % 4]), -1., 1.));
      const double side =
          internal::dot(internal::cross(internal::sub(b1, b0), internal::sub(a1, a0)), internal::sub(a0, b0));
      total += side > 0. ? omega : side < 0. ? -omega : 0.;
    }
  }
  return total / (4. * internal::pi);
}

Error_code assemble_link(const std::vector<Link_component>& components, Triangle_soup& scene, Link_report& report,
                         bool count_self_intersections, Error_detail* detail)
{
  if(components.empty())
    return internal::fail(Error_code::ERROR_EMPTY_MESH, detail, "a scene needs at least one component");
  Triangle_soup out;
  Link_report r;
  std::vector<std::vector<Point_3d>> cores(components.size());
  for(std::size_t c = 0; c < components.size(); ++c) {
    const auto& t = components[c].transform;
    const bool finite =
        std::isfinite(t.scale) &&
        std::all_of(t.rotation_degrees.begin(), t.rotation_degrees.end(), [](double x) { return std::isfinite(x); }) &&
        std::all_of(t.translation.begin(), t.translation.end(), [](double x) { return std::isfinite(x); });
    if(!finite || t.scale == 0.)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "component " + std::to_string(c) + " has a non-finite transform or scale 0");
    if(out.points.size() + components[c].soup.points.size() >= 0xffffffffull)
      return internal::fail(Error_code::ERROR_SIZE_LIMIT, detail, "the scene does not fit 32-bit indices");
    const auto offset = static_cast<std::uint32_t>(out.points.size());
    r.vertex_offset.push_back(offset);
    r.face_offset.push_back(out.triangles.size());
    for(const auto& p : components[c].soup.points)
      out.points.push_back(t.apply(p));
    for(const auto& tri : components[c].soup.triangles)
      out.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    for(const auto& p : components[c].core)
      cores[c].push_back(t.apply(p));
  }
  for(std::size_t i = 0; i < components.size(); ++i)
    for(std::size_t j = i + 1; j < components.size(); ++j)
      if(cores[i].size() >= 3 && cores[j].size() >= 3) {
        Linking_entry e;
        e.first = i;
        e.second = j;
        e.gauss_integral = gauss_linking_integral(cores[i], cores[j]);
        e.linking_number = std::lround(e.gauss_integral);
        e.residual = std::abs(e.gauss_integral - static_cast<double>(e.linking_number));
        r.linking_numbers.push_back(e);
      }
  if(count_self_intersections) {
    std::vector<Face_pair> pairs;
    find_intersecting_pairs(out.points, out.triangles, pairs);
    r.self_intersecting_pairs = static_cast<long>(pairs.size());
    r.pairs_between_components = 0;
    for(const auto& q : pairs) {
      const auto component_of = [&](std::uint32_t f) {
        return std::upper_bound(r.face_offset.begin(), r.face_offset.end(), f) - r.face_offset.begin();
      };
      if(component_of(q.first) != component_of(q.second))
        ++r.pairs_between_components;
    }
  }
  r.topology = compute_topology_report(out);
  scene = std::move(out);
  report = std::move(r);
  return Error_code::OK;
}

Error_code shape_core_curve(const std::string& shape, const Shape_options& options, std::size_t samples,
                            std::vector<Point_3d>& core, Error_detail* detail)
{
  if(samples < 3)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "a core curve needs at least 3 samples");
  std::vector<Point_3d> out(samples);
  for(std::size_t k = 0; k < samples; ++k) {
    const double t = 2. * internal::pi * static_cast<double>(k) / static_cast<double>(samples);
    if(shape == "torus" || shape == "mobius")
      out[k] = {std::cos(t), std::sin(t), 0.};
    else if(shape == "torus-knot" || shape == "mobius-knot")
      out[k] = torus_knot_frame(options.p, options.q, 2., 0.8, t).point;
    else
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the shape '" + shape +
                                "' has no closed core curve (torus, mobius, torus-knot and mobius-knot have)");
  }
  core = std::move(out);
  return Error_code::OK;
}

} // namespace ReSy
