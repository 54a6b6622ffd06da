// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/displacement.h>

#include "internal/geometry.h"
#include "render/render_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <numeric>

namespace ReSy {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// one level of 1-to-4 splits of `r` in place
void split_once(Refined_surface& r)
{
  const Triangle_soup coarse = r.soup;
  const Soup_connectivity connectivity(coarse);
  const std::uint32_t V = static_cast<std::uint32_t>(coarse.points.size());
  const std::size_t F = coarse.triangles.size();
  r.soup.points.resize(V + connectivity.number_of_edges());
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const auto [a, b] = connectivity.edge_vertices(e);
    r.soup.points[V + e] = internal::scale(internal::add(coarse.points[a], coarse.points[b]), 0.5);
  }
  const Corner_uv_map map = r.map;
  const auto barycentric = r.coarse_barycentric;
  const auto coarse_face = r.coarse_face;
  r.soup.triangles.assign(4 * F, Triangle_indices{});
  r.map.corner_numerator.assign(12 * F, {0, 0});
  r.map.quantization_bits = map.quantization_bits + 1;
  r.map.section = Section(4 * F);
  r.coarse_barycentric.assign(12 * F, {0, 0, 0});
  r.coarse_face.assign(4 * F, 0);
  // children as (parent corner k, or 3 + k for the midpoint of side k = corner k -> k+1)
  static const int child[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  for(std::uint32_t f = 0; f < F; ++f) {
    const Triangle_indices& t = coarse.triangles[f];
    std::array<std::uint32_t, 6> vertex;
    std::array<std::array<std::int64_t, 2>, 6> uv;
    std::array<std::array<std::uint32_t, 3>, 6> beta;
    for(int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      vertex[k] = t[k];
      vertex[3 + k] = V + connectivity.edge_of_side(3 * f + k);
      const auto& xa = map.corner_numerator[3 * f + k];
      const auto& xb = map.corner_numerator[3 * f + l];
      uv[k] = {2 * xa[0], 2 * xa[1]};
      uv[3 + k] = {xa[0] + xb[0], xa[1] + xb[1]};
      for(int d = 0; d < 3; ++d) {
        beta[k][d] = 2 * barycentric[3 * f + k][d];
        beta[3 + k][d] = barycentric[3 * f + k][d] + barycentric[3 * f + l][d];
      }
    }
    for(int c = 0; c < 4; ++c) {
      const std::uint32_t g = 4 * f + c;
      r.map.section.set_reversed(g, map.section.is_reversed(f));
      r.coarse_face[g] = coarse_face[f];
      for(int k = 0; k < 3; ++k) {
        r.soup.triangles[g][k] = vertex[child[c][k]];
        r.map.corner_numerator[3 * g + k] = uv[child[c][k]];
        r.coarse_barycentric[3 * g + k] = beta[child[c][k]];
      }
    }
  }
  ++r.levels;
}

} // namespace

Error_code refine_with_map(const Surface& surface, const Corner_uv_map& map, int levels, Refined_surface& refined,
                           Error_detail* detail)
{
  refined = Refined_surface();
  const std::size_t F = surface.number_of_faces();
  if(levels < 0 || levels > 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "levels must be in [0, 6]");
  if(map.corner_numerator.size() != 3 * F || map.section.size() != F)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the map does not fit the surface");
  if(const Error_code code = surface.check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  if((F << (2 * levels)) > (std::size_t(1) << 28))
    return internal::fail(Error_code::ERROR_SIZE_LIMIT, detail,
                          std::to_string(F) + " triangles refined " + std::to_string(levels) +
                              " times exceed 2^28 triangles");
  const std::int64_t bound = std::int64_t(1) << (50 - levels);
  for(const auto& x : map.corner_numerator)
    if(std::llabs(x[0]) >= bound || std::llabs(x[1]) >= bound)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "corner values too large to refine exactly");
  refined.soup = surface.soup();
  refined.map = map;
  refined.coarse_face.resize(F);
  std::iota(refined.coarse_face.begin(), refined.coarse_face.end(), 0u);
  refined.coarse_barycentric.assign(3 * F, {0, 0, 0});
  for(std::size_t c = 0; c < 3 * F; ++c)
    refined.coarse_barycentric[c][c % 3] = 1;
  for(int level = 0; level < levels; ++level)
    split_once(refined);
  return Error_code::OK;
}

