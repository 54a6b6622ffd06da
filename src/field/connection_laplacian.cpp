// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/connection_laplacian.h>

#include <complex>

namespace ReSy {

double edge_weight(const Field_surface& surface, std::uint32_t e, Laplacian_weights weights)
{
  return weights == Laplacian_weights::UNIFORM ? 1. : surface.edge_cotan_weight(e);
}

std::array<double, 4> edge_transport_matrix(const Field_surface& surface, std::uint32_t e, int n)
{
  const std::complex<double> q = power_of_angle(surface.edge_transport_angle(e), n);
  const double a = q.real(), b = q.imag();
  if(surface.edge_flips(e))
    return {a, b, b, -a}; // R(q)·C
  return {a, -b, b, a};
}

std::complex<double> transport_along_edge(const Field_surface& surface, std::uint32_t e, int n, std::uint32_t from,
                                          std::complex<double> u)
{
  const std::complex<double> q = power_of_angle(surface.edge_transport_angle(e), n);
  const bool flip = surface.edge_flips(e);
  if(from == surface.edge_vertices(e)[0])
    return q * (flip ? std::conj(u) : u);
  // The inverse of z -> q z is z -> conj(q) z; the inverse of z -> q conj(z) is itself.
  return flip ? q * std::conj(u) : std::conj(q) * u;
}

void assemble_connection_laplacian(const Field_surface& surface, int n, Laplacian_weights weights,
                                   std::vector<Matrix_entry>& laplacian, std::vector<double>& mass)
{
  laplacian.clear();
  laplacian.reserve(16 * surface.number_of_edges());
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const double w = edge_weight(surface, e, weights);
    const auto Q = edge_transport_matrix(surface, e, n);
    for(std::uint32_t r = 0; r < 2; ++r) {
      laplacian.push_back({2 * i + r, 2 * i + r, w});
      laplacian.push_back({2 * j + r, 2 * j + r, w});
      for(std::uint32_t s = 0; s < 2; ++s) {
        laplacian.push_back({2 * j + r, 2 * i + s, -w * Q[2 * r + s]});
        laplacian.push_back({2 * i + s, 2 * j + r, -w * Q[2 * r + s]});
      }
    }
  }
  mass.assign(surface.number_of_vertices(), 0.);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v))
      mass[v] = surface.vertex_mass(v);
}

double connection_energy(const Reflection_field& field, Laplacian_weights weights)
{
  const Field_surface& surface = field.surface();
  double energy = 0.;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const std::complex<double> d =
        field.representative(j) - transport_along_edge(surface, e, field.symmetry(), i, field.representative(i));
    energy += edge_weight(surface, e, weights) * std::norm(d);
  }
  return energy;
}

double mass_norm_squared(const Reflection_field& field)
{
  const Field_surface& surface = field.surface();
  double m = 0.;
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v))
      m += surface.vertex_mass(v) * std::norm(field.representative(v));
  return m;
}

} // namespace ReSy
