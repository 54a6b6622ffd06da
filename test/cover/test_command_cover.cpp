// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// `resy cover` as a user runs it (skipped when the tool is not built: RESY_BINARY).
#include <ReSy/Error_code.h>

#include "command_run.h"
#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

using ReSy_test::exit_code_of;
using ReSy_test::have_binary;
using ReSy_test::Run;
using ReSy_test::run;
using ReSy_test::slurp;

// a small mesh written by `resy generate`
std::string generated(const std::string& resy, const std::string& shape, int resolution)
{
  const std::string path = ReSy_test::temporary_path(".obj");
  const Run r = run(resy, "generate " + shape + " --resolution " + std::to_string(resolution) + " -o " + path);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return path;
}

} // namespace

TEST_CASE("resy cover: JSON keys, Riemann-Hurwitz, OBJ with a group per layer, picture", "[cover][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string mesh = generated(resy, "klein-figure8", 12);
  const std::string obj = ReSy_test::temporary_path(".obj"), png = ReSy_test::temporary_path(".png");
  const Run r =
      run(resy, "cover " + mesh + " -N 4 --layout pairwise --json -o " + obj + " --picture " + png + " --size 160");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key :
      {"n", "base", "cover", "riemann_hurwitz", "cut_paths", "tubes", "sealed_openings", "docking_stations",
       "self_intersecting_pairs", "seconds", "groups", "matches_cover", "layout_topology"})
    CHECK(j.contains(key));
  for(const char* key :
      {"euler_characteristic", "components", "orientable", "classification", "vertices", "faces", "edges"})
  {
    CHECK(j["base"].contains(key));
    CHECK(j["cover"].contains(key));
  }
  CHECK(j["n"] == 4);
  CHECK(j["base"]["euler_characteristic"] == 0);
  CHECK(j["riemann_hurwitz"]["holds"] == true);
  CHECK(j["riemann_hurwitz"]["predicted"] == j["cover"]["euler_characteristic"]);
  CHECK(j["riemann_hurwitz"]["predicted"].get<long>() == -j["riemann_hurwitz"]["branching"].get<long>());
  CHECK(j["matches_cover"] == true);
  CHECK(j["docking_stations"] == 0);
  CHECK(j["layout_topology"]["euler_characteristic"] == j["cover"]["euler_characteristic"]);
  for(const auto& p : j["cut_paths"])
    CHECK(p["longest_cycle"].get<int>() <= 2);
  const std::string text = slurp(obj);
  CHECK(text.find("g sheet_0\n") != std::string::npos);
  CHECK(text.find("g sheet_3\n") != std::string::npos);
  CHECK(text.find("mtllib ") != std::string::npos);
  CHECK(std::ifstream(obj.substr(0, obj.size() - 4) + ".mtl").good());
  CHECK(std::ifstream(png).good());
}

TEST_CASE("resy cover: the three layouts are the same surface", "[cover][tool]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string mesh = generated(resy, "torus", 10);
  for(const char* n : {"2", "3"}) {
    nlohmann::json reference;
    for(const char* layout : {"coincident", "docking", "pairwise"}) {
      INFO("N = " << n << ", " << layout);
      const Run r = run(resy, "cover " + mesh + " -N " + n + " --layout " + layout +
                                  " --offset 0.01 --no-self-intersections --json");
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      const auto j = nlohmann::json::parse(r.out);
      CHECK(j["matches_cover"] == true);
      CHECK(j["self_intersecting_pairs"].is_null());
      for(const char* key : {"euler_characteristic", "components", "orientable"})
        CHECK(j["layout_topology"][key] == j["cover"][key]);
      if(reference.is_null())
        reference = j["cover"];
      CHECK(j["cover"]["euler_characteristic"] == reference["euler_characteristic"]);
      CHECK(j["cover"]["vertices"] == reference["vertices"]);
    }
  }
}

TEST_CASE("resy cover: refusals and help", "[cover][tool]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string mesh = generated(resy, "torus", 6);
  CHECK(run(resy, "cover --help").exit_code == 0);
  CHECK(run(resy, "cover " + mesh + " -o " + mesh).exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "cover " + mesh + " --layout stacked").exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "cover " + mesh + " -o out.stl").exit_code == exit_code_of(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  CHECK(run(resy, "cover " + mesh + " --picture out.jpg").exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  CHECK(run(resy, "cover " + mesh + " -N 0").exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "cover " + mesh + " --bogus").exit_code == 2);
  CHECK(run(resy, "cover /nonexistent.obj").exit_code == exit_code_of(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
}
