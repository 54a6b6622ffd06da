// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/connection_laplacian.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Soup_connectivity.h>

#include "field_test_support.h"

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <complex>
#include <map>

using field_test::pi;

namespace {

using Complex = std::complex<double>;

/// the real 2V×2V operator of the library as a dense matrix, and M^{-1/2} (per unknown)
void dense_real_operator(const ReSy::Field_surface& surface, int n, Eigen::MatrixXd& L,
                         Eigen::VectorXd& inverse_sqrt_mass)
{
  std::vector<ReSy::Matrix_entry> entries;
  std::vector<double> mass;
  ReSy::assemble_connection_laplacian(surface, n, ReSy::Laplacian_weights::COTAN, entries, mass);
  const auto size = static_cast<Eigen::Index>(2 * surface.number_of_vertices());
  L = Eigen::MatrixXd::Zero(size, size);
  for(const auto& e : entries)
    L(e.row, e.column) += e.value;
  inverse_sqrt_mass.resize(size);
  for(Eigen::Index r = 0; r < size; ++r)
    inverse_sqrt_mass[r] = 1. / std::sqrt(mass[r / 2]);
}

Eigen::VectorXd real_spectrum(const ReSy::Field_surface& surface, int n)
{
  Eigen::MatrixXd L;
  Eigen::VectorXd s;
  dense_real_operator(surface, n, L, s);
  const Eigen::MatrixXd A = s.asDiagonal() * L * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues();
}

/// An independent N-RoSy Laplacian on the orientation double cover: one complex unknown per cover
/// vertex, frames from its own fan walk (acos angles, its own reference edge), rotations only.
struct Cover_operator
{
  Eigen::MatrixXcd L;
  Eigen::VectorXd mass;
  std::vector<std::map<std::uint32_t, double>> angle; // angle[c][neighbour cover vertex]
};

double clamped_cot(const ReSy::Point_3d& apex, const ReSy::Point_3d& a, const ReSy::Point_3d& b)
{
  const Eigen::Vector3d o(apex[0], apex[1], apex[2]);
  const Eigen::Vector3d u = Eigen::Vector3d(a[0], a[1], a[2]) - o, w = Eigen::Vector3d(b[0], b[1], b[2]) - o;
  const double c = u.dot(w), s = u.cross(w).norm();
  const double limit = ReSy::Field_surface::max_cotangent;
  return s > 0 ? std::clamp(c / s, -limit, limit) : (c > 0 ? limit : -limit);
}

Cover_operator cover_operator(const ReSy::Triangle_soup& soup, int n)
{
  const ReSy::Soup_connectivity base(soup);
  const ReSy::Cover_connectivity cover(base);
  const std::size_t CV = cover.number_of_vertices();
  auto position = [&](std::uint32_t c) { return soup.points[cover.base_vertex(c)]; };
  auto corner_angle = [&](std::uint32_t h) { // angle at the head of h between the reversed h and next(h)
    const auto p = position(cover.target(h)), a = position(cover.source(h)),
               b = position(cover.target(ReSy::Cover_connectivity::next(h)));
    const Eigen::Vector3d o(p[0], p[1], p[2]);
    const Eigen::Vector3d u = (Eigen::Vector3d(a[0], a[1], a[2]) - o).normalized(),
                          w = (Eigen::Vector3d(b[0], b[1], b[2]) - o).normalized();
    return std::acos(std::clamp(u.dot(w), -1., 1.));
  };
  // Incoming halfedges per cover vertex.
  std::vector<std::vector<std::uint32_t>> incoming(CV);
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h)
    incoming[cover.target(h)].push_back(h);
  Cover_operator op;
  op.angle.resize(CV);
  op.mass = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(CV));
  for(std::uint32_t c = 0; c < CV; ++c) {
    // Walk to the clockwise end, then counter-clockwise: h -> prev(opposite(h)).
    std::uint32_t start = incoming[c][0];
    for(std::size_t s = 0; s < incoming[c].size(); ++s) {
      const std::uint32_t o = cover.opposite(ReSy::Cover_connectivity::next(start));
      if(o == ReSy::Cover_connectivity::invalid)
        break;
      start = o;
    }
    std::vector<std::uint32_t> fan;
    for(std::uint32_t h = start;;) {
      fan.push_back(h);
      const std::uint32_t o = cover.opposite(h);
      if(o == ReSy::Cover_connectivity::invalid)
        break;
      h = ReSy::Cover_connectivity::prev(o);
      if(h == start)
        break;
    }
    REQUIRE(fan.size() == incoming[c].size());
    const bool boundary = cover.opposite(fan.back()) == ReSy::Cover_connectivity::invalid;
    double total = 0.;
    for(std::uint32_t h : fan)
      total += corner_angle(h);
    const double ratio = (boundary ? pi : 2 * pi) / total;
    double phi = 0.;
    // The reference edge is the last fan edge, not the first (a different gauge from the library).
    for(auto it = fan.rbegin(); it != fan.rend(); ++it)
      phi -= ratio * corner_angle(*it);
    for(std::uint32_t h : fan) {
      op.angle[c][cover.target(ReSy::Cover_connectivity::next(h))] = phi;
      phi += ratio * corner_angle(h);
      op.angle[c][cover.source(h)] = phi;
      const auto p0 = position(cover.source(h)), p1 = position(c),
                 p2 = position(cover.target(ReSy::Cover_connectivity::next(h)));
      const Eigen::Vector3d a(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]),
          b(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
      op.mass[c] += a.cross(b).norm() / 6.;
    }
  }
  // Edge weights from the faces of each cover edge, summed per unordered pair.
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> weight;
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
    const std::uint32_t a = cover.source(h), b = cover.target(h);
    const std::uint32_t apex = cover.target(ReSy::Cover_connectivity::next(h));
    weight[std::minmax(a, b)] += 0.5 * clamped_cot(position(apex), position(a), position(b));
  }
  op.L = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(CV), static_cast<Eigen::Index>(CV));
  for(const auto& [pair, w_raw] : weight) {
    const double w = std::clamp(w_raw, ReSy::Field_surface::min_edge_weight, ReSy::Field_surface::max_edge_weight);
    const auto [a, b] = pair;
    // r maps a's frame to b's: the edge a->b goes to minus the edge b->a.
    const Complex r = -std::polar(1., op.angle[b].at(a)) / std::polar(1., op.angle[a].at(b));
    const Complex q = std::pow(r, n);
    op.L(a, a) += w;
    op.L(b, b) += w;
    op.L(b, a) -= w * q;
    op.L(a, b) -= w * std::conj(q);
  }
  return op;
}

