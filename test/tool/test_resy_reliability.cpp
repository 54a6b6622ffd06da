// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The resy tool as a daily tool (issue 20): safe outputs, field files bound to their mesh, errors as
// JSON, several meshes, standard streams, progress, scans (repair, unwelded soups, y-up), the demo's
// report on failures and multi-component surfaces.
#include "test_data.h"
#include "tool_test_support.h"

#include <ReSy/Error_code.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using resy_tool_test::Run;
using resy_tool_test::run;
using resy_tool_test::slurp;
using resy_tool_test::write_file;
using Json = nlohmann::json;

namespace {

int code_of(ReSy::Error_code code) { return ReSy::exit_code(code); }

std::string generated(const std::string& shape, int resolution, const std::string& suffix = ".off")
{
  const std::string path = ReSy_test::temporary_path(suffix);
  const Run r = run("generate " + shape + " --resolution " + std::to_string(resolution) + " -o " + path);
  REQUIRE(r.exit_code == 0);
  return path;
}

std::string fresh_folder()
{
  const std::string dir = ReSy_test::temporary_path("_dir");
  std::filesystem::create_directories(dir);
  return dir;
}

/// an OFF file of `soup`, written by the test (not by resy)
std::string off_of(const ReSy::Triangle_soup& soup)
{
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << soup.points.size() << " " << soup.triangles.size() << " 0\n";
  for(const auto& p : soup.points)
    s << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& t : soup.triangles)
    s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return write_file(".off", s.str());
}

/// the soup of an OFF file written by resy (triangles only)
ReSy::Triangle_soup read_off(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  std::size_t v = 0, f = 0, e = 0;
  in >> header >> v >> f >> e;
  ReSy::Triangle_soup soup;
  soup.points.resize(v);
  for(auto& p : soup.points)
    in >> p[0] >> p[1] >> p[2];
  soup.triangles.resize(f);
  for(auto& t : soup.triangles) {
    std::size_t n = 0;
    in >> n >> t[0] >> t[1] >> t[2];
  }
  return soup;
}

/// the OBJ of an OFF file, converted by resy itself (a file, not a stream)
std::string off_to_obj(const std::string& off)
{
  const std::string obj = ReSy_test::temporary_path(".obj");
  const Run r = run("repair " + off + " -o " + obj);
  REQUIRE(r.exit_code == 0);
  return obj;
}

/// the JSON objects of a JSON Lines output
std::vector<Json> json_lines(const std::string& out)
{
  std::istringstream lines(out);
  std::vector<Json> objects;
  for(std::string line; std::getline(lines, line);)
    objects.push_back(Json::parse(line));
  return objects;
}

const std::string bowtie = "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n";

} // namespace

// ---- item 3: field files are bound to the mesh they were computed for -------------------------------

TEST_CASE("resy field files: refused on the same mesh stored with other vertex orders", "[tool]")
{
  const std::string mesh = generated("klein-bottle", 12), field = ReSy_test::temporary_path(".txt");
  REQUIRE(run("field " + mesh + " -o " + field).exit_code == 0);
  const std::string restored = off_of(ReSy_test::randomly_reversed(read_off(mesh), 0.5, 3));
  for(const std::string command : {"streamlines", "render"}) {
    INFO(command);
    const std::string out = ReSy_test::temporary_path(command == "render" ? ".png" : ".obj");
    const Run r = run(command + " " + restored + " --field " + field + " -o " + out +
                      (command == "render" ? " --size 32x32" : ""));
    CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
    CHECK(r.err.find("fingerprint") != std::string::npos);
    // the mesh it belongs to is accepted
    CHECK(run(command + " " + mesh + " --field " + field + " -o " + out + (command == "render" ? " --size 32x32" : ""))
              .exit_code == 0);
  }
  // an old file (format version 1, no fingerprint) is read on counts alone, with a warning
  std::string text = slurp(field);
  text.replace(0, text.find('\n'), "RESY_FIELD 1");
  const auto at = text.find("fingerprint ");
  text.erase(at, text.find('\n', at) + 1 - at);
  const std::string old = write_file(".txt", text);
  const Run r = run("streamlines " + mesh + " --field " + old + " -o " + ReSy_test::temporary_path(".obj"));
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("warning") != std::string::npos);
}

