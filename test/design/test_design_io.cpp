// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/design_io.h>

#include <ReSy/IO/read_triangle_soup.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

TEST_CASE("write_soup_atomically: the file appears whole, no temporary is left", "[design][unit]")
{
  const std::string dir = ReSy_test::temporary_path("_atomic");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/out.obj";
  const ReSy::Triangle_soup soup = design_test::shape_soup("mobius", 8);
  REQUIRE(ReSy::write_soup_atomically(path, soup) == ReSy::Error_code::OK);
  ReSy::Triangle_soup back;
  ReSy::Read_report read;
  REQUIRE(ReSy::read_triangle_soup(path, back, read) == ReSy::Error_code::OK);
  CHECK(back.triangles == soup.triangles);
  CHECK(back.points == soup.points);
  REQUIRE(ReSy::write_text_atomically(dir + "/note.txt", "hello\n") == ReSy::Error_code::OK);
  std::size_t files = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir)) {
    CHECK(entry.path().filename().string().find("resy-tmp") == std::string::npos);
    ++files;
  }
  CHECK(files == 2);
  CHECK(ReSy::write_soup_atomically(dir + "/out.xyz", soup) == ReSy::Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(ReSy::write_soup_atomically(dir + "/missing/out.obj", soup) != ReSy::Error_code::OK);
  std::filesystem::remove_all(dir);
}

TEST_CASE("check_output_path: an output that names an input is refused, however it is spelled", "[design][unit]")
{
  const std::string dir = ReSy_test::temporary_path("_same");
  std::filesystem::create_directories(dir);
  const std::string input = dir + "/in.obj";
  std::ofstream(input) << "v 0 0 0\n";
  ReSy::Error_detail detail;
  CHECK(ReSy::check_output_path(input, {input}, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::check_output_path(dir + "/./in.obj", {input}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::check_output_path(dir + "/../" + std::filesystem::path(dir).filename().string() + "/in.obj", {input}) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::check_output_path(dir + "/out.obj", {input, ""}) == ReSy::Error_code::OK);
  std::filesystem::remove_all(dir);
}
