// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/separatrices.h>

#include "topology_test_support.h"

#include <algorithm>

using namespace topology_test;

namespace {

/// on the flat unit square, the field whose representative in the global xy frame is `u(z)`
ReSy::Reflection_field planar_field(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                    const std::function<std::complex<double>(std::complex<double>)>& u)
{
  ReSy::Reflection_field field(surface, n);
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
    if(!surface->is_used_vertex(v))
      continue;
    const auto& p = surface->soup().points[v];
    const std::complex<double> value = u({p[0], p[1]});
    const double a = std::arg(value) / n;
    const double psi = surface->vertex_angle_of_direction(v, {std::cos(a), std::sin(a), 0.});
    field.set_representative(v, std::polar(std::abs(value), n * psi));
  }
  return field;
}

std::vector<double> sorted_xy_angles(const std::vector<ReSy::Radial_direction>& radial)
{
  std::vector<double> a;
  for(const auto& r : radial)
    a.push_back(std::fmod(std::atan2(r.direction[1], r.direction[0]) + 2 * pi, 2 * pi));
  std::sort(a.begin(), a.end());
  return a;
}

} // namespace

TEST_CASE("radial_directions: N - k directions at a planar zero of index k/N")
{
  // u = e^{iα} w gives index +1/N, u = e^{iα} w̄ gives −1/N; on the circle w = e^{iφ} the member
  // at φ is radial iff α + kφ − Nφ ≡ 0 (mod π), i.e. φ = (α + πm)/(N − k), with the real part
  // cos(α + kφ − Nφ) positive (outgoing), or negative for odd N (incoming).
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 16, 16));
  const std::complex<double> z0(0.53, 0.47);
  const double alpha = 0.3;
  for(int n : {1, 2, 3, 4, 6})
    for(int k : {+1, -1}) {
      const auto field = planar_field(surface, n, [&](std::complex<double> z) {
        const std::complex<double> w = z - z0;
        return std::polar(1., alpha) * (k > 0 ? w : std::conj(w));
      });
      const auto report = singularities_of(field);
      const ReSy::Singularity* zero = nullptr;
      for(const auto& s : report.singularities)
        if(distance(s.position, {z0.real(), z0.imag(), 0.}) < 1e-9)
          zero = &s;
      INFO("N = " << n << ", k = " << k);
      REQUIRE(zero != nullptr);
      CHECK(zero->index_numerator == k);
      const auto radial = ReSy::radial_directions(field, zero->face, zero->barycentric);
      const auto angles = sorted_xy_angles(radial);
      std::vector<double> expected;
      for(int m = 0; m < 4 * (n + 1); ++m) {
        const double d = n - k; // N − k for u ∝ w (k = 1) or N + 1 for w̄ (k = −1)
        if(d == 0)
          break;
        const double phi = std::fmod(alpha / d + pi * m / d, 2 * pi);
        const double re = std::cos(alpha + k * phi - n * phi);
        if(re > 0. || n % 2 == 1)
          expected.push_back(phi);
      }
      std::sort(expected.begin(), expected.end());
      expected.erase(
          std::unique(expected.begin(), expected.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
          expected.end());
      REQUIRE(angles.size() == expected.size());
      for(std::size_t i = 0; i < angles.size(); ++i)
        CHECK(std::abs(std::remainder(angles[i] - expected[i], 2 * pi)) < 1e-7);
      if(n % 2 == 0)
        CHECK(static_cast<int>(angles.size()) == n - k);
    }
}

TEST_CASE("trace_separatrices: planar separatrices are straight rays from the zero")
{
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 20, 20));
  const std::complex<double> z0(0.512, 0.487);
  for(int k : {+1, -1}) {
    const auto field = planar_field(surface, 4, [&](std::complex<double> z) {
      const std::complex<double> w = z - z0;
      return k > 0 ? w : std::conj(w);
    });
    const auto report = singularities_of(field);
    std::vector<ReSy::Separatrix> separatrices;
    REQUIRE(ReSy::trace_separatrices(field, report, ReSy::Streamline_options(), separatrices) == ReSy::Error_code::OK);
    std::size_t at_zero = 0;
    for(const auto& x : separatrices) {
      if(distance(x.line.points.front(), {z0.real(), z0.imag(), 0.}) > 1e-9)
        continue; // the corner triangles of the square are singular too
      ++at_zero;
      INFO("k = " << k << " stop " << ReSy::streamline_stop_name(x.line.stop_forward));
      CHECK(x.index_numerator == k);
      CHECK(x.line.stop_forward == ReSy::Streamline_stop::BOUNDARY);
      double worst = 0.;
      for(const auto& p : x.line.points) {
        const double cx = p[0] - z0.real(), cy = p[1] - z0.imag();
        worst = std::max(worst, std::abs(cx * x.radial.direction[1] - cy * x.radial.direction[0]));
        CHECK(cx * x.radial.direction[0] + cy * x.radial.direction[1] >= -1e-12);
      }
      CHECK(worst < 1e-9);
    }
    CHECK(at_zero == static_cast<std::size_t>(4 - k));
  }
}

TEST_CASE("trace_separatrices: at least N - k separatrices at each singularity of a smoothest field")
{
  for(const std::string name : {"sphere", "klein-bottle", "boy"}) {
    const auto surface = surface_of(shape(name, 24));
    for(int n : {4, 6}) {
      const auto field = smoothest(surface, n);
      const auto report = singularities_of(field);
      std::vector<ReSy::Separatrix> separatrices;
      REQUIRE(ReSy::trace_separatrices(field, report, ReSy::Streamline_options(), separatrices) ==
              ReSy::Error_code::OK);
      std::vector<int> count(report.singularities.size(), 0);
      for(const auto& x : separatrices) {
        ++count[x.singularity];
        CHECK(distance(x.line.points.front(), report.singularities[x.singularity].position) < 1e-12);
        CHECK(x.line.points.size() >= 2);
      }
      std::size_t simple = 0, as_expected = 0;
      std::string odd;
      for(std::size_t i = 0; i < count.size(); ++i) {
        const int k = report.singularities[i].index_numerator;
        if(std::abs(k) != 1)
          continue;
        ++simple;
        as_expected += count[i] == n - k;
        // arg U − Nφ turns by 2π(k − N) around the zero, so it meets 0 (mod 2π) at least N − k times.
        CHECK(count[i] >= n - k);
        if(count[i] != n - k)
          odd += " (k " + std::to_string(k) + ": " + std::to_string(count[i]) + ")";
      }
      INFO(name << " N = " << n << ": " << report.singularities.size() << " singularities, " << simple << " simple, "
                << as_expected << " with N - k separatrices;" << odd);
      CHECK(simple >= report.singularities.size() * 8 / 10);
      // Where |α| ≈ |β| in U ≈ αw + βw̄ extra radial directions appear (boy: 15 of 18 exact for N = 4).
      CHECK(as_expected >= simple * 8 / 10);
    }
  }
}