TEST_CASE("resy demo: the field files of the folder belong to the mesh they are saved with", "[tool][nonorientable]")
{
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run r = run("demo --json --size 64x64 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j.contains("field_mesh"));
  const std::string mesh = j["field_mesh"].get<std::string>();
  CHECK(std::filesystem::path(mesh).parent_path() == std::filesystem::path(dir));
  // the oriented copy and the smoothest field drawn together: the field's own singularities
  const Run drawn =
      run("render " + dir + "/oriented.off --field " + dir +
          "/field_smooth.txt --singularities --size 32x32 --json -o " + ReSy_test::temporary_path(".png"));
  REQUIRE(drawn.exit_code == 0);
  CHECK(Json::parse(drawn.out)["singularities"] == j["stages"]["smoothest_field"]["singularities"].size());
  CHECK(Json::parse(drawn.out)["index_numerator_sum"] == 0);
}

// ---- item 4: outputs ------------------------------------------------------------------------------

TEST_CASE("resy: an output that names an input is refused and the input is untouched", "[tool]")
{
  const std::string dir = fresh_folder();
  const std::string mesh = dir + "/mesh.off";
  std::filesystem::copy_file(generated("sphere", 8), mesh);
  const std::string field = dir + "/field.txt";
  REQUIRE(run("field " + mesh + " -o " + field).exit_code == 0);
  const std::string mesh_bytes = slurp(mesh), field_bytes = slurp(field);
  const std::string same =
      dir + "/../" + std::filesystem::path(dir).filename().string() + "/mesh.off"; // another spelling
  const std::vector<std::string> commands = {
      "field " + mesh + " -o " + mesh,
      "field " + mesh + " -o " + same,
      "field " + mesh + " -o " + dir + "/f.txt --glyphs " + dir + "/f.txt",
      "orient " + mesh + " -o " + dir + "/./mesh.off",
      "repair " + mesh + " -o " + same,
      "streamlines " + mesh + " --field " + field + " -o " + field,
      "edit " + mesh + " --field " + field + " --reduce -o " + field,
      "render " + mesh + " --field " + field + " -o " + field,
      "hatch " + mesh + " --field " + field + " -o " + dir + "/h.svg --preview " + mesh,
      "export " + mesh + " --seams " + mesh,
      "demo " + dir + "/oriented.off --out " + dir + " --size 32x32", // the demo writes oriented.off there
  };
  std::filesystem::copy_file(mesh, dir + "/oriented.off");
  for(const auto& command : commands) {
    INFO(command);
    const Run r = run(command);
    CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
    CHECK((r.err.find("overwrite") != std::string::npos || r.err.find("two outputs") != std::string::npos));
    CHECK(slurp(mesh) == mesh_bytes);
    CHECK(slurp(dir + "/oriented.off") == mesh_bytes);
    CHECK(slurp(field) == field_bytes);
  }
}

TEST_CASE("resy: a write beyond a file size limit fails cleanly and leaves the previous file", "[tool]")
{
  const std::string dir = fresh_folder(), out = dir + "/sphere.off";
  const std::string limited = "ulimit -f 8; "; // 8 blocks of 512 or 1024 bytes: far less than the mesh
  Run r = run("generate sphere --resolution 96 -o " + out, "/dev/null", limited);
  CHECK_FALSE(r.signaled);
  CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE));
  CHECK(ReSy_test::folder_entries(dir).empty());
  std::ofstream(out) << "previous";
  r = run("generate sphere --resolution 96 -o " + out, "/dev/null", limited);
  CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE));
  CHECK(slurp(out) == "previous");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"sphere.off"});
  // the field file too
  const std::string mesh = generated("torus", 48);
  std::ofstream(dir + "/field.txt") << "previous";
  r = run("field " + mesh + " -o " + dir + "/field.txt", "/dev/null", limited);
  CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE));
  CHECK(slurp(dir + "/field.txt") == "previous");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"field.txt", "sphere.off"});
}

