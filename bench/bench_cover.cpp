// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Branched-cover benchmark (issue 17): the whole pipeline (field surface, smoothest N-field, face
// matchings, cover with its topology report, linear and polygonal cut graphs, the three layouts
// glued by index and checked) at about 50k triangles; time per stage, counts, machine load.
// Standalone (RESY_BUILD_BENCHMARKS).
// Usage: bench_cover [--small] [--self-intersections] (--small: about 10k triangles).
#include <ReSy/cover/Branched_cover.h>
#include <ReSy/cover/cover_cut_graph.h>
#include <ReSy/cover/cover_layout.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/shapes/generate_shape.h>

#include <chrono>
#include <cstdio>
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

bool layout(const ReSy::Branched_cover& cover, const ReSy::Cover_cut_graph& cut, ReSy::Cover_layout_kind kind,
            const char* name, bool self_intersections)
{
  ReSy::Cover_layout_options options;
  options.kind = kind;
  options.count_self_intersections = self_intersections;
  ReSy::Cover_layout l;
  ReSy::Error_detail detail;
  const auto t = Clock::now();
  const ReSy::Error_code code = ReSy::compute_cover_layout(cover, cut, options, l, &detail);
  std::printf("  layout %-10s %7.3f s  faces %7zu  chi %5ld  tubes %4zu  stations %3zu  same surface %s%s%s\n", name,
              since(t), l.soup.triangles.size(), l.topology.euler_characteristic, l.tubes.size(), l.stations.size(),
              l.matches_cover ? "yes" : "NO", self_intersections ? "  intersecting pairs " : "",
              self_intersections ? std::to_string(l.self_intersecting_pairs).c_str() : "");
  if(code != ReSy::Error_code::OK)
    std::printf("    %s\n", detail.message.c_str());
  return code == ReSy::Error_code::OK;
}

bool run(const char* shape, int resolution, int n, bool self_intersections)
{
  std::printf("%s, resolution %d, N = %d (load %s)\n", shape, resolution, n, load().c_str());
  const auto start = Clock::now();
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options shape_options;
  shape_options.resolution = resolution;
  if(ReSy::generate_shape(shape, soup, info, shape_options) != ReSy::Error_code::OK)
    return false;
  auto t = Clock::now();
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(ReSy::make_field_surface(soup, surface) != ReSy::Error_code::OK)
    return false;
  const double surface_seconds = since(t);
  t = Clock::now();
  ReSy::Field_options options;
  options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  if(ReSy::compute_smoothest_field(surface, options, field, report) != ReSy::Error_code::OK)
    return false;
  const double field_seconds = since(t);
  t = Clock::now();
  ReSy::Face_matchings matchings;
  if(ReSy::compute_face_matchings(*surface, field, matchings) != ReSy::Error_code::OK)
    return false;
  const double matching_seconds = since(t);
  t = Clock::now();
  ReSy::Branched_cover cover;
  ReSy::Error_detail detail;
  if(ReSy::compute_branched_cover(surface->surface_pointer(), matchings, cover, ReSy::Cover_options(), &detail) !=
     ReSy::Error_code::OK)
  {
    std::printf("  cover failed: %s\n", detail.message.c_str());
    return false;
  }
  const double cover_seconds = since(t);
  t = Clock::now();
  ReSy::Cover_cut_graph linear, polygonal;
  ReSy::Cover_cut_options polygon_options;
  polygon_options.polygonal = true;
  if(ReSy::compute_cover_cut_graph(cover.base, linear) != ReSy::Error_code::OK)
    return false;
  const double linear_seconds = since(t);
  t = Clock::now();
  if(ReSy::compute_cover_cut_graph(cover.base, polygonal, polygon_options) != ReSy::Error_code::OK)
    return false;
  const double polygonal_seconds = since(t);
  std::printf("  %zu triangles, %zu cones (%zu branch points), %zu refined edges\n", surface->number_of_faces(),
              matchings.cones.size(), cover.riemann_hurwitz.branch_points, cover.base.split_edges);
  std::printf("  field surface %.3f s, smoothest field %.3f s, matchings %.3f s, cover + topology report %.3f s\n",
              surface_seconds, field_seconds, matching_seconds, cover_seconds);
  std::printf("  cover: %zu faces, chi %ld (Riemann-Hurwitz %ld: %s), %zu components, %s\n", cover.number_of_faces(),
              cover.topology.euler_characteristic, cover.riemann_hurwitz.predicted,
              cover.riemann_hurwitz.holds ? "holds" : "FAILS", cover.topology.components,
              cover.topology.orientable == ReSy::Tristate::YES ? "orientable" : "non-orientable");
  std::printf(
      "  cut graph linear %.3f s (%zu groups, %zu paths, %zu loops), polygonal %.3f s (%zu paths, %s, %zu notes)\n",
      linear_seconds, linear.groups.size(), linear.paths.size(), linear.generator_loops, polygonal_seconds,
      polygonal.paths.size(), polygonal.all_involutions() ? "all involutions" : "NOT all involutions",
      polygonal.notes.size());
  const double pipeline = since(start);
  bool ok = layout(cover, linear, ReSy::Cover_layout_kind::COINCIDENT, "coincident", false);
  ok = layout(cover, linear, ReSy::Cover_layout_kind::DOCKING, "docking", self_intersections) && ok;
  if(polygonal.all_involutions())
    ok = layout(cover, polygonal, ReSy::Cover_layout_kind::PAIRWISE, "pairwise", self_intersections) && ok;
  std::printf("  pipeline to the cut graphs %.3f s; everything %.3f s\n\n", pipeline, since(start));
  return ok;
}

} // namespace

int main(int argc, char** argv)
{
  bool small = false, self_intersections = false;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--small"))
      small = true;
    else if(!std::strcmp(argv[i], "--self-intersections"))
      self_intersections = true;
    else {
      std::fprintf(stderr, "usage: bench_cover [--small] [--self-intersections]\n");
      return 2;
    }
  }
  // klein-figure8 and torus are 2n x n grids of quads: 4 n^2 triangles (n = 112: 50176)
  const int resolution = small ? 50 : 112;
  bool ok = run("klein-figure8", resolution, 4, self_intersections);
  ok = run("torus", resolution, 4, self_intersections) && ok;
  ok = run("klein-figure8", resolution, 3, self_intersections) && ok;
  return ok ? 0 : 1;
}
