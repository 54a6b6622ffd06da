// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The resy tool as a user runs it: exit codes, messages and JSON.
#include "test_data.h"
#include "tool_test_support.h"

#include <ReSy/Error_code.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using resy_tool_test::Run;
using resy_tool_test::run;
using resy_tool_test::write_file;

TEST_CASE("resy info: the built-in Klein bottle as JSON", "[tool][nonorientable]")
{
  const Run r = run("info --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["euler_characteristic"] == 0);
  CHECK(j["orientable"] == false);
  CHECK(j["boundary_loops"] == 0);
  CHECK(j["classification"] == "Klein bottle");
  for(const char* key : {"vertices", "faces", "edges", "components", "seam_edges", "nonmanifold_edges",
                         "nonmanifold_vertices", "degenerate_faces", "component_reports", "diagnosis"})
    CHECK(j.contains(key));
}

TEST_CASE("resy info --self-intersections: a closed non-orientable surface is never embedded", "[tool][nonorientable]")
{
  const Run r = run("info --json --self-intersections");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["embedded"] == false);
  CHECK(j["self_intersecting_pairs"].get<int>() > 0);
}

TEST_CASE("resy info: bad input gets a clear message and its own exit code, never a signal", "[tool]")
{
  struct Case
  {
    const char* name;
    std::string path;
    ReSy::Error_code expected;
  };
  const std::vector<Case> cases = {
      {"missing file", "/nonexistent/dir/mesh.off", ReSy::Error_code::ERROR_CANNOT_OPEN_FILE},
      {"unknown extension", write_file(".xyz", "hello"), ReSy::Error_code::ERROR_UNKNOWN_FORMAT},
      {"malformed", write_file(".off", "OFF\nthree 1 0\n"), ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"truncated", write_file(".off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"), ReSy::Error_code::ERROR_TRUNCATED_FILE},
      {"NaN coordinate", write_file(".off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
       ReSy::Error_code::ERROR_NON_FINITE_COORDINATE},
      {"index out of range", write_file(".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
       ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"empty mesh", write_file(".off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), ReSy::Error_code::ERROR_EMPTY_MESH},
      {"huge claimed count", write_file(".off", "OFF\n1000000000000 1 0\n"), ReSy::Error_code::ERROR_SIZE_LIMIT},
  };
  for(const auto& c : cases) {
    INFO(c.name);
    const Run r = run("info " + c.path);
    CHECK_FALSE(r.signaled);
    CHECK(r.exit_code == ReSy::exit_code(c.expected));
    CHECK(r.err.find(ReSy::get_error_name(c.expected)) != std::string::npos);
    CHECK(r.err.find(c.path) != std::string::npos);
  }
  CHECK(run("info --no-such-flag").exit_code == 2);
  CHECK(run("no-such-command").exit_code == 2);
}

TEST_CASE("resy orient: a misoriented torus comes back with no seam, a Klein bottle with a short one",
          "[tool][nonorientable]")
{
  const std::string torus = ReSy_test::temporary_path(".off"), oriented = ReSy_test::temporary_path(".off");
  REQUIRE(run("generate torus -o " + torus).exit_code == 0);
  // Reverse every other face of the generated torus as stored.
  {
    std::ifstream in(torus);
    std::string header;
    std::size_t v = 0, f = 0, e = 0;
    in >> header >> v >> f >> e;
    std::vector<std::string> vertices(v);
    std::getline(in, header);
    for(auto& line : vertices)
      std::getline(in, line);
    std::ofstream out(torus + ".flipped.off");
    out << "OFF\n" << v << " " << f << " 0\n";
    for(const auto& line : vertices)
      out << line << "\n";
    for(std::size_t i = 0; i < f; ++i) {
      std::size_t n = 0, a = 0, b = 0, c = 0;
      in >> n >> a >> b >> c;
      out << "3 " << a << " " << (i % 2 ? c : b) << " " << (i % 2 ? b : c) << "\n";
    }
  }
  Run r = run("info --json " + torus + ".flipped.off");
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["seam_edges"].get<int>() > 0);
  r = run("orient --json " + torus + ".flipped.off -o " + oriented);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["seam_edges_after"] == 0);
  CHECK(j["orientable"] == true);
  r = run("info --json " + oriented);
  CHECK(nlohmann::json::parse(r.out)["seam_edges"] == 0);
  CHECK(nlohmann::json::parse(r.out)["classification"] == "torus");

  r = run("orient --json -o " + oriented); // the built-in Klein bottle
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["seam_edges_after"].get<int>() > 0);
  CHECK(j["seam_edges_after"].get<int>() <= j["seam_edges_before"].get<int>());
  CHECK(j["classification"] == "Klein bottle");
  CHECK(run("orient").exit_code == 2); // -o is required
}

TEST_CASE("resy generate: every shape's measured topology matches the textbook value", "[tool]")
{
  for(const char* shape :
      {"sphere", "mobius", "klein-figure8", "klein-bottle", "boy", "cross-cap", "roman", "cross-handle", "genus"})
  {
    INFO(shape);
    const std::string out = ReSy_test::temporary_path(".ply");
    const Run r = run(std::string("generate ") + shape + " --resolution 12 --json -o " + out);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["euler_characteristic"] == j["expected_euler_characteristic"]);
    CHECK(j["orientable"] == j["expected_orientable"]);
    const Run again = run("info --json " + out);
    REQUIRE(again.exit_code == 0);
    CHECK(nlohmann::json::parse(again.out)["euler_characteristic"] == j["expected_euler_characteristic"]);
  }
  CHECK(run("generate no-such-shape -o x.off").exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run("generate sphere --resolution 2 -o x.off").exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
}

TEST_CASE("resy repair: the non-manifold Klein bottle becomes a manifold, the unwelded one a Klein bottle",
          "[tool][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(kleine, "vcglib_kleine_nonmanifold.ply");
  RESY_REQUIRE_EXTERNAL_MESH(unwelded, "mesh_handler_klein_bottle_unwelded.obj");
  const std::string out = ReSy_test::temporary_path(".ply");
  Run r = run("info --json " + kleine);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["nonmanifold_edges"] == 8);
  CHECK(j["orientable"].is_null());
  CHECK(j["diagnosis"].get<std::string>().find("resy repair") != std::string::npos);
  r = run("repair --json " + kleine + " -o " + out);
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["before"]["nonmanifold_edges"] == 8);
  CHECK(j["after"]["nonmanifold_edges"] == 0);
  CHECK(j["after"]["nonmanifold_vertices"] == 0);
  r = run("info --json " + out);
  CHECK(nlohmann::json::parse(r.out)["nonmanifold_edges"] == 0);

  r = run("repair --json " + unwelded + " --weld-tolerance 1e-6 -o " + out);
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["before"]["classification"] == "disk");
  CHECK(j["after"]["classification"] == "Klein bottle");
  CHECK(j["topology_changed"] == true);
  CHECK(run("repair --json " + unwelded + " --weld-tolerance -1 -o " + out).exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run("repair " + unwelded).exit_code == 2); // -o is required
}

