// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Read + double cover + topology report of a large soup, against what a CGAL user does today
// (read_polygon_soup + orient_polygon_soup + polygon_soup_to_polygon_mesh). One mode per process,
// so that the peak memory of each path is its own: see bench/run_surface_bench.sh.
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/surface/Orientation_double_cover.h>
#include <ReSy/surface/Topology_report.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double peak_megabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.;
}

// A figure-8 Klein bottle or a torus grid with nu x nv quads, a random 30% of triangles reversed.
ReSy::Triangle_soup make_grid(bool klein, int nu, int nv)
{
  ReSy::Triangle_soup soup;
  const double pi = std::acos(-1.);
  soup.points.resize(static_cast<std::size_t>(nu) * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      if(klein) {
        const double c = 3 + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
        soup.points[i * nv + j] = {c * std::cos(u), c * std::sin(u),
                                   std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v)};
      } else {
        const double r = 2 + 0.7 * std::cos(v);
        soup.points[i * nv + j] = {r * std::cos(u), r * std::sin(u), 0.7 * std::sin(v)};
      }
    }
  auto id = [&](int i, int j) {
    j %= nv;
    if(i == nu) {
      i = 0;
      if(klein)
        j = (nv - j) % nv;
    }
    return static_cast<std::uint32_t>(i * nv + j);
  };
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> coin(0., 1.);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      ReSy::Triangle_indices a{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, b{id(i, j), id(i + 1, j + 1), id(i, j + 1)};
      if(coin(rng) < 0.3)
        std::swap(a[1], a[2]);
      if(coin(rng) < 0.3)
        std::swap(b[1], b[2]);
      soup.triangles.push_back(a);
      soup.triangles.push_back(b);
    }
  return soup;
}

int run_resy(const std::string& path)
{
  const double t0 = now();
  ReSy::Triangle_soup soup;
  ReSy::Read_report read;
  if(ReSy::read_triangle_soup(path, soup, read) != ReSy::Error_code::OK) {
    std::cerr << "read failed: " << read.error.message << "\n";
    return 1;
  }
  const double t1 = now();
  std::shared_ptr<const ReSy::Surface> surface;
  if(ReSy::make_surface(std::move(soup), surface) != ReSy::Error_code::OK)
    return 1;
  const auto& cover = surface->double_cover(); // the Surface_mesh is built on first use
  const double t2 = now();
  const auto report = ReSy::compute_topology_report(*surface);
  const double t3 = now();
  std::cout << "resy  read " << t1 - t0 << " s, cover (connectivity + Surface_mesh of "
            << cover.cover().number_of_faces() << " faces) " << t2 - t1 << " s, report " << t3 - t2 << " s, total "
            << t3 - t0 << " s, peak " << peak_megabytes() << " MB; " << report.classification << ", chi "
            << report.euler_characteristic << "\n";
  return 0;
}

int run_cgal(const std::string& path)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const double t0 = now();
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons))
    return 1;
  const double t1 = now();
  const bool orientable = CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  const double t2 = now();
  CGAL::Surface_mesh<Point> mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const double t3 = now();
  std::cout << "cgal  read " << t1 - t0 << " s, orient_polygon_soup " << t2 - t1 << " s, polygon_soup_to_polygon_mesh "
            << t3 - t2 << " s, total " << t3 - t0 << " s, peak " << peak_megabytes() << " MB; "
            << (orientable ? "orientable" : "not orientable: vertices duplicated") << ", " << points.size()
            << " vertices after\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: bench_surface generate-klein|generate-torus FILE [TRIANGLES] | resy FILE | cgal FILE\n";
    return 2;
  }
  const std::string mode = argv[1], path = argv[2];
  if(mode == "generate-klein" || mode == "generate-torus") {
    const long triangles = argc > 3 ? std::atol(argv[3]) : 1000000;
    const int nv = static_cast<int>(std::sqrt(triangles / 4.)), nu = static_cast<int>(triangles / (2 * nv));
    const auto soup = make_grid(mode == "generate-klein", nu, nv);
    if(ReSy::write_triangle_soup(path, soup) != ReSy::Error_code::OK)
      return 1;
    std::cout << "wrote " << soup.triangles.size() << " triangles to " << path << "\n";
    return 0;
  }
  return mode == "resy" ? run_resy(path) : mode == "cgal" ? run_cgal(path) : 2;
}
