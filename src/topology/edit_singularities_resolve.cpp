// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The re-solve of a disk region of the singularity edits: lifted harmonic angles with prescribed
// index jumps, or the Dirichlet extension of the representatives.
#include "topology/edit_singularities_internal.h"

#include "field/connection_system.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>

namespace ReSy {
namespace internal {
namespace edit {

/*
 * The Dirichlet problem of the connection Laplacian: the free values minimize
 * Σ_e w_e |u_j − T_e(u_i)|² with the others fixed, i.e. L_FF x_F = −L_FC x_C in the real O(2)
 * form (math.md §1.3), which needs no orientation of the region.
 */
Error_code solve_dirichlet(const Field_surface& surface, int n, Laplacian_weights weights,
                           const std::vector<std::uint8_t>& is_free, std::vector<std::complex<double>>& values)
{
  const Free_vertices free = number_free_vertices(is_free);
  if(free.count == 0)
    return Error_code::OK;
  Split_system system;
  assemble_connection_system(surface, n, weights, free, values, {}, system);
  Eigen::VectorXd x;
  if(!solve_split_system(system, Cholesky_ordering::SCALAR, x))
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  for(std::uint32_t v = 0; v < free.id.size(); ++v)
    if(free.id[v] != invalid)
      values[v] = {x[2 * free.id[v]], x[2 * free.id[v] + 1]};
  return Error_code::OK;
}

namespace {

/*
 * Re-solves the field on the interior of a disk region R so that its triangles get the index
 * numerators `wanted` (0 everywhere for a cancellation), keeping every other value.
 *
 * A linear (Dirichlet) re-solve of the representatives would keep the zeros of a field that is
 * already nearly harmonic, such as a smoothest field, so the directions are solved as lifted
 * angles instead (the angle form of math.md §1.1/§2.1). R is a disk, so its vertex frames can be
 * given signs σ_v that make every edge orientation-preserving (σ flips across `edge_flips`); with
 * b_v = σ_v·arg(u_v), the field layer's Δ of edge e = (i, j) is σ_j·(b_j − b_i − c_e) mod 2π, c_e =
 * σ_j·N·κ_e. Writing b_j − b_i − c_e = 2π p_e + d_e with |d_e| < π, the numerator of a triangle is
 * (N K_f − Σ ε c_e)/2π − Σ ε p_e (ε the boundary orientation of the triangle in R), so the index
 * changes only through the integer jumps p_e. The jumps are changed along a spanning tree of the
 * dual graph of R (edges with a free end), which moves every unit of index to where it is wanted
 * (Stokes: the total is kept); then the angles b minimize Σ w_e (b_j − b_i − c_e − 2π p_e)² with
 * the values outside the interior fixed — a lifted harmonic angle field, without zeros as long as
 * every |d_e| stays below π. The moduli are the harmonic interpolation of the fixed ones; with an
 * `exact_face` the moduli at its corners are set so that its interpolant vanishes at `exact_b`.
 */
class Region_resolver
{
public:
  Region_resolver(const Reflection_field& field, const Singularity_report& singularities, const Region_request& request,
                  std::vector<std::uint8_t>& free)
    : m_field(field)
    , m_surface(field.surface())
    , m_singularities(singularities)
    , m_request(request)
    , m_free(free)
  {}

  /// false with `why` set when the region cannot be re-solved
  bool signs(std::string& why);
  void current_jumps();
  bool move_index(std::string& why);
  /// the lifted harmonic angles and moduli; `why` set (and OK) when the region has no interior
  Error_code harmonic_values(std::vector<std::complex<double>>& values, std::string& why);
  bool place_exact_zero(std::vector<std::complex<double>>& values, std::string& why) const;

private:
  int epsilon(std::uint32_t f, std::uint32_t k) const;
  bool move_along_tree(std::uint32_t root, std::unordered_map<std::uint32_t, char>& visited, std::string& why);

