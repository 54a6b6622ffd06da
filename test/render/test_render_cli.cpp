// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy render / export / hatch as a user runs them (needs RESY_BINARY, set by ctest).
#include <ReSy/Error_code.h>
#include <ReSy/render/Image.h>

#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace {

struct Run
{
  int exit_code = -1;
  std::string out, err;
};

/// runs `resy ARGUMENTS`; false (and a warning) when the binary is not known
bool run(const std::string& arguments, Run& r)
{
  const char* binary = std::getenv("RESY_BINARY");
  if(binary == nullptr) {
    WARN("skipped: RESY_BINARY is not set (run through ctest)");
    return false;
  }
  const std::string out = ReSy_test::temporary_path(".out"), err = ReSy_test::temporary_path(".err");
  const int status =
      std::system((std::string(binary) + " " + arguments + " >" + out + " 2>" + err + " </dev/null").c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return true;
}

/// the `v` lines and, per group, the index lists of the `l` records of an OBJ file
struct Obj_polylines
{
  std::vector<std::string> vertices;
  std::map<std::string, std::vector<std::vector<std::size_t>>> lines;
};

Obj_polylines read_obj_polylines(const std::string& path)
{
  Obj_polylines obj;
  std::ifstream in(path);
  std::string group;
  for(std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string record;
    words >> record;
    if(record == "v")
      obj.vertices.push_back(line);
    else if(record == "g")
      words >> group;
    else if(record == "l") {
      std::vector<std::size_t> indices;
      for(std::size_t i; words >> i;)
        indices.push_back(i);
      obj.lines[group].push_back(indices);
    }
  }
  return obj;
}

} // namespace

TEST_CASE("resy render: a picture of the requested size, JSON, and clear errors", "[render][tool]")
{
  const std::string png = ReSy_test::temporary_path(".png");
  Run r;
  if(!run("render -o " + png + " --size 120x90 --seams --json", r))
    return;
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["width"] == 120);
  CHECK(j["height"] == 90);
  CHECK(j["seam_edges"].get<int>() > 0); // the built-in Klein bottle
  ReSy::Image image;
  REQUIRE(ReSy::read_png(png, image) == ReSy::Error_code::OK);
  CHECK(image.width == 120);
  CHECK(image.height == 90);

  const int invalid = ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  for(const char* size : {"0x10", "20000x10", "10", "axb", "10.5x10"}) {
    INFO(size);
    REQUIRE(run(std::string("render -o ") + png + " --size " + size, r));
    CHECK(r.exit_code == invalid);
    CHECK(r.err.find("--size") != std::string::npos);
  }
  REQUIRE(run("render -o " + png + " --view 0,91", r));
  CHECK(r.exit_code == invalid);
  REQUIRE(run("render -o /nonexistent-directory/x.png", r));
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE));
  CHECK(r.err.find("/nonexistent-directory/x.png") != std::string::npos);
  REQUIRE(run("render -o picture.jpg", r));
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  REQUIRE(run("render", r));
  CHECK(r.exit_code == 2);
  REQUIRE(run("render -o " + png + " --lic", r));
  CHECK(r.exit_code == invalid); // a field is needed
}

TEST_CASE("resy render --field: singularity numerators add up to N chi", "[render][tool][nonorientable]")
{
  const std::string png = ReSy_test::temporary_path(".png");
  Run r;
  // Boy's surface is a projective plane: chi = 1, so N = 4 gives a numerator sum of 4.
  if(!run("render --shape boy-bryant-kusner --resolution 16 -o " + png +
              " --size 160x160 --field smooth -N 4 --singularities --streamlines --json",
          r))
    return;
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["n"] == 4);
  CHECK(j["index_numerator_sum"] == 4);
  CHECK(j["streamlines"].get<int>() > 0);
}

TEST_CASE("resy export: the Moebius band has one boundary polyline", "[render][tool][nonorientable]")
{
  const std::string obj = ReSy_test::temporary_path(".obj"), ply = ReSy_test::temporary_path(".ply");
  Run r;
  if(!run("export --shape mobius --resolution 16 --seams " + obj + " --boundary " + obj + " --colored " + ply +
              " --json",
          r))
    return;
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["boundary_polylines"] == 1);
  CHECK(j["seams_edges"].get<int>() > 0);
  std::ifstream in(obj);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("g seams") != std::string::npos);
  CHECK(text.find("g boundary") != std::string::npos);
  std::ifstream p(ply, std::ios::binary);
  std::string first;
  std::getline(p, first);
  CHECK(first == "ply");
  REQUIRE(run("export --shape mobius", r));
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT)); // nothing to write
}

TEST_CASE("resy export --segments: every edge once as a 2-point line, the same vertices",
          "[render][tool][nonorientable]")
{
  // The boundary of a Moebius band is one circle: as segments, every boundary vertex is on exactly
  // two records, there are as many records as boundary edges, and they are the edges of the chain.
  const std::string chains = ReSy_test::temporary_path(".obj"), segments = ReSy_test::temporary_path(".obj");
  Run r;
  if(!run("export --shape mobius --resolution 16 --boundary " + chains + " --seams " + chains + " --json", r))
    return;
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(
      run("export --shape mobius --resolution 16 --boundary " + segments + " --seams " + segments + " --segments", r));
  REQUIRE(r.exit_code == 0);
  const Obj_polylines a = read_obj_polylines(chains), b = read_obj_polylines(segments);
  CHECK(a.vertices == b.vertices);
  for(const char* group : {"boundary", "seams"}) {
    INFO(group);
    std::set<std::pair<std::size_t, std::size_t>> from_chains, from_segments;
    std::size_t chain_edges = 0;
    for(const auto& chain : a.lines.at(group))
      for(std::size_t k = 0; k + 1 < chain.size(); ++k, ++chain_edges)
        from_chains.insert(std::minmax(chain[k], chain[k + 1]));
    std::map<std::size_t, int> degree;
    for(const auto& record : b.lines.at(group)) {
      REQUIRE(record.size() == 2);
      from_segments.insert(std::minmax(record[0], record[1]));
      ++degree[record[0]];
      ++degree[record[1]];
    }
    CHECK(b.lines.at(group).size() == j[std::string(group) + "_edges"].get<std::size_t>());
    CHECK(b.lines.at(group).size() == chain_edges);
    CHECK(from_segments.size() == b.lines.at(group).size()); // no edge twice
    CHECK(from_segments == from_chains);
    if(std::string(group) == "boundary") {
      CHECK(a.lines.at(group).size() == 1);
      for(const auto& [vertex, d] : degree)
        CHECK(d == 2);
    }
  }
  std::remove(chains.c_str());
  std::remove(segments.c_str());
}

TEST_CASE("resy hatch: an SVG drawing", "[render][tool]")
{
  const std::string svg = ReSy_test::temporary_path(".svg");
  Run r;
  if(!run("hatch --resolution 16 --shape torus --field smooth -N 4 -o " + svg + " --size 200x160 --json", r))
    return;
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["hatch_lines"].get<int>() > 0);
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("<svg") != std::string::npos);
  CHECK(text.find("<polyline") != std::string::npos);
  REQUIRE(run("hatch -o " + svg, r));
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT)); // no field
}