TEST_CASE("resy demo: the main job writes index.html, report.json and pictures on the built-in Klein bottle",
          "[tool][nonorientable]")
{
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run r = run("demo --json --size 200x200 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stages"]["topology"]["classification"] == "Klein bottle");
  CHECK(j["failed_stages"].empty());
  // Poincare-Hopf on a closed surface: the numerators sum to N chi = 0, and the demo says so.
  CHECK(j["stages"]["smoothest_field"]["index_sum_numerator"] == 0);
  CHECK(j["poincare_hopf_holds"] == true);
  for(const char* file : {"index.html", "report.json", "surface.png", "field.png", "oriented.off", "field_smooth.txt"})
  {
    INFO(file);
    CHECK(std::ifstream(dir + "/" + file).good());
  }
  std::ifstream html(dir + "/index.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  CHECK(page.find("<img src=\"field.png\"") != std::string::npos);
  CHECK(page.find("Klein bottle") != std::string::npos);
  CHECK(run("demo /nonexistent.off --out " + dir).exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
}

TEST_CASE("resy field --method curvature: a torus of revolution has no umbilics, so no singularities", "[tool]")
{
  const std::string torus = ReSy_test::temporary_path(".off"), field = ReSy_test::temporary_path(".txt");
  REQUIRE(run("generate torus --resolution 24 -o " + torus).exit_code == 0);
  const Run r = run("field --json --method curvature -N 4 " + torus + " -o " + field);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["singularities"].empty());
  CHECK(j["index_sum_numerator"] == 0);
  // Odd N has no curvature alignment: a clear refusal.
  CHECK(run("field --method curvature -N 3 " + torus + " -o " + field).exit_code != 0);
}

