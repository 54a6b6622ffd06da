// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/field_io.h>
#include <ReSy/field/solve_reflection_field.h>

#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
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
  REQUIRE(ReSy::compute_designed_field(surface,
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

TEST_CASE("read_reflection_field: refuses foreign, truncated and malformed files with the line", "[field][io][robustness]")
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

  // A garbage number on the first value line (line 8: header, 2 comments, 4 keys, 'values').
  std::string garbage = text;
  const auto at = garbage.find("values\n") + 7;
  garbage.replace(at, garbage.find(' ', at) - at, "1.2.3");
  std::istringstream bad(garbage);
  CHECK(ReSy::read_reflection_field(bad, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(report.line == 9);
  CHECK(report.message.find("1.2.3") != std::string::npos);

  std::istringstream not_a_field("OFF\n3 1 0\n");
  CHECK(ReSy::read_reflection_field(not_a_field, surface, back, report) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  std::string nan_text = text;
  nan_text.replace(at, nan_text.find(' ', at) - at, "nan");
  std::istringstream with_nan(nan_text);
  CHECK(ReSy::read_reflection_field(with_nan, surface, back, report) == ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
  CHECK(ReSy::read_reflection_field("/nonexistent/field.txt", surface, back, report) == ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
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
    {"regular face 3 1 1 1 direction 1 0\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "missing a direction component"},
    {"regular face 3 1 1 1 direction 1 0 0 colour red\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "unknown option 'colour'"},
    {"regular face 3 1 -1 1 direction 1 0 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "barycentric"},
    {"regular face 3 1 1 1 direction 1 0 0 weight -2\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "weight"},
    {"symmetry 0\n", ReSy::Error_code::ERROR_INVALID_ARGUMENT, 1, "symmetry"},
    {"regular sphere 3\n", ReSy::Error_code::ERROR_MALFORMED_FILE, 1, "unknown location 'sphere'"},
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
      const double length = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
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