namespace {

/// per input vertex: smoothstep(distance in edges to the seam / band), 1 without a band
std::vector<double> fade_weights(const Surface& surface, const Section& section, int band)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<double> weight(surface.number_of_vertices(), 1.);
  if(band <= 0)
    return weight;
  const std::uint32_t unreached = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> distance(surface.number_of_vertices(), unreached);
  std::vector<std::vector<std::uint32_t>> neighbours(surface.number_of_vertices());
  std::deque<std::uint32_t> queue;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const auto [a, b] = connectivity.edge_vertices(e);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
    if(section.is_seam_edge(connectivity, e))
      for(std::uint32_t v : {a, b})
        if(distance[v] == unreached) {
          distance[v] = 0;
          queue.push_back(v);
        }
  }
  while(!queue.empty()) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    if(distance[v] >= static_cast<std::uint32_t>(band))
      continue;
    for(std::uint32_t w : neighbours[v])
      if(distance[w] == unreached) {
        distance[w] = distance[v] + 1;
        queue.push_back(w);
      }
  }
  for(std::size_t v = 0; v < weight.size(); ++v)
    if(distance[v] != unreached) {
      const double t = std::min(1., static_cast<double>(distance[v]) / band);
      weight[v] = t * t * (3. - 2. * t);
    }
  return weight;
}

/// The displaced vertices: per refined vertex the position its first corner gives, whether some
/// corner reached it, and its fade weight.
struct Displaced_vertices
{
  std::vector<Point_3d> position;
  std::vector<std::uint8_t> seen;
  std::vector<double> weight;
};

/// moves every refined corner along its oriented normal (interpolated from the input corners of
/// `section`, so nothing is averaged across the seam) by amplitude · w · h; the first corner of a
/// vertex places it, the others are measured against it (`report.max_corner_gap`)
Displaced_vertices displace_corners(const Surface& surface, const Refined_surface& refined, const Section& section,
                                    int band, const Lattice_pattern& pattern, double amplitude,
                                    Displacement_report& report)
{
  const std::vector<std::array<Point_3d, 3>> normals = internal::oriented_corner_normals(surface, section);
  const std::vector<double> weight = fade_weights(surface, section, band);
  const std::size_t V = refined.soup.points.size(), RF = refined.soup.triangles.size();
  const double unit = std::ldexp(1., refined.levels);
  Displaced_vertices out;
  out.position.assign(V, Point_3d{0., 0., 0.});
  out.seen.assign(V, 0);
  out.weight.assign(V, 1.);
  for(std::uint32_t g = 0; g < RF; ++g) {
    const std::uint32_t f = refined.coarse_face[g];
    const auto x = refined.map.reduced_face_lattice(g);
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * g + k, v = refined.soup.triangles[g][k];
      const auto& beta = refined.coarse_barycentric[c];
      // the same non-zero terms in any order from every face around v: the sums agree exactly
      Point_3d n{0., 0., 0.};
      double w = 0.;
      for(int j = 0; j < 3; ++j) {
        const double b = beta[j] / unit;
        n = internal::add(n, internal::scale(normals[f][j], b));
        w += b * weight[surface.triangles()[f][j]];
      }
      const double lift = amplitude * w * pattern.height(x[k]);
      const Point_3d p = internal::add(refined.soup.points[v], internal::scale(internal::unit(n), lift));
      report.max_displacement = std::max(report.max_displacement, std::fabs(lift));
      if(!out.seen[v]) {
        out.seen[v] = 1;
        out.position[v] = p;
        out.weight[v] = w;
        continue;
      }
      const double gap = internal::distance(p, out.position[v]);
      if(gap > report.max_corner_gap) {
        report.max_corner_gap = gap;
        report.worst_vertex = v;
      }
    }
  }
  return out;
}

bool same_topology(const Topology_report& a, const Topology_report& b)
{
  return a.euler_characteristic == b.euler_characteristic && a.orientable == b.orientable &&
         a.components == b.components && a.boundary_loops == b.boundary_loops &&
         a.nonmanifold_edges == b.nonmanifold_edges && a.nonmanifold_vertices == b.nonmanifold_vertices &&
         a.classification == b.classification;
}

} // namespace

