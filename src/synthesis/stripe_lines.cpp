// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/stripes.h>

#include "internal/geometry.h"
#include "render/render_support.h"
#include "synthesis/sample_colors.h"
#include "topology/polyline_obj.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace ReSy {

namespace {

using internal::two_pi;

/// the canonical phase of edge `side`'s edge at parameter `t` from the side's tail to its head
double edge_phase_at(const Surface& surface, const Stripe_pattern& pattern, std::uint32_t side, double t)
{
  const std::uint32_t e = surface.connectivity().edge_of_side(side);
  const auto& beta = pattern.edge_phase[e];
  const bool from_smaller = surface.connectivity().side_tail(side) < surface.connectivity().side_head(side);
  return from_smaller ? (1. - t) * beta[0] + t * beta[1] : t * beta[0] + (1. - t) * beta[1];
}

double smoothstep01(double t)
{
  t = std::clamp(t, 0., 1.);
  return t * t * (3. - 2. * t);
}

} // namespace

double Stripe_pattern::value(const Surface& surface, std::uint32_t f, const std::array<double, 3>& b) const
{
  if(face_kind[f] == Stripe_face_kind::REGULAR)
    return std::cos(b[0] * corner_phase[3 * f] + b[1] * corner_phase[3 * f + 1] + b[2] * corner_phase[3 * f + 2]);
  // Radial extension of the edge values from the centroid: continuous with the neighbours.
  const double third = 1. / 3.;
  const std::array<double, 3> d{b[0] - third, b[1] - third, b[2] - third};
  double reach = 0.; // the largest −d_k / c_k: the boundary is at 1/reach along d
  int k = 0;
  for(int j = 0; j < 3; ++j)
    if(-d[j] / third > reach) {
      reach = -d[j] / third;
      k = j;
    }
  if(!(reach > 1e-12))
    return 0.;
  const std::array<double, 3> q{third + d[0] / reach, third + d[1] / reach, third + d[2] / reach};
  // q lies on the side opposite corner k: from corner k+1 to corner k+2
  const int a = (k + 1) % 3, c = (k + 2) % 3;
  const double sum = q[a] + q[c];
  const double t = sum > 0. ? std::clamp(q[c] / sum, 0., 1.) : 0.5;
  return std::cos(edge_phase_at(surface, *this, 3 * f + static_cast<std::uint32_t>(a), t)) * smoothstep01(reach);
}

