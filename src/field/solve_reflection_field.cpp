// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/solve_reflection_field.h>

#include <ReSy/field/Reflection_field_solver.h>

#include "field/connection_system.h"
#include "field/eigensolver.h"
#include "field/field_constraints.h"
#include "field/field_gauge.h"
#include "field/field_solve_cache.h"
#include "field/linear_solver.h"
#include "field/multilevel_start.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

// The solver works in the normalized frame of the surface (`Surface::normalized_points()`: the
// stored geometry scaled by 2^-k, k = scale_exponent()), where masses are O(1) whatever the input's
// scale: masses are multiplied by 4^-k and quantities in 1/length² (soft weights, the shift, λ) by
// 4^k on the way in and 4^-k on the way out. These are powers of two, so for any mesh whose
// products stay in range the result is bit for bit the one computed in stored units.

/// a mass (an area) of the stored geometry in the normalized frame
double normalized_mass(const Field_surface& surface, double mass)
{
  return std::ldexp(mass, -2 * surface.surface().scale_exponent());
}
/// a quantity in 1/length² (a soft weight, a shift, an eigenvalue) of the normalized frame in stored units
double stored_inverse_area(const Field_surface& surface, double x)
{
  return std::ldexp(x, -2 * surface.surface().scale_exponent());
}
/// the same from stored units to the normalized frame
double normalized_inverse_area(const Field_surface& surface, double x)
{
  return std::ldexp(x, 2 * surface.surface().scale_exponent());
}

/// ε = field_shift_relative · tr L / tr M, in the normalized frame
double spectral_shift(const Field_surface& surface, Laplacian_weights weights)
{
  double trace_l = 0., trace_m = 0.;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
    trace_l += 4. * edge_weight(surface, e, weights);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v))
      trace_m += 2. * normalized_mass(surface, surface.vertex_mass(v));
  return trace_m > 0. ? field_shift_relative * trace_l / trace_m : field_shift_relative;
}

/// A = L_FF + (μ + ε) M_FF (lower triangle) and b = −L_FC x_C + μ M x*; `mass` = diag M_FF
void assemble_field_system(const Field_surface& surface, const Field_options& options,
                           const Field_constraints& constraints, const Field_unknowns& u, double shift,
                           Split_system& system, Eigen::VectorXd& mass, bool with_matrix = true)
{
  const std::size_t V = surface.number_of_vertices();
  std::vector<double> diagonal;
  if(with_matrix) {
    diagonal.assign(V, 0.);
    for(std::uint32_t v = 0; v < V; ++v)
      if(u.free.id[v] != Field_surface::invalid)
        diagonal[v] = normalized_mass(surface, surface.vertex_mass(v)) *
                      (normalized_inverse_area(surface, constraints.soft_weight[v]) +
                       (u.constrained[surface.vertex_component(v)] ? 0. : shift));
  }
  assemble_connection_system(surface, options.n, options.weights, u.free, constraints.hard_value, diagonal, system,
                             with_matrix);
  mass.resize(2 * static_cast<Eigen::Index>(u.free.count));
  for(std::uint32_t v = 0; v < V; ++v) {
    const std::uint32_t f = u.free.id[v];
    if(f == Field_surface::invalid)
      continue;
    const double m = normalized_mass(surface, surface.vertex_mass(v));
    mass[2 * f] = mass[2 * f + 1] = m;
    // soft_target = weight · x* has the units of a soft weight
    system.rhs[2 * f] += m * normalized_inverse_area(surface, constraints.soft_target[v].real());
    system.rhs[2 * f + 1] += m * normalized_inverse_area(surface, constraints.soft_target[v].imag());
  }
}