Error_code displace_surface(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                            const Displacement_options& options, Triangle_soup& displaced, Displacement_report& report,
                            Error_detail* detail, Corner_uv_map* displaced_map)
{
  report = Displacement_report();
  displaced = Triangle_soup();
  if(!std::isfinite(options.amplitude) || options.seam_band < 0 || options.seam_band > 1000 ||
     !(options.tear_tolerance >= 0. && std::isfinite(options.tear_tolerance)))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "amplitude must be finite, seam band in [0, 1000], tear tolerance >= 0");
  if(pattern.symmetry() != map.n)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the pattern is made for another N than the map");
  Uv_map_check check;
  if(const Error_code code = check_corner_uv_map(surface, map, check, detail); code != Error_code::OK)
    return code;
  if(!check.seamless)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map is not seamless at edge " + std::to_string(check.first_bad_edge) +
                              ": the displacement would tear");
  report.pseudo_scalar = pattern.is_pseudo_scalar();
  report.map_section = report.pseudo_scalar || options.section == nullptr;
  const Section& section = report.map_section ? map.section : *options.section;
  if(section.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the section does not fit the surface");
  report.levels = options.levels;
  report.seam_band = options.seam_band;
  report.amplitude = options.amplitude;
  report.seam_edges = section.number_of_seam_edges(surface.connectivity());
  if(!report.pseudo_scalar && options.seam_band == 0 && report.seam_edges > 0)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "the pattern '" + pattern.name() +
            "' is an ordinary (invariant) height, but the normal of the section flips at its " +
            std::to_string(report.seam_edges) + " seam edges" +
            (compute_topology_report(surface).orientable == Tristate::NO
                 ? " (the surface is non-orientable: every section has a seam)"
                 : "") +
            ", so the displaced surface would tear there: fade it with a seam band of R >= 1 rings, or use a "
            "pseudo-scalar pattern (h(Lx + t) = det(L) h(x)), such as 'pseudo'");

  auto clock = Clock::now();
  Refined_surface refined;
  if(const Error_code code = refine_with_map(surface, map, options.levels, refined, detail); code != Error_code::OK)
    return code;
  report.seconds_refine = seconds_since(clock);
  clock = Clock::now();
  const Displaced_vertices moved =
      displace_corners(surface, refined, section, options.seam_band, pattern, options.amplitude, report);
  const std::size_t V = refined.soup.points.size();
  const std::vector<std::uint8_t>& seen = moved.seen;
  const std::array<double, 6>& box = surface.bounding_box();
  const double radius = 0.5 * internal::norm({box[3] - box[0], box[4] - box[1], box[5] - box[2]});
  for(std::size_t v = 0; v < V; ++v)
    report.faded_vertices += seen[v] && moved.weight[v] < 1. ? 1 : 0;
  report.seconds_displace = seconds_since(clock);
  if(report.max_corner_gap > options.tear_tolerance * std::max(1., radius))
    return internal::fail(Error_code::ERROR_NOT_CONVERGED, detail,
                          "corners of vertex " + std::to_string(report.worst_vertex) + " would land " +
                              std::to_string(report.max_corner_gap) + " apart: the displaced surface would tear");
  displaced.points = refined.soup.points;
  for(std::size_t v = 0; v < V; ++v)
    if(seen[v])
      displaced.points[v] = moved.position[v];
  displaced.triangles = refined.soup.triangles;
  report.input_vertices = surface.number_of_used_vertices();
  report.input_faces = surface.number_of_faces();
  report.output_faces = displaced.triangles.size();
  report.output_vertices = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  clock = Clock::now();
  report.input_topology = compute_topology_report(surface);
  report.output_topology = compute_topology_report(displaced);
  report.same_topology = same_topology(report.input_topology, report.output_topology);
  report.seconds_topology = seconds_since(clock);
  if(!report.same_topology) {
    displaced = Triangle_soup();
    return internal::fail(Error_code::ERROR_NOT_CONVERGED, detail,
                          "the displaced surface has another topology than the input");
  }
  if(displaced_map)
    *displaced_map = std::move(refined.map);
  return Error_code::OK;
}

} // namespace ReSy