void compute_stripe_lines(const Surface& surface, const Stripe_pattern& pattern, std::vector<Stripe_polyline>& lines)
{
  lines.clear();
  const Soup_connectivity& connectivity = surface.connectivity();
  const auto& points = surface.points();
  const std::size_t E = connectivity.number_of_edges(), F = surface.number_of_faces();
  if(pattern.edge_phase.size() != E || pattern.face_kind.size() != F)
    return;
  // Crossings of the levels 2πm on every edge, from its canonical phases (a vertex exactly on a
  // level counts as above it, for both triangles alike).
  std::vector<Point_3d> node;
  std::vector<std::uint32_t> first(E + 1, 0);
  std::vector<long> level;
  for(std::uint32_t e = 0; e < E; ++e) {
    first[e] = static_cast<std::uint32_t>(node.size());
    const auto& beta = pattern.edge_phase[e];
    const auto [a, b] = connectivity.edge_vertices(e);
    const long lo = static_cast<long>(std::ceil(std::min(beta[0], beta[1]) / two_pi));
    const long hi = static_cast<long>(std::floor(std::max(beta[0], beta[1]) / two_pi));
    for(long m = lo; m <= hi; ++m) {
      const double L = two_pi * m;
      if((beta[0] >= L) == (beta[1] >= L))
        continue;
      const double t = (L - beta[0]) / (beta[1] - beta[0]);
      node.push_back(internal::lerp(points[a], points[b], t));
      level.push_back(m);
    }
  }
  first[E] = static_cast<std::uint32_t>(node.size());
  std::vector<std::array<std::uint32_t, 2>> segments;
  for(std::uint32_t f = 0; f < F; ++f) {
    if(pattern.face_kind[f] != Stripe_face_kind::REGULAR) {
      // spokes from the centroid to every crossing on the boundary
      const Triangle_indices& t = surface.triangles()[f];
      const std::uint32_t centre = static_cast<std::uint32_t>(node.size());
      node.push_back(internal::scale(internal::add(internal::add(points[t[0]], points[t[1]]), points[t[2]]), 1. / 3.));
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
        for(std::uint32_t i = first[e]; i < first[e + 1]; ++i)
          segments.push_back({centre, i});
      }
      continue;
    }
    // face level K = σ m + k_e on each side: pair the two crossings of each face level
    std::map<long, std::vector<std::uint32_t>> by_level;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t side = 3 * f + k, e = connectivity.edge_of_side(side);
      const std::uint32_t smaller = std::min(connectivity.side_tail(side), connectivity.side_head(side));
      const std::uint32_t corner = 3 * f + (connectivity.side_tail(side) == smaller ? k : (k + 1) % 3);
      const int sigma = pattern.corner_sign[corner];
      const long shift = std::lround((pattern.corner_phase[corner] - sigma * pattern.edge_phase[e][0]) / two_pi);
      for(std::uint32_t i = first[e]; i < first[e + 1]; ++i)
        by_level[sigma * level[i] + shift].push_back(i);
    }
    for(const auto& [K, ends] : by_level)
      if(ends.size() == 2)
        segments.push_back({ends[0], ends[1]});
  }
  for(const auto& chain : internal::chain_segments(node.size(), segments)) {
    Stripe_polyline line;
    line.closed = chain.size() > 2 && chain.front() == chain.back();
    for(std::size_t i = 0; i + (line.closed ? 1 : 0) < chain.size(); ++i)
      line.points.push_back(node[chain[i]]);
    lines.push_back(std::move(line));
  }
}

