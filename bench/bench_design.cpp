// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Surface design benchmark and the Fig. 14 measurement (not a test: prints figures).
//   bench_design [resolution=112]   attach every part to a sphere of about 4 n² triangles (n = 112: 50k)
//   bench_design fig14              double curve versus seam before and after smoothing, with and without seam terms
#include <ReSy/design/attach_part.h>
#include <ReSy/design/seam_editing.h>
#include <ReSy/design/self_intersection_control.h>
#include <ReSy/design/smoothing.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/shapes/parametric_surfaces.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846;

std::shared_ptr<const ReSy::Surface> make(ReSy::Triangle_soup soup)
{
  std::shared_ptr<const ReSy::Surface> s;
  if(ReSy::make_surface(std::move(soup), s) != ReSy::Error_code::OK)
    std::exit(1);
  return s;
}

std::shared_ptr<const ReSy::Surface> shape(const std::string& name, int n)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = n;
  if(ReSy::generate_shape(name, soup, info, options) != ReSy::Error_code::OK)
    std::exit(1);
  return make(std::move(soup));
}

ReSy::Edge_loop latitude(const ReSy::Surface& s, int n, int j)
{
  std::vector<ReSy::Point_3d> points;
  for(int i = 0; i < 2 * n; ++i)
    points.push_back(ReSy::sphere_point(2. * pi * i / (2 * n), pi * j / n));
  ReSy::Edge_loop loop;
  ReSy::Error_detail detail;
  if(ReSy::make_loop_from_points(s, points, loop, ReSy::Loop_options(), nullptr, &detail) != ReSy::Error_code::OK) {
    std::fprintf(stderr, "loop: %s\n", detail.message.c_str());
    std::exit(1);
  }
  return loop;
}

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int attach_benchmark(int n)
{
  const auto t0 = std::chrono::steady_clock::now();
  const auto sphere = shape("sphere", n);
  const ReSy::Edge_loop loop = latitude(*sphere, n, n / 6);
  std::printf("sphere n = %d: %zu triangles, loop of %zu vertices (built in %.2f s)\n", n, sphere->number_of_faces(),
              loop.vertices.size(), seconds_since(t0));
  std::printf("%-13s %8s %9s %6s %12s %9s %9s %9s\n", "part", "faces", "chi", "orient", "pairs after", "s total",
              "s nocount", "s control");
  for(const auto& name : ReSy::part_names()) {
    ReSy::Part_kind kind;
    ReSy::part_kind_from_name(name, kind);
    double seconds[3] = {0., 0., 0.};
    ReSy::Design_report report;
    ReSy::Triangle_soup result;
    for(int mode = 0; mode < 3; ++mode) {
      ReSy::Design_options options;
      options.count_self_intersections = mode != 1;
      options.control = mode == 2;
      const auto t = std::chrono::steady_clock::now();
      ReSy::Design_report r;
      ReSy::Error_detail detail;
      const auto code = ReSy::attach_part(*sphere, loop, kind, options, result, r, &detail);
      seconds[mode] = seconds_since(t);
      if(code != ReSy::Error_code::OK)
        std::printf("  %s (mode %d): %s\n", name.c_str(), mode, detail.message.c_str());
      if(mode == 0)
        report = r;
    }
    std::printf("%-13s %8zu %9ld %6s %12ld %9.2f %9.2f %9.2f\n", name.c_str(), report.after.faces,
                report.after.euler_characteristic, report.after.orientable == ReSy::Tristate::YES ? "yes" : "no",
                report.self_intersecting_pairs_after, seconds[0], seconds[1], seconds[2]);
  }
  return 0;
}

struct Case
{
  std::string name;
  std::shared_ptr<const ReSy::Surface> surface;
};

ReSy::Triangle_soup attach_twice(ReSy::Part_kind kind, int n)
{
  const auto sphere = shape("sphere", n);
  ReSy::Triangle_soup once, twice;
  ReSy::Design_report report;
  if(ReSy::attach_part(*sphere, latitude(*sphere, n, 3), kind, ReSy::Design_options(), once, report) !=
     ReSy::Error_code::OK)
    std::exit(1);
  const auto s = make(once);
  if(ReSy::attach_part(*s, latitude(*s, n, n - 3), kind, ReSy::Design_options(), twice, report) != ReSy::Error_code::OK)
    std::exit(1);
  return twice;
}

// the same soup with the vertex orders of `section` (its seam as stored)
std::shared_ptr<const ReSy::Surface> with_section(const ReSy::Surface& s, const ReSy::Section& section)
{
  return make(section.applied_to(s.soup()));
}

int fig14()
{
  std::vector<Case> cases;
  for(auto [kind, label] : {std::pair{ReSy::Part_kind::CROSS_CAP, "sphere + 2 cross-caps"},
                            std::pair{ReSy::Part_kind::CROSS_HANDLE, "sphere + 2 cross-handles"}})
  {
    const auto base = make(attach_twice(kind, 16));
    ReSy::Section shortest;
    ReSy::orient_with_few_seams(base->connectivity(), shortest);
    cases.push_back({std::string(label) + ", short seam", with_section(*base, shortest)});
    ReSy::Section away;
    const std::size_t inside = ReSy::section_avoiding(*base, ReSy::faces_near_double_curve(*base, 2), away);
    cases.push_back({std::string(label) + ", seam edited off the double curve (" + std::to_string(inside) +
                         " seam edges left in it)",
                     with_section(*base, away)});
  }
  const auto klein = shape("klein-figure8", 16);
  cases.push_back({"klein-figure8 as generated", klein});
  ReSy::Section away;
  ReSy::section_avoiding(*klein, ReSy::faces_near_double_curve(*klein, 2), away);
  cases.push_back({"klein-figure8, seam edited off the double curve", with_section(*klein, away)});

  std::printf("distances in bounding diagonals; c->s: double curve to seam, s->c: seam to double curve (means, max)\n");
  for(const auto& c : cases) {
    std::printf("%s (%zu triangles)\n", c.name.c_str(), c.surface->number_of_faces());
    for(auto term : {ReSy::Seam_term::NONE, ReSy::Seam_term::REFLECT, ReSy::Seam_term::PRESSURE}) {
      ReSy::Smoothing_options options;
      options.frames = 20;
      options.tau = 5e-4;
      options.seam_term = term;
      options.measure_seam_distance = true;
      std::vector<std::vector<ReSy::Point_3d>> frames;
      ReSy::Smoothing_report report;
      if(ReSy::smooth_surface(*c.surface, ReSy::Section(c.surface->number_of_faces()), options, frames, report) !=
         ReSy::Error_code::OK)
        return 1;
      const char* names[] = {"none", "reflect", "pressure"};
      for(std::size_t k : {std::size_t(0), std::size_t(10), std::size_t(20)}) {
        const auto& f = report.frames[k];
        const double d = f.seam_distance.bounding_diagonal;
        std::printf("  %-8s frame %2zu: pairs %5ld  c->s mean %.4f max %.4f  s->c mean %.4f max %.4f  (%zu curve "
                    "segments, %zu seam edges)\n",
                    names[static_cast<int>(term)], k, f.self_intersecting_pairs, f.seam_distance.curve_to_seam_mean / d,
                    f.seam_distance.curve_to_seam_max / d, f.seam_distance.seam_to_curve_mean / d,
                    f.seam_distance.seam_to_curve_max / d, f.seam_distance.curve_segments, f.seam_distance.seam_edges);
      }
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc > 1 && std::string(argv[1]) == "fig14")
    return fig14();
  return attach_benchmark(argc > 1 ? std::atoi(argv[1]) : 112);
}
