// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/write_cover.h>

#include <ReSy/IO/read_triangle_soup.h>

#include "cover_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

namespace {

std::string contents(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ReSy::Cover_layout pairwise_layout(int n)
{
  const ReSy::Branched_cover cover = cover_test::cover_of(cover_test::sphere_with_two_groups(n, 16, 0.3, 4));
  ReSy::Cover_cut_graph cut;
  ReSy::Cover_cut_options polygonal;
  polygonal.polygonal = true;
  REQUIRE(ReSy::compute_cover_cut_graph(cover.base, cut, polygonal) == ReSy::Error_code::OK);
  ReSy::Cover_layout_options options;
  options.kind = ReSy::Cover_layout_kind::PAIRWISE;
  options.count_self_intersections = false;
  ReSy::Cover_layout layout;
  REQUIRE(ReSy::compute_cover_layout(cover, cut, options, layout) == ReSy::Error_code::OK);
  return layout;
}

} // namespace

TEST_CASE("write_cover_layout: OBJ groups and materials per layer, PLY face colours, both read back glued by index",
          "[unit]")
{
  const ReSy::Cover_layout layout = pairwise_layout(3);
  const cover_test::Counts expected = cover_test::counts_of(layout.soup);
  for(const char* extension : {".obj", ".ply"}) {
    INFO(extension);
    const std::string path = ReSy_test::temporary_path(extension);
    ReSy::Error_detail detail;
    REQUIRE(ReSy::write_cover_layout(path, layout, &detail) == ReSy::Error_code::OK);
    CHECK_FALSE(std::ifstream(path + ".resy-tmp").good());
    ReSy::Triangle_soup soup;
    ReSy::Read_report report;
    REQUIRE(ReSy::read_triangle_soup(path, soup, report) == ReSy::Error_code::OK);
    const cover_test::Counts read = cover_test::counts_of(soup);
    CHECK(read.vertices == expected.vertices);
    CHECK(read.faces == expected.faces);
    CHECK(read.euler_characteristic == expected.euler_characteristic);
    CHECK(read.components == expected.components);
    CHECK(read.orientable == expected.orientable);
    const std::string text = contents(path);
    if(std::string(extension) == ".obj") {
      for(const char* group :
          {"g sheet_0\n", "g sheet_1\n", "g sheet_2\n", "g tube_0\n", "usemtl sheet_2\n", "mtllib "})
        CHECK(text.find(group) != std::string::npos);
      const std::string mtl = contents(path.substr(0, path.size() - 4) + ".mtl");
      CHECK(mtl.find("newmtl sheet_0\nKd ") != std::string::npos);
      CHECK(mtl.find("newmtl tube_5\nKd ") != std::string::npos);
    } else {
      CHECK(text.find("property uchar red") != std::string::npos);
    }
  }
}

TEST_CASE("write_cover_layout: refuses unknown formats and unwritable places", "[unit]")
{
  const ReSy::Cover_layout layout = pairwise_layout(2);
  ReSy::Error_detail detail;
  CHECK(ReSy::write_cover_layout(ReSy_test::temporary_path(".stl"), layout, &detail) ==
        ReSy::Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(ReSy::write_cover_layout("/nonexistent-folder/cover.obj", layout, &detail) ==
        ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
}
