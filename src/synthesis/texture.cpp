// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/texture.h>

#include "internal/geometry.h"
#include "synthesis/sample_colors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ReSy {

namespace {

using Lattice = std::array<double, 2>;

double seconds_now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Error_code check_fit(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                     Error_detail* detail)
{
  if(map.corner_numerator.size() != 3 * surface.number_of_faces() || map.section.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map does not fit the surface (one value per corner, one section bit per face)");
  if(map.n != pattern.symmetry())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the pattern is made for N = " + std::to_string(pattern.symmetry()) +
                              ", the map has N = " + std::to_string(map.n));
  return Error_code::OK;
}

Lattice interpolate(const std::array<Lattice, 3>& x, const std::array<double, 3>& l)
{
  return {l[0] * x[0][0] + l[1] * x[1][0] + l[2] * x[2][0], l[0] * x[0][1] + l[1] * x[1][1] + l[2] * x[2][1]};
}

/// the corner (0, 1 or 2) of face `side / 3` at vertex `v`
int local_corner(const Surface& surface, std::uint32_t f, std::uint32_t v)
{
  for(int k = 0; k < 3; ++k)
    if(surface.triangles()[f][k] == v)
      return k;
  return 0;
}

} // namespace

Error_code measure_pattern_jumps(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                                 int samples, Pattern_jump_report& report, Error_detail* detail)
{
  report = Pattern_jump_report();
  if(const Error_code code = check_fit(surface, map, pattern, detail); code != Error_code::OK)
    return code;
  if(samples < 2 || samples > 1000)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "samples per edge must be in [2, 1000]");
  report.samples_per_edge = static_cast<std::size_t>(samples);
  const Soup_connectivity& connectivity = surface.connectivity();
  double worst = -1.;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    ++report.interior_edges;
    const std::uint32_t f = connectivity.sides_begin(e)[0] / 3, g = connectivity.sides_begin(e)[1] / 3;
    const auto [a, b] = connectivity.edge_vertices(e);
    const int fa = local_corner(surface, f, a), fb = local_corner(surface, f, b);
    const int ga = local_corner(surface, g, a), gb = local_corner(surface, g, b);
    const bool cut = map.corner_numerator[3 * f + fa] != map.corner_numerator[3 * g + ga] ||
                     map.corner_numerator[3 * f + fb] != map.corner_numerator[3 * g + gb];
    report.cut_edges += cut ? 1 : 0;
    const double sign = pattern.is_pseudo_scalar() && map.section.is_seam_edge(connectivity, e) ? -1. : 1.;
    const auto xf = map.reduced_face_lattice(f), xg = map.reduced_face_lattice(g);
    for(int i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) / (samples - 1);
      std::array<double, 3> lf{0., 0., 0.}, lg{0., 0., 0.};
      lf[fa] = 1. - t;
      lf[fb] = t;
      lg[ga] = 1. - t;
      lg[gb] = t;
      const Lattice pf = interpolate(xf, lf), pg = interpolate(xg, lg);
      const auto cf = pattern.color(pf), cg = pattern.color(pg);
      double jump = 0.;
      for(int c = 0; c < 3; ++c)
        jump = std::max(jump, std::fabs(cf[c] - cg[c]));
      if(!cut) {
        report.max_color_jump_uncut = std::max(report.max_color_jump_uncut, jump);
        continue;
      }
      report.max_color_jump = std::max(report.max_color_jump, jump);
      const double height_jump = std::fabs(pattern.height(pg) - sign * pattern.height(pf));
      report.max_height_jump = std::max(report.max_height_jump, height_jump);
      if(std::max(jump, height_jump) > worst) {
        worst = std::max(jump, height_jump);
        report.worst_edge = e;
      }
    }
  }
  return Error_code::OK;
}

