// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/solve_reflection_field.h>

#include "field/connection_system.h"
#include "field/eigensolver.h"
#include "field/field_constraints.h"
#include "field/linear_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The unknowns of one solve: free vertices numbered component by component (each component is
/// one block of rows), and which components carry a constraint (they are solved directly, the
/// others as eigenproblems).
struct Field_unknowns
{
  Free_vertices free;
  std::vector<std::uint32_t> component_begin;
  std::vector<std::uint8_t> constrained;

  bool has_rows(std::size_t c) const { return component_begin[c + 1] > component_begin[c]; }
};

Field_unknowns number_unknowns(const Field_surface& surface, const Field_constraints& constraints, Field_report& report)
{
  const std::size_t V = surface.number_of_vertices();
  const std::size_t C = surface.number_of_components();
  Field_unknowns u;
  u.constrained.assign(C, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && (constraints.is_hard[v] || constraints.soft_weight[v] > 0.))
      u.constrained[surface.vertex_component(v)] = 1;
  u.component_begin.assign(C + 1, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && !constraints.is_hard[v])
      ++u.component_begin[surface.vertex_component(v) + 1];
  for(std::size_t c = 0; c < C; ++c)
    u.component_begin[c + 1] += u.component_begin[c];
  u.free.id.assign(V, Field_surface::invalid);
  std::vector<std::uint32_t> fill(u.component_begin.begin(), u.component_begin.end() - 1);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && !constraints.is_hard[v])
      u.free.id[v] = fill[surface.vertex_component(v)]++;
  u.free.count = u.component_begin[C];
  report.free_vertices = u.free.count;
  report.constrained_vertices = 0;
  report.soft_vertices = 0;
  for(std::uint32_t v = 0; v < V; ++v) {
    report.constrained_vertices += surface.is_used_vertex(v) && constraints.is_hard[v];
    report.soft_vertices += surface.is_used_vertex(v) && !constraints.is_hard[v] && constraints.soft_weight[v] > 0.;
  }
  return u;
}

/// ε = field_shift_relative · tr L / tr M
double spectral_shift(const Field_surface& surface, Laplacian_weights weights)
{
  double trace_l = 0., trace_m = 0.;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
    trace_l += 4. * edge_weight(surface, e, weights);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v))
      trace_m += 2. * surface.vertex_mass(v);
  return trace_m > 0. ? field_shift_relative * trace_l / trace_m : field_shift_relative;
}

/// A = L_FF + (μ + ε) M_FF (lower triangle) and b = −L_FC x_C + μ M x*; `mass` = diag M_FF
void assemble_field_system(const Field_surface& surface, const Field_options& options, const Field_constraints& constraints,
                           const Field_unknowns& u, double shift, Split_system& system, Eigen::VectorXd& mass)
{
  const std::size_t V = surface.number_of_vertices();
  std::vector<double> diagonal(V, 0.);
  for(std::uint32_t v = 0; v < V; ++v)
    if(u.free.id[v] != Field_surface::invalid)
      diagonal[v] = surface.vertex_mass(v) * (constraints.soft_weight[v] + (u.constrained[surface.vertex_component(v)] ? 0. : shift));
  assemble_connection_system(surface, options.n, options.weights, u.free, constraints.hard_value, diagonal, system);
  mass.resize(2 * static_cast<Eigen::Index>(u.free.count));
  for(std::uint32_t v = 0; v < V; ++v) {
    const std::uint32_t f = u.free.id[v];
    if(f == Field_surface::invalid)
      continue;
    const double m = surface.vertex_mass(v);
    mass[2 * f] = mass[2 * f + 1] = m;
    system.rhs[2 * f] += m * constraints.soft_target[v].real();
    system.rhs[2 * f + 1] += m * constraints.soft_target[v].imag();
  }
}

/// whether AUTOMATIC factorizes: measured, conjugate gradients win for a single Dirichlet solve at
/// every size (also against CHOLMOD: 50k faces 0.35 s vs 0.6 s CPU); a factorization pays off for
/// the eigensolver's many solves, with CHOLMOD at every size measured (up to 1M faces), with
/// SimplicialLDLT on small meshes only.
bool use_direct_solver(const Field_options& options, bool has_eigen_rows, std::size_t unknowns)
{
  const bool automatic_direct =
    has_eigen_rows && (Sparse_cholesky::has_cholmod() || unknowns <= direct_solver_limit);
  return options.solver == Linear_solver_kind::DIRECT ||
         (options.solver == Linear_solver_kind::AUTOMATIC && automatic_direct);
}

