// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// `resy field` as a user runs it (skipped when the tool is not built: RESY_BINARY).
#include <ReSy/Error_code.h>

#include "hand_made.h"
#include "command_run.h"
#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>

namespace {

using ReSy_test::exit_code_of;
using ReSy_test::have_binary;
using ReSy_test::Run;
using ReSy_test::run;

/// an OFF file of `soup` (written here: the field tests do not link the IO layer)
std::string write_off(const ReSy::Triangle_soup& soup)
{
  const std::string path = ReSy_test::temporary_path(".off");
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << soup.points.size() << ' ' << soup.triangles.size() << " 0\n";
  for(const auto& p : soup.points)
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& t : soup.triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return path;
}

std::string write_text(const std::string& suffix, const std::string& content)
{
  const std::string path = ReSy_test::temporary_path(suffix);
  std::ofstream(path) << content;
  return path;
}

} // namespace

TEST_CASE("resy field: the built-in Klein bottle, smoothest 4-field, as JSON", "[field][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string field = ReSy_test::temporary_path(".field"), glyphs = ReSy_test::temporary_path(".obj");
  const Run r = run(resy, "field -N 4 --json -o " + field + " --glyphs " + glyphs);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["n"] == 4);
  CHECK(j["method"] == "smooth");
  CHECK(j["euler_characteristic"] == 0);
  CHECK(j["index_sum"]["numerator"] == 0);
  CHECK(j["index_sum"]["fraction"] == "0/4");
  CHECK(j["converged"] == true);
  CHECK(j["eigenvalue"].get<double>() > 0.);
  CHECK(j["energy"].get<double>() == Approx(j["eigenvalue"].get<double>()).epsilon(1e-6));
  long sum = 0;
  for(const auto& s : j["singularities"]) {
    CHECK(s["position"].size() == 3);
    CHECK(s["index"].get<double>() == Approx(s["index_numerator"].get<int>() / 4.));
    sum += s["index_numerator"].get<long>();
  }
  CHECK(sum == 0);
  for(const char* key : {"seconds", "iterations", "max_rounding_residual", "seconds_ordering"})
    CHECK(j.contains(key));
  // The built-in Klein bottle has handedness flips on one seam: with CHOLMOD the complex form and the
  // seam's Schur complement are factorized, on some BLAS.
  CHECK(j["solver"] == "direct");
  if(j["factorization"].get<std::string>().rfind("CHOLMOD", 0) == 0)
    CHECK(j["factorization"].get<std::string>().find("seam Schur complement") != std::string::npos);
  CHECK_FALSE(j["blas"].get<std::string>().empty());
  CHECK(std::ifstream(field).good());
  CHECK(std::ifstream(glyphs).good());
  CHECK(j["coarse_levels"] == 0); // a random start: the built-in Klein bottle is below the default's 20000 vertices

  // --multilevel 1: the multilevel start; the same λ₁ and Poincaré–Hopf
  const Run m = run(resy, "field -N 4 --json --tolerance 1e-10 --multilevel 1");
  INFO(m.err);
  REQUIRE(m.exit_code == 0);
  const auto k = nlohmann::json::parse(m.out);
  CHECK(k["coarse_levels"].get<int>() >= 1);
  CHECK(k["seconds_coarse_start"].get<double>() >= 0.);
  CHECK(k["seconds_coarse_start"].get<double>() <= k["seconds_solve"].get<double>());
  CHECK(k["converged"] == true);
  CHECK(k["eigenvalue"].get<double>() == Approx(j["eigenvalue"].get<double>()).epsilon(1e-7));
  CHECK(k["index_sum"]["numerator"] == 0);
}

TEST_CASE("resy field: a designed field on a sphere and an aligned Moebius band", "[field][tool]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string sphere = ReSy_test::temporary_path(".off");
  // A consistently ordered octahedron is too coarse for rings; use the sphere generator.
  const Run g = run(resy, "generate sphere -o " + sphere + " --resolution 24");
  REQUIRE(g.exit_code == 0);
  const std::string constraints = write_text(".txt", "# one +1 element\nsymmetry 4\nsingular face 10 1 1 1 index 4\n");
  const Run r = run(resy, "field " + sphere + " --method design --constraints " + constraints + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "design");
  CHECK(j["index_sum"]["numerator"] == 8);
  CHECK(j["euler_characteristic"] == 2);

  const std::string band = write_off(ReSy_test::randomly_reversed(ReSy_test::grid_surface("mobius", 30, 6), 0.4, 2));
  const Run m = run(resy, "field " + band + " -N 3 --boundary aligned --json");
  INFO(m.err);
  REQUIRE(m.exit_code == 0);
  const auto k = nlohmann::json::parse(m.out);
  CHECK(k["index_sum"]["numerator"] == 0);
  CHECK(k["boundary_turning_sum"] == 0);
  CHECK(k["boundary_loops"] == 1);
}

TEST_CASE("resy field: bad input gives a clear message and the error's exit code", "[field][tool][robustness]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  Run r = run(resy, "field -N 0");
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(r.err.find("symmetry order") != std::string::npos);

  const std::string fin =
      write_text(".off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 1 0 4\n");
  r = run(resy, "field " + fin);
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE));
  CHECK(r.err.find("edge (0, 1)") != std::string::npos);
  CHECK(r.err.find("resy repair") != std::string::npos);

  const std::string garbage = write_text(".txt", "regular face 3 0.2 0.3 zz direction 1 0 0\n");
  r = run(resy, "field --method design --constraints " + garbage);
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_MALFORMED_FILE));
  CHECK(r.err.find("line 1") != std::string::npos);
  CHECK(r.err.find("'zz'") != std::string::npos);

  r = run(resy, "field --method design");
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  r = run(resy, "field --method sideways");
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  r = run(resy, "field --glyphs out.svg");
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
}
