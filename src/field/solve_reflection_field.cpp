// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/solve_reflection_field.h>

#include <ReSy/field/internal/field_constraints.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Error_code fail(Error_code code, const std::string& what, std::string* message)
{
  if(message)
    *message = what;
  return code;
}

} // namespace

Error_code check_field_options(const Field_options& options, std::string* message)
{
  if(options.n < 1 || options.n > Field_options::max_symmetry)
    return fail(Error_code::ERROR_INVALID_ARGUMENT,
                "the symmetry order N must be between 1 and " + std::to_string(Field_options::max_symmetry) +
                  " (got " + std::to_string(options.n) + ")",
                message);
  if(!(options.tolerance > 0.) || !std::isfinite(options.tolerance))
    return fail(Error_code::ERROR_INVALID_ARGUMENT, "the tolerance must be positive", message);
  if(options.max_iterations < 1)
    return fail(Error_code::ERROR_INVALID_ARGUMENT, "max_iterations must be at least 1", message);
  if(options.block_size < 1 || options.block_size > 32)
    return fail(Error_code::ERROR_INVALID_ARGUMENT, "block_size must be between 1 and 32", message);
  return Error_code::OK;
}

Error_code solve_field(const std::shared_ptr<const Field_surface>& surface_pointer, const Field_options& options,
                       const Field_constraints& constraints, Reflection_field& field, Field_report& report,
                       std::string* message)
{
  using Sparse = Eigen::SparseMatrix<double>;
  const auto start = Clock::now();
  const Field_surface& surface = *surface_pointer;
  const int n = options.n;
  const std::size_t V = surface.number_of_vertices();
  const std::size_t C = surface.number_of_components();
  const std::uint32_t invalid = Field_surface::invalid;

  // Components with any constraint are solved directly; the others as eigenproblems.
  std::vector<std::uint8_t> constrained(C, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && (constraints.is_hard[v] || constraints.soft_weight[v] > 0.))
      constrained[surface.vertex_component(v)] = 1;

  // Free unknowns numbered component by component, so each component is one block of rows.
  std::vector<std::uint32_t> component_begin(C + 1, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && !constraints.is_hard[v])
      ++component_begin[surface.vertex_component(v) + 1];
  for(std::size_t c = 0; c < C; ++c)
    component_begin[c + 1] += component_begin[c];
  std::vector<std::uint32_t> free_id(V, invalid);
  {
    std::vector<std::uint32_t> fill(component_begin.begin(), component_begin.end() - 1);
    for(std::uint32_t v = 0; v < V; ++v)
      if(surface.is_used_vertex(v) && !constraints.is_hard[v])
        free_id[v] = fill[surface.vertex_component(v)]++;
  }
  const std::size_t nf = component_begin[C];
  report.free_vertices = nf;
  report.constrained_vertices = 0;
  report.soft_vertices = 0;
  for(std::uint32_t v = 0; v < V; ++v) {
    report.constrained_vertices += surface.is_used_vertex(v) && constraints.is_hard[v];
    report.soft_vertices += surface.is_used_vertex(v) && !constraints.is_hard[v] && constraints.soft_weight[v] > 0.;
  }

  double trace_l = 0., trace_m = 0.;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
    trace_l += 4. * edge_weight(surface, e, options.weights);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v))
      trace_m += 2. * surface.vertex_mass(v);
  const double shift = trace_m > 0. ? field_shift_relative * trace_l / trace_m : field_shift_relative;
  report.shift = shift;

  // ---- assembly of A = L_FF + (μ + ε) M_FF (lower triangle) and b = −L_FC x_C + μ M x* ----
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(10 * surface.number_of_edges() + 2 * nf);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const double w = edge_weight(surface, e, options.weights);
    const auto Q = edge_transport_matrix(surface, e, n);
    const std::uint32_t fi = free_id[i], fj = free_id[j];
    for(const std::uint32_t f : {fi, fj})
      if(f != invalid) {
        triplets.emplace_back(2 * f, 2 * f, w);
        triplets.emplace_back(2 * f + 1, 2 * f + 1, w);
      }
    if(fi != invalid && fj != invalid) {
      for(int r = 0; r < 2; ++r)
        for(int s = 0; s < 2; ++s) {
          // L_ji = −wQ (rows of j, columns of i); keep whichever block lies below the diagonal.
          if(fj > fi)
            triplets.emplace_back(2 * fj + r, 2 * fi + s, -w * Q[2 * r + s]);
          else
            triplets.emplace_back(2 * fi + s, 2 * fj + r, -w * Q[2 * r + s]);
        }
    } else if(fi != invalid && constraints.is_hard[j]) {
      const std::complex<double> x = constraints.hard_value[j];
      for(int s = 0; s < 2; ++s)
        b[2 * fi + s] += w * (Q[s] * x.real() + Q[2 + s] * x.imag()); // + w Qᵀ x_j
    } else if(fj != invalid && constraints.is_hard[i]) {
      const std::complex<double> x = constraints.hard_value[i];
      for(int r = 0; r < 2; ++r)
        b[2 * fj + r] += w * (Q[2 * r] * x.real() + Q[2 * r + 1] * x.imag()); // + w Q x_i
    }
  }
  Eigen::VectorXd mass(2 * static_cast<Eigen::Index>(nf));
  for(std::uint32_t v = 0; v < V; ++v) {
    const std::uint32_t f = free_id[v];
    if(f == invalid)
      continue;
    const double m = surface.vertex_mass(v);
    mass[2 * f] = mass[2 * f + 1] = m;
    const double diagonal = m * (constraints.soft_weight[v] + (constrained[surface.vertex_component(v)] ? 0. : shift));
    if(diagonal != 0.) {
      triplets.emplace_back(2 * f, 2 * f, diagonal);
      triplets.emplace_back(2 * f + 1, 2 * f + 1, diagonal);
    }
    b[2 * f] += m * constraints.soft_target[v].real();
    b[2 * f + 1] += m * constraints.soft_target[v].imag();
  }
  Sparse A(2 * static_cast<Eigen::Index>(nf), 2 * static_cast<Eigen::Index>(nf));
  A.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);
  report.seconds_assembly = seconds_since(start);

  // ---- factorization ------------------------------------------------------------------------
  const auto factor_start = Clock::now();
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> ldlt;
  if(nf > 0) {
    ldlt.compute(A);
    if(ldlt.info() != Eigen::Success)
      return fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, "the LDLT factorization of the connection Laplacian failed",
                  message);
  }
  report.seconds_factorization = seconds_since(factor_start);

  // ---- solves -------------------------------------------------------------------------------
  const auto solve_start = Clock::now();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  bool any_direct = false;
  for(std::size_t c = 0; c < C; ++c)
    any_direct |= constrained[c] && component_begin[c + 1] > component_begin[c];
  if(any_direct) {
    x = ldlt.solve(b);
    if(ldlt.info() != Eigen::Success || !x.allFinite())
      return fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, "the constrained solve failed", message);
  }

  report.component_eigenvalues.assign(C, std::numeric_limits<double>::quiet_NaN());
  report.eigenvalue = std::numeric_limits<double>::quiet_NaN();
  report.iterations = 0;
  report.residual = 0.;
  report.converged = true;
  std::vector<std::uint32_t> eigen_components;
  for(std::uint32_t c = 0; c < C; ++c)
    if(!constrained[c] && component_begin[c + 1] > component_begin[c])
      eigen_components.push_back(c);
  if(!eigen_components.empty()) {
    // Block inverse iteration with Rayleigh–Ritz. A is block diagonal by component, so one solve
    // with a multi-column right-hand side iterates every component at once.
    const int p = options.block_size;
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(2 * static_cast<Eigen::Index>(nf), p);
    std::mt19937 rng(options.seed);
    std::normal_distribution<double> normal(0., 1.);
    std::vector<int> columns(C, 0);
    for(std::uint32_t c : eigen_components) {
      const Eigen::Index r0 = 2 * component_begin[c], len = 2 * (component_begin[c + 1] - component_begin[c]);
      columns[c] = static_cast<int>(std::min<Eigen::Index>(p, len));
      for(Eigen::Index r = 0; r < len; ++r)
        for(int k = 0; k < columns[c]; ++k)
          X(r0 + r, k) = normal(rng);
    }
    std::vector<double> residuals(C, 0.);
    for(int iteration = 1; iteration <= options.max_iterations; ++iteration) {
      const Eigen::MatrixXd R = mass.asDiagonal() * X;
      const Eigen::MatrixXd Y = ldlt.solve(R);
      if(!Y.allFinite())
        return fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, "the inverse iteration produced non-finite values",
                    message);
      const Eigen::MatrixXd AY = A.selfadjointView<Eigen::Lower>() * Y;
      bool all_converged = true;
      for(std::uint32_t c : eigen_components) {
        const Eigen::Index r0 = 2 * component_begin[c], len = 2 * (component_begin[c + 1] - component_begin[c]);
        const int pc = columns[c];
        const auto Yc = Y.block(r0, 0, len, pc);
        const auto mc = mass.segment(r0, len);
        const Eigen::MatrixXd MYc = mc.asDiagonal() * Yc;
        const Eigen::MatrixXd LYc = AY.block(r0, 0, len, pc) - shift * MYc;
        const Eigen::MatrixXd G = Yc.transpose() * MYc;
        const Eigen::MatrixXd H = Yc.transpose() * LYc;
        // M-orthonormalize through the eigenvectors of G (robust to nearly dependent columns).
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(G);
        const Eigen::VectorXd s = gram.eigenvalues();
        const double smax = s.maxCoeff();
        int keep = 0;
        for(int k = 0; k < pc; ++k)
          keep += s[k] > 1e-14 * smax;
        if(keep == 0)
          return fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, "the inverse iteration lost its vectors", message);
        Eigen::MatrixXd W = gram.eigenvectors().rightCols(keep);
        for(int k = 0; k < keep; ++k)
          W.col(k) /= std::sqrt(s[pc - keep + k]);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(W.transpose() * H * W);
        const Eigen::MatrixXd Vc = W * ritz.eigenvectors();
        const double lambda = ritz.eigenvalues()[0];
        X.block(r0, 0, len, pc).setZero();
        X.block(r0, 0, len, keep) = Yc * Vc;
        const Eigen::VectorXd x1 = X.block(r0, 0, len, 1);
        const Eigen::VectorXd r = LYc * Vc.col(0) - lambda * mc.cwiseProduct(x1);
        const double eta = std::sqrt(r.cwiseAbs2().cwiseQuotient(mc).sum()) / (std::abs(lambda) + shift);
        residuals[c] = eta;
        report.component_eigenvalues[c] = lambda;
        all_converged &= eta < options.tolerance;
      }
      report.iterations = iteration;
      if(all_converged)
        break;
    }
    double largest = -std::numeric_limits<double>::infinity();
    for(std::uint32_t c : eigen_components) {
      report.residual = std::max(report.residual, residuals[c]);
      largest = std::max(largest, report.component_eigenvalues[c]);
      const Eigen::Index r0 = 2 * component_begin[c], len = 2 * (component_begin[c + 1] - component_begin[c]);
      // Scale so that the mass-weighted mean of |u|² is 1.
      const double area = 0.5 * mass.segment(r0, len).sum();
      x.segment(r0, len) = std::sqrt(area) * X.block(r0, 0, len, 1);
    }
    report.eigenvalue = largest;
    report.converged = report.residual < options.tolerance;
  }

  std::vector<std::complex<double>> values(V);
  for(std::uint32_t v = 0; v < V; ++v) {
    if(!surface.is_used_vertex(v))
      continue;
    if(constraints.is_hard[v])
      values[v] = constraints.hard_value[v];
    else
      values[v] = {x[2 * free_id[v]], x[2 * free_id[v] + 1]};
  }
  field = Reflection_field(surface_pointer, n, std::move(values));
  const double mass_norm = mass_norm_squared(field);
  report.energy = mass_norm > 0. ? connection_energy(field, options.weights) / mass_norm : 0.;
  report.seconds_solve = seconds_since(solve_start);
  return Error_code::OK;
}

} // namespace internal

Error_code compute_smoothest_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                                   Reflection_field& field, Field_report& report, std::string* message)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, "no surface", message);
  if(const Error_code code = internal::check_field_options(options, message); code != Error_code::OK)
    return code;
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  return internal::solve_field(surface, options, constraints, field, report, message);
}

Error_code compute_designed_field(const std::shared_ptr<const Field_surface>& surface,
                                  const std::vector<Design_element>& elements, const Field_options& options,
                                  Reflection_field& field, Field_report& report, std::string* message)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, "no surface", message);
  if(const Error_code code = internal::check_field_options(options, message); code != Error_code::OK)
    return code;
  const auto start = std::chrono::steady_clock::now();
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(const Error_code code =
       internal::add_design_elements(*surface, options.n, elements, constraints, report.element_vertices, message);
     code != Error_code::OK)
    return code;
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  const double seconds_constraints = internal::seconds_since(start);
  auto element_vertices = std::move(report.element_vertices);
  const Error_code code = internal::solve_field(surface, options, constraints, field, report, message);
  report.element_vertices = std::move(element_vertices);
  report.seconds_assembly += seconds_constraints;
  return code;
}

} // namespace ReSy
