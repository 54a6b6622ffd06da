// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/field_gauge.h"

#include <ReSy/field/Reflection_field.h>

#include "internal/geometry.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <unordered_map>

namespace ReSy {
namespace internal {

namespace {

/// the handedness signs σ_v of the frames (σ flips across `edge_flips`), or empty when they conflict
std::vector<int> frame_signs(const Field_surface& surface, const std::vector<std::uint32_t>& vertices)
{
  std::unordered_map<std::uint32_t, int> sign;
  sign[vertices.front()] = 1;
  std::vector<std::uint32_t> stack{vertices.front()};
  while(!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for(auto it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
      const auto& ends = surface.edge_vertices(*it);
      const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
      const int s = surface.edge_flips(*it) ? -sign[v] : sign[v];
      const auto found = sign.find(w);
      if(found == sign.end()) {
        sign[w] = s;
        stack.push_back(w);
      } else if(found->second != s)
        return {};
    }
  }
  std::vector<int> out(vertices.size());
  for(std::size_t k = 0; k < vertices.size(); ++k)
    out[k] = sign[vertices[k]];
  return out;
}

void principal_axes(const Field_surface& surface, const std::vector<std::uint32_t>& vertices,
                    const Eigen::Vector3d& centre, double mass, std::vector<Vector_3d>& axes);

/// the mass of `v` in the normalized frame
double normalized_vertex_mass(const Field_surface& surface, std::uint32_t v)
{
  return std::ldexp(surface.vertex_mass(v), -2 * surface.surface().scale_exponent());
}

/// the axes to align with, best first: the principal axes of the mass-weighted vertex cloud, the
/// one whose variance is the most separated from the other two first (none when all three are
/// equal), then the world axes
std::vector<Vector_3d> candidate_axes(const Field_surface& surface, const std::vector<std::uint32_t>& vertices)
{
  // On the normalized geometry (an exact power-of-two scaling): the moments below are products of
  // up to five lengths, which overflow or underflow at extreme input scales in stored units.
  const auto& points = surface.surface().normalized_points();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double mass = 0.;
  for(std::uint32_t v : vertices) {
    centre += normalized_vertex_mass(surface, v) * Eigen::Vector3d(points[v][0], points[v][1], points[v][2]);
    mass += normalized_vertex_mass(surface, v);
  }
  std::vector<Vector_3d> axes;
  if(mass > 0.) {
    centre /= mass;
    principal_axes(surface, vertices, centre, mass, axes);
  }
  for(const Vector_3d& world : {Vector_3d{0., 0., 1.}, Vector_3d{1., 0., 0.}, Vector_3d{0., 1., 0.}})
    axes.push_back(world);
  return axes;
}

/// the principal axes (see candidate_axes()) appended to `axes`
void principal_axes(const Field_surface& surface, const std::vector<std::uint32_t>& vertices,
                    const Eigen::Vector3d& centre, double mass, std::vector<Vector_3d>& axes)
{
  const auto& points = surface.surface().normalized_points();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(std::uint32_t v : vertices) {
    const Eigen::Vector3d d = Eigen::Vector3d(points[v][0], points[v][1], points[v][2]) - centre;
    covariance += normalized_vertex_mass(surface, v) * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance / mass);
  const Eigen::Vector3d e = solver.eigenvalues();
  const double gap_low = e[1] - e[0], gap_high = e[2] - e[1];
  if(std::max(gap_low, gap_high) > 1e-3 * std::abs(e[2])) {
    const int first = gap_low > gap_high ? 0 : 2;
    for(int k : {first, 1, 2 - first}) {
      Eigen::Vector3d axis = solver.eigenvectors().col(k);
      // Its sign (which matters for odd N): the third moment along it, or, for a cloud symmetric
      // about its centre, its largest world component made positive.
      double third = 0., scale = 0.;
      for(std::uint32_t v : vertices) {
        const double t = (Eigen::Vector3d(points[v][0], points[v][1], points[v][2]) - centre).dot(axis);
        third += normalized_vertex_mass(surface, v) * t * t * t;
        scale += normalized_vertex_mass(surface, v) * std::abs(t * t * t);
      }
      Eigen::Index largest = 0;
      axis.cwiseAbs().maxCoeff(&largest);
      if(std::abs(third) > 1e-6 * scale ? third < 0. : axis[largest] < 0.)
        axis = -axis;
      axes.push_back({axis[0], axis[1], axis[2]});
    }
  }
}

/// Σ over the corners of the component's triangles, in the face frames, of the field's value
/// brought into the face times conj(a_f) (both exact, whatever the storage); `size` gets Σ |terms|
std::complex<double> alignment(const Field_surface& surface, int n, const Vector_3d& axis,
                               const std::vector<std::uint32_t>& slot, const std::vector<int>& sigma,
                               const std::vector<std::complex<double>>& u, double& size)
{
  const auto& triangles = surface.soup().triangles;
  std::complex<double> sum = 0.;
  size = 0.;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    if(slot[triangles[f][0]] == Field_surface::invalid)
      continue;
    const double x = dot(axis, surface.face_e1(f)), y = dot(axis, surface.face_e2(f));
    const std::complex<double> axis_power =
        std::conj(power_of_angle(std::atan2(y, x), n)) * ((x * x + y * y) * surface.face_area(f) / 3.);
    // τ_f: the handedness of the face frame against the frames made of one handedness
    const int tau = sigma.empty() ? 1 : sigma[slot[triangles[f][0]]] * surface.corner_orientation(3 * f);
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * f + k;
      const std::complex<double> value = u[slot[triangles[f][k]]];
      const std::complex<double> in_face = power_of_angle(surface.vertex_to_face_angle(c), n) *
                                           (surface.corner_orientation(c) > 0 ? value : std::conj(value));
      const std::complex<double> term = axis_power * in_face;
      sum += tau > 0 ? term : std::conj(term);
      size += std::abs(term);
    }
  }
  return sum;
}

} // namespace

void fix_global_gauge(const Field_surface& surface, int n, const std::vector<std::uint32_t>& vertices,
                      std::vector<std::complex<double>>& u)
{
  if(vertices.empty())
    return;
  const std::vector<int> sigma = frame_signs(surface, vertices);
  std::vector<std::uint32_t> slot(surface.number_of_vertices(), Field_surface::invalid);
  for(std::size_t k = 0; k < vertices.size(); ++k)
    slot[vertices[k]] = static_cast<std::uint32_t>(k);
  // The first axis whose alignment does not vanish (by a symmetry of the surface and the field).
  std::complex<double> sum = 0.;
  for(const Vector_3d& axis : candidate_axes(surface, vertices)) {
    double size = 0.;
    sum = alignment(surface, n, axis, slot, sigma, u, size);
    if((sigma.empty() ? std::abs(sum.real()) : std::abs(sum)) > 1e-6 * size)
      break;
    sum = 0.;
  }
  if(sigma.empty()) {
    if(sum.real() < 0.)
      for(auto& x : u)
        x = -x;
    return;
  }
  if(!(std::abs(sum) > 0.))
    return;
  const std::complex<double> alpha = std::conj(sum) / std::abs(sum);
  for(std::size_t k = 0; k < vertices.size(); ++k)
    u[k] *= sigma[k] > 0 ? alpha : std::conj(alpha);
}

} // namespace internal
} // namespace ReSy
