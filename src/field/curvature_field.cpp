// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/curvature_field.h>

#include <ReSy/field/connection_laplacian.h>
#include "field/field_constraints.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ReSy {

namespace {

Curvature_alignment resolve(Curvature_alignment alignment, int n)
{
  if(alignment != Curvature_alignment::AUTOMATIC)
    return alignment;
  return n % 4 == 0 ? Curvature_alignment::PRINCIPAL_CROSS : Curvature_alignment::LARGEST_MAGNITUDE;
}

} // namespace

Error_code curvature_alignment_targets(const Field_surface& surface,
                                       const std::vector<Principal_curvatures>& curvatures, int n,
                                       Curvature_alignment alignment, double weak_anisotropy,
                                       std::vector<std::complex<double>>& targets, std::vector<double>& weights,
                                       double* median_anisotropy, Error_detail* detail)
{
  const std::size_t V = surface.number_of_vertices();
  if(curvatures.size() != V)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "one curvature estimate per vertex is needed");
  if(n < 1 || n > Field_options::max_symmetry)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the symmetry order is out of range");
  alignment = resolve(alignment, n);
  if(n % 2 != 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "curvature directions are lines (defined up to sign): N must be even, not " +
                              std::to_string(n));
  if(alignment == Curvature_alignment::PRINCIPAL_CROSS && n % 4 != 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "both principal directions are only representable when 4 divides N (got " +
                              std::to_string(n) + ")");
  if(!(weak_anisotropy >= 0.) || !std::isfinite(weak_anisotropy))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "weak_anisotropy must be a finite number >= 0");
  targets.assign(V, std::complex<double>(0., 0.));
  weights.assign(V, 0.);
  std::vector<double> anisotropy(V, 0.);
  std::vector<double> present;
  for(std::uint32_t v = 0; v < V; ++v) {
    const Principal_curvatures& c = curvatures[v];
    if(!surface.is_used_vertex(v) || !c.valid)
      continue;
    const double psi_max = surface.vertex_angle_of_direction(v, c.d_max);
    const double psi_min = surface.vertex_angle_of_direction(v, c.d_min);
    std::complex<double> u;
    double a;
    if(alignment == Curvature_alignment::PRINCIPAL_CROSS) {
      // Both directions enter symmetrically, so swapping max and min (a normal flip) changes nothing.
      u = power_of_angle(psi_max, n) + power_of_angle(psi_min, n);
      a = std::abs(c.k_max - c.k_min);
    } else {
      const bool max_is_larger = std::abs(c.k_max) >= std::abs(c.k_min);
      const bool take_max = alignment == Curvature_alignment::LARGEST_MAGNITUDE ? max_is_larger : !max_is_larger;
      u = power_of_angle(take_max ? psi_max : psi_min, n);
      a = std::abs(std::abs(c.k_max) - std::abs(c.k_min));
    }
    const double modulus = std::abs(u);
    if(!(modulus > 1e-12) || !std::isfinite(a))
      continue;
    targets[v] = u / modulus;
    anisotropy[v] = a;
    present.push_back(a);
  }
  double median = 0.;
  if(!present.empty()) {
    std::nth_element(present.begin(), present.begin() + static_cast<std::ptrdiff_t>(present.size() / 2), present.end());
    median = present[present.size() / 2];
  }
  if(median_anisotropy)
    *median_anisotropy = median;
  for(std::uint32_t v = 0; v < V; ++v) {
    const double a = anisotropy[v];
    if(!(a > 0.))
      continue;
    const double c = weak_anisotropy * median;
    weights[v] = c > 0. ? a / (a + c) : 1.;
  }
  return Error_code::OK;
}

Error_code compute_curvature_aligned_field(const std::shared_ptr<const Field_surface>& surface,
                                           const Curvature_field_options& options, Reflection_field& field,
                                           Curvature_field_report& report, Error_detail* detail)
{
  report = Curvature_field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options.field, detail); code != Error_code::OK)
    return code;
  if(!(options.alignment_weight > 0.) || !std::isfinite(options.alignment_weight))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the alignment weight must be positive");
  const int n = options.field.n;
  report.alignment = resolve(options.alignment, n);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Principal_curvatures> curvatures;
  if(const Error_code code = estimate_principal_curvatures(*surface, options.curvature, curvatures, detail);
     code != Error_code::OK)
    return code;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    if(surface->is_used_vertex(v))
      (curvatures[v].valid ? report.estimated_vertices : report.failed_vertices) += 1;
  std::vector<std::complex<double>> targets;
  std::vector<double> weights;
  if(const Error_code code =
         curvature_alignment_targets(*surface, curvatures, n, options.alignment, options.weak_anisotropy, targets,
                                     weights, &report.median_anisotropy, detail);
     code != Error_code::OK)
    return code;
  report.seconds_curvature = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // μ at the spectral scale of the Laplacian, so that alignment_weight means the same on any mesh.
  double trace_l = 0., trace_m = 0.;
  for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e)
    trace_l += 2. * edge_weight(*surface, e, options.field.weights);
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    if(surface->is_used_vertex(v))
      trace_m += surface->vertex_mass(v);
  report.mu = options.alignment_weight * (trace_m > 0. ? trace_l / trace_m : 1.);
  internal::Field_constraints constraints(surface->number_of_vertices());
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    if(weights[v] > 0.) {
      constraints.soft_weight[v] = report.mu * weights[v];
      constraints.soft_target[v] = report.mu * weights[v] * targets[v];
    }
  if(options.field.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, n, constraints);
  const auto solve_start = std::chrono::steady_clock::now();
  const Error_code code = internal::solve_field(surface, options.field, constraints, field, report.solve, detail);
  report.seconds_solve = std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  return code;
}

} // namespace ReSy