/// the components solved as eigenproblems and their rows
std::vector<Block_range> eigen_blocks(const Field_unknowns& u, std::vector<std::uint32_t>& components)
{
  std::vector<Block_range> ranges;
  components.clear();
  for(std::uint32_t c = 0; c + 1 < u.component_begin.size(); ++c)
    if(!u.constrained[c] && u.has_rows(c)) {
      components.push_back(c);
      ranges.push_back({2 * static_cast<Eigen::Index>(u.component_begin[c]),
                        2 * static_cast<Eigen::Index>(u.component_begin[c + 1] - u.component_begin[c])});
    }
  return ranges;
}

/// the eigen-solved components of `x`, scaled so that the mass-weighted mean of |u|² is 1
Error_code solve_eigen_components(Linear_solver& solver, const Eigen::VectorXd& mass, const Field_unknowns& u,
                                  const Field_options& options, Eigen::VectorXd& x, Field_report& report, Error_detail* detail)
{
  report.component_eigenvalues.assign(u.constrained.size(), std::numeric_limits<double>::quiet_NaN());
  report.eigenvalue = std::numeric_limits<double>::quiet_NaN();
  report.iterations = 0;
  report.residual = 0.;
  report.converged = true;
  std::vector<std::uint32_t> components;
  const std::vector<Block_range> ranges = eigen_blocks(u, components);
  if(ranges.empty())
    return Error_code::OK;
  Eigensolver_options eigen_options;
  eigen_options.tolerance = options.tolerance;
  eigen_options.max_iterations = options.max_iterations;
  eigen_options.block_size = options.block_size;
  eigen_options.seed = options.seed;
  eigen_options.preconditioner_iterations = options.preconditioner_iterations;
  Eigensolver_result result;
  if(const Error_code code = smallest_eigenvectors(solver, mass, report.shift, ranges, eigen_options, result, detail);
     code != Error_code::OK)
    return code;
  report.iterations = result.iterations;
  double largest = -std::numeric_limits<double>::infinity();
  for(std::size_t q = 0; q < components.size(); ++q) {
    report.residual = std::max(report.residual, result.residuals[q]);
    report.component_eigenvalues[components[q]] = result.lambdas[q];
    largest = std::max(largest, result.lambdas[q]);
    const double area = 0.5 * mass.segment(ranges[q].begin, ranges[q].size).sum();
    x.segment(ranges[q].begin, ranges[q].size) = std::sqrt(area) * result.first.segment(ranges[q].begin, ranges[q].size);
  }
  report.eigenvalue = largest;
  report.converged = report.residual < options.tolerance;
  return Error_code::OK;
}

/// the field from the free unknowns `x` and the hard values
void write_field(const std::shared_ptr<const Field_surface>& surface, int n, const Field_constraints& constraints,
                 const Free_vertices& free, const Eigen::VectorXd& x, Reflection_field& field)
{
  std::vector<std::complex<double>> values(surface->number_of_vertices());
  for(std::uint32_t v = 0; v < values.size(); ++v) {
    if(!surface->is_used_vertex(v))
      continue;
    if(constraints.is_hard[v])
      values[v] = constraints.hard_value[v];
    else
      values[v] = {x[2 * free.id[v]], x[2 * free.id[v] + 1]};
  }
  field = Reflection_field(surface, n, std::move(values));
}

} // namespace

Error_code check_field_options(const Field_options& options, Error_detail* detail)
{
  if(options.n < 1 || options.n > Field_options::max_symmetry)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the symmetry order N must be between 1 and " + std::to_string(Field_options::max_symmetry) +
                  " (got " + std::to_string(options.n) + ")");
  if(!(options.tolerance > 0.) || !std::isfinite(options.tolerance))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the tolerance must be positive");
  if(options.max_iterations < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "max_iterations must be at least 1");
  if(options.preconditioner_iterations < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "preconditioner_iterations must be at least 1");
  if(!(options.linear_tolerance > 0.) || !std::isfinite(options.linear_tolerance))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the linear tolerance must be positive");
  if(options.block_size < 1 || options.block_size > 32)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "block_size must be between 1 and 32");
  return Error_code::OK;
}