// ---- item 5: the demo's report -------------------------------------------------------------------

TEST_CASE("resy demo: a stage that refuses legitimate input gives its own code, and the report says which", "[tool]")
{
  const std::string dir = ReSy_test::temporary_path("_demo");
  const std::string mesh = write_file(".off", bowtie); // readable, but no field on a non-manifold vertex
  const Run r = run("demo " + mesh + " --json --size 32x32 --out " + dir);
  CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_NON_MANIFOLD_VERTEX));
  const Json j = Json::parse(r.out);
  CHECK(std::find(j["failed_stages"].begin(), j["failed_stages"].end(), "smoothest_field") != j["failed_stages"].end());
  CHECK(j["stages"]["smoothest_field"]["error"] == "ERROR_NON_MANIFOLD_VERTEX");
  CHECK(Json::parse(slurp(dir + "/report.json"))["failed_stages"] == j["failed_stages"]);
  const std::string page = slurp(dir + "/index.html");
  CHECK(page.find("id=\"failed-stages\"") != std::string::npos);
  CHECK(page.find("separate fans") != std::string::npos);

  // an unreadable file: its own code, and still a report
  const std::string missing = ReSy_test::temporary_path("_demo");
  CHECK(run("demo /nonexistent/mesh.off --size 32x32 --out " + missing).exit_code ==
        code_of(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
  CHECK(Json::parse(slurp(missing + "/report.json"))["failed_stages"] == Json::array({"topology"}));
  CHECK(std::filesystem::exists(missing + "/index.html"));
}

TEST_CASE("resy demo: index.html shows the smallest eigenvalue over all components", "[tool]")
{
  // a sphere and a torus in one file; each component's eigenvalue computed on its own is the oracle
  const std::string sphere = generated("sphere", 10), torus = generated("torus", 10);
  ReSy::Triangle_soup both = read_off(sphere);
  const ReSy::Triangle_soup second = read_off(torus);
  const auto offset = static_cast<std::uint32_t>(both.points.size());
  for(auto p : second.points)
    both.points.push_back({p[0] + 5., p[1], p[2]});
  for(auto t : second.triangles)
    both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const std::string mesh = off_of(both);
  double expected = 1e300;
  for(const auto& part : {sphere, torus}) {
    const Run r = run("field " + part + " --json");
    REQUIRE(r.exit_code == 0);
    expected = std::min(expected, Json::parse(r.out)["eigenvalue"].get<double>());
  }
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run r = run("demo " + mesh + " --json --size 32x32 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const std::string page = slurp(dir + "/index.html");
  const auto row = page.find("id=\"smallest-eigenvalue\"");
  REQUIRE(row != std::string::npos);
  const auto value = page.find("data-value=\"", row) + 12;
  const double shown = std::stod(page.substr(value, page.find('"', value) - value));
  CHECK(shown == Approx(expected).epsilon(1e-6));
  CHECK(Json::parse(r.out)["smallest_eigenvalue"].get<double>() == Approx(expected).epsilon(1e-6));
}

// ---- item 8: the daily CLI -----------------------------------------------------------------------

TEST_CASE("resy: --help exits 0 on every subcommand, --version prints the project version", "[tool]")
{
  const Run usage = run("--help");
  REQUIRE(usage.exit_code == 0);
  std::istringstream lines(usage.out.substr(usage.out.find("commands:")));
  std::string line;
  std::getline(lines, line);
  std::size_t commands = 0;
  while(std::getline(lines, line) && line.rfind("  ", 0) == 0) {
    const std::string name = line.substr(2, line.find(' ', 2) - 2);
    INFO(name);
    const Run r = run(name + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("help") != std::string::npos);
    ++commands;
  }
  CHECK(commands >= 10);
  const Run version = run("--version");
  CHECK(version.exit_code == 0);
  CHECK(version.out == std::string("resy ") + RESY_PROJECT_VERSION + "\n");
}

TEST_CASE("resy --json: every error is also one JSON object on stdout", "[tool]")
{
  const std::string mesh = generated("sphere", 8);
  struct Case
  {
    std::string arguments;
    int code;
  };
  const std::vector<Case> cases = {
      {"info /nonexistent/mesh.off --json", code_of(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE)},
      {"info " + write_file(".off", "OFF\n3 1 0\n0 0 0\n") + " --json",
       code_of(ReSy::Error_code::ERROR_TRUNCATED_FILE)},
      {"info --no-such-flag --json", 2},
      {"no-such-command --json", 2},
      {"orient " + mesh + " --json", 2},
      {"field " + mesh + " -N 0 --json", code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT)},
      {"field " + write_file(".off", bowtie) + " --json", code_of(ReSy::Error_code::ERROR_NON_MANIFOLD_VERTEX)},
      {"streamlines " + mesh + " --lines=-3 --json", code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT)},
      {"render " + mesh + " --json", 2},
      {"orient " + mesh + " -o " + mesh + " --json", code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT)},
      {"edit " + mesh + " --cancel 0 0 --json", code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT)},
  };
  for(const auto& c : cases) {
    INFO(c.arguments);
    const Run r = run(c.arguments);
    CHECK(r.exit_code == c.code);
    Json j;
    REQUIRE_NOTHROW(j = Json::parse(r.out)); // exactly one JSON value, nothing else on stdout
    REQUIRE(j.is_object());
    CHECK(j["code"] == c.code);
    CHECK(j["error"].is_string());
    CHECK_FALSE(j["message"].get<std::string>().empty());
  }
}

