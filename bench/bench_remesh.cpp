// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Remeshing benchmark (issue 14): quad remesh of klein-figure8 and a torus at about 50k triangles,
// end to end (smoothest 4-field, seamless map, extraction, Hausdorff distance), time per stage,
// flipped triangles of the map, inverted quads, counts and the identities. Standalone
// (RESY_BUILD_BENCHMARKS). Usage: bench_remesh [--small] [--faces-per-cell K] [--n 4|6]
// (--small: about 10k triangles).
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/remesh/remesh_surface.h>
#include <ReSy/shapes/generate_shape.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string load()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

bool run(const char* shape, int resolution, int n, double faces_per_cell)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options shape_options;
  shape_options.resolution = resolution;
  if(ReSy::generate_shape(shape, soup, info, shape_options) != ReSy::Error_code::OK)
    return false;
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(ReSy::make_field_surface(soup, surface) != ReSy::Error_code::OK)
    return false;
  const double surface_seconds = since(start);
  auto t = Clock::now();
  ReSy::Field_options field_options;
  field_options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report field_report;
  if(ReSy::compute_smoothest_field(surface, field_options, field, field_report) != ReSy::Error_code::OK)
    return false;
  const double field_seconds = since(t);
  ReSy::Remesh_options options;
  options.param.target_faces =
      static_cast<std::size_t>(static_cast<double>(surface->number_of_faces()) / faces_per_cell);
  ReSy::Polygon_soup out;
  ReSy::Seamless_map map;
  ReSy::Remesh_report r;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::remesh_surface(*surface, field, options, out, map, r, &detail);
  const double total = since(start) - r.seconds_distance;
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC; // all threads, distance included
  if(code != ReSy::Error_code::OK) {
    std::printf("| %s | %zu | FAILED: %s (flipped triangles %zu) |\n", shape, surface->number_of_faces(),
                detail.message.c_str(), map.report.flipped_triangles);
    return false;
  }
  const ReSy::Grid_mesh_report& m = r.mesh;
  const long chi = surface->euler_characteristic();
  long defect = 0;
  const long regular = n == 4 ? 4 : 6;
  for(std::size_t k = 0; k < m.output.interior_valence.size(); ++k)
    defect += (regular - static_cast<long>(k)) * static_cast<long>(m.output.interior_valence[k]);
  const bool identities =
      m.topology_preserved && static_cast<long>(m.faces) == m.expected_faces && defect == regular * chi;
  std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f | %.3f | %.2f | %.2f | %.2f | %zu | %zu | %zu | %zu | %zu | %.3f "
              "/ %.3f | %s | %s |\n",
              shape, surface->number_of_faces(), m.cones.size(), surface_seconds, field_seconds,
              r.seconds_map + r.seconds_matchings, r.seconds_extraction, r.seconds_distance, total, cpu,
              map.report.flipped_triangles, m.faces, m.vertices, m.inverted_faces, m.seam_edges,
              r.distance.max_distance, r.target_edge_length, identities ? "yes" : "NO", load().c_str());
  std::fflush(stdout);
  return identities;
}

} // namespace

int main(int argc, char** argv)
{
  bool small = false;
  double faces_per_cell = 8.;
  int n = 4;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--small") == 0)
      small = true;
    else if(std::strcmp(argv[i], "--faces-per-cell") == 0 && i + 1 < argc)
      faces_per_cell = std::atof(argv[++i]);
    else if(std::strcmp(argv[i], "--n") == 0 && i + 1 < argc)
      n = std::atoi(argv[++i]);
  }
  std::printf(
      "N = %d, one cell per %.1f triangles; total = surface + field + map + extraction (the distance is extra)\n", n,
      faces_per_cell);
  std::printf("| mesh | triangles | cones | surface s | field s | map s | extraction s | distance s | total s | CPU s "
              "(with distance) | flipped triangles | "
              "faces | vertices | inverted faces | seam edges | Hausdorff / edge | identities | load (1, 5, 15 min) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const int resolution = small ? 50 : 112;
  bool ok = run("klein-figure8", resolution, n, faces_per_cell);
  ok = run("torus", resolution, n, faces_per_cell) && ok;
  return ok ? 0 : 1;
}
