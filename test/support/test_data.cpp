// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "test_data.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <algorithm>
#include <csignal>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ReSy_test {

std::optional<std::string> external_mesh(const std::string& name)
{
  namespace fs = std::filesystem;
  if(const char* env = std::getenv("RESY_EXTERNAL_DATA")) {
    const fs::path p = fs::path(env) / name;
    if(fs::exists(p))
      return p.string();
  }
  const fs::path p = fs::path(RESY_DEFAULT_EXTERNAL_DATA) / name;
  if(fs::exists(p))
    return p.string();
  return std::nullopt;
}

bool external_data_required()
{
  const char* env = std::getenv("RESY_REQUIRE_EXTERNAL_DATA");
  return env != nullptr && *env != '\0' && std::string(env) != "0";
}

std::string temporary_path(const std::string& suffix)
{
  // The process id alone is not enough: ids are reused, and an earlier run may have left a file (or a
  // folder) of the same name. A random token per process and a check that the name is free are.
  static std::atomic<int> counter{0};
  static const std::string token = std::to_string(std::random_device{}() % 1000000u);
  const auto dir = std::filesystem::temp_directory_path() / "resy_tests";
  std::filesystem::create_directories(dir);
  for(;;) {
    const auto path = dir / ("t" + std::to_string(::getpid()) + "_" + token + "_" + std::to_string(counter++) + suffix);
    if(!std::filesystem::exists(std::filesystem::symlink_status(path)))
      return path.string();
  }
}

int run_with_file_size_limit(std::size_t max_file_bytes, const std::function<int()>& body)
{
  const pid_t child = ::fork();
  if(child < 0)
    throw std::runtime_error("fork failed");
  if(child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(max_file_bytes);
    int result = 255;
    if(::setrlimit(RLIMIT_FSIZE, &limit) == 0)
      result = body();
    ::_exit(result & 0xff);
  }
  int status = 0;
  if(::waitpid(child, &status, 0) != child || !WIFEXITED(status))
    return -1;
  return WEXITSTATUS(status);
}

std::vector<std::string> folder_entries(const std::string& dir)
{
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

ReSy::Triangle_soup randomly_reversed(const ReSy::Triangle_soup& soup, double fraction, std::uint32_t seed)
{
  ReSy::Triangle_soup out = soup;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coin(0., 1.);
  for(auto& t : out.triangles)
    if(coin(rng) < fraction)
      std::swap(t[1], t[2]);
  return out;
}

ReSy::Triangle_soup grid_surface(const std::string& kind, int nu, int nv)
{
  const bool wrap_u = kind != "disk";
  const bool wrap_v = kind == "torus" || kind == "klein";
  const bool flip_u = kind == "mobius" || kind == "klein";
  if(kind != "disk" && kind != "cylinder" && kind != "torus" && kind != "mobius" && kind != "klein")
    throw std::invalid_argument("grid_surface: unknown kind " + kind);

  // Representative of grid node (i, j) after the identifications, by index only.
  auto canonical = [&](int i, int j) {
    if(wrap_v && j == nv)
      j = 0;
    if(wrap_u && i == nu) {
      i = 0;
      if(flip_u)
        j = wrap_v ? (nv - j) % nv : nv - j;
    }
    return std::pair<int, int>(i, j);
  };
  const int rows = wrap_v ? nv : nv + 1;
  auto id = [&](int i, int j) {
    const auto [a, b] = canonical(i, j);
    return static_cast<std::uint32_t>(a * rows + b);
  };

  ReSy::Triangle_soup soup;
  const int columns = wrap_u ? nu : nu + 1;
  soup.points.resize(static_cast<std::size_t>(columns) * rows);
  const double pi = std::acos(-1.);
  for(int i = 0; i < columns; ++i)
    for(int j = 0; j < rows; ++j) {
      const double u = 2 * pi * i / nu, v = static_cast<double>(j) / nv;
      ReSy::Point_3d p;
      if(kind == "disk")
        p = {static_cast<double>(i) / nu, v, 0.};
      else if(kind == "cylinder")
        p = {std::cos(u), std::sin(u), v};
      else if(kind == "torus") {
        const double w = 2 * pi * v, r = 2 + 0.7 * std::cos(w);
        p = {r * std::cos(u), r * std::sin(u), 0.7 * std::sin(w)};
      } else if(kind == "mobius") {
        const double s = 2 * v - 1, r = 1 + 0.5 * s * std::cos(u / 2);
        p = {r * std::cos(u), r * std::sin(u), 0.5 * s * std::sin(u / 2)};
      } else { // figure-8 Klein bottle immersion
        const double w = 2 * pi * v, c = 3 + std::cos(u / 2) * std::sin(w) - std::sin(u / 2) * std::sin(2 * w);
        p = {c * std::cos(u), c * std::sin(u), std::sin(u / 2) * std::sin(w) + std::cos(u / 2) * std::sin(2 * w)};
      }
      soup.points[static_cast<std::size_t>(i) * rows + j] = p;
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      soup.triangles.push_back({a, b, c});
      soup.triangles.push_back({a, c, d});
    }
  return soup;
}

} // namespace ReSy_test
