// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The design subcommands as a user runs them (skipped when the tool is not built: RESY_BINARY).
#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/shapes/parametric_surfaces.h>
#include <ReSy/surface/Topology_report.h>

#include "command_run.h"
#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

using ReSy_test::exit_code_of;
using ReSy_test::have_binary;
using ReSy_test::Run;
using ReSy_test::run;

nlohmann::json json_of(const Run& r)
{
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

struct Folder
{
  std::string path = ReSy_test::temporary_path("_design");
  Folder() { std::filesystem::create_directories(path); }
  ~Folder() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& name) const { return path + "/" + name; }
};

// a points file on the latitude row j of `resy generate sphere --resolution n`
std::string latitude_points(const Folder& dir, int n, int j)
{
  const std::string file = dir / ("lat" + std::to_string(j) + ".txt");
  std::ofstream out(file);
  out.precision(17);
  for(int i = 0; i < 2 * n; ++i) {
    const auto p = ReSy::sphere_point(2. * 3.14159265358979323846 * i / (2 * n), 3.14159265358979323846 * j / n);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  return file;
}

} // namespace

TEST_CASE("resy loop and resy attach: the sphere minus a cap plus a cross-cap, as JSON",
          "[design][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  for(const char* command : {"loop", "attach", "cut-handle", "link", "seam", "smooth"})
    CHECK(run(resy, std::string(command) + " --help").exit_code == 0);
  const Folder dir;
  REQUIRE(run(resy, "generate sphere --resolution 10 -o " + (dir / "sphere.obj")).exit_code == 0);
  const auto loop = json_of(run(resy, "loop " + (dir / "sphere.obj") + " --points " + latitude_points(dir, 10, 3) +
                                          " -o " + (dir / "north.loop") + " --json"));
  CHECK(loop["kind"] == "separating");
  CHECK(loop["two_sided"] == true);
  CHECK(loop["loop_vertices"] == 20);
  CHECK(loop["side_a_euler_characteristic"] == 1);
  CHECK(loop["snapped"].size() == 20);
  // the file is the viewer's format and reads back
  std::ifstream file(dir / "north.loop");
  std::string first;
  std::getline(file, first);
  CHECK(first == "RESY_LOOP 1");
  CHECK(json_of(run(resy, "loop " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") + " --json"))["loop"] ==
        loop["loop"]);

  const auto j = json_of(run(resy, "attach " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") +
                                       " --part cross-cap -o " + (dir / "rp2.obj") + " --json"));
  for(const char* key : {"mesh",
                         "output",
                         "operation",
                         "part",
                         "expected_euler_characteristic",
                         "expected_orientable",
                         "topology_change",
                         "removed_faces",
                         "removed_euler_characteristic",
                         "part_euler_characteristic",
                         "placement",
                         "collar_vertices",
                         "relaxation",
                         "self_intersecting_pairs_before",
                         "self_intersecting_pairs",
                         "pairs_outside_allowed",
                         "before",
                         "vertices",
                         "faces",
                         "euler_characteristic",
                         "orientable",
                         "classification",
                         "seconds"})
    CHECK(j.contains(key));
  CHECK(j["euler_characteristic"] == 1);
  CHECK(j["orientable"] == false);
  CHECK(j["expected_euler_characteristic"] == j["euler_characteristic"]);
  CHECK(j["before"]["euler_characteristic"] == 2);
  // the written file has the reported topology
  ReSy::Triangle_soup soup;
  ReSy::Read_report read;
  REQUIRE(ReSy::read_triangle_soup(dir / "rp2.obj", soup, read) == ReSy::Error_code::OK);
  CHECK(ReSy::compute_topology_report(soup).classification == "projective plane");

  // refusals: output over an input, a loop drawn on another mesh, an unknown part, a non-separating loop
  CHECK(run(resy, "attach " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") + " --part disk -o " +
                      (dir / "sphere.obj"))
            .exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "attach " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") + " --part disk -o " +
                      (dir / "./sphere.obj"))
            .exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy,
            "attach " + (dir / "rp2.obj") + " --loop " + (dir / "north.loop") + " --part disk -o " + (dir / "x.obj"))
            .exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "attach " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") + " --part teapot -o " +
                      (dir / "x.obj"))
            .exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(run(resy, "attach " + (dir / "sphere.obj") + " --part disk -o " + (dir / "x.obj")).exit_code == 2);
  CHECK(!std::filesystem::exists(dir / "x.obj"));

  // a tube between the two polar caps, straight and twisted
  REQUIRE(run(resy, "loop " + (dir / "sphere.obj") + " --points " + latitude_points(dir, 10, 7) + " -o " +
                        (dir / "south.loop"))
              .exit_code == 0);
  for(bool twisted : {false, true}) {
    const auto t = json_of(run(resy, "attach " + (dir / "sphere.obj") + " --loop " + (dir / "north.loop") + " --loop " +
                                         (dir / "south.loop") + " --part handle" + (twisted ? " --twisted" : "") +
                                         " -o " + (dir / "tube.obj") + " --json"));
    CHECK(t["classification"] == (twisted ? "Klein bottle" : "torus"));
    CHECK(t["twisted"] == twisted);
  }
}

