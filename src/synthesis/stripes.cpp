// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/stripes.h>

#include <ReSy/field/connection_laplacian.h>

#include "internal/geometry.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace ReSy {

namespace {

using internal::two_pi;
using internal::wrap_angle;
using Clock = std::chrono::steady_clock;
using Sparse = Eigen::SparseMatrix<double>;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// relative shift of the factorized matrix (times tr L / tr M): makes L + εM definite when the
/// stripe bundle is flat (an exact phase exists), without changing the eigenvectors
constexpr double stripe_shift_relative = 1e-8;
/// the residual is measured against λ + this times the spectral scale tr L / tr M
constexpr double stripe_residual_floor = 1e-6;
/// vectors iterated together: eigenvalues of stripe problems come in near-degenerate clusters (a
/// phase shift along a symmetry costs little), and a block finds the lowest of a cluster reliably
constexpr Eigen::Index stripe_block_size = 4;

/// The per-edge data of the stripe energy.
struct Edge_data
{
  std::vector<std::int8_t> sign; // s_e
  std::vector<double> omega;     // ω_e from the smaller vertex
  std::vector<double> weight;    // cotangent weight
};

Edge_data edge_data(const Field_surface& surface, const Reflection_field& field, const std::vector<Vector_3d>& X,
                    double nu, Stripe_report& report)
{
  const std::size_t E = surface.number_of_edges();
  Edge_data d;
  d.sign.assign(E, 1);
  d.omega.assign(E, 0.);
  d.weight.assign(E, 0.);
  const auto& p = surface.soup().points;
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = surface.edge_vertices(e);
    const std::uint32_t i = ends[0], j = ends[1];
    const std::complex<double> zi = std::polar(1., field.first_direction_angle(i));
    const std::complex<double> zj = std::polar(1., field.first_direction_angle(j));
    const std::complex<double> carried = transport_along_edge(surface, e, 1, i, zi);
    d.sign[e] = (std::conj(zj) * carried).real() >= 0. ? 1 : -1;
    report.sign_flip_edges += d.sign[e] < 0 ? 1 : 0;
    const Vector_3d sum = internal::add(X[i], internal::scale(X[j], d.sign[e]));
    d.omega[e] = 0.5 * nu * internal::dot(sum, internal::sub(p[j], p[i]));
    d.weight[e] = surface.edge_cotan_weight(e);
    report.max_edge_phase = std::max(report.max_edge_phase, std::fabs(d.omega[e]));
  }
  return d;
}

/// the smallest eigenvector of L x = λ M x on one component, by block inverse iteration
/// with Rayleigh–Ritz on one factorization of L + εM
Error_code solve_component(const Field_surface& surface, const Edge_data& data,
                           const std::vector<std::uint32_t>& vertices, const std::vector<std::uint32_t>& local,
                           const Stripe_options& options, std::vector<std::complex<double>>& psi, Stripe_report& report,
                           Error_detail* detail)
{
  const Eigen::Index n = static_cast<Eigen::Index>(2 * vertices.size());
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd mass(n);
  double trace_l = 0., trace_m = 0.;
  for(std::size_t k = 0; k < vertices.size(); ++k) {
    mass[2 * k] = mass[2 * k + 1] = surface.vertex_mass(vertices[k]);
    trace_m += 2. * surface.vertex_mass(vertices[k]);
  }
  for(std::uint32_t v : vertices)
    for(const std::uint32_t* it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
      const std::uint32_t e = *it;
      const auto ends = surface.edge_vertices(e);
      if(ends[0] != v)
        continue; // each edge once, from its smaller vertex
      const Eigen::Index a = 2 * local[ends[0]], b = 2 * local[ends[1]];
      const double w = data.weight[e], c = std::cos(data.omega[e]), s = std::sin(data.omega[e]);
      // Q = R(ω), or C R(ω) when the directions disagree (s_e = −1)
      const double sg = data.sign[e];
      const double Q[2][2] = {{c, -s}, {sg * s, sg * c}};
      for(int r = 0; r < 2; ++r) {
        triplets.emplace_back(a + r, a + r, w);
        triplets.emplace_back(b + r, b + r, w);
        for(int q = 0; q < 2; ++q) {
          triplets.emplace_back(b + r, a + q, -w * Q[r][q]);
          triplets.emplace_back(a + q, b + r, -w * Q[r][q]);
        }
      }
      trace_l += 4. * w;
    }
  Sparse L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  const double scale = trace_m > 0. ? trace_l / trace_m : 1.;
  const double epsilon = stripe_shift_relative * scale;
  Sparse A = L;
  for(Eigen::Index k = 0; k < n; ++k)
    A.coeffRef(k, k) += epsilon * mass[k];
  const auto factor_start = Clock::now();
  Eigen::SimplicialLDLT<Sparse> ldlt(A);
  report.seconds_factorization += seconds_since(factor_start);
  if(ldlt.info() != Eigen::Success)
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                          "the stripe matrix could not be factorized");
  // Start vectors with real values only: they do not change when the direction X_v of a vertex is
  // flipped (ψ_v becomes conj ψ_v), so the iteration does not depend on which of the two
  // directions the field's representatives pick.
  const Eigen::Index block = std::min<Eigen::Index>(stripe_block_size, n);
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, block);
  for(Eigen::Index k = 0; k < n; k += 2)
    for(Eigen::Index col = 0; col < block; ++col)
      X(k, col) = normal(rng);
  if(n / 2 < block) // a tiny component: fill the imaginary parts too
    for(Eigen::Index k = 1; k < n; k += 2)
      for(Eigen::Index col = 0; col < block; ++col)
        X(k, col) = normal(rng);
  Eigen::VectorXd x;
  double lambda = 0., residual = 1.;
  int it = 0;
  for(; it < options.max_iterations; ++it) {
    Eigen::MatrixXd Y = ldlt.solve(mass.asDiagonal() * X);
    // M-orthonormalize the columns (modified Gram–Schmidt, twice)
    for(int pass = 0; pass < 2; ++pass)
      for(Eigen::Index col = 0; col < block; ++col) {
        for(Eigen::Index prev = 0; prev < col; ++prev)
          Y.col(col) -= Y.col(prev).dot(mass.cwiseProduct(Y.col(col))) * Y.col(prev);
        const double norm = std::sqrt(Y.col(col).dot(mass.cwiseProduct(Y.col(col))));
        if(!(norm > 0.) || !std::isfinite(norm))
          return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                                "the stripe eigenvector iteration broke down");
        Y.col(col) /= norm;
      }
    const Eigen::MatrixXd H = Y.transpose() * (L * Y);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(0.5 * (H + H.transpose()));
    X = Y * ritz.eigenvectors();
    x = X.col(0);
    lambda = std::max(0., ritz.eigenvalues()[0]);
    const Eigen::VectorXd r = L * x - lambda * mass.cwiseProduct(x);
    residual = std::sqrt(r.dot(r.cwiseQuotient(mass))) / (lambda + stripe_residual_floor * scale);
    if(residual < options.tolerance) {
      ++it;
      break;
    }
  }
  report.iterations = std::max(report.iterations, it);
  report.residual = std::max(report.residual, residual);
  report.eigenvalue = std::max(report.eigenvalue, lambda);
  if(!(residual < options.tolerance))
    report.converged = false;
  for(std::size_t k = 0; k < vertices.size(); ++k)
    psi[vertices[k]] = {x[static_cast<Eigen::Index>(2 * k)], x[static_cast<Eigen::Index>(2 * k + 1)]};
  return Error_code::OK;
}

