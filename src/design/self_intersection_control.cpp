// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/self_intersection_control.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "design/design_graph.h"
#include "internal/geometry.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include "internal/triangle_intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/version.h>

#include <algorithm>
#include <limits>

namespace ReSy {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = K::Point_3;
using Segment_3 = K::Segment_3;
using Triangle_3 = K::Triangle_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

using internal::intersect;
using internal::make_simplex;
using internal::Simplex;

bool share_vertex(const Triangle_indices& s, const Triangle_indices& t)
{
  for(auto i : s)
    for(auto j : t)
      if(i == j)
        return true;
  return false;
}

// The double curve's segments are constructed exactly (Epeck): near-coplanar pairs, common along
// the double circle of an immersion, make inexact constructions wander off the triangles.
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

Point_3d to_point(const Exact::Point_3& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// The two farthest points of a point set (the ends of a convex intersection polygon's diameter).
std::array<Point_3d, 2> farthest_pair(const std::vector<Point_3d>& points)
{
  std::array<Point_3d, 2> best{points[0], points[0]};
  double d = -1.;
  for(std::size_t i = 0; i < points.size(); ++i)
    for(std::size_t j = i + 1; j < points.size(); ++j)
      if(internal::distance(points[i], points[j]) > d) {
        d = internal::distance(points[i], points[j]);
        best = {points[i], points[j]};
      }
  return best;
}

struct Intersection_ends
{
  std::array<Point_3d, 2>* ends;
  void operator()(const Exact::Point_3& p) const { *ends = {to_point(p), to_point(p)}; }
  void operator()(const Exact::Segment_3& s) const { *ends = {to_point(s.source()), to_point(s.target())}; }
  void operator()(const Exact::Triangle_3& t) const
  {
    *ends = farthest_pair({to_point(t[0]), to_point(t[1]), to_point(t[2])});
  }
  void operator()(const std::vector<Exact::Point_3>& polygon) const
  {
    std::vector<Point_3d> points;
    for(const auto& p : polygon)
      points.push_back(to_point(p));
    *ends = points.empty() ? std::array<Point_3d, 2>{} : farthest_pair(points);
  }
};

double point_segment_distance(const Point_3d& p, const Point_3d& a, const Point_3d& b)
{
  const internal::Vec3 ab = internal::sub(b, a), ap = internal::sub(p, a);
  const double l2 = internal::dot(ab, ab);
  const double t = l2 > 0. ? std::clamp(internal::dot(ap, ab) / l2, 0., 1.) : 0.;
  return internal::distance(p, internal::add(a, internal::scale(ab, t)));
}

// Largest and mean distance from samples of `from` to the segment set `to`.
void directed_distance(const std::vector<std::array<Point_3d, 2>>& from, const std::vector<std::array<Point_3d, 2>>& to,
                       int samples, double& max_distance, double& mean_distance)
{
  max_distance = mean_distance = 0.;
  if(from.empty())
    return;
  if(to.empty()) {
    max_distance = mean_distance = std::numeric_limits<double>::infinity();
    return;
  }
  double weighted = 0., total = 0.;
  for(const auto& s : from) {
    const double length = std::max(internal::distance(s[0], s[1]), 1e-300);
    for(int k = 0; k < samples; ++k) {
      const Point_3d p = internal::lerp(s[0], s[1], (k + 0.5) / samples);
      double d = std::numeric_limits<double>::infinity();
      for(const auto& t : to)
        d = std::min(d, point_segment_distance(p, t[0], t[1]));
      max_distance = std::max(max_distance, d);
      weighted += d * length;
      total += length;
    }
  }
  mean_distance = weighted / total;
}

} // namespace

void find_intersecting_pairs(const std::vector<Point_3d>& points, const std::vector<Triangle_indices>& triangles,
                             std::vector<Face_pair>& pairs, const std::vector<std::uint8_t>* subset)
{
  pairs.clear();
  std::vector<Point_3> p;
  p.reserve(points.size());
  for(const auto& q : points)
    p.emplace_back(q[0], q[1], q[2]);
  std::vector<Simplex> simplices(triangles.size());
  std::vector<Box> boxes, chosen;
  boxes.reserve(triangles.size());
  for(std::uint32_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    simplices[f] = make_simplex(p[t[0]], p[t[1]], p[t[2]]);
    boxes.emplace_back(p[t[0]].bbox() + p[t[1]].bbox() + p[t[2]].bbox(), f);
    if(subset && (*subset)[f])
      chosen.push_back(boxes.back());
  }
  auto callback = [&](const Box& bx, const Box& by) {
    const std::uint32_t f = bx.info(), g = by.info();
    if(f == g || share_vertex(triangles[f], triangles[g]))
      return;
    if(intersect(simplices[f], simplices[g]))
      pairs.push_back({std::min(f, g), std::max(f, g)});
  };
  if(subset)
    CGAL::box_intersection_d(chosen.begin(), chosen.end(), boxes.begin(), boxes.end(), callback);
  else
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), callback);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