Eigen::VectorXd cover_spectrum(const Cover_operator& op, Eigen::MatrixXcd* vectors = nullptr)
{
  const Eigen::VectorXd s = op.mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXcd A = s.asDiagonal() * op.L * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> solver(A);
  if(vectors)
    *vectors = s.asDiagonal() * solver.eigenvectors();
  return solver.eigenvalues();
}

} // namespace

TEST_CASE("assemble_connection_laplacian: same spectrum as the Hermitian Laplacian of the double cover",
          "[field][nonorientable]")
{
  const std::vector<std::pair<std::string, ReSy::Triangle_soup>> cases = {
      {"klein grid", ReSy_test::grid_surface("klein", 14, 10)},
      {"boy", field_test::shape("boy", 12)},
      {"rp2 6-vertex", ReSy_test::projective_plane_6()},
      {"moebius grid", ReSy_test::grid_surface("mobius", 16, 6)},
      {"sphere", field_test::octahedral_sphere(2)}};
  for(const auto& [name, clean] : cases)
    for(int n : {1, 2, 4, 6}) {
      INFO(name << ", N = " << n);
      const auto soup = ReSy_test::randomly_reversed(clean, 0.4, 31);
      const auto surface = field_test::surface_of(soup);
      const Eigen::VectorXd real = real_spectrum(*surface, n);
      const Cover_operator op = cover_operator(soup, n);
      const Eigen::VectorXd complex_spectrum = cover_spectrum(op);
      REQUIRE(real.size() == complex_spectrum.size());
      const double scale = real.maxCoeff();
      for(Eigen::Index k = 0; k < std::min<Eigen::Index>(12, real.size()); ++k)
        CHECK(std::abs(real[k] - complex_spectrum[k]) <= 1e-8 * std::abs(real[k]) + 1e-12 * scale);
    }
}