  const Reflection_field& m_field;
  const Field_surface& m_surface;
  const Singularity_report& m_singularities;
  const Region_request& m_request;
  std::vector<std::uint8_t>& m_free;
  std::vector<std::uint32_t> m_edges;                                       // edges of R
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> m_incident; // vertex -> edges of R
  std::vector<int> m_sigma;
  std::vector<double> m_b;                                // lifted angles
  std::unordered_map<std::uint32_t, double> m_connection; // c_e
  std::unordered_map<std::uint32_t, long> m_jump;         // p_e
  std::unordered_map<std::uint32_t, long> m_excess;       // current minus wanted numerator
};

bool Region_resolver::signs(std::string& why)
{
  const auto& triangles = m_surface.soup().triangles;
  m_free = interior_vertices(m_surface, m_request.in);
  // Edges of R and the signs σ by breadth-first search over them.
  std::unordered_map<std::uint32_t, int> seen;
  for(std::uint32_t f : m_request.region_faces)
    for(std::uint32_t k = 0; k < 3; ++k)
      if(seen.emplace(m_surface.edge_of_side(3 * f + k), 0).second)
        m_edges.push_back(m_surface.edge_of_side(3 * f + k));
  for(std::uint32_t e : m_edges)
    for(int end = 0; end < 2; ++end)
      m_incident[m_surface.edge_vertices(e)[end]].push_back(e);
  m_sigma.assign(m_surface.number_of_vertices(), 0);
  const std::uint32_t root = triangles[m_request.region_faces.front()][0];
  m_sigma[root] = 1;
  std::vector<std::uint32_t> stack{root};
  while(!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for(std::uint32_t e : m_incident[v]) {
      const auto& ends = m_surface.edge_vertices(e);
      const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
      const int s = m_surface.edge_flips(e) ? -m_sigma[v] : m_sigma[v];
      if(m_sigma[w] == 0) {
        m_sigma[w] = s;
        stack.push_back(w);
      } else if(m_sigma[w] != s) {
        why = "the frames of the region cannot be made consistent (not a disk?)";
        return false;
      }
    }
  }
  return true;
}

void Region_resolver::current_jumps()
{
  const int n = m_field.symmetry();
  m_b.assign(m_surface.number_of_vertices(), 0.);
  for(const auto& [v, list] : m_incident)
    m_b[v] = m_sigma[v] * std::arg(m_field.representative(v));
  for(std::uint32_t e : m_edges) {
    const auto [i, j] = m_surface.edge_vertices(e);
    const double c = m_sigma[j] * n * m_surface.edge_transport_angle(e);
    m_connection[e] = c;
    const double x = m_b[j] - m_b[i] - c;
    m_jump[e] = std::lround((x - wrap_angle(x)) / two_pi);
  }
}

// ε_fe: +1 if triangle f, oriented as R (τ_f), runs edge e from its smaller to its larger end.
// τ_f follows from σ: σ_v = τ_f · corner_orientation(v in f) for every corner.
int Region_resolver::epsilon(std::uint32_t f, std::uint32_t k) const
{
  const auto& triangles = m_surface.soup().triangles;
  const int tau = m_sigma[triangles[f][0]] * m_surface.corner_orientation(3 * f);
  const std::uint32_t e = m_surface.edge_of_side(3 * f + k);
  const bool forward = triangles[f][k] == m_surface.edge_vertices(e)[0];
  return tau * (forward ? 1 : -1);
}

/// one tree of the dual spanning forest through edges with a free end, from `root`: leaves pass
/// their excess to their parents
bool Region_resolver::move_along_tree(std::uint32_t root, std::unordered_map<std::uint32_t, char>& visited,
                                      std::string& why)
{
  std::unordered_map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> parent; // face -> (parent, own side)
  std::vector<std::uint32_t> order{root};
  visited[root] = 1;
  for(std::size_t q = 0; q < order.size(); ++q) {
    const std::uint32_t f = order[q];
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t e = m_surface.edge_of_side(3 * f + k);
      const auto& ends = m_surface.edge_vertices(e);
      if(!m_free[ends[0]] && !m_free[ends[1]])
        continue; // its jump is fixed by the kept values
      for(auto it = m_surface.fan_begin(ends[0]); it != m_surface.fan_end(ends[0]); ++it) {
        const std::uint32_t g = Field_surface::corner_face(*it);
        if(g == f || !m_request.in[g] || visited.count(g))
          continue;
        for(std::uint32_t m = 0; m < 3; ++m)
          if(m_surface.edge_of_side(3 * g + m) == e) {
            visited[g] = 1;
            parent[g] = {f, 3 * g + m};
            order.push_back(g);
          }
      }
    }
  }
  for(std::size_t q = order.size() - 1; q > 0; --q) {
    const std::uint32_t f = order[q];
    const auto [up, side] = parent[f];
    // With only the parent edge left, Σ_e ε δp_e = excess_f gives δp = ε·excess (ε = ±1);
    // the parent runs that edge the other way and inherits the excess.
    m_jump[m_surface.edge_of_side(side)] += epsilon(f, side % 3) * m_excess[f];
    m_excess[up] += m_excess[f];
    m_excess[f] = 0;
  }
  if(m_excess[root] != 0) {
    why = "part of the region is cut off by kept values and holds index";
    return false;
  }
  return true;
}

bool Region_resolver::move_index(std::string& why)
{
  long total = 0;
  for(std::uint32_t f : m_request.region_faces) {
    const auto it = m_request.wanted.find(f);
    const long x = m_singularities.face_numerators[f] - (it == m_request.wanted.end() ? 0 : it->second);
    m_excess[f] = x;
    total += x;
  }
  if(total != 0) {
    why = "the wanted indices do not sum to those of the region";
    return false;
  }
  std::unordered_map<std::uint32_t, char> visited;
  for(std::uint32_t root : m_request.region_faces)
    if(!visited.count(root) && !move_along_tree(root, visited, why))
      return false;
  return true;
}

Error_code Region_resolver::harmonic_values(std::vector<std::complex<double>>& values, std::string& why)
{
  // Lifted harmonic angles and harmonic moduli on the free vertices.
  const std::uint32_t V = static_cast<std::uint32_t>(m_surface.number_of_vertices());
  Free_vertices free;
  free.id.assign(V, invalid);
  for(const auto& [v, list] : m_incident)
    if(m_free[v])
      free.id[v] = free.count++;
  if(free.count == 0) {
    why = "the region has no interior vertex";
    return Error_code::OK;
  }
  std::vector<double> offsets(m_edges.size()), moduli(V, 0.);
  for(std::size_t k = 0; k < m_edges.size(); ++k)
    offsets[k] = m_connection[m_edges[k]] + two_pi * static_cast<double>(m_jump[m_edges[k]]); // b_j − b_i ≈ g
  for(const auto& [v, list] : m_incident)
    moduli[v] = std::abs(m_field.representative(v));
  Split_system angle_system, modulus_system;
  assemble_scalar_system(m_surface, m_request.weights, m_edges, offsets, free, m_b, angle_system);
  assemble_scalar_system(m_surface, m_request.weights, m_edges, {}, free, moduli, modulus_system);
  Eigen::VectorXd angle, modulus;
  if(!solve_split_system(angle_system, Cholesky_ordering::SCALAR, angle) ||
     !solve_split_system(modulus_system, Cholesky_ordering::SCALAR, modulus))
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  values = m_field.representatives();
  for(std::uint32_t v = 0; v < V; ++v)
    if(free.id[v] != invalid)
      values[v] = std::polar(std::max(modulus[free.id[v]], 1e-300), m_sigma[v] * angle[free.id[v]]);
  return Error_code::OK;
}

bool Region_resolver::place_exact_zero(std::vector<std::complex<double>>& values, std::string& why) const
{
  // Moduli λ_k/b_k at the corners, Σ λ_k e^{iα_k} = 0 (α_k the face-frame angles): the
  // interpolant then vanishes at exact_b.
  const std::uint32_t face = m_request.exact_face;
  const auto& t = m_surface.soup().triangles[face];
  const int n = m_field.symmetry();
  std::complex<double> unit_in_face[3];
  for(int k = 0; k < 3; ++k) {
    const std::uint32_t c = 3 * face + static_cast<std::uint32_t>(k);
    const std::complex<double> u = values[t[k]] / std::abs(values[t[k]]);
    unit_in_face[k] =
        power_of_angle(m_surface.vertex_to_face_angle(c), n) * (m_surface.corner_orientation(c) > 0 ? u : std::conj(u));
  }
  // λ ∝ the cofactors of [cos α; sin α; 1].
  double lambda[3];
  for(int k = 0; k < 3; ++k) {
    const std::complex<double>& p = unit_in_face[(k + 1) % 3];
    const std::complex<double>& q = unit_in_face[(k + 2) % 3];
    lambda[k] = p.real() * q.imag() - p.imag() * q.real();
  }
  const double sum = lambda[0] + lambda[1] + lambda[2];
  if(!(std::abs(sum) > 0.)) {
    why = "the target triangle does not wind";
    return false;
  }
  double mean = 0.;
  for(int k = 0; k < 3; ++k) {
    lambda[k] /= sum;
    if(!(lambda[k] > 0.)) {
      why = "the directions at the target triangle do not surround a zero";
      return false;
    }
    mean += std::abs(values[t[k]]) / 3.;
  }
  double scale = 0.;
  for(int k = 0; k < 3; ++k)
    scale += lambda[k] / m_request.exact_b[k] / 3.;
  for(int k = 0; k < 3; ++k)
    values[t[k]] *= (mean / scale) * (lambda[k] / m_request.exact_b[k]) / std::abs(values[t[k]]);
  return true;
}

} // namespace

Error_code resolve_region(const Reflection_field& field, const Singularity_report& singularities,
                          const Region_request& request, std::vector<std::uint8_t>& free, Reflection_field& out,
                          std::string& why)
{
  Region_resolver resolver(field, singularities, request, free);
  if(!resolver.signs(why))
    return Error_code::OK;
  resolver.current_jumps();
  if(!resolver.move_index(why))
    return Error_code::OK;
  std::vector<std::complex<double>> values;
  if(const Error_code code = resolver.harmonic_values(values, why); code != Error_code::OK || values.empty())
    return code;
  if(request.exact_face != invalid && !resolver.place_exact_zero(values, why))
    return Error_code::OK;
  out = Reflection_field(field.surface_pointer(), field.symmetry(), std::move(values));
  return Error_code::OK;
}

} // namespace edit
} // namespace internal
} // namespace ReSy