double argument(const std::complex<double>& z) { return z == std::complex<double>(0., 0.) ? 0. : std::arg(z); }

/// edge phases, corner phases and face kinds from ψ
void phases(const Field_surface& surface, const Edge_data& data, const std::vector<Vector_3d>& X, double nu,
            Stripe_pattern& out, Stripe_report& report)
{
  const std::size_t F = surface.number_of_faces(), E = surface.number_of_edges();
  const auto& p = surface.soup().points;
  out.edge_phase.assign(E, {0., 0.});
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = surface.edge_vertices(e);
    const double bi = argument(out.vertex_value[ends[0]]);
    const std::complex<double> pj = out.vertex_value[ends[1]];
    const double aj = argument(data.sign[e] > 0 ? pj : std::conj(pj));
    out.edge_phase[e] = {bi, bi + data.omega[e] + wrap_angle(aj - bi - data.omega[e])};
  }
  out.corner_phase.assign(3 * F, 0.);
  out.corner_sign.assign(3 * F, 1);
  out.face_kind.assign(F, Stripe_face_kind::REGULAR);
  out.face_winding.assign(F, 0);
  for(std::uint32_t f = 0; f < F; ++f) {
    const Triangle_indices& t = surface.soup().triangles[f];
    const std::int8_t s01 = data.sign[surface.edge_of_side(3 * f)], s12 = data.sign[surface.edge_of_side(3 * f + 1)];
    const std::int8_t s20 = data.sign[surface.edge_of_side(3 * f + 2)];
    const std::int8_t sigma[3] = {1, s01, s20};
    const bool regular = s12 == sigma[1] * sigma[2];
    double arg_aligned[3];
    for(int k = 0; k < 3; ++k) {
      const std::complex<double> v = out.vertex_value[t[k]];
      arg_aligned[k] = argument(sigma[k] > 0 ? v : std::conj(v));
      out.corner_sign[3 * f + k] = sigma[k];
    }
    // ω̃ from corner a to corner b along σ_a X_a + σ_b X_b
    auto omega = [&](int a, int b) {
      const Vector_3d sum = internal::add(internal::scale(X[t[a]], sigma[a]), internal::scale(X[t[b]], sigma[b]));
      return 0.5 * nu * internal::dot(sum, internal::sub(p[t[b]], p[t[a]]));
    };
    double* alpha = &out.corner_phase[3 * f];
    alpha[0] = arg_aligned[0];
    for(int k = 1; k < 3; ++k) {
      const double w = omega(0, k);
      alpha[k] = alpha[0] + w + wrap_angle(arg_aligned[k] - alpha[0] - w);
    }
    const double spread = std::max({alpha[0], alpha[1], alpha[2]}) - std::min({alpha[0], alpha[1], alpha[2]});
    if(!regular) {
      out.face_kind[f] = Stripe_face_kind::FIELD_SINGULAR;
      ++report.field_singular_faces;
      continue;
    }
    double turn = 0.;
    for(int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      const double w = omega(k, l);
      turn += w + wrap_angle(arg_aligned[l] - arg_aligned[k] - w);
    }
    const int winding = static_cast<int>(std::lround(turn / two_pi));
    out.face_winding[f] = winding;
    if(winding != 0) {
      out.face_kind[f] = Stripe_face_kind::BRANCH;
      ++report.branch_faces;
      report.absolute_winding_sum += std::abs(winding);
    } else {
      ++report.regular_faces;
      report.max_corner_phase_difference = std::max(report.max_corner_phase_difference, spread);
    }
  }
}

} // namespace