std::size_t count_pairs_outside(const std::vector<Face_pair>& pairs, const std::vector<std::uint8_t>& allowed)
{
  std::size_t n = 0;
  for(const auto& q : pairs)
    if(!allowed[q.first] || !allowed[q.second])
      ++n;
  return n;
}

std::vector<std::uint8_t> faces_near_seam(const Surface& surface, const Section& section, int rings)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::uint8_t> faces(surface.number_of_faces(), 0);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(section.is_seam_edge(connectivity, e))
      for(const std::uint32_t* s = connectivity.sides_begin(e); s != connectivity.sides_end(e); ++s)
        faces[*s / 3] = 1;
  design_internal::grow_faces_by_rings(surface.soup(), faces, rings);
  return faces;
}

std::vector<std::uint8_t> faces_near_double_curve(const Surface& surface, int rings)
{
  std::vector<Face_pair> pairs;
  find_intersecting_pairs(surface.points(), surface.triangles(), pairs);
  std::vector<std::uint8_t> faces(surface.number_of_faces(), 0);
  for(const auto& q : pairs)
    faces[q.first] = faces[q.second] = 1;
  design_internal::grow_faces_by_rings(surface.soup(), faces, rings);
  return faces;
}

void double_curve_segments(const Triangle_soup& soup, std::vector<Double_curve_segment>& segments)
{
  segments.clear();
  std::vector<Face_pair> pairs;
  find_intersecting_pairs(soup.points, soup.triangles, pairs);
  const auto corner = [&](std::uint32_t f, int k) {
    const Point_3d& q = soup.points[soup.triangles[f][k]];
    return Exact::Point_3(q[0], q[1], q[2]);
  };
  for(const auto& q : pairs) {
    Double_curve_segment s;
    s.faces = q;
    const Exact::Point_3 a0 = corner(q.first, 0), a1 = corner(q.first, 1), a2 = corner(q.first, 2);
    const Exact::Point_3 b0 = corner(q.second, 0), b1 = corner(q.second, 1), b2 = corner(q.second, 2);
    if(CGAL::collinear(a0, a1, a2) || CGAL::collinear(b0, b1, b2))
      continue; // a degenerate triangle adds no length to the curve
    const auto result = CGAL::intersection(Exact::Triangle_3(a0, a1, a2), Exact::Triangle_3(b0, b1, b2));
    if(!result)
      continue;
    Intersection_ends visitor{&s.ends};
#if CGAL_VERSION_NR >= 1060000000
    std::visit(visitor, *result);
#else
    boost::apply_visitor(visitor, *result);
#endif
    segments.push_back(s);
  }
}

Curve_seam_distance double_curve_seam_distance(const Surface& surface, const Section& section, int samples)
{
  Curve_seam_distance d;
  std::vector<Double_curve_segment> curve;
  double_curve_segments(surface.soup(), curve);
  std::vector<std::array<Point_3d, 2>> c, s;
  for(const auto& x : curve)
    c.push_back(x.ends);
  const Soup_connectivity& connectivity = surface.connectivity();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(section.is_seam_edge(connectivity, e)) {
      const auto ab = connectivity.edge_vertices(e);
      s.push_back({surface.points()[ab.first], surface.points()[ab.second]});
    }
  d.curve_segments = c.size();
  d.seam_edges = s.size();
  samples = std::max(1, samples);
  directed_distance(c, s, samples, d.curve_to_seam_max, d.curve_to_seam_mean);
  directed_distance(s, c, samples, d.seam_to_curve_max, d.seam_to_curve_mean);
  d.hausdorff = std::max(d.curve_to_seam_max, d.seam_to_curve_max);
  const auto& box = surface.bounding_box();
  d.bounding_diagonal = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                  (box[5] - box[2]) * (box[5] - box[2]));
  return d;
}

} // namespace ReSy
