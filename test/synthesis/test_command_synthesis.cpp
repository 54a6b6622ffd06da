// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// `resy texture`, `resy displace` and `resy stripes` as a user runs them (skipped when the tool is
// not built: RESY_BINARY).
#include <ReSy/Error_code.h>
#include <ReSy/render/Image.h>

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

/// a 4-map of the built-in Klein bottle written by resy param (at a small cell count)
std::string param_file(const std::string& resy, const std::string& n)
{
  const std::string path = ReSy_test::temporary_path(".obj");
  const Run r = run(resy, "param -N " + n + " --faces 300 -o " + path);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return path;
}

} // namespace

TEST_CASE("resy texture: a pattern through the map of resy param - as JSON - picture and textured OBJ",
          "[synthesis][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  CHECK(run(resy, "texture --help").exit_code == 0);
  const std::string param = param_file(resy, "4");
  const std::string png = ReSy_test::temporary_path(".png"), obj = ReSy_test::temporary_path(".obj");
  const Run r =
      run(resy, "texture --param " + param + " --pattern weave -o " + png + " --obj " + obj + " --size 200x150 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key : {"mesh",
                         "param",
                         "map_source",
                         "n",
                         "scale",
                         "vertices",
                         "faces",
                         "cut_edges",
                         "reflection_transitions",
                         "seam_edges",
                         "flipped_triangles",
                         "pattern",
                         "pseudo_scalar",
                         "tile",
                         "samples_per_edge",
                         "max_color_jump",
                         "max_height_jump",
                         "output",
                         "obj",
                         "mtl",
                         "texture",
                         "covered_fraction",
                         "seconds"})
    CHECK(j.contains(key));
  CHECK(j["map_source"] == "file");
  CHECK(j["max_color_jump"].get<double>() <= 1e-12);
  CHECK(j["reflection_transitions"] == j["seam_edges"]);
  CHECK(j["seam_edges"].get<int>() > 0);
  ReSy::Image image;
  REQUIRE(ReSy::read_png(png, image) == ReSy::Error_code::OK);
  CHECK(image.width == 200);
  CHECK(image.height == 150);
  const std::string stem = obj.substr(0, obj.size() - 4);
  CHECK(std::ifstream(stem + ".mtl").good());
  CHECK(std::ifstream(stem + "_texture.png").good());
  // without --param the map is computed, and the tool says so
  const Run computed = run(resy, "texture -N 6 --faces 300 --pattern hex -o " + png + " --size 64x64 --json");
  INFO(computed.err);
  REQUIRE(computed.exit_code == 0);
  CHECK(nlohmann::json::parse(computed.out)["map_source"] == "computed");
  CHECK(computed.err.find("computed") != std::string::npos);
  for(const std::string& f : {param, png, obj, stem + ".mtl", stem + "_texture.png"})
    std::remove(f.c_str());
}

