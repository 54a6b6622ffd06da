// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// A tube between two holes (a handle or a cross-handle), the gluing direction chosen on the cover.
#include <ReSy/design/attach_part.h>

#include <ReSy/surface/Surface.h>

#include "design/assembly.h"
#include "design/design_graph.h"
#include "design/loop_analysis.h"
#include "design/placement.h"
#include "internal/geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ReSy {

using design_internal::Assembly;
using design_internal::Loop_analysis;
using internal::Vec3;

namespace {

Eigen::Vector3d to_eigen(const Point_3d& p) { return Eigen::Vector3d(p[0], p[1], p[2]); }
Point_3d from_eigen(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

// the smallest rotation taking unit vector a to unit vector b
Eigen::Matrix3d rotation_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

// The loop as seen from the kept side: the order that is its boundary orientation in the sheet of
// the cover that holds `sheet_face`, and that sheet's cover component.
struct Oriented_hole
{
  int orientation = 1;         // +1: the loop's order, -1: reversed
  std::uint32_t component = 0; // cover component of the sheet
};

Oriented_hole orient_hole(const Surface& surface, const Loop_analysis& analysis, int kept_side)
{
  const Cover_connectivity& cover = surface.cover_connectivity();
  const bool kept_is_left = (kept_side == 0) == analysis.a_is_left;
  // face(h) lies left of h: on the kept side the loop runs with the kept surface on its left.
  const std::uint32_t h = kept_is_left ? analysis.lift[0] : cover.opposite(analysis.lift[0]);
  Oriented_hole o;
  o.orientation = kept_is_left ? 1 : -1;
  o.component = cover.face_component(Cover_connectivity::face(h));
  return o;
}

std::vector<std::uint32_t> in_order(const std::vector<std::uint32_t>& loop, int orientation, std::size_t shift)
{
  const std::size_t m = loop.size();
  std::vector<std::uint32_t> out(m);
  for(std::size_t i = 0; i < m; ++i)
    out[i] = loop[orientation > 0 ? (shift + i) % m : (shift + m - i) % m];
  return out;
}

// position along a closed polygon at parameter x in [0, 1)
Eigen::Vector3d along(const std::vector<Eigen::Vector3d>& ring, double x)
{
  const double y = x * ring.size();
  const std::size_t i = static_cast<std::size_t>(std::floor(y)) % ring.size();
  const double f = y - std::floor(y);
  return (1. - f) * ring[i] + f * ring[(i + 1) % ring.size()];
}

struct Tube_geometry
{
  std::vector<Eigen::Vector3d> curve, tangent;
  std::vector<Eigen::Matrix3d> forward, backward;
};

// A piecewise cubic Hermite curve through `q` (chord-length parameter), leaving along `t0` and
// arriving along `t1` (unit vectors), sampled at rings + 1 points evenly in its parameter, with frames
// parallel transported from each end.
Tube_geometry tube_curve(const std::vector<Eigen::Vector3d>& q, const Eigen::Vector3d& t0, const Eigen::Vector3d& t1,
                         int rings)
{
  const std::size_t n = q.size();
  std::vector<double> s(n, 0.);
  for(std::size_t k = 1; k < n; ++k)
    s[k] = s[k - 1] + std::max((q[k] - q[k - 1]).norm(), 1e-300);
  std::vector<Eigen::Vector3d> m(n);
  m.front() = t0;
  m.back() = t1;
  for(std::size_t k = 1; k + 1 < n; ++k)
    m[k] = (q[k + 1] - q[k - 1]) / (s[k + 1] - s[k - 1]);
  Tube_geometry g;
  std::size_t seg = 0;
  for(int k = 0; k <= rings; ++k) {
    const double x = s.back() * k / rings;
    while(seg + 2 < n && x > s[seg + 1])
      ++seg;
    const double h = s[seg + 1] - s[seg], t = std::clamp((x - s[seg]) / h, 0., 1.);
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t, h01 = -2 * t * t * t + 3 * t * t,
                 h11 = t * t * t - t * t;
    const double d00 = 6 * t * t - 6 * t, d10 = 3 * t * t - 4 * t + 1, d01 = -6 * t * t + 6 * t,
                 d11 = 3 * t * t - 2 * t;
    g.curve.push_back(h00 * q[seg] + h10 * h * m[seg] + h01 * q[seg + 1] + h11 * h * m[seg + 1]);
    const Eigen::Vector3d d = d00 * q[seg] + d10 * h * m[seg] + d01 * q[seg + 1] + d11 * h * m[seg + 1];
    g.tangent.push_back(d.norm() > 0. ? d.normalized() : (k == 0 ? t0 : g.tangent.back()));
  }
  g.forward.assign(rings + 1, Eigen::Matrix3d::Identity());
  g.backward.assign(rings + 1, Eigen::Matrix3d::Identity());
  for(int k = 1; k <= rings; ++k)
    g.forward[k] = rotation_between(g.tangent[k - 1], g.tangent[k]) * g.forward[k - 1];
  for(int k = rings - 1; k >= 0; --k)
    g.backward[k] = rotation_between(g.tangent[k + 1], g.tangent[k]) * g.backward[k + 1];
  return g;
}

// The tube's path: out of hole 1 along n1, into hole 2 along `arrive`, and round the outside of the
// body (a waypoint at its radius) when the straight way between the two would cross it.
std::vector<Eigen::Vector3d> tube_path(const Eigen::Vector3d& c1, const Eigen::Vector3d& n1, const Eigen::Vector3d& c2,
                                       const Eigen::Vector3d& n2, const Eigen::Vector3d& arrive, double lift,
                                       const Eigen::Vector3d& centre, double radius)
{
  const Eigen::Vector3d p1 = c1 + lift * n1, p2 = c2 - lift * arrive;
  std::vector<Eigen::Vector3d> q{c1, p1};
  const Eigen::Vector3d u = p2 - p1;
  const double t = u.squaredNorm() > 0. ? std::clamp((centre - p1).dot(u) / u.squaredNorm(), 0., 1.) : 0.;
  const Eigen::Vector3d closest = p1 + t * u;
  const double reach = std::min((c1 - centre).norm(), (c2 - centre).norm());
  if((closest - centre).norm() < 0.8 * reach) {
    Eigen::Vector3d d = (0.5 * (p1 + p2) - centre) - ((0.5 * (p1 + p2) - centre).dot(u.normalized())) * u.normalized();
    if(d.norm() < 1e-9 * std::max(radius, 1e-300)) {
      // symmetric (antipodal holes): any direction across the chord, the world axis least along it
      Eigen::Index axis = 0;
      (u.cwiseAbs()).minCoeff(&axis);
      d = Eigen::Vector3d::Unit(axis) - Eigen::Vector3d::Unit(axis).dot(u.normalized()) * u.normalized();
    }
    q.push_back(centre + (radius + lift) * d.normalized());
  }
  q.push_back(p2);
  q.push_back(c2);
  (void)n2;
  return q;
}

// Builds the tube's rings between ring0 (loop 1, in its gluing order) and the second loop's ids
// `second` (in its gluing order, start not yet chosen), appending vertices and triangles.
void build_tube(const std::vector<std::uint32_t>& ring0, const std::vector<std::uint32_t>& second,
                const Point_3d& away1, const Point_3d& away2, double flatten, int rings_wanted, Assembly& assembly,
                std::vector<Triangle_indices>& triangles)
{
  auto& pts = assembly.soup.points;
  std::vector<Point_3d> p1, p2;
  for(auto v : ring0)
    p1.push_back(pts[v]);
  for(auto v : second)
    p2.push_back(pts[v]);
  Point_3d c1, a1, c2, a2;
  design_internal::polygon_plane(p1, c1, a1);
  design_internal::polygon_plane(p2, c2, a2);
  Vec3 n1 = a1, n2 = a2;
  internal::normalize(n1);
  internal::normalize(n2);
  const int sense1 = internal::dot(internal::sub(away1, c1), n1) >= 0. ? 1 : -1;
  const int sense2 = internal::dot(internal::sub(away2, c2), n2) >= 0. ? 1 : -1;
  // n1, n2 point to the removed sides; the ring orientations around them are sense1, sense2.
  n1 = internal::scale(n1, sense1);
  n2 = internal::scale(n2, sense2);
  double edge = 0.;
  for(std::size_t i = 0; i < p1.size(); ++i)
    edge += internal::distance(p1[i], p1[(i + 1) % p1.size()]) / p1.size();
  double loop_radius = 0.;
  for(const auto& p : p1)
    loop_radius = std::max(loop_radius, internal::distance(p, c1));
  for(const auto& p : p2)
    loop_radius = std::max(loop_radius, internal::distance(p, c2));
  // the kept body (the triangles present before the tube): its centre and radius
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double count = 0., radius = 0.;
  for(const auto& t : assembly.soup.triangles)
    for(auto v : t) {
      centre += to_eigen(pts[v]);
      count += 1.;
    }
  centre /= std::max(count, 1.);
  for(const auto& t : assembly.soup.triangles)
    for(auto v : t)
      radius = std::max(radius, (to_eigen(pts[v]) - centre).norm());
  // The rings must turn alike about the tube's direction at both ends: ring 0 turns sense1 about n1,
  // the last ring sense2 about n2. Equal senses: arrive along n2, from behind the surface (through the
  // wall, as a Klein bottle's neck); opposite senses: arrive against n2, from outside (a handle).
  const Eigen::Vector3d e1 = to_eigen(n1), e2 = to_eigen(n2), arrive = sense1 == sense2 ? e2 : Eigen::Vector3d(-e2);
  // with control, a tube that meets the surface is built again closer to the surface (flatter)
  const double lift = flatten * std::max(2. * loop_radius, 4. * edge);
  const std::vector<Eigen::Vector3d> path = tube_path(to_eigen(c1), e1, to_eigen(c2), e2, arrive, lift, centre, radius);
  double curve_length = 0.;
  {
    const Tube_geometry probe = tube_curve(path, e1, arrive, 64);
    for(int k = 1; k <= 64; ++k)
      curve_length += (probe.curve[k] - probe.curve[k - 1]).norm();
  }
  const int rings = rings_wanted > 0
                        ? rings_wanted
                        : std::clamp(static_cast<int>(std::lround(curve_length / std::max(edge, 1e-300))), 2, 400);
  const Tube_geometry g = tube_curve(path, e1, arrive, rings);
  std::vector<Eigen::Vector3d> o1, o2;
  for(const auto& p : p1)
    o1.push_back(to_eigen(p) - to_eigen(c1));
  for(const auto& p : p2)
    o2.push_back(to_eigen(p) - to_eigen(c2));
  // The start on the second loop: the one whose transported shape best matches the first at mid-tube.
  const int mid = rings / 2;
  std::size_t best_shift = 0;
  double best = std::numeric_limits<double>::infinity();
  for(std::size_t s = 0; s < o2.size(); ++s) {
    double e = 0.;
    for(std::size_t i = 0; i < o2.size(); ++i)
      e += (g.forward[mid] * along(o1, static_cast<double>(i) / o2.size()) - g.backward[mid] * o2[(s + i) % o2.size()])
               .squaredNorm();
    if(e < best) {
      best = e;
      best_shift = s;
    }
  }
  std::rotate(o2.begin(), o2.begin() + static_cast<std::ptrdiff_t>(best_shift), o2.end());
  std::vector<std::uint32_t> ring_last = second;
  std::rotate(ring_last.begin(), ring_last.begin() + static_cast<std::ptrdiff_t>(best_shift), ring_last.end());

  std::vector<std::uint32_t> previous = ring0;
  for(int k = 1; k < rings; ++k) {
    const double t = static_cast<double>(k) / rings, w = t * t * (3. - 2. * t);
    const auto n = static_cast<std::size_t>(std::lround(o1.size() + (static_cast<double>(o2.size()) - o1.size()) * t));
    std::vector<std::uint32_t> ring(n);
    for(std::size_t j = 0; j < n; ++j) {
      const double x = static_cast<double>(j) / n;
      const Eigen::Vector3d q =
          g.curve[k] + (1. - w) * (g.forward[k] * along(o1, x)) + w * (g.backward[k] * along(o2, x));
      ring[j] = static_cast<std::uint32_t>(pts.size());
      pts.push_back(from_eigen(q));
    }
    design_internal::zip_rings(previous, ring, triangles);
    previous = std::move(ring);
  }
  design_internal::zip_rings(previous, ring_last, triangles);
}

} // namespace

Error_code attach_tube(const Surface& surface, const Edge_loop& first, const Edge_loop& second,
                       const Design_options& options, Triangle_soup& result, Design_report& report,
                       Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  Loop_analysis analysis[2];
  const Edge_loop* loops[2] = {&first, &second};
  for(int k = 0; k < 2; ++k) {
    if(const Error_code status = check_loop(surface, *loops[k], detail); status != Error_code::OK)
      return status;
    design_internal::analyze_loop(surface, *loops[k], analysis[k]);
    if(!analysis[k].separating)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            std::string(k == 0 ? "the first" : "the second") +
                                " loop does not separate the surface: a tube joins two holes cut by separating loops");
  }
  const int removed_side = options.keep_side_a ? 1 : 0;
  const std::size_t F = surface.number_of_faces();
  std::vector<std::uint8_t> removed[2], keep(F, 1), vertex_removed[2];
  for(int k = 0; k < 2; ++k) {
    removed[k].assign(F, 0);
    vertex_removed[k].assign(surface.number_of_vertices(), 0);
    for(std::size_t f = 0; f < F; ++f)
      if(analysis[k].face_side[f] == removed_side) {
        removed[k][f] = 1;
        keep[f] = 0;
      }
    // the interior vertices of the removed side (a vertex of the loop itself stays)
    for(std::size_t f = 0; f < F; ++f)
      if(removed[k][f])
        for(auto v : surface.triangles()[f])
          vertex_removed[k][v] = 1;
    for(auto v : loops[k]->vertices)
      vertex_removed[k][v] = 0;
  }
  for(int k = 0; k < 2; ++k)
    for(auto v : loops[1 - k]->vertices)
      if(vertex_removed[k][v] ||
         std::find(loops[k]->vertices.begin(), loops[k]->vertices.end(), v) != loops[k]->vertices.end())
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "the loops meet, or one lies in the side the other removes (vertex " + std::to_string(v) +
                                  ")");

  Design_report r;
  r.operation = "attach-tube";
  r.part = options.twisted ? "twisted tube" : "tube";
  r.loop_vertices = first.vertices.size();
  r.before = compute_topology_report(surface);
  for(int k = 0; k < 2; ++k) {
    r.removed_euler_characteristic += design_internal::euler_characteristic_of_faces(surface, removed[k]);
    for(auto x : removed[k])
      r.removed_faces += x;
  }
  r.part_euler_characteristic = 0;
  r.expected_euler_characteristic = r.before.euler_characteristic - r.removed_euler_characteristic;
  const Topology_report kept = design_internal::topology_of_faces(surface, keep);
  const bool same_component = surface.connectivity().face_component(analysis[0].left[0][0]) ==
                              surface.connectivity().face_component(analysis[1].left[0][0]);
  r.expected_orientable =
      kept.orientable == Tristate::YES && (!same_component || !options.twisted) ? Tristate::YES : Tristate::NO;

  // Gluing directions on the cover: both holes' boundary orientations in one sheet.
  const int kept_side = 1 - removed_side;
  const Oriented_hole h1 = orient_hole(surface, analysis[0], kept_side);
  Oriented_hole h2 = orient_hole(surface, analysis[1], kept_side);
  if(same_component && h2.component != h1.component)
    h2.orientation = -h2.orientation; // the other sheet (the deck image) holds the same orientation as h1's
  // An orientation-preserving tube meets the second hole against its boundary orientation.
  const int second_order = options.twisted ? h2.orientation : -h2.orientation;

  const Point_3d away[2] = {design_internal::centroid_of_faces(surface, removed[0]),
                            design_internal::centroid_of_faces(surface, removed[1])};
  const auto build = [&](double flatten, Assembly& assembly, Design_report& rr) {
    design_internal::start_assembly(surface, nullptr, keep, options, assembly, rr);
    std::vector<Triangle_indices> triangles;
    build_tube(in_order(first.vertices, h1.orientation, 0), in_order(second.vertices, second_order, 0), away[0],
               away[1], flatten, options.tube_rings, assembly, triangles);
    design_internal::append_new_triangles(assembly, triangles);
    rr.added_faces = triangles.size();
    assembly.collar_seeds = first.vertices;
    assembly.collar_seeds.insert(assembly.collar_seeds.end(), second.vertices.begin(), second.vertices.end());
    return Error_code::OK;
  };
  Triangle_soup out;
  if(const Error_code status = design_internal::build_with_control(build, options, r, out, detail);
     status != Error_code::OK)
    return status;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result = std::move(out);
  report = std::move(r);
  return Error_code::OK;
}

} // namespace ReSy
