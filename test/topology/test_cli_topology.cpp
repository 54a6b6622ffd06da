// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy streamlines and resy edit as a user runs them (skipped when the binary is not built).
#include "command_run.h"
#include "test_data.h"

#include <ReSy/Error_code.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>
#include <sys/stat.h>
#include <sys/wait.h>

namespace {

using ReSy_test::Run;
using ReSy_test::slurp;

std::string resy_binary()
{
  const char* path = std::getenv("RESY_BINARY");
  return path ? path : "";
}

bool have_binary()
{
  struct stat info;
  return !resy_binary().empty() && stat(resy_binary().c_str(), &info) == 0;
}

Run run(const std::string& arguments) { return ReSy_test::run(resy_binary(), arguments); }

std::size_t count_records(const std::string& text, const std::string& record)
{
  std::size_t count = 0;
  for(std::size_t at = 0; (at = text.find("\n" + record + " ", at)) != std::string::npos; ++at)
    ++count;
  return count;
}

/// the `v` lines and the index lists of the `l` records of an OBJ file
void read_obj_polylines(const std::string& path, std::vector<std::string>& vertices,
                        std::vector<std::vector<std::size_t>>& lines)
{
  std::ifstream in(path);
  for(std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string record;
    words >> record;
    if(record == "v")
      vertices.push_back(line);
    else if(record == "l") {
      lines.emplace_back();
      for(std::size_t i; words >> i;)
        lines.back().push_back(i);
    }
  }
}

} // namespace

#define RESY_REQUIRE_BINARY()                                                                                          \
  if(!have_binary()) {                                                                                                 \
    WARN("skipped: set RESY_BINARY to the resy tool (ctest does)");                                                    \
    return;                                                                                                            \
  }

TEST_CASE("resy streamlines: polylines and separatrices of the smoothest field on the built-in Klein bottle", "[tool]")
{
  RESY_REQUIRE_BINARY();
  const std::string lines = ReSy_test::temporary_path(".obj"), separatrices = ReSy_test::temporary_path(".obj");
  const Run r = run("streamlines --lines 40 --json -o " + lines + " --separatrices " + separatrices);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["n"] == 4);
  CHECK(j["lines"].get<int>() > 10);
  CHECK(j["lines"].get<int>() <= 40);
  CHECK(j["seam_crossings"].get<int>() > 0); // the Klein bottle has a seam, and lines cross it
  const std::string obj = slurp(lines);
  CHECK(count_records(obj, "l") == j["lines"].get<std::size_t>());
  CHECK(count_records(obj, "v") == j["points"].get<std::size_t>());
  const int singularities = j["singularities"].get<int>();
  REQUIRE(j["separatrices"].size() > 0);
  for(const auto& s : j["separatrices"]) {
    CHECK(s["singularity"].get<int>() < singularities);
    CHECK(std::abs(s["index_numerator"].get<int>()) >= 1);
  }
  CHECK(count_records(slurp(separatrices), "l") == j["separatrices"].size());
  std::remove(lines.c_str());
  std::remove(separatrices.c_str());
}

