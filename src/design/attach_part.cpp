// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/attach_part.h>

#include <ReSy/surface/Surface.h>

#include "design/assembly.h"
#include "design/design_graph.h"
#include "design/loop_analysis.h"
#include "internal/geometry.h"

#include <chrono>

namespace ReSy {

using design_internal::Assembly;
using design_internal::Loop_analysis;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Error_code check_options(const Design_options& options, Error_detail* detail)
{
  if(options.collar_rings < 0 || options.collar_rings > 1000 || options.relaxation_iterations < 0 ||
     options.relaxation_iterations > 100000 || !(options.relaxation_step > 0. && options.relaxation_step <= 1.) ||
     options.tube_rings < 0 || options.tube_rings > 100000 || options.max_halvings < 0 || options.max_halvings > 60)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "collar rings, iterations and tube rings must be >= 0, the relaxation step in (0, 1], halvings in [0, 60]");
  return Error_code::OK;
}

} // namespace

Error_code attach_part(const Surface& surface, const Edge_loop& loop, Part_kind kind, const Design_options& options,
                       Triangle_soup& result, Design_report& report, Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  if(const Error_code status = check_options(options, detail); status != Error_code::OK)
    return status;
  if(const Error_code status = check_loop(surface, loop, detail); status != Error_code::OK)
    return status;
  Loop_analysis analysis;
  design_internal::analyze_loop(surface, loop, analysis);
  if(!analysis.separating)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        std::string("the loop is ") + (analysis.two_sided ? "two-sided but does not separate" : "one-sided") +
            ": a part replaces one side of a separating loop (cut-handle takes a two-sided non-separating one)");
  Design_report r;
  r.operation = "attach";
  r.part = part_name(kind);
  r.loop_vertices = loop.vertices.size();
  r.before = compute_topology_report(surface);
  const int removed_side = options.keep_side_a ? 1 : 0;
  std::vector<std::uint8_t> removed(surface.number_of_faces(), 0), keep(surface.number_of_faces(), 0);
  for(std::size_t f = 0; f < removed.size(); ++f) {
    removed[f] = analysis.face_side[f] == removed_side ? 1 : 0;
    keep[f] = 1 - removed[f];
    r.removed_faces += removed[f];
  }
  r.removed_euler_characteristic = design_internal::euler_characteristic_of_faces(surface, removed);

  Canonical_part part;
  if(const Error_code status = make_canonical_part(
         kind, design_internal::part_boundary_size(kind, loop.vertices.size()), part, options.part, detail);
     status != Error_code::OK)
    return status;
  r.part_euler_characteristic = part.euler_characteristic;
  r.expected_euler_characteristic =
      r.before.euler_characteristic - r.removed_euler_characteristic + part.euler_characteristic;
  const Topology_report kept = design_internal::topology_of_faces(surface, keep);
  r.expected_orientable = kept.orientable == Tristate::YES && part.orientable ? Tristate::YES : Tristate::NO;

  const Point_3d away = design_internal::centroid_of_faces(surface, removed);
  const auto build = [&](double flatten, Assembly& assembly, Design_report& rr) {
    design_internal::start_assembly(surface, nullptr, keep, options, assembly, rr);
    design_internal::place_part(part, loop.vertices, away, options.direction, flatten, assembly, rr);
    return Error_code::OK;
  };
  Triangle_soup out;
  if(const Error_code status = design_internal::build_with_control(build, options, r, out, detail);
     status != Error_code::OK)
    return status;
  r.seconds = seconds_since(start);
  result = std::move(out);
  report = std::move(r);
  return Error_code::OK;
}

Error_code cut_handle(const Surface& surface, const Edge_loop& loop, const Design_options& options,
                      Triangle_soup& result, Design_report& report, Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  if(const Error_code status = check_options(options, detail); status != Error_code::OK)
    return status;
  Loop_report kind;
  if(const Error_code status = classify_loop(surface, loop, kind, detail); status != Error_code::OK)
    return status;
  if(kind.kind != Loop_kind::TWO_SIDED_NON_SEPARATING)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        std::string("the loop is ") + loop_kind_name(kind.kind) +
            (kind.separating ? ": cutting it leaves two pieces (use attach to replace one)"
                             : ": cutting it leaves one boundary loop of twice its length, the rim of a Moebius band") +
            "; cut-handle needs a two-sided non-separating loop");
  Loop_cut cut;
  if(const Error_code status = cut_along_loop(surface, loop, cut, detail); status != Error_code::OK)
    return status;

  // Pull each copy of the loop half a ring towards its own side, so that the caps do not touch.
  {
    const Soup_connectivity connectivity(cut.soup);
    const design_internal::Vertex_graph graph(connectivity, cut.soup.points.size());
    std::vector<std::uint8_t> on_boundary(cut.soup.points.size(), 0);
    for(const auto& b : cut.boundaries)
      for(auto v : b)
        on_boundary[v] = 1;
    std::vector<Point_3d> moved = cut.soup.points;
    for(const auto& b : cut.boundaries)
      for(auto v : b) {
        Point_3d mean{0., 0., 0.};
        double n = 0.;
        for(std::uint32_t k = 0; k < graph.degree(v); ++k)
          if(!on_boundary[graph.neighbor(v, k)]) {
            mean = internal::add(mean, cut.soup.points[graph.neighbor(v, k)]);
            n += 1.;
          }
        if(n > 0.)
          moved[v] = internal::lerp(cut.soup.points[v], internal::scale(mean, 1. / n), 0.5);
      }
    cut.soup.points = std::move(moved);
  }

  Design_report r;
  r.operation = "cut-handle";
  r.part = "2 caps";
  r.loop_vertices = loop.vertices.size();
  r.before = compute_topology_report(surface);
  r.expected_euler_characteristic = r.before.euler_characteristic + 2;
  r.part_euler_characteristic = 2;
  Part_options flat = options.part;
  flat.cap_height = 0.;
  Canonical_part cap;
  if(const Error_code status = make_canonical_part(Part_kind::DISK, loop.vertices.size(), cap, flat, detail);
     status != Error_code::OK)
    return status;
  const std::vector<std::uint8_t> everything(surface.number_of_faces(), 1);
  const auto build = [&](double flatten, Assembly& assembly, Design_report& rr) {
    design_internal::start_assembly(surface, &cut.soup, everything, options, assembly, rr);
    for(const auto& boundary : cut.boundaries) {
      Point_3d c{0., 0., 0.};
      for(auto v : boundary)
        c = internal::add(c, internal::scale(assembly.soup.points[v], 1. / boundary.size()));
      design_internal::place_part(cap, boundary, c, Gluing_direction::BEST, flatten, assembly, rr);
    }
    return Error_code::OK;
  };
  Triangle_soup out;
  if(const Error_code status = design_internal::build_with_control(build, options, r, out, detail);
     status != Error_code::OK)
    return status;
  if(r.after.boundary_loops != r.before.boundary_loops)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "internal error: cut-handle changed the number of boundary loops");
  r.seconds = seconds_since(start);
  result = std::move(out);
  report = std::move(r);
  return Error_code::OK;
}

} // namespace ReSy
