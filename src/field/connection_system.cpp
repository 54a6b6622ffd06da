// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/connection_system.h"

namespace ReSy {
namespace internal {

Free_vertices number_free_vertices(const std::vector<std::uint8_t>& is_free)
{
  Free_vertices free;
  free.id.assign(is_free.size(), Field_surface::invalid);
  for(std::uint32_t v = 0; v < is_free.size(); ++v)
    if(is_free[v])
      free.id[v] = free.count++;
  return free;
}

void assemble_connection_system(const Field_surface& surface, int n, Laplacian_weights weights,
                                const Free_vertices& free, const std::vector<std::complex<double>>& values,
                                const std::vector<double>& extra_diagonal, Split_system& system, bool with_matrix)
{
  constexpr std::uint32_t invalid = Field_surface::invalid;
  const Eigen::Index size = 2 * static_cast<Eigen::Index>(free.count);
  std::vector<Eigen::Triplet<double>> triplets;
  if(with_matrix)
    triplets.reserve(10 * surface.number_of_edges() + 2 * free.count);
  system.rhs = Eigen::VectorXd::Zero(size);
  Eigen::VectorXd& b = system.rhs;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const std::uint32_t fi = free.id[i], fj = free.id[j];
    if(fi == invalid && fj == invalid)
      continue;
    const double w = edge_weight(surface, e, weights);
    const auto Q = edge_transport_matrix(surface, e, n);
    if(with_matrix)
      for(const std::uint32_t f : {fi, fj})
        if(f != invalid) {
          triplets.emplace_back(2 * f, 2 * f, w);
          triplets.emplace_back(2 * f + 1, 2 * f + 1, w);
        }
    if(fi != invalid && fj != invalid) {
      if(with_matrix)
        for(int r = 0; r < 2; ++r)
          for(int s = 0; s < 2; ++s) {
            // L_ji = −wQ (rows of j, columns of i); keep whichever block lies below the diagonal.
            if(fj > fi)
              triplets.emplace_back(2 * fj + r, 2 * fi + s, -w * Q[2 * r + s]);
            else
              triplets.emplace_back(2 * fi + s, 2 * fj + r, -w * Q[2 * r + s]);
          }
    } else if(fi != invalid) {
      const std::complex<double> x = values[j];
      for(int s = 0; s < 2; ++s)
        b[2 * fi + s] += w * (Q[s] * x.real() + Q[2 + s] * x.imag()); // + w Qᵀ x_j
    } else {
      const std::complex<double> x = values[i];
      for(int r = 0; r < 2; ++r)
        b[2 * fj + r] += w * (Q[2 * r] * x.real() + Q[2 * r + 1] * x.imag()); // + w Q x_i
    }
  }
  if(!with_matrix)
    return;
  if(!extra_diagonal.empty())
    for(std::uint32_t v = 0; v < free.id.size(); ++v) {
      const std::uint32_t f = free.id[v];
      if(f != invalid && extra_diagonal[v] != 0.) {
        triplets.emplace_back(2 * f, 2 * f, extra_diagonal[v]);
        triplets.emplace_back(2 * f + 1, 2 * f + 1, extra_diagonal[v]);
      }
    }
  system.lower = Sparse_matrix(size, size);
  system.lower.setFromTriplets(triplets.begin(), triplets.end());
}

void assemble_scalar_system(const Field_surface& surface, Laplacian_weights weights,
                            const std::vector<std::uint32_t>& edges, const std::vector<double>& offsets,
                            const Free_vertices& free, const std::vector<double>& values, Split_system& system)
{
  constexpr std::uint32_t invalid = Field_surface::invalid;
  std::vector<Eigen::Triplet<double>> triplets;
  system.rhs = Eigen::VectorXd::Zero(free.count);
  for(std::size_t k = 0; k < edges.size(); ++k) {
    const std::uint32_t e = edges[k];
    const auto [i, j] = surface.edge_vertices(e);
    if(free.id[i] == invalid && free.id[j] == invalid)
      continue;
    const double w = edge_weight(surface, e, weights);
    for(const std::uint32_t x : {i, j}) {
      const std::uint32_t fx = free.id[x];
      if(fx == invalid)
        continue;
      const std::uint32_t y = x == i ? j : i;
      triplets.emplace_back(fx, fx, w);
      if(!offsets.empty())
        system.rhs[fx] += w * (x == j ? offsets[k] : -offsets[k]);
      if(free.id[y] != invalid) {
        if(fx > free.id[y])
          triplets.emplace_back(fx, free.id[y], -w);
      } else
        system.rhs[fx] += w * values[y];
    }
  }
  system.lower = Sparse_matrix(free.count, free.count);
  system.lower.setFromTriplets(triplets.begin(), triplets.end());
}

bool solve_split_system(const Split_system& system, Cholesky_ordering ordering, Eigen::VectorXd& x)
{
  Linear_solver solver(system.lower, true, Cholesky_backend::SIMPLICIAL, ordering);
  Eigen::MatrixXd X;
  if(!solver.prepare() || !solver.solve(system.rhs, X, 0., 0, 0.))
    return false;
  x = X.col(0);
  return true;
}

} // namespace internal
} // namespace ReSy
