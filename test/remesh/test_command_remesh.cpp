// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// `resy remesh` as a user runs it (skipped when the tool is not built: RESY_BINARY).
#include <ReSy/Error_code.h>

#include "command_run.h"
#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

using ReSy_test::exit_code_of;
using ReSy_test::have_binary;
using ReSy_test::Run;
using ReSy_test::run;

// the closed-mesh identities read from the JSON: V − F = χ (quads) or 2V − F = 2χ (triangles),
// Σ(N' − valence) = N'χ (N' = 4 or 6), every cone of index k/N at a vertex of valence N' − k
void check_identities(const nlohmann::json& j, int n)
{
  const long chi = j["input"]["euler_characteristic"].get<long>();
  const long regular = n == 4 ? 4 : 6, degree = n == 4 ? 4 : 3;
  CHECK(j["topology_preserved"] == true);
  CHECK(j["output"]["euler_characteristic"].get<long>() == chi);
  CHECK(j["output"]["orientable"] == j["input"]["orientable"]);
  CHECK(j["output"]["classification"] == j["input"]["classification"]);
  CHECK(j["faces_by_degree"].size() == 1);
  CHECK(j["faces_by_degree"][std::to_string(degree)].get<long>() == j["expected_faces"].get<long>());
  const long V = j["output"]["vertices"].get<long>(), F = j["output"]["faces"].get<long>();
  CHECK(F == j["expected_faces"].get<long>());
  CHECK((n == 4 ? V - F : 2 * V - F) == (n == 4 ? chi : 2 * chi));
  long defect = 0;
  for(const auto& [valence, count] : j["vertex_valences"].items())
    defect += (regular - std::stol(valence)) * count.get<long>();
  CHECK(defect == regular * chi);
  for(const auto& c : j["cones"])
    CHECK(c["valence"].get<long>() == regular - c["index_numerator"].get<long>());
  CHECK(j["hausdorff_distance"].get<double>() < 0.5 * j["target_edge_length"].get<double>());
}

} // namespace

TEST_CASE("resy remesh: the built-in Klein bottle becomes a quad Klein bottle - JSON, OBJ with quads, picture",
          "[remesh][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string obj = ReSy_test::temporary_path(".obj"), png = ReSy_test::temporary_path(".png");
  const Run r = run(resy, "remesh --faces 300 --json -o " + obj + " --picture " + png + " --size 200");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for(const char* key : {"mesh", "n", "input", "output", "topology_preserved", "faces_by_degree", "expected_faces",
                         "irregular_vertices", "cones", "hausdorff_distance", "target_edge_length", "seamless",
                         "flipped_triangles", "output_file", "picture", "seconds"})
    CHECK(j.contains(key));
  CHECK(j["n"] == 4);
  CHECK(j["output"]["classification"] == "Klein bottle");
  CHECK(j["output"]["orientable"] == false);
  CHECK(j["output"]["seam_edges"].get<long>() > 0);
  check_identities(j, 4);
  // the file holds the quads as quads, and reads back as a Klein bottle
  std::ifstream in(obj);
  REQUIRE(in.good());
  std::string line;
  std::size_t quads = 0, others = 0;
  while(std::getline(in, line))
    if(line.rfind("f ", 0) == 0) {
      std::istringstream s(line.substr(2));
      std::string token;
      std::size_t count = 0;
      while(s >> token)
        ++count;
      (count == 4 ? quads : others) += 1;
    }
  CHECK(quads == j["expected_faces"].get<std::size_t>());
  CHECK(others == 0);
  const Run info = run(resy, "info " + obj + " --json");
  REQUIRE(info.exit_code == 0);
  const auto i = nlohmann::json::parse(info.out);
  CHECK(i["classification"] == "Klein bottle");
  CHECK(i["triangulated_polygons"] == quads);
  CHECK(std::ifstream(png).good());
  std::remove(obj.c_str());
  std::remove(png.c_str());
}