TEST_CASE("resy texture: refusals - output over input - an asymmetric tile without symmetrizing - hex on a 4-map",
          "[synthesis][tool][robustness]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string param = param_file(resy, "4");
  const std::string png = ReSy_test::temporary_path(".png");
  CHECK(run(resy, "texture --param " + param + " -o " + param).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  CHECK(run(resy, "texture --param " + param + " --pattern hex -o " + png).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  // a tile with a gradient has no mirror symmetry
  ReSy::Image tile(8, 8);
  for(int y = 0; y < 8; ++y)
    for(int x = 0; x < 8; ++x)
      tile.set(x, y, {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(20 * y), 100, 255});
  const std::string tile_path = ReSy_test::temporary_path(".png");
  REQUIRE(ReSy::write_png(tile_path, tile) == ReSy::Error_code::OK);
  const Run strict =
      run(resy, "texture --param " + param + " --pattern image:" + tile_path + " --no-symmetrize -o " + png);
  CHECK(strict.exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(strict.err.find("p4m") != std::string::npos);
  CHECK_FALSE(std::ifstream(png).good());
  const Run averaged =
      run(resy, "texture --param " + param + " --pattern image:" + tile_path + " -o " + png + " --size 64x64 --json");
  INFO(averaged.err);
  REQUIRE(averaged.exit_code == 0);
  const auto j = nlohmann::json::parse(averaged.out);
  CHECK(j["tile"]["symmetrized"] == true);
  CHECK(j["tile"]["asymmetry"].get<int>() > 0);
  CHECK(j["max_color_jump"].get<double>() <= 1e-12);
  CHECK(run(resy, "texture --param " + param + " --pattern image:" + tile_path + " -o " + tile_path).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  for(const std::string& f : {param, png, tile_path})
    std::remove(f.c_str());
}

TEST_CASE("resy displace: a pseudo-scalar height on the Klein bottle - refusal of an ordinary one without band",
          "[synthesis][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  CHECK(run(resy, "displace --help").exit_code == 0);
  const std::string param = param_file(resy, "4");
  const std::string out = ReSy_test::temporary_path(".off"), png = ReSy_test::temporary_path(".png");
  const Run r = run(resy, "displace --param " + param + " --pattern pseudo --levels 1 -o " + out + " --picture " + png +
                              " --size 96x96 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key :
      {"input_vertices", "input_faces", "vertices", "faces", "pattern", "pseudo_scalar", "amplitude", "levels",
       "seam_band", "section", "max_corner_gap", "same_topology", "input_topology", "topology", "output", "seconds"})
    CHECK(j.contains(key));
  CHECK(j["same_topology"] == true);
  CHECK(j["max_corner_gap"].get<double>() <= 1e-12);
  CHECK(j["faces"].get<long>() == 4 * j["input_faces"].get<long>());
  CHECK(j["topology"]["euler_characteristic"] == j["input_topology"]["euler_characteristic"]);
  CHECK(j["topology"]["orientable"] == false);
  // the written mesh, read back by resy info, is still a Klein bottle
  const Run info = run(resy, "info " + out + " --json");
  REQUIRE(info.exit_code == 0);
  const auto i = nlohmann::json::parse(info.out);
  CHECK(i["euler_characteristic"] == 0);
  CHECK(i["orientable"] == false);
  CHECK(i["faces"] == j["faces"]);
  const Run refused = run(resy, "displace --param " + param + " --pattern checker --seam-band 0 -o " + out + ".obj");
  CHECK(refused.exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(refused.err.find("tear") != std::string::npos);
  CHECK_FALSE(std::ifstream(out + ".obj").good());
  const Run banded =
      run(resy, "displace --param " + param + " --pattern checker --seam-band 2 --levels 1 -o " + out + ".obj --json");
  INFO(banded.err);
  REQUIRE(banded.exit_code == 0);
  CHECK(nlohmann::json::parse(banded.out)["faded_vertices"].get<long>() > 0);
  for(const std::string& f : {param, out, png, out + ".obj"})
    std::remove(f.c_str());
}

TEST_CASE("resy stripes: stripes of the smoothest line field - as JSON - polylines - phases and picture",
          "[synthesis][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  CHECK(run(resy, "stripes --help").exit_code == 0);
  const std::string obj = ReSy_test::temporary_path(".obj"), phases = ReSy_test::temporary_path(".obj"),
                    png = ReSy_test::temporary_path(".png");
  const Run r = run(resy, "stripes -o " + obj + " --phases " + phases + " --picture " + png + " --size 96x96 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key :
      {"mesh", "field", "n", "vertices", "faces", "frequency", "eigenvalue", "iterations", "converged",
       "field_singularities", "half_index_singularities", "regular_faces", "branch_faces", "field_singular_faces",
       "stripe_lines", "output", "phases", "picture", "seconds"})
    CHECK(j.contains(key));
  CHECK(j["n"] == 2);
  CHECK(j["converged"] == true);
  CHECK(j["field_singular_faces"] == j["half_index_singularities"]);
  CHECK(j["regular_faces"].get<long>() + j["branch_faces"].get<long>() + j["field_singular_faces"].get<long>() ==
        j["faces"].get<long>());
  CHECK(std::ifstream(obj).good());
  CHECK(run(resy, "stripes -o " + obj + " --frequency 1000").exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  const std::string stem = phases.substr(0, phases.size() - 4);
  for(const std::string& f : {obj, phases, png, stem + ".mtl", stem + "_texture.png"})
    std::remove(f.c_str());
}