TEST_CASE("assemble_connection_laplacian: J-symmetrized cover eigenvectors are eigenvectors of the real operator",
          "[field][nonorientable]")
{
  for(const auto& clean : {ReSy_test::grid_surface("klein", 12, 8), field_test::shape("boy", 10)})
    for(int n : {1, 3, 4}) {
      const auto soup = ReSy_test::randomly_reversed(clean, 0.5, 8);
      const auto surface = field_test::surface_of(soup);
      const ReSy::Soup_connectivity base(soup);
      const ReSy::Cover_connectivity cover(base);
      const Cover_operator op = cover_operator(soup, n);
      Eigen::MatrixXcd vectors;
      const Eigen::VectorXd lambda = cover_spectrum(op, &vectors);
      const Eigen::VectorXcd v = vectors.col(0);
      // (Jv)(c) = exp(iNγ_c) conj(v(τc)), where the frame of τc is the mirror of the frame of c:
      // φ_τc(τa) = γ_c − φ_c(a) for every neighbour a.
      const auto CV = static_cast<Eigen::Index>(cover.number_of_vertices());
      Eigen::VectorXcd Jv(CV);
      for(std::uint32_t c = 0; c < CV; ++c) {
        const std::uint32_t tc = cover.deck_vertex(c);
        double gamma = 0.;
        bool first = true;
        for(const auto& [a, phi] : op.angle[c]) {
          const double g = op.angle[tc].at(cover.deck_vertex(a)) + phi;
          if(first)
            gamma = g;
          else
            CHECK(std::abs(std::remainder(g - gamma, 2 * pi)) < 1e-9);
          first = false;
        }
        Jv[c] = std::polar(1., n * gamma) * std::conj(v[tc]);
      }
      Eigen::VectorXcd w = v + Jv;
      if(w.norm() < 1e-6 * v.norm())
        w = Complex(0., 1.) * (v - Jv);
      // Still an eigenvector of the cover operator, for the same λ.
      const Eigen::VectorXcd r = op.L * w - lambda[0] * op.mass.asDiagonal() * w;
      CHECK(r.norm() <= 1e-8 * (lambda[0] * (op.mass.asDiagonal() * w).norm() + 1e-12));
      // Read on the library's lifts, rotated into the library's frames, it is an eigenvector of the
      // real O(2) operator.
      Eigen::VectorXd x(2 * static_cast<Eigen::Index>(surface->number_of_vertices()));
      for(std::uint32_t vb = 0; vb < surface->number_of_vertices(); ++vb) {
        const std::uint32_t c = surface->vertex_lift(vb);
        // Frame offset through any corner: the library angle of an edge minus the test's.
        const std::uint32_t corner = *surface->fan_begin(vb);
        const std::uint32_t f = corner / 3, k = corner % 3;
        const std::uint32_t next_base = soup.triangles[f][(k + 1) % 3];
        std::uint32_t neighbour = ReSy::Cover_connectivity::invalid;
        for(const auto& entry : op.angle[c])
          if(cover.base_vertex(entry.first) == next_base)
            neighbour = entry.first;
        REQUIRE(neighbour != ReSy::Cover_connectivity::invalid);
        const double offset = surface->edge_angle_next(corner) - op.angle[c].at(neighbour);
        const Complex value = std::polar(1., n * offset) * w[c];
        x[2 * vb] = value.real();
        x[2 * vb + 1] = value.imag();
      }
      Eigen::MatrixXd L;
      Eigen::VectorXd s;
      dense_real_operator(*surface, n, L, s);
      const Eigen::VectorXd Mx = s.cwiseAbs2().cwiseInverse().asDiagonal() * x;
      const Eigen::VectorXd rr = L * x - lambda[0] * Mx;
      CHECK(rr.norm() <= 1e-8 * lambda[0] * Mx.norm());
    }
}

TEST_CASE("assemble_connection_laplacian: the spectrum does not depend on the stored vertex orders",
          "[field][nonorientable]")
{
  for(const auto& clean :
      {ReSy_test::grid_surface("klein", 12, 8), field_test::shape("cross-cap", 10), field_test::octahedral_sphere(2)})
  {
    const Eigen::VectorXd reference = real_spectrum(*field_test::surface_of(clean), 4);
    for(std::uint32_t seed : {1u, 2u}) {
      const Eigen::VectorXd flipped =
          real_spectrum(*field_test::surface_of(ReSy_test::randomly_reversed(clean, 0.4, seed)), 4);
      for(Eigen::Index k = 0; k < reference.size(); ++k)
        CHECK(flipped[k] == Approx(reference[k]).epsilon(1e-10).margin(1e-10 * reference.maxCoeff()));
    }
  }
}

