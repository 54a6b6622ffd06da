// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// ReSy/render/Image.h: the RGBA raster and its PNG files.
#include <ReSy/render/Image.h>

#include "test_data.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

TEST_CASE("Image: filled on construction, set and at address the same pixel", "[render][unit]")
{
  ReSy::Image image(7, 5, {10, 20, 30, 40});
  REQUIRE(image.pixels.size() == 7u * 5u * 4u);
  CHECK_FALSE(image.empty());
  CHECK(ReSy::Image().empty());
  for(int y = 0; y < 5; ++y)
    for(int x = 0; x < 7; ++x)
      CHECK(image.at(x, y) == ReSy::Color_rgba8{10, 20, 30, 40});
  image.set(6, 4, {1, 2, 3, 4});
  CHECK(image.at(6, 4) == ReSy::Color_rgba8{1, 2, 3, 4});
  // row-major, top row first: the last pixel is the last four bytes
  CHECK(image.pixels[image.pixels.size() - 4] == 1);
  CHECK(image.at(5, 4) == ReSy::Color_rgba8{10, 20, 30, 40});
}

TEST_CASE("Image: write_png and read_png round-trip every byte, refusals are error codes", "[render][unit]")
{
  std::mt19937 random(7);
  ReSy::Image image(37, 23);
  for(auto& byte : image.pixels)
    byte = static_cast<std::uint8_t>(random() & 0xff);
  const std::string path = ReSy_test::temporary_path(".png");
  REQUIRE(ReSy::write_png(path, image) == ReSy::Error_code::OK);
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  CHECK(std::string(signature, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  ReSy::Image back;
  REQUIRE(ReSy::read_png(path, back) == ReSy::Error_code::OK);
  CHECK(back.width == 37);
  CHECK(back.height == 23);
  CHECK(back.pixels == image.pixels);
  std::remove(path.c_str());

  CHECK(ReSy::write_png("/nonexistent-folder/x.png", image) != ReSy::Error_code::OK);
  CHECK(ReSy::read_png("/nonexistent-folder/x.png", back) != ReSy::Error_code::OK);
  const std::string not_png = ReSy_test::temporary_path(".png");
  std::ofstream(not_png) << "OFF\n0 0 0\n";
  CHECK(ReSy::read_png(not_png, back) != ReSy::Error_code::OK);
  std::remove(not_png.c_str());
}
