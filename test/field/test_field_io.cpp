// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/field_io.h>
#include <ReSy/field/solve_reflection_field.h>

#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

ReSy::Reflection_field designed_klein(std::shared_ptr<const ReSy::Field_surface>& surface, int n)
{
  surface = field_test::surface_of(ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 12, 8), 0.5, 1));
  ReSy::Field_options options;
  options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_designed_field(
              surface,
              {ReSy::Design_element::singular(ReSy::Surface_location::in_face(10, {0.2, 0.3, 0.5}), 1),
               ReSy::Design_element::regular(ReSy::Surface_location::at_vertex(40), {0., 0., 1.})},
              options, field, report) == ReSy::Error_code::OK);
  return field;
}

} // namespace

TEST_CASE("write_reflection_field: a written field reads back bit for bit", "[field][io]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  for(int n : {1, 4}) {
    const ReSy::Reflection_field field = designed_klein(surface, n);
    ReSy::Singularity_report singularities;
    REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
    const std::string path = ReSy_test::temporary_path(".field");
    REQUIRE(ReSy::write_reflection_field(path, field, &singularities) == ReSy::Error_code::OK);
    ReSy::Reflection_field back;
    ReSy::Error_detail report;
    REQUIRE(ReSy::read_reflection_field(path, surface, back, report) == ReSy::Error_code::OK);
    CHECK(back.symmetry() == n);
    CHECK(back.representatives() == field.representatives()); // exact: 17 significant digits
    ReSy::Singularity_report again;
    REQUIRE(ReSy::compute_singularities(back, again) == ReSy::Error_code::OK);
    CHECK(again.face_numerators == singularities.face_numerators);
  }
}