/// whether AUTOMATIC factorizes: a factorization pays off for the eigensolver's many solves (with
/// CHOLMOD at every size, with SimplicialLDLT on small meshes only). For a single constrained
/// (Dirichlet) solve, measured with CHOLMOD (complex form where possible, OpenBLAS, CPU seconds):
/// conjugate gradients 0.36 / 0.29 s against 0.29 / 0.37 s at 50k faces (torus / Klein bottle),
/// 3.1 / 3.1 s against 1.1 / 1.8 s at 200k, 41 / 40 s against 6.6 / 11.3 s at 1M: factorize from
/// `direct_constrained_limit` unknowns on.
bool use_direct_solver(const Field_options& options, bool has_eigen_rows, std::size_t unknowns)
{
  const bool automatic_direct = Sparse_cholesky::has_cholmod() ? has_eigen_rows || unknowns >= direct_constrained_limit
                                                               : has_eigen_rows && unknowns <= direct_solver_limit;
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
/// the geometric gauge (field_gauge.h) of every eigen-solved component of `x`
void apply_gauge(const Field_surface& surface, int n, const Field_unknowns& u,
                 const std::vector<std::uint32_t>& components, Eigen::VectorXd& x)
{
  std::vector<std::vector<std::uint32_t>> vertices(u.constrained.size());
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(u.free.id[v] != Field_surface::invalid)
      vertices[surface.vertex_component(v)].push_back(v); // in vertex order, as numbered
  for(std::size_t q = 0; q < components.size(); ++q) {
    const std::vector<std::uint32_t>& list = vertices[components[q]];
    std::vector<std::complex<double>> values(list.size());
    for(std::size_t k = 0; k < list.size(); ++k)
      values[k] = {x[2 * u.free.id[list[k]]], x[2 * u.free.id[list[k]] + 1]};
    fix_global_gauge(surface, n, list, values);
    for(std::size_t k = 0; k < list.size(); ++k) {
      x[2 * u.free.id[list[k]]] = values[k].real();
      x[2 * u.free.id[list[k]] + 1] = values[k].imag();
    }
  }
}

Error_code solve_eigen_components(const Field_surface& surface, Linear_solver& solver, const Eigen::VectorXd& mass,
                                  const Field_unknowns& u, const Field_options& options, Eigen::VectorXd& x,
                                  Field_report& report, Error_detail* detail)
{
  report.component_eigenvalues.assign(u.constrained.size(), std::numeric_limits<double>::quiet_NaN());
  report.eigenvalue = std::numeric_limits<double>::quiet_NaN();
  report.iterations = 0;
  report.coarse_levels = 0;
  report.seconds_coarse_start = 0.;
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
  if(options.progress) {
    const auto start = Clock::now();
    eigen_options.on_iteration = [&options, start](int iteration, double residual) {
      options.progress(Field_progress{"iterations", iteration, residual, seconds_since(start)});
    };
  }
  Eigen::MatrixXd start;
  const auto vertices = static_cast<std::size_t>(block_vertices(ranges));
  if(options.multilevel_vertices > 0 && vertices >= options.multilevel_vertices) {
    const auto coarse_start = Clock::now();
    Multilevel_options multilevel;
    multilevel.seed = options.seed;
    // the coarsest level: at most 2000 vertices, and a sixteenth of the mesh (small meshes get levels too)
    multilevel.coarsest_vertices = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(vertices / 16), 16, 2000);
    Multilevel_report levels;
    if(const Error_code code =
           multilevel_start(solver.full(), mass, report.shift, ranges, multilevel, start, levels, detail);
       code != Error_code::OK)
      return code;
    report.coarse_levels = levels.levels;
    report.seconds_coarse_start = seconds_since(coarse_start);
    eigen_options.start = start.size() > 0 ? &start : nullptr;
    if(options.progress)
      options.progress(Field_progress{"coarse start", 0, 0., report.seconds_coarse_start});
  }
  Eigensolver_result result;
  if(const Error_code code = smallest_eigenvectors(solver, mass, report.shift, ranges, eigen_options, result, detail);
     code != Error_code::OK)
    return code;
  report.iterations = result.iterations;
  apply_gauge(surface, options.n, u, components, result.first);
  double largest = -std::numeric_limits<double>::infinity();
  for(std::size_t q = 0; q < components.size(); ++q) {
    report.residual = std::max(report.residual, result.residuals[q]);
    report.component_eigenvalues[components[q]] = result.lambdas[q];
    largest = std::max(largest, result.lambdas[q]);
    const double area = 0.5 * mass.segment(ranges[q].begin, ranges[q].size).sum();
    x.segment(ranges[q].begin, ranges[q].size) =
        std::sqrt(area) * result.first.segment(ranges[q].begin, ranges[q].size);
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

/// the fraction of used vertices with |u| below near_zero_threshold × the largest |u| of their component
double near_zero_fraction(const Reflection_field& field)
{
  const Field_surface& surface = field.surface();
  std::vector<double> largest(surface.number_of_components(), 0.);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v))
      largest[surface.vertex_component(v)] =
          std::max(largest[surface.vertex_component(v)], std::abs(field.representative(v)));
  std::size_t used = 0, small = 0;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v)) {
      ++used;
      small += std::abs(field.representative(v)) < near_zero_threshold * largest[surface.vertex_component(v)];
    }
  return used > 0 ? static_cast<double>(small) / static_cast<double>(used) : 0.;
}

