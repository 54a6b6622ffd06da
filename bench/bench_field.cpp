// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Field layer benchmark: a torus grid of 50,000 triangles and a Klein bottle grid of 1,000,000
// triangles; times of surface build (frames, transports), smoothest and designed 4-fields
// (assembly, factorization, solve) and singularities; peak memory. Standalone: see the report
// for the compile line. Usage: bench_field [--small] (--small: only the 50k torus).
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include "bench_support.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <sys/resource.h>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_megabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.; // kilobytes on Linux
}

/// grid of nu x nv quads, two triangles each, identified by index: torus or figure-8 Klein bottle
ReSy::Triangle_soup grid(bool klein, int nu, int nv)
{
  const double pi = std::acos(-1.);
  ReSy::Triangle_soup soup;
  soup.points.resize(static_cast<std::size_t>(nu) * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, w = 2 * pi * j / nv;
      ReSy::Point_3d p;
      if(klein) {
        const double c = 3 + std::cos(u / 2) * std::sin(w) - std::sin(u / 2) * std::sin(2 * w);
        p = {c * std::cos(u), c * std::sin(u), std::sin(u / 2) * std::sin(w) + std::cos(u / 2) * std::sin(2 * w)};
      } else {
        const double r = 2 + 0.7 * std::cos(w);
        p = {r * std::cos(u), r * std::sin(u), 0.7 * std::sin(w)};
      }
      soup.points[static_cast<std::size_t>(i) * nv + j] = p;
    }
  auto id = [&](int i, int j) {
    if(j == nv)
      j = 0;
    if(i == nu) {
      i = 0;
      if(klein)
        j = (nv - j) % nv;
    }
    return static_cast<std::uint32_t>(i * nv + j);
  };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      soup.triangles.push_back({a, b, c});
      soup.triangles.push_back({a, c, d});
    }
  return soup;
}

void run(const char* name, bool klein, int nu, int nv)
{
  const ReSy::Triangle_soup soup = grid(klein, nu, nv);
  std::printf("%s: %zu vertices, %zu triangles\n", name, soup.points.size(), soup.triangles.size());
  auto t = Clock::now();
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  if(ReSy::make_field_surface(soup, surface, &detail) != ReSy::Error_code::OK) {
    std::printf("  make_field_surface failed: %s\n", detail.message.c_str());
    return;
  }
  std::printf("  surface (frames, transports, weights): %8.3f s\n", since(t));

  ReSy::Field_options options;
  options.n = 4;
  options.max_iterations = 5000; // let the eigensolver converge, to time it to the default tolerance
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  t = Clock::now();
  ReSy_bench::require_ok(ReSy::compute_smoothest_field(surface, options, field, report), "the smoothest field");
  std::printf("  smoothest 4-field:                     %8.3f s  (assembly %.3f, factorization %.3f, eigensolver %.3f; "
              "lambda %.6g, %d iterations, residual %.2g%s, cg %ld)\n",
              since(t), report.seconds_assembly, report.seconds_factorization, report.seconds_solve, report.eigenvalue,
              report.iterations, report.residual, report.converged ? "" : ", NOT converged", report.linear_iterations);
  ReSy::Singularity_report singularities;
  t = Clock::now();
  ReSy_bench::require_ok(ReSy::compute_singularities(field, singularities), "the singularities");
  std::printf("  singularities:                         %8.3f s  (%zu singular triangles, sum %ld = 4 chi, max "
              "residual %.2g)\n",
              since(t), singularities.singularities.size(), singularities.numerator_sum,
              singularities.max_rounding_residual);

  const auto F = static_cast<std::uint32_t>(soup.triangles.size());
  const std::vector<ReSy::Design_element> elements = {
      ReSy::Design_element::singular(ReSy::Surface_location::in_face(F / 7, {0.3, 0.3, 0.4}), 1),
      ReSy::Design_element::singular(ReSy::Surface_location::in_face((3 * F) / 7, {0.3, 0.3, 0.4}), -1),
      ReSy::Design_element::regular(ReSy::Surface_location::in_face((5 * F) / 7, {0.3, 0.3, 0.4}), {0., 0., 1.})};
  t = Clock::now();
  ReSy_bench::require_ok(ReSy::compute_designed_field(surface, elements, options, field, report), "the designed field");
  std::printf(
      "  designed 4-field:                      %8.3f s  (assembly %.3f, factorization %.3f, solve %.3f, cg %ld)\n",
      since(t), report.seconds_assembly, report.seconds_factorization, report.seconds_solve, report.linear_iterations);
  t = Clock::now();
  ReSy_bench::require_ok(ReSy::compute_singularities(field, singularities), "the singularities");
  std::printf("  singularities:                         %8.3f s  (%zu singular triangles, sum %ld)\n", since(t),
              singularities.singularities.size(), singularities.numerator_sum);
  std::printf("  peak memory so far:                    %8.0f MB\n", peak_megabytes());
}

} // namespace

int main(int argc, char** argv)
{
  const bool small = argc > 1 && std::strcmp(argv[1], "--small") == 0;
  run("torus grid", false, 250, 100); // 50,000 triangles
  if(!small)
    run("Klein bottle grid", true, 1000, 500); // 1,000,000 triangles
  return 0;
}