TEST_CASE("compute_smoothest_field: the eigenvalue is the smallest dense eigenvalue", "[field][nonorientable]")
{
  const std::vector<std::pair<std::string, ReSy::Triangle_soup>> cases = {
      {"klein grid", ReSy_test::grid_surface("klein", 16, 10)},
      {"boy", field_test::shape("boy", 14)},
      {"sphere (degenerate lambda)", field_test::octahedral_sphere(3)},
      {"torus grid (degenerate lambda)", ReSy_test::grid_surface("torus", 16, 10)},
      {"klein-bottle", field_test::shape("klein-bottle", 14)}};
  std::string summary;
  for(const auto& [name, clean] : cases)
    for(int n : {1, 4})
      for(const auto solver : {ReSy::Linear_solver_kind::DIRECT, ReSy::Linear_solver_kind::ITERATIVE}) {
        INFO(name << ", N = " << n << (solver == ReSy::Linear_solver_kind::DIRECT ? ", direct" : ", iterative"));
        const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(clean, 0.4, 4));
        const double dense = real_spectrum(*surface, n)[0];
        ReSy::Field_options options;
        options.n = n;
        options.solver = solver;
        ReSy::Reflection_field field;
        ReSy::Field_report report;
        REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
        CHECK(report.converged);
        CHECK(report.residual < options.tolerance);
        CHECK(report.eigenvalue == Approx(dense).epsilon(1e-8));
        // The field realizes its eigenvalue as a Rayleigh quotient, and has unit mean power.
        CHECK(report.energy == Approx(dense).epsilon(1e-7));
        double total_mass = 0.;
        for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
          total_mass += surface->vertex_mass(v);
        CHECK(ReSy::mass_norm_squared(field) == Approx(total_mass).epsilon(1e-9));
        summary += name + ", N = " + std::to_string(n) + (report.direct_solver ? " direct: " : " iterative: ") +
                   std::to_string(report.iterations) + " iterations; ";
      }
  WARN(summary);
}

TEST_CASE("compute_smoothest_field: each component gets its own eigenvector", "[field]")
{
  ReSy::Triangle_soup a = field_test::octahedral_sphere(2), b = ReSy_test::grid_surface("klein", 10, 8);
  ReSy::Triangle_soup both = a;
  const auto offset = static_cast<std::uint32_t>(a.points.size());
  for(auto p : b.points) {
    p[0] += 10.;
    both.points.push_back(p);
  }
  for(auto t : b.triangles)
    both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const auto surface = field_test::surface_of(both);
  REQUIRE(surface->number_of_components() == 2);
  ReSy::Field_options options;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  CHECK(report.component_eigenvalues[0] == Approx(real_spectrum(*field_test::surface_of(a), 4)[0]).epsilon(1e-8));
  CHECK(report.component_eigenvalues[1] == Approx(real_spectrum(*field_test::surface_of(b), 4)[0]).epsilon(1e-8));
  double min_modulus[2] = {1e300, 1e300};
  for(std::uint32_t v = 0; v < both.points.size(); ++v)
    min_modulus[v >= offset] = std::min(min_modulus[v >= offset], std::abs(field.representative(v)));
  CHECK(min_modulus[0] > 0.); // neither component is left at zero
  CHECK(min_modulus[1] > 0.);
}

TEST_CASE("compute_smoothest_field: invalid options are refused", "[field][robustness]")
{
  const auto surface = field_test::surface_of(ReSy_test::octahedron());
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  ReSy::Field_options options;
  options.n = 0;
  CHECK(ReSy::compute_smoothest_field(surface, options, field, report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("N must be") != std::string::npos);
  options.n = -3;
  CHECK(ReSy::compute_designed_field(surface, {}, options, field, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options = ReSy::Field_options();
  options.tolerance = 0.;
  CHECK(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options = ReSy::Field_options();
  options.block_size = 0;
  CHECK(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
