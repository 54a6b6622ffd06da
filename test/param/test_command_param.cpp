// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// `resy param` as a user runs it (skipped when the tool is not built: RESY_BINARY).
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

} // namespace

TEST_CASE("resy param: the built-in Klein bottle gives an exactly seamless map - as JSON - OBJ and picture",
          "[param][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string obj = ReSy_test::temporary_path(".obj"), png = ReSy_test::temporary_path(".png");
  const Run r = run(resy, "param --faces 300 --json -o " + obj + " --picture " + png + " --size 200");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key : {"mesh",
                         "n",
                         "faces",
                         "cones",
                         "cut_edges",
                         "seam_edges",
                         "reflection_transitions",
                         "integer_variables",
                         "rounding_steps",
                         "rounding_retries",
                         "constraint_residual",
                         "seamless_error",
                         "max_translation_fraction",
                         "flipped_triangles",
                         "degenerate_triangles",
                         "uv_area",
                         "max_conformal_distortion",
                         "min_area_ratio",
                         "max_area_ratio",
                         "seconds_setup",
                         "seconds_solve",
                         "seconds_rounding",
                         "seconds"})
    CHECK(j.contains(key));
  CHECK(j["n"] == 4);
  CHECK(j["seamless"] == true);
  CHECK(j["seamless_error"] == 0.);
  CHECK(j["constraint_residual"] == 0);
  CHECK(j["reflection_transitions"] == j["seam_edges"]);
  CHECK(j["reflection_transitions"].get<long>() > 0);
  long sum = 0;
  for(const auto& c : j["cones"])
    sum += c["index_numerator"].get<long>();
  CHECK(sum == 4 * j["euler_characteristic"].get<long>());
  // one vt per corner
  std::ifstream in(obj);
  REQUIRE(in.good());
  std::string line;
  std::size_t vt = 0, f = 0;
  while(std::getline(in, line)) {
    vt += line.rfind("vt ", 0) == 0 ? 1 : 0;
    f += line.rfind("f ", 0) == 0 ? 1 : 0;
  }
  CHECK(f == j["faces"].get<std::size_t>());
  CHECK(vt == 3 * f);
  CHECK(std::ifstream(png).good());
  std::remove(obj.c_str());
  std::remove(png.c_str());
}

TEST_CASE("resy param: refusals and exit codes", "[param][tool]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  CHECK(run(resy, "param --help").exit_code == 0);
  CHECK(run(resy, "param --no-such-flag").exit_code == 2);
  CHECK(run(resy, "param -N 3").exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "param --method nonsense").exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  const std::string band = ReSy_test::temporary_path(".off");
  REQUIRE(run(resy, "generate mobius -r 8 -o " + band).exit_code == 0);
  const Run r = run(resy, "param " + band + " --json");
  CHECK(r.exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(r.err.find("boundary") != std::string::npos);
  // an output may not overwrite the input
  CHECK(run(resy, "param " + band + " -o " + band).exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  std::remove(band.c_str());
}
