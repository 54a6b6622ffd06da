// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/Corner_uv_map.h>

#include "synthesis_test_support.h"
#include "surface_of.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

using synthesis_test::mapped;
using synthesis_test::shape;

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void spit(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
}

} // namespace

TEST_CASE("check_corner_uv_map: a seamless map has a transition on every edge - reflecting exactly on the seam",
          "[unit][synthesis][nonorientable]")
{
  for(int n : {4, 6}) {
    INFO("N = " << n);
    const auto m = mapped(ReSy_test::randomly_reversed(shape("klein-figure8", 14), 0.4, 3), n);
    ReSy::Uv_map_check check;
    REQUIRE(ReSy::check_corner_uv_map(m.base(), m.uv, check) == ReSy::Error_code::OK);
    CHECK(check.seamless);
    CHECK(check.interior_edges == m.base().number_of_edges()); // closed
    // the integer reconstruction agrees with what the param layer reports
    CHECK(check.reflection_transitions == m.map.report.reflection_transitions);
    CHECK(check.seam_edges == m.map.report.seam_edges);
    CHECK(check.reflection_transitions == check.seam_edges);
    CHECK(check.seam_edges > 0); // a Klein bottle has no section without seam
    CHECK(check.flipped_triangles == m.map.report.flipped_triangles);
    CHECK(check.cut_edges <= m.map.report.cut_edges);
  }
}

TEST_CASE("check_corner_uv_map: a changed corner value or a moved seam is found", "[unit][synthesis][nonorientable]")
{
  const auto m = mapped(shape("klein-figure8", 12), 4);
  {
    ReSy::Corner_uv_map broken = m.uv;
    broken.corner_numerator[7][0] += 1; // 2^-20 of a cell
    ReSy::Uv_map_check check;
    REQUIRE(ReSy::check_corner_uv_map(m.base(), broken, check) == ReSy::Error_code::OK);
    CHECK_FALSE(check.seamless);
    CHECK(check.first_bad_edge != ReSy::Surface::invalid);
  }
  {
    // the map's values are kept but the section changes: reflections no longer sit on the seam
    ReSy::Corner_uv_map moved = m.uv;
    moved.section.flip(0u);
    ReSy::Uv_map_check check;
    REQUIRE(ReSy::check_corner_uv_map(m.base(), moved, check) == ReSy::Error_code::OK);
    CHECK_FALSE(check.seamless);
  }
  {
    ReSy::Corner_uv_map wrong = m.uv;
    wrong.corner_numerator.pop_back();
    ReSy::Uv_map_check check;
    CHECK(ReSy::check_corner_uv_map(m.base(), wrong, check) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  }
}

TEST_CASE("read_param_obj: the file of write_param_obj reads back exactly", "[unit][synthesis][nonorientable]")
{
  for(int n : {4, 6}) {
    INFO("N = " << n);
    const auto soup = ReSy_test::randomly_reversed(shape("klein-figure8", 12), 0.5, 7);
    const auto m = mapped(soup, n);
    const std::string path = ReSy_test::temporary_path(".obj");
    REQUIRE(ReSy::write_param_obj(path, m.base(), m.map) == ReSy::Error_code::OK);
    ReSy::Triangle_soup read;
    ReSy::Corner_uv_map uv;
    ReSy::Param_obj_info info;
    ReSy::Error_detail detail;
    const ReSy::Error_code code = ReSy::read_param_obj(path, read, uv, info, &detail);
    INFO(detail.message << " (line " << detail.line << ")");
    REQUIRE(code == ReSy::Error_code::OK);
    CHECK(info.n == n);
    CHECK(info.scale == Approx(m.map.scale).epsilon(1e-12));
    CHECK(read.points == m.base().points());
    CHECK(read.triangles == m.base().triangles());
    CHECK(uv.n == n);
    CHECK(uv.corner_numerator == m.map.corner_numerator); // bit for bit, also for N = 6
    for(std::uint32_t f = 0; f < m.base().number_of_faces(); ++f)
      REQUIRE(uv.section.is_reversed(f) == m.map.cut.section.is_reversed(f));
    std::remove(path.c_str());
  }
}

TEST_CASE("read_param_obj: anything write_param_obj does not write is refused with the line",
          "[unit][synthesis][robustness]")
{
  const auto m = mapped(shape("klein-figure8", 8), 4);
  const std::string good = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_param_obj(good, m.base(), m.map) == ReSy::Error_code::OK);
  const std::string text = slurp(good);
  struct Case
  {
    std::string name, text;
    ReSy::Error_code code;
  };
  const std::size_t vt = text.find("\nvt ") + 1;
  const std::size_t f = text.find("\nf ") + 1;
  std::vector<Case> cases = {
      {"no header", text.substr(text.find('\n') + 1), ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"empty", "", ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a vt that is no lattice value", text.substr(0, vt) + "vt 0.1 0.3\n" + text.substr(vt),
       ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a vt that is not a number", text.substr(0, vt) + "vt zero 1\n" + text.substr(vt),
       ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a non-finite coordinate", text.substr(0, vt) + "v nan 0 0\n" + text.substr(vt),
       ReSy::Error_code::ERROR_NON_FINITE_COORDINATE},
      {"a vertex index out of range", text.substr(0, f) + "f 99999/1 1/2 2/3\n" + text.substr(f),
       ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"a corner without texture index", text.substr(0, f) + "f 1 2 3\n" + text.substr(f),
       ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a quad", text.substr(0, f) + "f 1/1 2/2 3/3 4/4\n" + text.substr(f), ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a truncated file", text.substr(0, text.size() / 2), ReSy::Error_code::ERROR_MALFORMED_FILE},
      {"a foreign record", text + "o object\n", ReSy::Error_code::ERROR_MALFORMED_FILE},
  };
  for(const Case& c : cases) {
    INFO(c.name);
    const std::string path = ReSy_test::temporary_path(".obj");
    spit(path, c.text);
    ReSy::Triangle_soup soup;
    ReSy::Corner_uv_map uv;
    ReSy::Param_obj_info info;
    ReSy::Error_detail detail;
    CHECK(ReSy::read_param_obj(path, soup, uv, info, &detail) == c.code);
    CHECK_FALSE(detail.message.empty());
    CHECK(soup.triangles.empty());
    std::remove(path.c_str());
  }
  ReSy::Triangle_soup soup;
  ReSy::Corner_uv_map uv;
  ReSy::Param_obj_info info;
  CHECK(ReSy::read_param_obj(good + ".missing", soup, uv, info) == ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
  std::remove(good.c_str());
}

TEST_CASE("Corner_uv_map: reduced face coordinates differ from the exact ones by one lattice vector",
          "[unit][synthesis]")
{
  const auto m = mapped(shape("torus", 10), 4);
  for(std::uint32_t f = 0; f < m.base().number_of_faces(); ++f) {
    const auto reduced = m.uv.reduced_face_lattice(f);
    const auto x0 = m.uv.corner_lattice(3 * f);
    const double du = x0[0] - reduced[0][0], dv = x0[1] - reduced[0][1];
    REQUIRE(du == std::floor(du));
    REQUIRE(dv == std::floor(dv));
    REQUIRE(reduced[0][0] >= 0.);
    REQUIRE(reduced[0][0] < 1.);
    for(int k = 1; k < 3; ++k) {
      const auto x = m.uv.corner_lattice(3 * f + k);
      REQUIRE(x[0] - reduced[k][0] == du);
      REQUIRE(x[1] - reduced[k][1] == dv);
    }
  }
}