TEST_CASE("resy field --method normalized: directions everywhere where the smoothest field is localized",
          "[tool][nonorientable]")
{
  // the generated Klein bottle's smoothest 4-field nearly vanishes on 1/8 of the vertices
  const std::string klein = ReSy_test::temporary_path(".off"), field = ReSy_test::temporary_path(".txt");
  REQUIRE(run("generate klein-bottle --resolution 16 -o " + klein).exit_code == 0);
  const Run smooth = run("field --json " + klein);
  REQUIRE(smooth.exit_code == 0);
  const auto s = nlohmann::json::parse(smooth.out);
  CHECK(s["near_zero_fraction"].get<double>() > 0.05);
  CHECK(s["normalization_iterations"] == 0);
  CHECK(s["eigenvector_near_zero_fraction"].is_null());
  const Run normalized = run("field --json --method normalized " + klein + " -o " + field);
  REQUIRE(normalized.exit_code == 0);
  const auto j = nlohmann::json::parse(normalized.out);
  CHECK(j["method"] == "normalized");
  CHECK(j["near_zero_fraction"] == 0.);
  CHECK(j["eigenvector_near_zero_fraction"] == s["near_zero_fraction"]);
  CHECK(j["eigenvector_energy"].get<double>() == Approx(s["energy"].get<double>()).epsilon(1e-9));
  CHECK(j["energy"].get<double>() >= j["eigenvalue"].get<double>());
  CHECK(j["normalization_iterations"] == 3);
  CHECK(j["seconds_normalization"].get<double>() >= 0.);
  CHECK(j["index_sum_numerator"] == 4 * j["euler_characteristic"].get<int>());
  CHECK(std::ifstream(field).good());
  const Run more = run("field --json --method normalized --normalization-iterations 7 " + klein);
  REQUIRE(more.exit_code == 0);
  CHECK(nlohmann::json::parse(more.out)["normalization_iterations"] == 7);
  const int invalid = ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("field --method normalized --normalization-iterations 0 " + klein).exit_code == invalid);
  CHECK(run("field --method normalized --normalization-iterations 1001 " + klein).exit_code == invalid);
  CHECK(run("field --normalization-iterations 3 " + klein).exit_code == invalid); // only with --method normalized
}

TEST_CASE("resy demo: a localized smoothest field is replaced by the normalized one, and the report says so",
          "[tool][nonorientable]")
{
  const std::string klein = ReSy_test::temporary_path(".off"), dir = ReSy_test::temporary_path("_demo");
  REQUIRE(run("generate klein-bottle --resolution 16 -o " + klein).exit_code == 0);
  const Run r = run("demo " + klein + " --json --size 32x32 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stages"]["smoothest_field"]["near_zero_fraction"].get<double>() >
        j["field_used"]["localized_threshold"].get<double>());
  CHECK(j["field_used"]["localized_threshold"] == 0.05);
  CHECK(j["field_used"]["method"] == "normalized");
  CHECK(j["field_used"]["stage"] == "normalized_field");
  CHECK(j["stages"]["normalized_field"]["exit_code"] == 0);
  CHECK(j["stages"]["normalized_field"]["near_zero_fraction"] == 0.);
  CHECK(j["poincare_hopf_holds"] == true);
  CHECK(j["summary"].get<std::string>().find("normalized") != std::string::npos);
  // the later stages read field_smooth.txt: it is the normalized field now, the eigenvector is kept beside it
  const std::string normalized = resy_tool_test::slurp(dir + "/field_smooth.txt");
  const std::string eigenvector = resy_tool_test::slurp(dir + "/field_eigenvector.txt");
  CHECK(!eigenvector.empty());
  CHECK(normalized != eigenvector);
  const std::string page = resy_tool_test::slurp(dir + "/index.html");
  CHECK(page.find("id=\"normalized-field\"") != std::string::npos);
  CHECK(page.find("Evenly spaced streamlines of the normalized 4-ReSy field") != std::string::npos);

  // the built-in Klein bottle's smoothest field lives everywhere: it is used as it is
  const std::string builtin = ReSy_test::temporary_path("_demo");
  const Run b = run("demo --json --size 32x32 --out " + builtin);
  REQUIRE(b.exit_code == 0);
  const auto k = nlohmann::json::parse(b.out);
  CHECK(k["field_used"]["method"] == "smooth");
  CHECK(!k["stages"].contains("normalized_field"));
  CHECK(!std::ifstream(builtin + "/field_eigenvector.txt").good());
}