/// u_v ← u_v / |u_v| at every eigen row pair (`rows`); a vertex with u_v = 0 exactly stays 0
void normalize_per_vertex(Eigen::VectorXd& y, const Eigen::VectorXd& rows)
{
  for(Eigen::Index f = 0; 2 * f < y.size(); ++f) {
    if(rows[2 * f] == 0.)
      continue;
    const double r = std::hypot(y[2 * f], y[2 * f + 1]);
    if(r > 0.) {
      y[2 * f] /= r;
      y[2 * f + 1] /= r;
    }
  }
}

/// the normalized field (Field_options::normalization_iterations) of the eigen rows `y` in place:
/// k steps of normalization and `A x = M u` with the factorization of the eigensolve, then a last
/// normalization; only the eigen rows are touched (the others of `y` are zero and stay so)
Error_code normalize_eigen_components(Linear_solver& solver, const Eigen::VectorXd& mass, const Eigen::VectorXd& rows,
                                      const Field_options& options, Eigen::VectorXd& y, Error_detail* detail)
{
  const int max_cg = std::max<int>(1000, static_cast<int>(20 * std::sqrt(double(y.size() / 2)) + 1000));
  Eigen::MatrixXd X;
  for(int k = 0; k < options.normalization_iterations; ++k) {
    normalize_per_vertex(y, rows);
    if(!solver.solve(mass.cwiseProduct(y), X, options.linear_tolerance, max_cg, 0.) || !X.allFinite())
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "a solve of the field normalization failed");
    y = rows.cwiseProduct(X.col(0));
  }
  normalize_per_vertex(y, rows);
  return Error_code::OK;
}

} // namespace

Error_code check_field_options(const Field_options& options, Error_detail* detail)
{
  if(options.n < 1 || options.n > Field_options::max_symmetry)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the symmetry order N must be between 1 and " + std::to_string(Field_options::max_symmetry) +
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
  if(options.normalization_iterations < 0 || options.normalization_iterations > max_normalization_iterations)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "normalization_iterations must be between 0 and " +
                              std::to_string(max_normalization_iterations));
  return Error_code::OK;
}