TEST_CASE("resy streamlines --segments: the same polylines as 2-point lines", "[tool]")
{
  RESY_REQUIRE_BINARY();
  const std::string path[2] = {ReSy_test::temporary_path(".obj"), ReSy_test::temporary_path(".obj")};
  const std::string separatrices[2] = {ReSy_test::temporary_path(".obj"), ReSy_test::temporary_path(".obj")};
  for(int k = 0; k < 2; ++k) {
    const Run r = run(std::string("streamlines --lines 20 -o ") + path[k] + " --separatrices " + separatrices[k] +
                      (k == 1 ? " --segments" : ""));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  for(const auto* files : {path, separatrices}) {
    std::vector<std::string> v[2];
    std::vector<std::vector<std::size_t>> l[2];
    for(int k = 0; k < 2; ++k)
      read_obj_polylines(files[k], v[k], l[k]);
    CHECK(v[0] == v[1]);
    // Every polyline p_1 ... p_m becomes the records (p_1, p_2), ..., (p_{m-1}, p_m), in order.
    std::vector<std::vector<std::size_t>> expected;
    for(const auto& polyline : l[0])
      for(std::size_t i = 0; i + 1 < polyline.size(); ++i)
        expected.push_back({polyline[i], polyline[i + 1]});
    REQUIRE(l[0].size() > 0);
    CHECK(l[1] == expected);
    CHECK(l[1].size() + l[0].size() == [&] {
      std::size_t points = 0;
      for(const auto& polyline : l[0])
        points += polyline.size();
      return points;
    }());
    for(int k = 0; k < 2; ++k)
      std::remove(files[k].c_str());
  }
}

TEST_CASE("resy streamlines: bad input gives the documented exit codes", "[tool]")
{
  RESY_REQUIRE_BINARY();
  CHECK(run("streamlines --field /nonexistent/field.txt -o x.obj").exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
  const Run nothing = run("streamlines");
  CHECK(nothing.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(!nothing.signaled);
}

TEST_CASE("resy edit: cancel, move and reduce keep the index sum; refusals exit non-zero", "[tool]")
{
  RESY_REQUIRE_BINARY();
  const std::string field = ReSy_test::temporary_path(".field"), edited = ReSy_test::temporary_path(".field");
  const Run made = run("field -N 4 --json -o " + field);
  INFO(made.err);
  REQUIRE(made.exit_code == 0);
  const auto f = nlohmann::json::parse(made.out);
  const auto& list = f["singularities"];
  REQUIRE(list.size() >= 2);
  // the closest pair of opposite singularities
  std::size_t bi = 0, bj = 0;
  double best = 1e300;
  for(std::size_t i = 0; i < list.size(); ++i)
    for(std::size_t j = 0; j < list.size(); ++j)
      if(list[i]["index_numerator"] == 1 && list[j]["index_numerator"] == -1) {
        double d = 0.;
        for(int k = 0; k < 3; ++k)
          d += std::pow(list[i]["position"][k].get<double>() - list[j]["position"][k].get<double>(), 2);
        if(d < best) {
          best = d;
          bi = i;
          bj = j;
        }
      }
  REQUIRE(best < 1e300);
  const Run cancel = run("edit --field " + field + " --cancel " + std::to_string(bi) + " " + std::to_string(bj) +
                         " --json -o " + edited);
  INFO(cancel.out << cancel.err);
  CHECK(!cancel.signaled);
  const auto c = nlohmann::json::parse(cancel.out);
  CHECK(c["index_sum_numerator_after"] == c["index_sum_numerator_before"]);
  if(c["success"].get<bool>()) {
    CHECK(cancel.exit_code == 0);
    CHECK(c["singularities_after"].get<int>() == c["singularities_before"].get<int>() - 2);
    // The edited field reads back for the same mesh.
    const Run again = run("streamlines --field " + edited + " --lines 5 --json");
    CHECK(again.exit_code == 0);
  } else
    CHECK(cancel.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));

  const auto& s = list[0];
  const std::string to = std::to_string(s["position"][0].get<double>()) + "," +
                         std::to_string(s["position"][1].get<double>()) + "," +
                         std::to_string(s["position"][2].get<double>());
  const Run move = run("edit --field " + field + " --move 0 --to " + to + " --json");
  CHECK(!move.signaled);
  const auto m = nlohmann::json::parse(move.out);
  CHECK(m["index_sum_numerator_after"] == m["index_sum_numerator_before"]);
  CHECK(m["singularities_after"] == m["singularities_before"]);

  const Run reduce = run("edit --field " + field + " --reduce --json");
  REQUIRE(reduce.exit_code == 0);
  const auto r = nlohmann::json::parse(reduce.out);
  CHECK(r["index_sum_numerator_after"] == r["index_sum_numerator_before"]);
  CHECK(r["singularities_after"].get<int>() <= r["singularities_before"].get<int>());

  CHECK(run("edit --field " + field + " --cancel 0 0").exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run("edit --field " + field).exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run("edit --field " + field + " --move 0 --to 1,2").exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  std::remove(field.c_str());
  std::remove(edited.c_str());
}