TEST_CASE("resy remesh: --param reads the map of resy param back exactly - N = 6 gives triangles",
          "[remesh][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const std::string mesh = ReSy_test::temporary_path(".off"), param = ReSy_test::temporary_path(".obj");
  REQUIRE(run(resy, "generate klein-figure8 -r 20 -o " + mesh).exit_code == 0);
  REQUIRE(run(resy, "param " + mesh + " -o " + param).exit_code == 0);
  const Run a = run(resy, "remesh " + mesh + " --json"), b = run(resy, "remesh --param " + param + " --json");
  INFO(a.err << b.err);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  CHECK(jb["source"] == param);
  for(const char* key : {"faces_by_degree", "expected_faces", "vertex_valences", "cones", "output"})
    CHECK(ja[key] == jb[key]);
  // a field file of resy field gives the same mesh as the field computed here
  const std::string field = ReSy_test::temporary_path(".field");
  REQUIRE(run(resy, "field " + mesh + " -N 4 -o " + field).exit_code == 0);
  const Run d = run(resy, "remesh " + mesh + " --field " + field + " --no-distance --json");
  REQUIRE(d.exit_code == 0);
  CHECK(nlohmann::json::parse(d.out)["faces_by_degree"] == ja["faces_by_degree"]);
  CHECK(run(resy, "remesh " + mesh + " --field " + field + " -N 6").exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  std::remove(field.c_str());
  const Run c = run(resy, "remesh --param " + param + " --no-distance --json");
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out)["hausdorff_distance"].is_null());
  // MESH beside --param is checked against the map's mesh
  CHECK(run(resy, "remesh " + mesh + " --param " + param + " --json").exit_code == 0);
  // triangles from a 6-map (flip-free on this shape at resolution 32)
  REQUIRE(run(resy, "generate klein-figure8 -r 32 -o " + mesh).exit_code == 0);
  CHECK(run(resy, "remesh " + mesh + " --param " + param).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  const Run t = run(resy, "remesh " + mesh + " -N 6 --json");
  INFO(t.err);
  REQUIRE(t.exit_code == 0);
  const auto jt = nlohmann::json::parse(t.out);
  CHECK(jt["n"] == 6);
  check_identities(jt, 6);
  std::remove(mesh.c_str());
  std::remove(param.c_str());
}

TEST_CASE("resy remesh: refusals and exit codes - nothing written", "[remesh][tool]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const int invalid = exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run(resy, "remesh --help").exit_code == 0);
  CHECK(run(resy, "remesh --no-such-flag").exit_code == 2);
  CHECK(run(resy, "remesh -N 3").exit_code == invalid);
  CHECK(run(resy, "remesh --faces 10 --scale 2").exit_code == invalid);
  CHECK(run(resy, "remesh -o out.stl").exit_code == exit_code_of(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  const std::string band = ReSy_test::temporary_path(".off"), out = ReSy_test::temporary_path(".obj");
  REQUIRE(run(resy, "generate mobius -r 8 -o " + band).exit_code == 0);
  const Run r = run(resy, "remesh " + band + " -o " + out);
  CHECK(r.exit_code == invalid);
  CHECK(r.err.find("boundary") != std::string::npos);
  CHECK(!std::ifstream(out).good());
  CHECK(run(resy, "remesh " + band + " -o " + band).exit_code == invalid);
  // a map with flipped triangles: refused with the count, nothing written
  const std::string mesh = ReSy_test::temporary_path(".off"), param = ReSy_test::temporary_path(".obj");
  REQUIRE(run(resy, "generate klein-bottle -r 20 -o " + mesh).exit_code == 0);
  REQUIRE(run(resy, "param " + mesh + " -o " + param).exit_code == 0);
  const Run f = run(resy, "remesh --param " + param + " -o " + out);
  if(f.exit_code == 0) {
    WARN("the klein-bottle map has no flipped triangle now: the refusal is not exercised");
  } else {
    CHECK(f.exit_code == invalid);
    CHECK(f.err.find("flipped") != std::string::npos);
    CHECK(!std::ifstream(out).good());
  }
  CHECK(run(resy, "remesh --param " + param + " -N 4").exit_code == invalid);
  CHECK(run(resy, "remesh --param /nonexistent/p.obj").exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
  std::remove(out.c_str());
  std::remove(band.c_str());
  std::remove(mesh.c_str());
  std::remove(param.c_str());
}