Error_code render_texture(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                          const Texture_options& options, Image& image, Texture_report* report, Error_detail* detail)
{
  if(const Error_code code = check_fit(surface, map, pattern, detail); code != Error_code::OK)
    return code;
  Surface_renderer renderer(surface, map.section, options.render);
  if(const Error_code code = renderer.rasterize(); code != Error_code::OK)
    return internal::fail(code, detail, "the surface cannot be rasterized with these options");
  const double start = seconds_now();
  std::size_t textured = 0;
  std::vector<Color_rgba8> colors = internal::sample_colors(
      renderer,
      [&](std::uint32_t f, const std::array<double, 3>& l) {
        return pattern.color8(interpolate(map.reduced_face_lattice(f), l));
      },
      textured);
  const double seconds_texture = seconds_now() - start;
  renderer.set_sample_colors(std::move(colors));
  Render_report render_report;
  if(const Error_code code = renderer.finish(image, &render_report); code != Error_code::OK)
    return internal::fail(code, detail, "the picture cannot be finished");
  if(report) {
    report->render = render_report;
    report->textured_samples = textured;
    report->seconds_texture = seconds_texture;
  }
  return Error_code::OK;
}

namespace {

std::string stem_of(const std::string& path) { return path.substr(0, path.size() - 4); }

std::string file_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// writes `text` to `path` through a temporary file in the same folder
Error_code write_text_file(const std::string& path, const std::string& text, Error_detail* detail)
{
  const std::string temporary = path + ".resy-tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.flush();
    if(!out) {
      std::remove(temporary.c_str());
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot write " + temporary);
    }
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

} // namespace

Error_code write_textured_obj(const std::string& obj_path, const Surface& surface, const Corner_uv_map& map,
                              const Lattice_pattern& pattern, int tile_size, Textured_obj_files* files,
                              Error_detail* detail)
{
  if(const Error_code code = check_fit(surface, map, pattern, detail); code != Error_code::OK)
    return code;
  if(tile_size < 8 || tile_size > 4096)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the tile size must be in [8, 4096]");
  if(obj_path.size() < 5 ||
     (obj_path.compare(obj_path.size() - 4, 4, ".obj") != 0 && obj_path.compare(obj_path.size() - 4, 4, ".OBJ") != 0))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the textured mesh is written as .obj");
  Textured_obj_files out;
  out.obj = obj_path;
  out.mtl = stem_of(obj_path) + ".mtl";
  out.texture = stem_of(obj_path) + "_texture.png";
  const Image tile = pattern_tile_image(pattern, tile_size);
  if(const Error_code code = write_png(out.texture, tile); code != Error_code::OK)
    return internal::fail(code, detail, "cannot write " + out.texture);
  std::ostringstream mtl;
  mtl << "# resy texture: one cell of the pattern '" << pattern.name() << "' (repeat the texture)\n"
      << "newmtl resy_pattern\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd " << file_name(out.texture) << "\n";
  if(const Error_code code = write_text_file(out.mtl, mtl.str(), detail); code != Error_code::OK)
    return code;
  std::ostringstream obj;
  obj << std::setprecision(17);
  obj << "# resy texture: N = " << map.n << ", pattern " << pattern.name() << "; vt = lattice coordinates"
      << (map.n == 6 ? " (a, b) of a + b w" : "") << ", one per corner 3f+k\n"
      << "mtllib " << file_name(out.mtl) << "\n";
  for(const auto& p : surface.points())
    obj << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  for(std::uint32_t c = 0; c < map.corner_numerator.size(); ++c) {
    const auto x = map.corner_lattice(c);
    obj << "vt " << x[0] << ' ' << x[1] << "\n";
  }
  obj << "usemtl resy_pattern\n";
  for(std::size_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto& t = surface.triangles()[f];
    obj << "f";
    for(int k = 0; k < 3; ++k)
      obj << ' ' << t[k] + 1 << '/' << 3 * f + k + 1;
    obj << "\n";
  }
  if(const Error_code code = write_text_file(out.obj, obj.str(), detail); code != Error_code::OK)
    return code;
  if(files)
    *files = out;
  return Error_code::OK;
}

} // namespace ReSy
