// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The optional stages of `resy demo` after the field (map, quads, synthesis, cover, viewer): they
// ran, their numbers obey the identities they should, their files exist, and a failure among them
// is reported without changing the exit code of the core stages.
#include "test_data.h"
#include "tool_test_support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <sstream>
#include <utility>
#include <vector>

using resy_tool_test::Run;
using resy_tool_test::run;
using resy_tool_test::slurp;
using Json = nlohmann::json;

namespace {

/// The faces of an OBJ polygon soup (vertex ids from 0) and its vertex count.
struct Obj_polygons
{
  std::size_t vertices = 0;
  std::vector<std::vector<long>> faces;
};

Obj_polygons read_obj_polygons(const std::string& path)
{
  Obj_polygons obj;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if(tag == "v")
      ++obj.vertices;
    else if(tag == "f") {
      std::vector<long> face;
      for(std::string corner; s >> corner;)
        face.push_back(std::stol(corner.substr(0, corner.find('/'))) - 1);
      obj.faces.push_back(face);
    }
  }
  return obj;
}

/// Whether the polygons can be given vertex orders in which every edge is traversed once each way
/// (orientable), found by propagating orders over the edges from every face; `closed_manifold`
/// is set when every edge lies in exactly two polygons.
bool orientable(const Obj_polygons& obj, bool& closed_manifold, std::size_t& edges)
{
  // edge (a < b) -> (face, +1 when the face runs a -> b)
  std::map<std::pair<long, long>, std::vector<std::pair<std::size_t, int>>> uses;
  for(std::size_t f = 0; f < obj.faces.size(); ++f)
    for(std::size_t k = 0; k < obj.faces[f].size(); ++k) {
      const long a = obj.faces[f][k], b = obj.faces[f][(k + 1) % obj.faces[f].size()];
      uses[{std::min(a, b), std::max(a, b)}].push_back({f, a < b ? 1 : -1});
    }
  edges = uses.size();
  closed_manifold = true;
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(obj.faces.size()); // (face, same direction)
  for(const auto& [edge, u] : uses) {
    if(u.size() != 2) {
      closed_manifold = false;
      continue;
    }
    neighbours[u[0].first].push_back({u[1].first, u[0].second == u[1].second});
    neighbours[u[1].first].push_back({u[0].first, u[0].second == u[1].second});
  }
  std::vector<int> flip(obj.faces.size(), 0); // 0: not reached, +1 kept, -1 reversed
  for(std::size_t seed = 0; seed < obj.faces.size(); ++seed) {
    if(flip[seed] != 0)
      continue;
    flip[seed] = 1;
    std::queue<std::size_t> queue;
    queue.push(seed);
    while(!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop();
      for(const auto& [g, same] : neighbours[f]) {
        const int wanted = same ? -flip[f] : flip[f]; // neighbours must traverse their edge in opposite directions
        if(flip[g] == 0) {
          flip[g] = wanted;
          queue.push(g);
        } else if(flip[g] != wanted)
          return false;
      }
    }
  }
  return true;
}