Error_code compute_stripe_pattern(const Reflection_field& field, const Stripe_options& options, Stripe_pattern& pattern,
                                  Stripe_report& report, Error_detail* detail)
{
  pattern = Stripe_pattern();
  report = Stripe_report();
  if(field.is_empty() || field.symmetry() != 2)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "stripes need a line field (N = 2)");
  if(!(options.frequency >= 0. && std::isfinite(options.frequency)) || !(options.tolerance > 0.) ||
     options.max_iterations < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "frequency must be >= 0, tolerance > 0, iterations >= 1");
  const Field_surface& surface = field.surface();
  const std::size_t V = surface.number_of_vertices();
  auto clock = Clock::now();
  double mean_edge = 0., longest = 0.;
  const auto& points = surface.soup().points;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto ends = surface.edge_vertices(e);
    const double length = internal::distance(points[ends[0]], points[ends[1]]);
    mean_edge += length;
    longest = std::max(longest, length);
  }
  mean_edge /= std::max<std::size_t>(1, surface.number_of_edges());
  // default: one stripe per 8 mean edge lengths, but at most a quarter period along the longest
  // edge (|ω_e| ≤ 2π f |e|), so that no edge aliases
  report.frequency = options.frequency > 0.
                         ? options.frequency
                         : (mean_edge > 0. ? std::min(1. / (8. * mean_edge), 1. / (4. * longest)) : 1.);
  pattern.frequency = report.frequency;
  const double nu = two_pi * report.frequency;
  pattern.vertex_direction.assign(V, Vector_3d{0., 0., 0.});
  // X_v from both directions of the line at v: the field's flattened frame puts the second one at
  // θ + π, which in 3D is not exactly the opposite of the first at a curved vertex. Their
  // difference is exactly negated when the two are swapped, so X_v does not depend on which one
  // the representative (that is, the frame) calls first.
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v)) {
      const double theta = field.first_direction_angle(v);
      Vector_3d d =
          internal::sub(surface.vertex_direction(v, theta), surface.vertex_direction(v, theta + internal::pi));
      if(!internal::normalize(d))
        d = surface.vertex_direction(v, theta);
      pattern.vertex_direction[v] = d;
    }
  const Edge_data data = edge_data(surface, field, pattern.vertex_direction, nu, report);
  report.seconds_assembly = seconds_since(clock);
  clock = Clock::now();
  pattern.vertex_value.assign(V, {0., 0.});
  std::vector<std::vector<std::uint32_t>> members(surface.number_of_components());
  std::vector<std::uint32_t> local(V, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v)) {
      auto& m = members[surface.vertex_component(v)];
      local[v] = static_cast<std::uint32_t>(m.size());
      m.push_back(v);
    }
  for(const auto& m : members) {
    if(m.empty())
      continue;
    ++report.components;
    if(const Error_code code = solve_component(surface, data, m, local, options, pattern.vertex_value, report, detail);
       code != Error_code::OK)
      return code;
  }
  report.seconds_solve = seconds_since(clock);
  clock = Clock::now();
  phases(surface, data, pattern.vertex_direction, nu, pattern, report);
  report.vertices = surface.number_of_used_vertices();
  report.faces = surface.number_of_faces();
  report.seconds_phases = seconds_since(clock);
  // Aliasing: a prescribed phase change of half a period or more along an edge, or more than one
  // period across a regular triangle (where the linear phase is the pattern).
  const double factor = std::max(report.max_corner_phase_difference / two_pi, report.max_edge_phase / internal::pi);
  if(factor > 1.) {
    pattern = Stripe_pattern();
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "the stripes would alias: " +
            (report.max_edge_phase >= internal::pi
                 ? "an edge spans " + std::to_string(report.max_edge_phase / two_pi) +
                       " periods (half a period at most)"
                 : "the phases of a triangle spread over " +
                       std::to_string(report.max_corner_phase_difference / two_pi) + " periods (one at most)") +
            "; lower the frequency below about " + std::to_string(report.frequency / factor) + " or refine the mesh");
  }
  return Error_code::OK;
}

} // namespace ReSy