TEST_CASE("resy info: several meshes or a folder give one JSON line per mesh", "[tool]")
{
  const std::string dir = fresh_folder();
  std::filesystem::copy_file(generated("sphere", 8), dir + "/a.off");
  std::filesystem::copy_file(generated("mobius", 8, ".ply"), dir + "/b.ply");
  std::filesystem::copy_file(generated("klein-bottle", 8, ".obj"), dir + "/c.obj");
  std::ofstream(dir + "/notes.txt") << "not a mesh";
  for(const std::string& arguments : std::vector<std::string>{dir + "/a.off " + dir + "/b.ply " + dir + "/c.obj", dir})
  {
    INFO(arguments);
    const Run r = run("info --json " + arguments);
    REQUIRE(r.exit_code == 0);
    const std::vector<Json> objects = json_lines(r.out);
    REQUIRE(objects.size() == 3);
    CHECK(objects[0]["classification"] == "sphere");
    CHECK(objects[1]["classification"] == "Moebius band");
    CHECK(objects[2]["classification"] == "Klein bottle");
  }
  // a bad mesh among good ones: its error line, the others still reported, its code at the end
  const Run r = run("info --json " + dir + "/a.off /nonexistent/x.off " + dir + "/b.ply");
  CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
  const std::vector<Json> objects = json_lines(r.out);
  REQUIRE(objects.size() == 3);
  CHECK(objects[1]["error"] == "ERROR_CANNOT_OPEN_FILE");
  CHECK(objects[2]["classification"] == "Moebius band");
}