namespace {

Error_code rename_into(const std::string& temporary, const std::string& path, Error_detail* detail)
{
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

bool has_obj_suffix(const std::string& path)
{
  return path.size() > 4 &&
         (path.compare(path.size() - 4, 4, ".obj") == 0 || path.compare(path.size() - 4, 4, ".OBJ") == 0);
}

std::string file_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

} // namespace

Error_code write_stripe_lines_obj(const std::string& path, const std::vector<Stripe_polyline>& lines,
                                  Error_detail* detail)
{
  std::vector<std::vector<Point_3d>> closed_points(lines.size());
  for(std::size_t i = 0; i < lines.size(); ++i) {
    closed_points[i] = lines[i].points;
    if(lines[i].closed && !lines[i].points.empty())
      closed_points[i].push_back(lines[i].points.front());
  }
  const std::string temporary = path + ".resy-tmp";
  const Error_code code = internal::write_polylines_obj(
      temporary, "resy stripes: " + std::to_string(lines.size()) + " stripe curves (level sets of the phase in 2 pi Z)",
      lines.size(), [&](std::size_t i) -> const std::vector<Point_3d>& { return closed_points[i]; },
      [&](std::size_t i, std::ostream& out) { out << "g stripe_" << i << (lines[i].closed ? " # closed\n" : "\n"); },
      false);
  if(code != Error_code::OK) {
    std::remove(temporary.c_str());
    return internal::fail(code, detail, "cannot write " + temporary);
  }
  return rename_into(temporary, path, detail);
}

Error_code write_stripe_phases_obj(const std::string& path, const Surface& surface, const Stripe_pattern& pattern,
                                   Error_detail* detail)
{
  if(!has_obj_suffix(path))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the phases are written as .obj");
  if(pattern.corner_phase.size() != 3 * surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the stripe pattern does not fit the surface");
  const std::string stem = path.substr(0, path.size() - 4), mtl = stem + ".mtl", texture = stem + "_texture.png";
  Image tile(256, 8);
  for(int x = 0; x < tile.width; ++x) {
    const double s = 0.5 + 0.5 * std::cos(two_pi * (x + 0.5) / tile.width);
    const auto c = static_cast<std::uint8_t>(std::floor(40. + s * 200. + 0.5));
    for(int y = 0; y < tile.height; ++y)
      tile.set(x, y, {c, c, static_cast<std::uint8_t>(std::min(255, c + 10)), 255});
  }
  if(const Error_code code = write_png(texture, tile); code != Error_code::OK)
    return internal::fail(code, detail, "cannot write " + texture);
  {
    std::ofstream out(mtl + ".resy-tmp", std::ios::binary);
    out << "# resy stripes: one period of the stripes (repeat the texture)\nnewmtl resy_stripes\nKa 1 1 1\nKd 1 1 "
           "1\nKs 0 0 0\n"
        << "illum 1\nmap_Kd " << file_name(texture) << "\n";
    if(!out.flush())
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot write " + mtl);
  }
  if(const Error_code code = rename_into(mtl + ".resy-tmp", mtl, detail); code != Error_code::OK)
    return code;
  const std::string temporary = path + ".resy-tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << std::setprecision(17) << "# resy stripes: frequency " << pattern.frequency
        << " per unit length; vt = (phase / 2 pi, 0.5) per corner 3f+k, stripes = cos(2 pi u)\n";
    for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
      if(pattern.face_kind[f] != Stripe_face_kind::REGULAR)
        out << "# " << (pattern.face_kind[f] == Stripe_face_kind::BRANCH ? "branch" : "field-singular") << " face " << f
            << " (linear interpolation of the phase is not the pattern there)\n";
    out << "mtllib " << file_name(mtl) << "\n";
    for(const auto& p : surface.points())
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    for(double alpha : pattern.corner_phase)
      out << "vt " << alpha / two_pi << " 0.5\n";
    out << "usemtl resy_stripes\n";
    for(std::size_t f = 0; f < surface.number_of_faces(); ++f) {
      const auto& t = surface.triangles()[f];
      out << "f " << t[0] + 1 << '/' << 3 * f + 1 << ' ' << t[1] + 1 << '/' << 3 * f + 2 << ' ' << t[2] + 1 << '/'
          << 3 * f + 3 << "\n";
    }
    if(!out.flush()) {
      std::remove(temporary.c_str());
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot write " + temporary);
    }
  }
  return rename_into(temporary, path, detail);
}

Error_code render_stripes(const Surface& surface, const Section& section, const Stripe_pattern& pattern,
                          const Stripe_render_options& options, Image& image, Render_report* report)
{
  if(pattern.face_kind.size() != surface.number_of_faces() || pattern.edge_phase.size() != surface.number_of_edges())
    return Error_code::ERROR_INVALID_ARGUMENT;
  Surface_renderer renderer(surface, section, options.render);
  if(const Error_code code = renderer.rasterize(); code != Error_code::OK)
    return code;
  std::size_t covered = 0;
  std::vector<Color_rgba8> colors = internal::sample_colors(
      renderer,
      [&](std::uint32_t f, const std::array<double, 3>& l) {
        const double s = 0.5 + 0.5 * pattern.value(surface, f, l);
        Color_rgba8 c{0, 0, 0, 255};
        for(int k = 0; k < 3; ++k)
          c[k] = static_cast<std::uint8_t>(std::floor((1. - s) * options.dark[k] + s * options.light[k] + 0.5));
        return c;
      },
      covered);
  renderer.set_sample_colors(std::move(colors));
  if(options.mark_special_faces)
    for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
      if(pattern.face_kind[f] == Stripe_face_kind::REGULAR)
        continue;
      const Triangle_indices& t = surface.triangles()[f];
      Render_marker marker;
      marker.position = internal::scale(
          internal::add(internal::add(surface.points()[t[0]], surface.points()[t[1]]), surface.points()[t[2]]),
          1. / 3.);
      marker.color = pattern.face_kind[f] == Stripe_face_kind::FIELD_SINGULAR ? Color_rgba8{210, 30, 30, 255}
                                                                              : Color_rgba8{30, 80, 220, 255};
      marker.radius = 4.;
      renderer.add_marker(marker);
    }
  return renderer.finish(image, report);
}

} // namespace ReSy