/// a PNG file with its signature and a nonzero width and height in IHDR
bool is_nonempty_png(const std::string& path)
{
  const std::string bytes = slurp(path);
  if(bytes.size() < 33 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return false;
  auto be32 = [&](std::size_t at) {
    unsigned long v = 0;
    for(std::size_t k = 0; k < 4; ++k)
      v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return be32(16) > 0 && be32(20) > 0;
}

} // namespace

TEST_CASE("resy demo: the map, quad, synthesis, cover and viewer stages on the built-in Klein bottle",
          "[tool][nonorientable]")
{
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run r = run("demo --json --size 160x160 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  const Json& stages = j["stages"];
  for(const char* key : {"param_map", "remesh", "texture", "displace", "stripes", "cover", "viewer"}) {
    INFO(key);
    REQUIRE(stages.contains(key));
    CHECK(stages[key]["exit_code"] == 0);
  }
  CHECK(j["failed_optional_stages"].empty());
  CHECK(j["skipped_stages"].empty());
  const long chi = stages["topology"]["euler_characteristic"].get<long>();
  CHECK(chi == 0);

  { // the quad mesh is a closed non-orientable quad mesh with the surface's chi: V - F = chi
    // the check itself: a cube with consistently ordered quads is closed and orientable, V - F = 2
    const Obj_polygons cube = read_obj_polygons(
        resy_tool_test::write_file(".obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"));
    bool cube_closed = false;
    std::size_t cube_edges = 0;
    CHECK(orientable(cube, cube_closed, cube_edges));
    CHECK(cube_closed);
    CHECK(cube_edges == 12);
    const Obj_polygons quads = read_obj_polygons(dir + "/quads.obj");
    REQUIRE(!quads.faces.empty());
    for(const auto& face : quads.faces)
      CHECK(face.size() == 4);
    bool closed_manifold = false;
    std::size_t edges = 0;
    const bool quads_orientable = orientable(quads, closed_manifold, edges);
    CHECK(closed_manifold);
    CHECK(edges == 2 * quads.faces.size()); // every quad has 4 edge sides, every edge 2 quads
    const long V = static_cast<long>(quads.vertices), F = static_cast<long>(quads.faces.size());
    CHECK(V - static_cast<long>(edges) + F == chi);
    CHECK(V - F == chi);
    CHECK_FALSE(quads_orientable); // a Klein bottle stays one-sided
    // the report says the same as the file
    const Json& remesh = stages["remesh"];
    CHECK(remesh["faces_by_degree"]["4"] == F);
    CHECK(remesh["output"]["euler_characteristic"] == chi);
    CHECK(remesh["output"]["orientable"] == false);
    CHECK(remesh["output"]["classification"] == "Klein bottle");
  }

  { // the cover's numbers obey Riemann-Hurwitz: chi(cover) = N chi(S) - sum(N - #preimages)
    const Json& cover = stages["cover"];
    const long n = cover["n"].get<long>();
    CHECK(n == j["symmetry"].get<long>());
    CHECK(cover["base"]["euler_characteristic"] == chi);
    // every vertex of the (refined) base has N preimages but the branch points: the missing ones
    // are N V(base) - V(cover), read off the vertex counts alone
    const long base_vertices = cover["base"]["vertices"].get<long>() + cover["refined_edges"].get<long>();
    const long cover_vertices = cover["cover"]["vertices"].get<long>();
    const long missing = n * base_vertices - cover_vertices;
    const long cover_chi = cover["cover"]["euler_characteristic"].get<long>();
    CHECK(cover_chi == cover_vertices - cover["cover"]["edges"].get<long>() + cover["cover"]["faces"].get<long>());
    CHECK(cover_chi == n * chi - missing);
    CHECK(cover["riemann_hurwitz"]["branching"] == missing);
    CHECK(cover["riemann_hurwitz"]["measured"] == cover_chi);
    CHECK(cover["riemann_hurwitz"]["holds"] == true);
    // the field has singularities, so the cover branches, at no more points than it has
    CHECK(cover["riemann_hurwitz"]["branch_points"].get<long>() > 0);
    CHECK(cover["riemann_hurwitz"]["branch_points"].get<std::size_t>() <=
          stages["smoothest_field"]["singularities"].size());
  }

  { // index.html links the viewer and shows the new pictures; they are PNGs
    const std::string page = slurp(dir + "/index.html");
    CHECK(page.find("<a id=\"viewer-link\" href=\"view/index.html\">open the interactive viewer</a>") !=
          std::string::npos);
    CHECK(std::filesystem::file_size(dir + "/view/index.html") > 0);
    CHECK(std::filesystem::file_size(dir + "/view/scene.js") > 0);
    CHECK(std::filesystem::exists(dir + "/view/lib/three.min.js"));
    for(const char* picture : {"param.png", "quads.png", "synthesis_texture.png", "synthesis_displaced.png",
                               "synthesis_stripes.png", "cover.png"})
    {
      INFO(picture);
      CHECK(is_nonempty_png(dir + "/" + picture));
      CHECK(page.find(std::string("<img src=\"") + picture + "\"") != std::string::npos);
    }
    // the key numbers of the sections, as the commands report them
    CHECK(page.find("id=\"quads-count\"><th>quads</th><td data-value=\"" +
                    stages["remesh"]["faces_by_degree"]["4"].dump() + "\"") != std::string::npos);
    CHECK(page.find("id=\"cover-chi\"><th>&chi; of the cover</th><td data-value=\"" +
                    stages["cover"]["cover"]["euler_characteristic"].dump() + "\"") != std::string::npos);
    for(const char* file : {"param.obj", "quads.obj", "displaced.obj", "cover.obj", "stripes.obj"}) {
      INFO(file);
      CHECK(page.find(std::string("<a href=\"") + file + "\"") != std::string::npos);
    }
  }
}

TEST_CASE("resy demo: a failed optional stage is reported and leaves the exit code to the core stages", "[tool]")
{
  // param.obj and view/ cannot be written: a folder where the map goes, a file where the viewer goes
  const std::string dir = ReSy_test::temporary_path("_demo");
  std::filesystem::create_directories(dir + "/param.obj");
  std::ofstream(dir + "/view") << "not a folder\n";
  const Run r = run("demo --json --size 32x32 --out " + dir);
  CHECK(r.exit_code == 0); // the core stages succeeded
  const Json j = Json::parse(r.out);
  CHECK(j["failed_stages"].empty());
  CHECK(j["failed_optional_stages"] == Json::array({"param_map", "viewer"}));
  for(const char* key : {"param_map", "viewer"}) {
    INFO(key);
    CHECK(j["stages"][key]["failed"] == true);
    CHECK(j["stages"][key]["optional"] == true);
    CHECK(j["stages"][key]["exit_code"] != 0);
  }
  // what needs the map is skipped with the reason; the rest still ran
  for(const char* key : {"remesh", "texture", "displace"}) {
    INFO(key);
    CHECK(j["skipped_stages"].contains(key));
    CHECK_FALSE(j["stages"].contains(key));
  }
  CHECK(j["stages"]["stripes"]["exit_code"] == 0);
  CHECK(j["stages"]["cover"]["exit_code"] == 0);
  const std::string page = slurp(dir + "/index.html");
  CHECK(page.find("open the interactive viewer") == std::string::npos);
  CHECK(page.find("<b>viewer</b> (optional)") != std::string::npos);
  CHECK(page.find("<img src=\"cover.png\"") != std::string::npos);
}

TEST_CASE("resy demo -N 3: no curvature-aligned field for odd N, and the 3-fold cover obeys Riemann-Hurwitz", "[tool]")
{
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run r = run("demo -N 3 --json --size 32x32 --out " + dir);
  CHECK(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["failed_stages"].empty());
  CHECK(j["skipped_stages"].contains("curvature_field"));
  CHECK_FALSE(j["stages"].contains("curvature_field"));
  const Json& cover = j["stages"]["cover"];
  REQUIRE(cover["exit_code"] == 0);
  CHECK(cover["n"] == 3);
  const long missing = 3 * (cover["base"]["vertices"].get<long>() + cover["refined_edges"].get<long>()) -
                       cover["cover"]["vertices"].get<long>();
  CHECK(cover["cover"]["euler_characteristic"].get<long>() ==
        3 * cover["base"]["euler_characteristic"].get<long>() - missing);
}