TEST_CASE("resy: - reads a mesh from standard input and writes one to standard output", "[tool]")
{
  const std::string torus = generated("torus", 10);
  const std::string flipped = off_of(ReSy_test::randomly_reversed(read_off(torus), 0.5, 9));
  const std::string oriented = ReSy_test::temporary_path(".obj");
  // orient from stdin to stdout (one --format names both), then read the result as a file
  const Run direct = run("orient - -o - --format obj", write_file(".obj", slurp(off_to_obj(flipped))));
  REQUIRE(direct.exit_code == 0);
  std::ofstream(oriented) << direct.out;
  Run r = run("info --json " + oriented);
  REQUIRE(r.exit_code == 0);
  CHECK(Json::parse(r.out)["classification"] == "torus");
  CHECK(Json::parse(r.out)["seam_edges"] == 0);
  r = run("info - --format off --json", flipped);
  REQUIRE(r.exit_code == 0);
  CHECK(Json::parse(r.out)["euler_characteristic"] == 0);
  CHECK(run("generate sphere -o - --format ply --resolution 6").out.rfind("ply\n", 0) == 0);
  // - needs a format, and stdout cannot carry both the mesh and the JSON object
  CHECK(run("info -", flipped).exit_code == code_of(ReSy::Error_code::ERROR_UNKNOWN_FORMAT));
  CHECK(run("orient " + torus + " -o - --json").exit_code == 2);
  CHECK(run("orient " + torus + " -o -").exit_code == 2);
}

TEST_CASE("resy: progress lines on stderr for long stages, nothing for quick ones", "[tool]")
{
  const std::string mesh = generated("sphere", 8);
  const Run quiet = run("info " + mesh);
  REQUIRE(quiet.exit_code == 0);
  CHECK(quiet.err.empty());
  // a delay of 0 announces every stage
  const Run loud = run("info " + mesh, "/dev/null", "RESY_PROGRESS_DELAY=0 ");
  REQUIRE(loud.exit_code == 0);
  CHECK(loud.err.find("resy info: reading " + mesh + " ...") != std::string::npos);
  CHECK(loud.err.find("done in") != std::string::npos);
  CHECK(loud.out == quiet.out);
}

// ---- item 9: scans ------------------------------------------------------------------------------

