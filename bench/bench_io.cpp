// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Times the soup writers and readers on a generated grid of about 1,000,000 triangles with full-precision
// coordinates, and checks that every round trip is exact. Usage: bench_io [triangles] [directory]
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

ReSy::Triangle_soup make_grid(std::size_t triangles)
{
  const auto n = static_cast<std::uint32_t>(std::ceil(std::sqrt(triangles / 2.0)));
  ReSy::Triangle_soup soup;
  for(std::uint32_t i = 0; i <= n; ++i)
    for(std::uint32_t j = 0; j <= n; ++j) {
      const double u = i / double(n), v = j / double(n);
      soup.points.push_back({std::cos(7 * u) + u / 3, std::sin(5 * v) * u, std::exp(u - v) / 7});
    }
  auto id = [n](std::uint32_t i, std::uint32_t j) { return i * (n + 1) + j; };
  for(std::uint32_t i = 0; i < n; ++i)
    for(std::uint32_t j = 0; j < n; ++j) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return soup;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char** argv)
{
  const std::size_t triangles = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const std::string directory = argc > 2 ? argv[2] : "/tmp";
  const ReSy::Triangle_soup soup = make_grid(triangles);
  std::printf("soup: %zu points, %zu triangles\n", soup.points.size(), soup.triangles.size());

  struct Case
  {
    const char* name;
    const char* extension;
    bool binary;
  };
  const Case cases[] = {
      {"OFF", ".off", false}, {"OBJ", ".obj", false}, {"PLY ascii", ".ply", false}, {"PLY binary", ".ply", true}};
  int failures = 0;
  for(const Case& c : cases) {
    const std::string path = directory + "/resy_bench_io" + (c.binary ? "_binary" : "") + c.extension;
    ReSy::Write_options write_options;
    write_options.binary = c.binary;
    auto start = std::chrono::steady_clock::now();
    const ReSy::Error_code written = ReSy::write_triangle_soup(path, soup, write_options);
    const double write_seconds = seconds_since(start);
    ReSy::Triangle_soup back;
    ReSy::Read_report report;
    start = std::chrono::steady_clock::now();
    const ReSy::Error_code read = ReSy::read_triangle_soup(path, back, report);
    const double read_seconds = seconds_since(start);
    const bool exact = written == ReSy::Error_code::OK && read == ReSy::Error_code::OK && back.points == soup.points &&
                       back.triangles == soup.triangles;
    failures += exact ? 0 : 1;
    std::printf("%-11s write %.3f s  read %.3f s  %s  %s\n", c.name, write_seconds, read_seconds,
                ReSy::format_name(report.format), exact ? "exact" : "MISMATCH");
    std::remove(path.c_str());
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