Error_code solve_field(const std::shared_ptr<const Field_surface>& surface_pointer, const Field_options& options,
                       const Field_constraints& constraints, Reflection_field& field, Field_report& report,
                       Error_detail* detail)
{
  const auto start = Clock::now();
  const Field_surface& surface = *surface_pointer;
  const Field_unknowns u = number_unknowns(surface, constraints, report);
  const std::size_t nf = u.free.count;
  report.shift = spectral_shift(surface, options.weights);
  Split_system system;
  Eigen::VectorXd mass;
  assemble_field_system(surface, options, constraints, u, report.shift, system, mass);
  report.seconds_assembly = seconds_since(start);

  // ---- factorization ------------------------------------------------------------------------
  const auto factor_start = Clock::now();
  Eigen::VectorXd eigen_rows = Eigen::VectorXd::Zero(mass.size());
  bool has_eigen_rows = false, any_direct = false;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(u.free.id[v] != Field_surface::invalid && !u.constrained[surface.vertex_component(v)])
      eigen_rows[2 * u.free.id[v]] = eigen_rows[2 * u.free.id[v] + 1] = 1.;
  for(std::size_t c = 0; c < u.constrained.size(); ++c) {
    has_eigen_rows |= !u.constrained[c] && u.has_rows(c);
    any_direct |= u.constrained[c] && u.has_rows(c);
  }
  const bool direct = use_direct_solver(options, has_eigen_rows, 2 * nf);
  Linear_solver solver(system.lower, direct);
  solver.set_shift_diagonal(mass, eigen_rows);
  bool prepared = nf == 0 || solver.prepare();
  // A factor too large for memory or 32-bit indices: AUTOMATIC falls back to linear memory.
  if(!prepared && direct && options.solver == Linear_solver_kind::AUTOMATIC && solver.factor_too_large()) {
    solver.use_iterative();
    prepared = solver.prepare();
  }
  report.direct_solver = solver.is_direct();
  if(!prepared)
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, solver.is_direct() ? "the sparse factorization of the connection Laplacian failed"
                                   : "the connection Laplacian has a non-positive diagonal");
  report.seconds_factorization = seconds_since(factor_start);

  // ---- solves -------------------------------------------------------------------------------
  const auto solve_start = Clock::now();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  if(any_direct) {
    Eigen::MatrixXd X;
    if(!solver.solve(system.rhs, X, options.linear_tolerance, std::max<int>(1000, static_cast<int>(20 * std::sqrt(double(nf)) + 1000)), 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the constrained solve failed");
    x = X.col(0);
  }
  if(const Error_code code = solve_eigen_components(solver, mass, u, options, x, report, detail); code != Error_code::OK)
    return code;
  report.linear_iterations = solver.iterations();
  write_field(surface_pointer, options.n, constraints, u.free, x, field);
  const double mass_norm = mass_norm_squared(field);
  report.energy = mass_norm > 0. ? connection_energy(field, options.weights) / mass_norm : 0.;
  report.seconds_solve = seconds_since(solve_start);
  return Error_code::OK;
}

} // namespace internal

Error_code compute_smoothest_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                                   Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  return internal::solve_field(surface, options, constraints, field, report, detail);
}

Error_code compute_designed_field(const std::shared_ptr<const Field_surface>& surface,
                                  const std::vector<Design_element>& elements, const Field_options& options,
                                  Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  const auto start = std::chrono::steady_clock::now();
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(const Error_code code =
       internal::add_design_elements(*surface, options.n, elements, constraints, report.element_vertices, detail);
     code != Error_code::OK)
    return code;
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  const double seconds_constraints = internal::seconds_since(start);
  auto element_vertices = std::move(report.element_vertices);
  const Error_code code = internal::solve_field(surface, options, constraints, field, report, detail);
  report.element_vertices = std::move(element_vertices);
  report.seconds_assembly += seconds_constraints;
  return code;
}

} // namespace ReSy