TEST_CASE("resy info and field agree on non-manifold vertices, and --repair gets past them", "[tool]")
{
  const std::vector<std::string> meshes = {
      write_file(".off", bowtie), generated("sphere", 8), generated("mobius", 8),
      write_file(".off", "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                         "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n")};
  for(const auto& mesh : meshes) {
    INFO(mesh);
    const Run info = run("info --json " + mesh);
    REQUIRE(info.exit_code == 0);
    const bool nonmanifold = Json::parse(info.out)["nonmanifold_vertices"].get<int>() > 0;
    const Run field = run("field " + mesh);
    CHECK((field.exit_code == code_of(ReSy::Error_code::ERROR_NON_MANIFOLD_VERTEX)) == nonmanifold);
    CHECK((field.exit_code == 0) == !nonmanifold);
    if(nonmanifold)
      CHECK(Json::parse(info.out)["diagnosis"].get<std::string>().find("'resy field' refuses") != std::string::npos);
    // with --repair the field is computed, and Poincare-Hopf holds on the repaired surface
    const Run repaired = run("field --repair --json " + mesh);
    REQUIRE(repaired.exit_code == 0);
    const Json j = Json::parse(repaired.out);
    CHECK(j["index_sum_numerator"] == 4 * j["euler_characteristic"].get<int>() + j["boundary_turning_sum"].get<int>());
  }
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run demo = run("demo --repair --json --size 32x32 --out " + dir + " " + meshes[0]);
  CHECK(demo.exit_code == 0);
  CHECK(Json::parse(demo.out)["failed_stages"].empty());
  CHECK(Json::parse(demo.out)["stages"]["repair"]["changes"]["split_nonmanifold_vertices"] == 1);
}

TEST_CASE("resy info: an unwelded soup is told so, with a repair that welds it", "[tool]")
{
  // every triangle of a sphere with its own three points: a soup of 224 disks
  ReSy::Triangle_soup welded = read_off(generated("sphere", 8)), soup;
  for(const auto& t : welded.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.points.size());
    for(auto v : t)
      soup.points.push_back(welded.points[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const std::string mesh = off_of(soup);
  const Run r = run("info --json " + mesh);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["looks_unwelded"] == true);
  const std::string suggestion = j["weld_suggestion"].get<std::string>();
  CHECK(j["diagnosis"].get<std::string>().find(suggestion) != std::string::npos);
  REQUIRE(suggestion.rfind("resy repair", 0) == 0);
  // the suggestion, run, gives back the sphere
  const std::string out = ReSy_test::temporary_path(".off");
  REQUIRE(run(suggestion.substr(5) + " " + mesh + " -o " + out).exit_code == 0);
  CHECK(Json::parse(run("info --json " + out).out)["classification"] == "sphere");
  // honest surfaces with boundary are not suspected
  for(const std::string shape : {"mobius", "disk", "cylinder"})
    CHECK(Json::parse(run("info --json " + generated(shape, 10)).out)["looks_unwelded"] == false);
}

TEST_CASE("resy info: the shared unwelded Klein bottle is suspected, and the suggestion welds it", "[tool][external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(unwelded, "mesh_handler_klein_bottle_unwelded.obj");
  const Json j = Json::parse(run("info --json " + unwelded).out);
  CHECK(j["looks_unwelded"] == true);
  const std::string out = ReSy_test::temporary_path(".off");
  REQUIRE(run(j["weld_suggestion"].get<std::string>().substr(5) + " " + unwelded + " -o " + out).exit_code == 0);
  CHECK(Json::parse(run("info --json " + out).out)["classification"] == "Klein bottle");
}

TEST_CASE("resy info: the human report lists 20 components and summarizes the rest", "[tool]")
{
  std::ostringstream s;
  s << "OFF\n" << 3 * 25 << " 25 0\n";
  for(int k = 0; k < 25; ++k)
    s << 3 * k << " 0 0\n" << 3 * k + 1 << " 0 0\n" << 3 * k << " 1 0\n";
  for(int k = 0; k < 25; ++k)
    s << "3 " << 3 * k << " " << 3 * k + 1 << " " << 3 * k + 2 << "\n";
  const Run r = run("info " + write_file(".off", s.str()));
  REQUIRE(r.exit_code == 0);
  std::size_t listed = 0;
  for(std::size_t at = r.out.find("  component "); at != std::string::npos; at = r.out.find("  component ", at + 1))
    ++listed;
  CHECK(listed == 20);
  CHECK(r.out.find("... and 5 more components (5 faces): 5 x disk") != std::string::npos);
}

TEST_CASE("resy render --up y draws a y-up mesh as its z-up twin, and the demo guesses y", "[tool]")
{
  const ReSy::Triangle_soup z_up = read_off(generated("boy", 12));
  ReSy::Triangle_soup y_up = z_up;
  for(auto& p : y_up.points)
    p = {p[1], p[2], p[0]}; // the z-up twin of this mesh is the cyclic permutation back
  const std::string a = off_of(z_up), b = off_of(y_up);
  const std::string pa = ReSy_test::temporary_path(".png"), pb = ReSy_test::temporary_path(".png");
  REQUIRE(run("render " + a + " --size 64x64 -o " + pa).exit_code == 0);
  REQUIRE(run("render " + b + " --up y --size 64x64 -o " + pb).exit_code == 0);
  CHECK(slurp(pa) == slurp(pb));
  CHECK(run("render " + b + " --up w -o " + pb).exit_code == code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));

  // a model standing on y = 0, centred in x and z, as scans are exported: the demo draws it y-up
  ReSy::Triangle_soup standing = read_off(generated("torus", 8));
  double lowest = 1e300;
  for(const auto& p : standing.points)
    lowest = std::min(lowest, p[2]);
  for(auto& p : standing.points)
    p = {p[0], p[2] - lowest, p[1]};
  const std::string dir = ReSy_test::temporary_path("_demo");
  const Run demo = run("demo " + off_of(standing) + " --json --size 32x32 --out " + dir);
  REQUIRE(demo.exit_code == 0);
  CHECK(Json::parse(demo.out)["up"] == "y");
  CHECK(Json::parse(run("demo --json --size 32x32 --out " + ReSy_test::temporary_path("_demo")).out)["up"] == "z");
}

// ---- item 10: messages and small refusals ---------------------------------------------------------

TEST_CASE("resy: sentinel indices never reach a message", "[tool]")
{
  const std::string mesh = generated("sphere", 8);
  const std::string far = write_file(".txt", "regular point 1e200 1e200 1e200 direction 1 0 0\n");
  const std::vector<std::string> commands = {
      "field " + mesh + " --method design --constraints " + far,
      "edit " + mesh + " --move 0 --to 1e300,1e300,1e300",
      "edit " + mesh + " --cancel 0 99999",
      "streamlines " + mesh + " --lines=-1",
  };
  for(const auto& command : commands) {
    INFO(command);
    const Run r = run(command + " --json");
    CHECK_FALSE(r.signaled);
    CHECK(r.exit_code != 0);
    for(const std::string& text : {r.out, r.err})
      for(const char* sentinel : {"4294967295 (", "vertex 4294967295", "face 4294967295", "18446744073709551615"})
        CHECK(text.find(sentinel) == std::string::npos);
  }
}

TEST_CASE("resy streamlines: a negative --lines is refused", "[tool]")
{
  const std::string mesh = generated("sphere", 8);
  for(const std::string lines : {"--lines=-5", "--lines=-1"}) {
    const Run r = run("streamlines " + mesh + " " + lines + " -o " + ReSy_test::temporary_path(".obj"));
    CHECK(r.exit_code == code_of(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
    CHECK(r.err.find("non-negative") != std::string::npos);
  }
  CHECK(run("streamlines " + mesh + " --lines 5 -o " + ReSy_test::temporary_path(".obj")).exit_code == 0);
}

TEST_CASE("resy info: a triangle with a repeated vertex is counted as degenerate, as the manual says", "[tool]")
{
  const std::string mesh = write_file(".off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n3 1 3 3\n");
  const Run r = run("info --json " + mesh);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["degenerate_faces"] == 1);
  CHECK(j["repeated_vertex_triangles"] == 1);
  CHECK(j["faces"] == 3);
  // the commands that need a surface still refuse it, with repair as the way out
  CHECK(run("field " + mesh).exit_code == code_of(ReSy::Error_code::ERROR_DEGENERATE_POLYGON));
  const std::string out = ReSy_test::temporary_path(".off");
  REQUIRE(run("repair " + mesh + " -o " + out).exit_code == 0);
  CHECK(Json::parse(run("info --json " + out).out)["degenerate_faces"] == 0);
}

// ---- item 2 through the tool ---------------------------------------------------------------------

TEST_CASE("resy info: what a reader ignored is reported, and a byte-order mark changes nothing", "[tool]")
{
  const std::string tetra = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const Run r = run("info --json " + write_file(".off", tetra + "3 0 1 2\n3 1 2 3\n"));
  REQUIRE(r.exit_code == 0);
  CHECK(Json::parse(r.out)["ignored_trailing_records"] == 2);
  CHECK(r.err.find("warning") != std::string::npos);
  const Run marked =
      run("info --json " +
          write_file(".obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"));
  REQUIRE(marked.exit_code == 0);
  const Json j = Json::parse(marked.out);
  CHECK(j["vertices"] == 4);
  CHECK(j["classification"] == "sphere");
  CHECK(j["byte_order_mark"] == true);
}
