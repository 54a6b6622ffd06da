// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/singularities.h>

#include <ReSy/field/connection_laplacian.h>

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {
constexpr double pi = 3.14159265358979323846;
}

std::array<double, 3> locate_zero_in_face(const Reflection_field& field, std::uint32_t f, bool& inside)
{
  // Solve Σ b_k R_k = 0, Σ b_k = 1 by Cramer's rule.
  std::complex<double> R[3];
  for(int k = 0; k < 3; ++k)
    R[k] = field.vertex_value_in_face(f, k);
  const double m[3][3] = {
      {R[0].real(), R[1].real(), R[2].real()}, {R[0].imag(), R[1].imag(), R[2].imag()}, {1., 1., 1.}};
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double det = det3(m);
  double scale = 0.;
  for(auto& r : R)
    scale = std::max(scale, std::norm(r));
  std::array<double, 3> b{{1. / 3, 1. / 3, 1. / 3}};
  inside = false;
  if(!(std::abs(det) > 1e-14 * scale) || !std::isfinite(det))
    return b;
  for(int k = 0; k < 3; ++k) {
    double mk[3][3];
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 3; ++c)
        mk[r][c] = c == k ? (r == 2 ? 1. : 0.) : m[r][c];
    b[k] = det3(mk) / det;
  }
  inside = b[0] >= 0. && b[1] >= 0. && b[2] >= 0.;
  if(!inside) {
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
  }
  return b;
}

Error_code compute_singularities(const Reflection_field& field, Singularity_report& report)
{
  report = Singularity_report();
  if(field.is_empty() || field.symmetry() < 1)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Field_surface& surface = field.surface();
  const int n = field.symmetry();
  const auto& triangles = surface.soup().triangles;
  report.n = n;
  report.euler_characteristic = surface.euler_characteristic();

  std::vector<std::complex<double>> u(field.representatives());
  for(std::uint32_t v = 0; v < u.size(); ++v)
    if(surface.is_used_vertex(v) && u[v] == std::complex<double>(0., 0.)) {
      u[v] = 1.;
      ++report.substituted_zero_vertices;
    }

  // Δ_e = Arg(u_j conj(T(u_i))) in the frame of j (the larger endpoint), once per edge.
  std::vector<double> delta(surface.number_of_edges());
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    delta[e] = std::arg(u[j] * std::conj(transport_along_edge(surface, e, n, i, u[i])));
  }

  report.face_numerators.assign(surface.number_of_faces(), 0);
  std::vector<double> loop_sum(surface.number_of_boundary_loops(), 0.);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    double x = n * surface.face_curvature(f);
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t e = surface.edge_of_side(3 * f + k);
      const std::uint32_t j = surface.edge_vertices(e)[1];
      // In the handedness of f and its traversal order: flip the sign if j's frame disagrees
      // with f, and again if f runs the edge from j to i.
      const bool forward = triangles[f][(k + 1) % 3] == j;
      const std::uint32_t cj = forward ? 3 * f + (k + 1) % 3 : 3 * f + k;
      const double term = (forward ? 1. : -1.) * surface.corner_orientation(cj) * delta[e];
      x += term;
      if(surface.is_boundary_edge(e))
        loop_sum[surface.boundary_loop(e)] += term;
    }
    x /= 2 * pi;
    const double k_f = std::round(x);
    const double residual = std::abs(x - k_f);
    report.max_rounding_residual = std::max(report.max_rounding_residual, residual);
    report.inexact_faces += residual > index_rounding_tolerance;
    const int numerator = static_cast<int>(k_f);
    report.face_numerators[f] = numerator;
    report.numerator_sum += numerator;
    if(numerator != 0) {
      Singularity s;
      s.face = f;
      s.index_numerator = numerator;
      s.barycentric = locate_zero_in_face(field, f, s.zero_inside);
      for(int kk = 0; kk < 3; ++kk)
        for(int d = 0; d < 3; ++d)
          s.position[d] += s.barycentric[kk] * surface.soup().points[triangles[f][kk]][d];
      report.singularities.push_back(s);
    }
  }
  for(double s : loop_sum) {
    const double x = s / (2 * pi);
    const double r = std::round(x);
    report.max_rounding_residual = std::max(report.max_rounding_residual, std::abs(x - r));
    report.boundary_turning.push_back(static_cast<long>(r));
    report.boundary_turning_sum += static_cast<long>(r);
  }
  return Error_code::OK;
}

} // namespace ReSy
