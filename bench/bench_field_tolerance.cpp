// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Which eigensolver tolerance the smoothest field needs (issue 19): on every generated shape (two
// resolutions, stored as generated and with a third of the triangles reversed) and the shared
// meshes, the singular triangles, index numerators and directions at tolerances 1e-3 … 1e-9
// against a reference at 1e-11. Usage: bench_field_tolerance [mesh files...]
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include "bench_support.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

struct Result
{
  std::map<std::uint32_t, long> singular; // face -> numerator
  std::vector<std::complex<double>> u;
  int iterations = 0;
  double seconds = 0.;
};

Result solve(const std::shared_ptr<const ReSy::Field_surface>& surface, double tolerance)
{
  ReSy::Field_options options;
  options.tolerance = tolerance;
  options.max_iterations = 20000;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  const auto t = std::chrono::steady_clock::now();
  ReSy_bench::require_ok(ReSy::compute_smoothest_field(surface, options, field, report), "the smoothest field");
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  r.iterations = report.iterations;
  ReSy::Singularity_report s;
  ReSy_bench::require_ok(ReSy::compute_singularities(field, s), "the singularities");
  for(const auto& x : s.singularities)
    r.singular[x.face] = x.index_numerator;
  r.u = field.representatives();
  return r;
}

/// the largest direction difference (radians, per component) after the best global phase (or sign)
double direction_difference(const ReSy::Field_surface& surface, const Result& a, const Result& b, int n)
{
  double worst = 0.;
  for(std::uint32_t c = 0; c < surface.number_of_components(); ++c) {
    std::complex<double> alpha = 0.;
    double real = 0.;
    for(std::uint32_t v = 0; v < a.u.size(); ++v)
      if(surface.is_used_vertex(v) && surface.vertex_component(v) == c) {
        alpha += surface.vertex_mass(v) * std::conj(b.u[v]) * a.u[v];
        real += surface.vertex_mass(v) * (b.u[v].real() * a.u[v].real() + b.u[v].imag() * a.u[v].imag());
      }
    // Orientable components have the phase symmetry u -> e^{iθ}u, the others only the sign.
    bool flips = false;
    for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
      flips |= surface.edge_flips(e) && surface.vertex_component(surface.edge_vertices(e)[0]) == c;
    const std::complex<double> phase =
        flips ? std::complex<double>(real >= 0. ? 1. : -1., 0.) : alpha / std::abs(alpha);
    double max_modulus = 0.;
    for(std::uint32_t v = 0; v < a.u.size(); ++v)
      if(surface.is_used_vertex(v) && surface.vertex_component(v) == c)
        max_modulus = std::max(max_modulus, std::abs(a.u[v]));
    for(std::uint32_t v = 0; v < a.u.size(); ++v)
      if(surface.is_used_vertex(v) && surface.vertex_component(v) == c && std::abs(a.u[v]) > 1e-3 * max_modulus)
        worst = std::max(worst, std::abs(std::arg(a.u[v] / (phase * b.u[v]))) / n);
  }
  return worst;
}

ReSy::Triangle_soup reversed(ReSy::Triangle_soup soup, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(1. / 3);
  for(auto& t : soup.triangles)
    if(coin(rng))
      std::swap(t[1], t[2]);
  return soup;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::pair<std::string, ReSy::Triangle_soup>> cases;
  for(const char* name :
      {"boy", "boy-bryant-kusner", "cross-cap", "cross-handle", "cylinder", "disk", "genus", "klein-bottle",
       "klein-figure8", "mobius", "mobius-knot", "roman", "sphere", "torus", "torus-knot"})
    for(int resolution : {16, 40}) {
      ReSy::Triangle_soup soup;
      ReSy::Shape_info info;
      ReSy::Shape_options options;
      options.resolution = resolution;
      if(ReSy::generate_shape(name, soup, info, options) != ReSy::Error_code::OK)
        continue;
      cases.emplace_back(std::string(name) + "/" + std::to_string(resolution), soup);
      cases.emplace_back(std::string(name) + "/" + std::to_string(resolution) + "/reversed", reversed(soup, 7));
    }
  for(int a = 1; a < argc; ++a) {
    ReSy::Triangle_soup soup;
    ReSy::Read_report report;
    if(ReSy::read_triangle_soup(argv[a], soup, report) == ReSy::Error_code::OK)
      cases.emplace_back(argv[a], soup);
  }
  const std::vector<double> tolerances{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  std::printf("%-44s %6s", "case", "faces");
  for(double t : tolerances)
    std::printf("  %-18.0e", t);
  std::printf("\n%-44s %6s", "", "");
  for(std::size_t k = 0; k < tolerances.size(); ++k)
    std::printf("  %-18s", "same it  dir");
  std::printf("\n");
  std::map<double, int> differing;
  for(const auto& [name, soup] : cases) {
    std::shared_ptr<const ReSy::Field_surface> surface;
    if(ReSy::make_field_surface(soup, surface) != ReSy::Error_code::OK)
      continue;
    const Result reference = solve(surface, 1e-11);
    std::printf("%-44s %6zu", name.c_str(), soup.triangles.size());
    for(double t : tolerances) {
      const Result r = solve(surface, t);
      const bool same = r.singular == reference.singular;
      differing[t] += !same;
      std::printf("  %-4s %3d %9.1e", same ? "yes" : "NO", r.iterations,
                  direction_difference(*surface, r, reference, 4));
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("cases with other singular triangles than at 1e-11:");
  for(const auto& [t, count] : differing)
    std::printf(" %.0e: %d", t, count);
  std::printf("\n");
  return 0;
}