/// numbering, assembly and factorization (or the Jacobi set-up) into `c`
Error_code prepare_system(const Field_surface& surface, const Field_options& options,
                          const Field_constraints& constraints, Field_solve_cache& c, Field_report& report,
                          Error_detail* detail)
{
  const auto start = Clock::now();
  const std::size_t factorizations = c.factorizations;
  c.solver.reset();
  c = Field_solve_cache();
  c.factorizations = factorizations;
  c.n = options.n;
  c.weights = options.weights;
  c.kind = options.solver;
  c.is_hard = constraints.is_hard;
  c.soft_weight = constraints.soft_weight;
  c.unknowns = number_unknowns(surface, constraints, c.counts);
  const Field_unknowns& u = c.unknowns;
  c.counts.shift = spectral_shift(surface, options.weights);
  assemble_field_system(surface, options, constraints, u, c.counts.shift, c.system, c.mass);
  report.seconds_assembly = seconds_since(start);
  if(options.progress)
    options.progress(Field_progress{"assembly", 0, 0., report.seconds_assembly});

  const auto factor_start = Clock::now();
  c.eigen_rows = Eigen::VectorXd::Zero(c.mass.size());
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(u.free.id[v] != Field_surface::invalid && !u.constrained[surface.vertex_component(v)])
      c.eigen_rows[2 * u.free.id[v]] = c.eigen_rows[2 * u.free.id[v] + 1] = 1.;
  for(std::size_t k = 0; k < u.constrained.size(); ++k) {
    c.has_eigen_rows |= !u.constrained[k] && u.has_rows(k);
    c.any_direct |= u.constrained[k] && u.has_rows(k);
  }
  const bool direct = use_direct_solver(options, c.has_eigen_rows, 2 * static_cast<std::size_t>(u.free.count));
  c.solver = std::make_unique<Linear_solver>(c.system.lower, direct);
  c.solver->set_shift_diagonal(c.mass, c.eigen_rows);
  bool prepared = u.free.count == 0 || c.solver->prepare();
  // A factor too large for memory or 32-bit indices: AUTOMATIC falls back to linear memory.
  if(!prepared && direct && options.solver == Linear_solver_kind::AUTOMATIC && c.solver->factor_too_large()) {
    c.solver->use_iterative();
    prepared = c.solver->prepare();
  }
  if(!prepared)
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                          c.solver->is_direct() ? "the sparse factorization of the connection Laplacian failed"
                                                : "the connection Laplacian has a non-positive diagonal");
  c.factorizations += c.solver->is_direct() && u.free.count > 0;
  report.seconds_factorization = seconds_since(factor_start);
  report.seconds_ordering = c.solver->seconds_ordering();
  if(options.progress)
    options.progress(Field_progress{"factorization", 0, 0., report.seconds_factorization});
  c.valid = true;
  return Error_code::OK;
}

/// the same matrix with other constraint values: only the right-hand side is assembled again; a
/// second right-hand side on a matrix that AUTOMATIC solved iteratively makes the factorization pay off
Error_code reuse_system(const Field_surface& surface, const Field_options& options,
                        const Field_constraints& constraints, Field_solve_cache& c, Field_report& report,
                        Error_detail* detail)
{
  const auto start = Clock::now();
  Eigen::VectorXd mass;
  assemble_field_system(surface, options, constraints, c.unknowns, c.counts.shift, c.system, mass, false);
  report.seconds_assembly = seconds_since(start);
  if(!c.solver->is_direct() && options.solver == Linear_solver_kind::AUTOMATIC && Sparse_cholesky::has_cholmod()) {
    const auto factor_start = Clock::now();
    auto direct = std::make_unique<Linear_solver>(c.system.lower, true);
    direct->set_shift_diagonal(c.mass, c.eigen_rows);
    if(direct->prepare()) {
      c.solver = std::move(direct);
      ++c.factorizations;
    } else if(!direct->factor_too_large())
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the sparse factorization of the connection Laplacian failed");
    report.seconds_factorization = seconds_since(factor_start);
    report.seconds_ordering = c.solver->seconds_ordering();
  }
  return Error_code::OK;
}