TEST_CASE("read_reflection_field: refuses foreign, truncated and malformed files with the line",
          "[field][io][robustness]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 4);
  std::ostringstream out;
  REQUIRE(ReSy::write_reflection_field(out, field) == ReSy::Error_code::OK);
  const std::string text = out.str();
  ReSy::Reflection_field back;
  ReSy::Error_detail report;

  // Another mesh.
  const auto other = field_test::surface_of(ReSy_test::octahedron());
  std::istringstream foreign(text);
  CHECK(ReSy::read_reflection_field(foreign, other, back, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(report.message.find("vertices") != std::string::npos);

  // Cut in the middle of the values.
  std::istringstream truncated(text.substr(0, text.size() / 2));
  CHECK(ReSy::read_reflection_field(truncated, surface, back, report) == ReSy::Error_code::ERROR_TRUNCATED_FILE);

  // A garbage number on the first value line (line 10: header, 2 comments, 5 keys, 'values').
  std::string garbage = text;
  const auto at = garbage.find("values\n") + 7;
  garbage.replace(at, garbage.find(' ', at) - at, "1.2.3");
  std::istringstream bad(garbage);
  CHECK(ReSy::read_reflection_field(bad, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(report.line == 10);
  CHECK(report.message.find("1.2.3") != std::string::npos);

  std::istringstream not_a_field("OFF\n3 1 0\n");
  CHECK(ReSy::read_reflection_field(not_a_field, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  std::string nan_text = text;
  nan_text.replace(at, nan_text.find(' ', at) - at, "nan");
  std::istringstream with_nan(nan_text);
  CHECK(ReSy::read_reflection_field(with_nan, surface, back, report) == ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
  CHECK(ReSy::read_reflection_field("/nonexistent/field.txt", surface, back, report) ==
        ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
}

TEST_CASE("read_design_elements: parses the documented constraint format", "[field][io]")
{
  const auto surface = field_test::surface_of(ReSy_test::grid_surface("klein", 12, 8));
  std::istringstream in("# design of a Klein bottle\n"
                        "symmetry 4\n"
                        "regular face 3 0.2 0.3 0.5 direction 1 0 0\n"
                        "regular vertex 7 direction 0 1 0 weight 2.5   # soft\n"
                        "\n"
                        "singular face 10 1 1 1 index -1\n"
                        "singular vertex 20 index 4 direction 0 0 1 rings 2\n"
                        "regular point 3.01 0 0.02 direction 0 1 0\n");
  std::vector<ReSy::Design_element> elements;
  int symmetry = 0;
  ReSy::Error_detail report;
  REQUIRE(ReSy::read_design_elements(in, *surface, elements, symmetry, report) == ReSy::Error_code::OK);
  CHECK(symmetry == 4);
  REQUIRE(elements.size() == 5);
  CHECK(elements[0].kind == ReSy::Design_element_kind::REGULAR);
  CHECK(elements[0].location.kind == ReSy::Surface_location::Kind::FACE);
  CHECK(elements[0].location.index == 3);
  CHECK(elements[0].location.barycentric[2] == 0.5);
  CHECK(elements[0].weight == 0.);
  CHECK(elements[1].location.kind == ReSy::Surface_location::Kind::VERTEX);
  CHECK(elements[1].weight == 2.5);
  CHECK(elements[2].kind == ReSy::Design_element_kind::SINGULAR);
  CHECK(elements[2].index_numerator == -1);
  CHECK(elements[3].index_numerator == 4);
  CHECK(elements[3].rings == 2);
  CHECK(elements[3].direction[2] == 1.);
  // The point (3.01, 0, 0.02) is nearest to grid vertex 0, which sits at (3, 0, 0).
  CHECK(elements[4].location.kind == ReSy::Surface_location::Kind::VERTEX);
  CHECK(elements[4].location.index == 0);

  // Writing and reading again gives the same elements.
  std::ostringstream out;
  REQUIRE(ReSy::write_design_elements(out, elements, symmetry) == ReSy::Error_code::OK);
  std::istringstream again(out.str());
  std::vector<ReSy::Design_element> back;
  int symmetry_back = 0;
  REQUIRE(ReSy::read_design_elements(again, *surface, back, symmetry_back, report) == ReSy::Error_code::OK);
  REQUIRE(back.size() == elements.size());
  CHECK(symmetry_back == 4);
  for(std::size_t q = 0; q < back.size(); ++q) {
    CHECK(back[q].kind == elements[q].kind);
    CHECK(back[q].location.index == elements[q].location.index);
    CHECK(back[q].location.barycentric == elements[q].location.barycentric);
    CHECK(back[q].direction == elements[q].direction);
    CHECK(back[q].index_numerator == elements[q].index_numerator);
    CHECK(back[q].weight == elements[q].weight);
    CHECK(back[q].rings == elements[q].rings);
  }
}

TEST_CASE("read_design_elements: garbage gives a clear error naming the line", "[field][io][robustness]")
{
  const auto surface = field_test::surface_of(ReSy_test::grid_surface("klein", 12, 8));
  struct Case
  {
    const char* text;
    ReSy::Error_code code;
    std::size_t line;
    const char* words;
  };
  const std::vector<Case> cases = {
      {"regular face 3 0.2 0.3 zz direction 1 0 0\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "'zz'"},
      {"# ok\nbanana face 3\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 2, "unknown keyword 'banana'"},
      {"regular face 999 1 0 0 direction 1 0 0\n", ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE, 1, "face 999"},
      {"regular vertex -1 direction 1 0 0\n", ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE, 1, "vertex -1"},
      {"singular face 3 1 1 1\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "needs 'index k'"},
      {"singular face 3 1 1 1 index 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "nonzero"},
      {"regular face 3 1 1 1\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "needs 'direction"},
      {"regular face 3 1 1 1 direction 0 0 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "nonzero"},
      {"regular face 3 1 1 1 direction 1 nan 0\n", ReSy::Error_code::ERROR_NON_FINITE_COORDINATE, 1, "not finite"},
      {"regular face 3 1 1 1 direction 1 0\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1,
       "missing a direction component"},
      {"regular face 3 1 1 1 direction 1 0 0 colour red\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1,
       "unknown option 'colour'"},
      {"regular face 3 1 -1 1 direction 1 0 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "barycentric"},
      {"regular face 3 1 1 1 direction 1 0 0 weight -2\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "weight"},
      {"symmetry 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "symmetry"},
      {"regular sphere 3\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "unknown location 'sphere'"},
      {"# far away: squared distances overflow\nregular point 1e200 1e200 1e200 direction 1 0 0\n",
       ReSy::Error_code::ERROR_INVALID_ARGUMENT, 2, "too far away"},
      {"\x01\x02\x03 garbage\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "unknown keyword"}};
  for(const Case& c : cases) {
    INFO(c.text);
    std::istringstream in(c.text);
    std::vector<ReSy::Design_element> elements;
    int symmetry = 0;
    ReSy::Error_detail report;
    CHECK(ReSy::read_design_elements(in, *surface, elements, symmetry, report) == c.code);
    CHECK(report.line == c.line);
    INFO(report.message);
    CHECK(report.message.find(c.words) != std::string::npos);
  }
}

TEST_CASE("write_field_glyphs: N segments per vertex, a fraction of the mean edge long", "[field][io]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 3);
  const std::string obj = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_field_glyphs(obj, field, 0.25) == ReSy::Error_code::OK);
  std::ifstream in(obj);
  std::vector<std::array<double, 3>> v;
  std::size_t lines = 0;
  for(std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if(tag == "v") {
      std::array<double, 3> p{};
      words >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if(tag == "l") {
      std::size_t a = 0, b = 0;
      words >> a >> b;
      REQUIRE(b == a + 1);
      const auto &p = v.at(a - 1), &q = v.at(b - 1);
      const double length =
          std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      CHECK(length == Approx(0.25 * surface->mean_edge_length()).epsilon(1e-6));
      ++lines;
    }
  }
  CHECK(lines == 3 * surface->number_of_used_vertices());
  CHECK(v.size() == 2 * lines);
  const std::string ply = ReSy_test::temporary_path(".ply");
  REQUIRE(ReSy::write_field_glyphs(ply, field) == ReSy::Error_code::OK);
  std::ifstream pin(ply);
  const std::string header((std::istreambuf_iterator<char>(pin)), std::istreambuf_iterator<char>());
  CHECK(header.find("element edge " + std::to_string(lines)) != std::string::npos);
  CHECK(ReSy::write_field_glyphs(ReSy_test::temporary_path(".svg"), field) == ReSy::Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(ReSy::write_field_glyphs("/nonexistent/dir/glyphs.obj", field) == ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
}

TEST_CASE("read_reflection_field: a field is refused on the same mesh stored with other triangles",
          "[field][io][robustness]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 4);
  const std::string path = ReSy_test::temporary_path(".field");
  REQUIRE(ReSy::write_reflection_field(path, field) == ReSy::Error_code::OK);
  const ReSy::Triangle_soup& soup = surface->soup();
  ReSy::Reflection_field back;
  ReSy::Error_detail report;

  // the same points and triangles, each stored with other vertex orders, or in another order: the
  // counts agree, the field's frames do not
  ReSy::Triangle_soup reversed = ReSy_test::randomly_reversed(soup, 0.5, 7);
  ReSy::Triangle_soup rotated = soup;
  std::swap(rotated.triangles[3][0], rotated.triangles[3][1]);
  std::swap(rotated.triangles[3][1], rotated.triangles[3][2]); // a cyclic shift of one triangle: same orientation
  ReSy::Triangle_soup renumbered = soup;
  std::swap(renumbered.triangles.front(), renumbered.triangles.back());
  for(const ReSy::Triangle_soup* other : {&reversed, &rotated, &renumbered}) {
    const auto restored = field_test::surface_of(*other);
    CHECK(ReSy::read_reflection_field(path, restored, back, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    INFO(report.message);
    CHECK(report.message.find("fingerprint") != std::string::npos);
  }

  // coordinates do not enter: a moved and scaled copy reads the field
  ReSy::Triangle_soup moved = soup;
  for(auto& p : moved.points)
    p = {3. * p[0] + 1., 3. * p[1] - 2., 3. * p[2]};
  REQUIRE(ReSy::read_reflection_field(path, field_test::surface_of(moved), back, report) == ReSy::Error_code::OK);
  CHECK(back.representatives() == field.representatives());
}

TEST_CASE("triangle_soup_fingerprint: the documented FNV-1a of the counts and the stored indices", "[field][io]")
{
  // values computed independently with the Python lines of doc/field_file_format.md
  ReSy::Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}};
  CHECK(ReSy::triangle_soup_fingerprint(soup) == 0xf1d762bcd7df3454ull);
  soup.triangles = {{0, 2, 1}};
  CHECK(ReSy::triangle_soup_fingerprint(soup) == 0x72d747bc2325a6c4ull);
  soup.points.push_back({0, 0, 1});
  soup.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  CHECK(ReSy::triangle_soup_fingerprint(soup) == 0x16e9a0d6c0e2b995ull);
}

TEST_CASE("read_reflection_field: version-1 files without a fingerprint are read on counts, and say so", "[field][io]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 4);
  std::ostringstream out;
  REQUIRE(ReSy::write_reflection_field(out, field) == ReSy::Error_code::OK);
  const std::string text = out.str();
  REQUIRE(text.rfind("RESY_FIELD 2\n", 0) == 0);
  const auto key = text.find("fingerprint ");
  REQUIRE(key != std::string::npos);
  const std::string without = text.substr(0, key) + text.substr(text.find('\n', key) + 1);
  ReSy::Reflection_field back;
  ReSy::Error_detail report;
  ReSy::Field_file_info info;

  std::istringstream current(text);
  REQUIRE(ReSy::read_reflection_field(current, surface, back, report, &info) == ReSy::Error_code::OK);
  CHECK(info.version == 2);
  CHECK(info.has_fingerprint);
  CHECK(info.fingerprint == ReSy::triangle_soup_fingerprint(surface->soup()));

  std::istringstream old("RESY_FIELD 1" + without.substr(12));
  REQUIRE(ReSy::read_reflection_field(old, surface, back, report, &info) == ReSy::Error_code::OK);
  CHECK(info.version == 1);
  CHECK_FALSE(info.has_fingerprint);
  CHECK(back.representatives() == field.representatives());

  std::istringstream missing(without);
  CHECK(ReSy::read_reflection_field(missing, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(report.message.find("fingerprint") != std::string::npos);
  std::string bad = text;
  bad.replace(key + 12, 16, "not-hexadecimal!");
  std::istringstream malformed(bad);
  CHECK(ReSy::read_reflection_field(malformed, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(report.line == 8);
}

TEST_CASE("field files and constraint files may begin with a UTF-8 byte-order mark", "[field][io]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 4);
  std::ostringstream out;
  REQUIRE(ReSy::write_reflection_field(out, field) == ReSy::Error_code::OK);
  std::istringstream marked("\xEF\xBB\xBF" + out.str());
  ReSy::Reflection_field back;
  ReSy::Error_detail report;
  REQUIRE(ReSy::read_reflection_field(marked, surface, back, report) == ReSy::Error_code::OK);
  CHECK(back.representatives() == field.representatives());

  std::istringstream constraints("\xEF\xBB\xBFsymmetry 4\nregular vertex 3 direction 1 0 0\n");
  std::vector<ReSy::Design_element> elements;
  int symmetry = 0;
  REQUIRE(ReSy::read_design_elements(constraints, *surface, elements, symmetry, report) == ReSy::Error_code::OK);
  CHECK(symmetry == 4);
  CHECK(elements.size() == 1);
}

TEST_CASE("field writers keep the previous file when a write fails half way", "[field][io][robustness]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  const ReSy::Reflection_field field = designed_klein(surface, 4);
  const std::string dir = ReSy_test::temporary_path("_dir");
  std::filesystem::create_directories(dir);
  for(const std::string name : {"field.txt", "glyphs.obj", "glyphs.ply"}) {
    INFO(name);
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "previous";
    const int result = ReSy_test::run_with_file_size_limit(2048, [&] {
      return static_cast<int>(name == "field.txt" ? ReSy::write_reflection_field(path, field)
                                                  : ReSy::write_field_glyphs(path, field));
    });
    CHECK(result == static_cast<int>(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE));
    std::ifstream in(path);
    CHECK(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()) == "previous");
  }
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"field.txt", "glyphs.obj", "glyphs.ply"});
}