TEST_CASE("resy cut-handle, link, seam and smooth as a user runs them", "[design][tool][nonorientable]")
{
  std::string resy;
  if(!have_binary(resy)) {
    WARN("skipped: RESY_BINARY not set or missing");
    return;
  }
  const Folder dir;
  REQUIRE(run(resy, "generate torus --resolution 8 -o " + (dir / "torus.obj")).exit_code == 0);
  {
    std::ofstream out(dir / "meridian.txt");
    out.precision(17);
    for(int k = 0; k < 8; ++k) {
      const auto p = ReSy::torus_point(0., 2. * 3.14159265358979323846 * k / 8, 1., 0.4);
      out << p[0] << "," << p[1] << "," << p[2] << "\n";
    }
  }
  const auto loop = json_of(run(resy, "loop " + (dir / "torus.obj") + " --points " + (dir / "meridian.txt") + " -o " +
                                          (dir / "m.loop") + " --json"));
  CHECK(loop["kind"] == "two-sided non-separating");
  const auto cut = json_of(run(resy, "cut-handle " + (dir / "torus.obj") + " --loop " + (dir / "m.loop") + " -o " +
                                         (dir / "sphere.off") + " --json"));
  CHECK(cut["classification"] == "sphere");
  CHECK(cut["euler_characteristic"] == 2);
  CHECK(cut["before"]["classification"] == "torus");
  CHECK(
      run(resy, "attach " + (dir / "torus.obj") + " --loop " + (dir / "m.loop") + " --part disk -o " + (dir / "no.obj"))
          .exit_code == exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));

  const auto link = json_of(run(resy, "link shape:torus shape:torus:resolution=16 --transform 1:90,0,0,1,0,0 -o " +
                                          (dir / "hopf.ply") + " --json"));
  REQUIRE(link["linking_numbers"].size() == 1);
  CHECK(std::abs(link["linking_numbers"][0]["linking_number"].get<long>()) == 1);
  CHECK(link["components"] == 2);
  CHECK(link["self_intersecting_pairs"] == 0);
  const auto apart = json_of(
      run(resy, "link shape:torus shape:torus --transform 1:90,0,0,5,0,0 -o " + (dir / "apart.obj") + " --json"));
  CHECK(apart["linking_numbers"][0]["linking_number"] == 0);
  CHECK(run(resy, "link shape:torus --transform 3:0,0,0,0,0,0 -o " + (dir / "bad.obj")).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));

  const auto seam = json_of(
      run(resy, "seam " + (dir / "torus.obj") + " --flip-faces 0,1,2,3 -o " + (dir / "edited.obj") + " --json"));
  CHECK(seam["flipped_faces"] == 4);
  CHECK(seam["seam_edges_before"] == 0);
  CHECK(seam["seam_edges_after"] == seam["region_boundary_edges"]);
  CHECK(seam["seam_edges"] == seam["seam_edges_after"]);
  CHECK(seam["euler_characteristic"] == 0);
  CHECK(seam["orientable"] == true);

  const std::string frames = dir / "frames";
  std::filesystem::create_directories(frames);
  const auto smooth = json_of(run(resy, "smooth " + (dir / "edited.obj") +
                                            " --frames 2 --tau 0.001 --size 64x64 --measure -o " + frames + " --json"));
  REQUIRE(smooth["frames"].size() == 3);
  for(int k = 0; k < 3; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d", k);
    CHECK(std::filesystem::exists(frames + name + ".obj")); // the viewer's frame names
    CHECK(std::filesystem::exists(frames + name + ".png"));
    CHECK(smooth["frames"][k]["self_intersecting_pairs"] == 0);
  }
  CHECK(std::filesystem::exists(frames + "/frame.html"));
  CHECK(smooth["euler_characteristic"] == 0);
  CHECK(run(resy, "smooth " + (dir / "edited.obj") + " --frames 1 --control -o " + (dir / "c")).exit_code ==
        exit_code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
}