Error_code solve_field(const std::shared_ptr<const Field_surface>& surface_pointer, const Field_options& options,
                       const Field_constraints& constraints, Reflection_field& field, Field_report& report,
                       Error_detail* detail, Field_solve_cache* cache)
{
  const Field_surface& surface = *surface_pointer;
  Field_solve_cache local;
  Field_solve_cache& c = cache ? *cache : local;
  const Error_code prepared = c.matches(options, constraints)
                                  ? reuse_system(surface, options, constraints, c, report, detail)
                                  : prepare_system(surface, options, constraints, c, report, detail);
  if(prepared != Error_code::OK) {
    c.valid = false;
    return prepared;
  }
  ++c.solves_with_matrix;
  report.free_vertices = c.counts.free_vertices;
  report.constrained_vertices = c.counts.constrained_vertices;
  report.soft_vertices = c.counts.soft_vertices;
  report.direct_solver = c.solver->is_direct();
  report.factorization = c.solver->is_direct() ? c.solver->cholesky().name() : std::string();
  const std::size_t nf = c.unknowns.free.count;
  Linear_solver& solver = *c.solver;

  const auto solve_start = Clock::now();
  const long iterations_before = solver.iterations();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  if(c.any_direct) {
    Eigen::MatrixXd X;
    if(!solver.solve(c.system.rhs, X, options.linear_tolerance,
                     std::max<int>(1000, static_cast<int>(20 * std::sqrt(double(nf)) + 1000)), 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the constrained solve failed");
    x = X.col(0);
    if(options.progress)
      options.progress(Field_progress{"solve", 0, 0., seconds_since(solve_start)});
  }
  if(!c.eigen_done) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
    c.eigen_report.shift = c.counts.shift;
    if(const Error_code code =
           solve_eigen_components(surface, solver, c.mass, c.unknowns, options, y, c.eigen_report, detail);
       code != Error_code::OK)
      return code;
    c.eigen_x = y;
    c.eigen_done = cache != nullptr;
    report.iterations = c.eigen_report.iterations;
    report.coarse_levels = c.eigen_report.coarse_levels;
    report.seconds_coarse_start = c.eigen_report.seconds_coarse_start;
  } else
    report.iterations = 0; // the eigen-solved components are those of the last solve
  Eigen::VectorXd eigen_x = c.eigen_rows.cwiseProduct(c.eigen_x);
  if(options.normalization_iterations > 0 && c.has_eigen_rows) {
    // the eigenvector's numbers first, then the normalized field in its place
    write_field(surface_pointer, options.n, constraints, c.unknowns.free, x + eigen_x, field);
    const double eigen_norm = mass_norm_squared(field);
    report.eigenvector_energy = eigen_norm > 0. ? connection_energy(field, options.weights) / eigen_norm : 0.;
    report.eigenvector_near_zero_fraction = near_zero_fraction(field);
    const auto normalization_start = Clock::now();
    if(const Error_code code = normalize_eigen_components(solver, c.mass, c.eigen_rows, options, eigen_x, detail);
       code != Error_code::OK)
      return code;
    report.normalization_iterations = options.normalization_iterations;
    report.seconds_normalization = seconds_since(normalization_start);
  }
  x += eigen_x;
  // λ and ε back in the units of the stored geometry
  report.component_eigenvalues = c.eigen_report.component_eigenvalues;
  for(double& lambda : report.component_eigenvalues)
    lambda = stored_inverse_area(surface, lambda);
  report.eigenvalue = stored_inverse_area(surface, c.eigen_report.eigenvalue);
  report.shift = stored_inverse_area(surface, c.counts.shift);
  report.residual = c.eigen_report.residual;
  report.converged = c.eigen_report.converged;
  report.linear_iterations = solver.iterations() - iterations_before;
  write_field(surface_pointer, options.n, constraints, c.unknowns.free, x, field);
  const double mass_norm = mass_norm_squared(field);
  report.energy = mass_norm > 0. ? connection_energy(field, options.weights) / mass_norm : 0.;
  report.near_zero_fraction = near_zero_fraction(field);
  report.seconds_solve = seconds_since(solve_start);
  return Error_code::OK;
}

} // namespace internal

Error_code compute_smoothest_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                                   Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  Reflection_field_solver solver;
  if(const Error_code code = solver.set_surface(surface, options, detail); code != Error_code::OK)
    return code;
  return solver.solve(field, report, detail);
}

Error_code compute_designed_field(const std::shared_ptr<const Field_surface>& surface,
                                  const std::vector<Design_element>& elements, const Field_options& options,
                                  Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  Reflection_field_solver solver;
  if(const Error_code code = solver.set_surface(surface, options, detail); code != Error_code::OK)
    return code;
  for(const Design_element& element : elements)
    solver.add_design_element(element);
  return solver.solve(field, report, detail);
}

} // namespace ReSy
