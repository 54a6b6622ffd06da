// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "view_support.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/field/singularities.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Section.h>
#include <ReSy/topology/streamlines.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <unordered_set>

namespace resy_cli {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t none = 0xffffffffu;
/// files of the page that `write_viewer()` writes itself (besides the web assets and data/)
const char* const generated_files[] = {"scene.js", "view.json", "mesh.ply"};

template <typename T>
Json packed(const char* type, const std::vector<T>& values, int item_size)
{
  Json j;
  j["type"] = type;
  j["item_size"] = item_size;
  j["count"] = values.size();
  j["data"] = base64_encode(values.data(), values.size() * sizeof(T));
  return j;
}

/// the float32 triples of `points` as a packed buffer
Json packed_points(const std::vector<ReSy::Point_3d>& points)
{
  std::vector<float> xyz;
  xyz.reserve(3 * points.size());
  for(const auto& p : points)
    for(int c = 0; c < 3; ++c)
      xyz.push_back(static_cast<float>(p[c]));
  return packed("f32", xyz, 3);
}

std::array<double, 3> cross(const ReSy::Point_3d& a, const ReSy::Point_3d& b, const ReSy::Point_3d& c)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

bool distinct(const ReSy::Triangle_indices& t) { return t[0] != t[1] && t[1] != t[2] && t[0] != t[2]; }

/// The surface as the page draws it: one buffer vertex per cover vertex used by the chosen copies
/// (so vertices along the seam appear twice, with opposite normals, and nothing is averaged across
/// it), triangles in the chosen copies' vertex order, and the edge layers indexing the same vertices.
struct Surface_buffers
{
  std::vector<float> positions;
  std::vector<std::int8_t> normals;
  std::vector<std::uint32_t> index, base_vertex, seam, boundary, nonmanifold;
  std::vector<std::uint8_t> reversed_bits; ///< bit f: face f is shown reversed
};

Surface_buffers surface_buffers(const ReSy::Surface& surface, const ReSy::Section& section)
{
  const auto& points = surface.points();
  const auto& triangles = surface.triangles();
  const std::size_t F = triangles.size();
  const std::size_t C = surface.cover_connectivity().number_of_vertices();
  // Oriented normals per cover vertex: every copy adds its normal to the cover vertices it has.
  std::vector<std::array<double, 3>> normal(C, {0., 0., 0.});
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = triangles[f];
    if(!distinct(t))
      continue;
    const auto n = cross(points[t[0]], points[t[1]], points[t[2]]);
    for(int s = 0; s < 2; ++s)
      for(std::uint32_t k = 0; k < 3; ++k) {
        auto& m = normal[surface.corner_lift(3 * f + k, s == 1)];
        for(int c = 0; c < 3; ++c)
          m[c] += s == 0 ? n[c] : -n[c];
      }
  }
  Surface_buffers b;
  std::vector<std::uint32_t> buffer_of_cover(C, none), buffer_of_base(points.size(), none);
  const auto add_vertex = [&](std::uint32_t base, const std::array<double, 3>& n) {
    const std::uint32_t id = static_cast<std::uint32_t>(b.base_vertex.size());
    b.base_vertex.push_back(base);
    for(int c = 0; c < 3; ++c)
      b.positions.push_back(static_cast<float>(points[base][c]));
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(int c = 0; c < 3; ++c)
      b.normals.push_back(static_cast<std::int8_t>(len > 0. ? std::lround(127. * n[c] / len) : 0));
    if(buffer_of_base[base] == none)
      buffer_of_base[base] = id;
    return id;
  };
  b.index.resize(3 * F, 0);
  b.reversed_bits.assign((F + 7) / 8, 0);
  std::vector<std::uint32_t> degenerate;
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = triangles[f];
    const bool reversed = section.is_reversed(f);
    if(reversed)
      b.reversed_bits[f / 8] |= static_cast<std::uint8_t>(1u << (f % 8));
    if(!distinct(t)) {
      degenerate.push_back(f);
      continue;
    }
    std::uint32_t corner_vertex[3];
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t cover = surface.corner_lift(3 * f + k, reversed);
      if(buffer_of_cover[cover] == none)
        buffer_of_cover[cover] = add_vertex(t[k], normal[cover]);
      corner_vertex[k] = buffer_of_cover[cover];
    }
    // The chosen copy's vertex order: stored (a,b,c), or reversed (a,c,b).
    b.index[3 * f] = corner_vertex[0];
    b.index[3 * f + 1] = corner_vertex[reversed ? 2 : 1];
    b.index[3 * f + 2] = corner_vertex[reversed ? 1 : 2];
  }
  const auto of_base = [&](std::uint32_t v) {
    return buffer_of_base[v] != none ? buffer_of_base[v] : add_vertex(v, {0., 0., 0.});
  };
  for(const std::uint32_t f : degenerate) // zero-area triangles keep the face numbering
    for(int k = 0; k < 3; ++k)
      b.index[3 * f + k] = of_base(triangles[f][0]);
  const auto& connectivity = surface.connectivity();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const std::uint32_t degree = connectivity.edge_degree(e);
    auto* list = degree == 1                             ? &b.boundary
                 : degree >= 3                           ? &b.nonmanifold
                 : section.is_seam_edge(connectivity, e) ? &b.seam
                                                         : nullptr;
    if(!list)
      continue;
    const auto [u, v] = connectivity.edge_vertices(e);
    list->push_back(of_base(u));
    list->push_back(of_base(v));
  }
  return b;
}

/// the script text that hands one data object to the page (`RESY_VIEW.add({...})`)
std::string data_script(const Json& data) { return "RESY_VIEW.add(" + data.dump() + ");\n"; }

/// true when `inner` is `dir` itself or inside it (both made absolute and normal)
bool relative_inside(const fs::path& dir, const fs::path& path, fs::path& relative)
{
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(dir, ec), ec),
                 b = fs::weakly_canonical(fs::absolute(path, ec), ec);
  relative = b.lexically_relative(a);
  return !relative.empty() && *relative.begin() != "..";
}

/// `OK` unless an input is one of the files the viewer writes into `dir`
ReSy::Error_code check_inputs(const std::string& dir, const std::string& web, const Viewer_options& options,
                              ReSy::Error_detail* detail)
{
  std::vector<std::string> outputs(std::begin(generated_files), std::end(generated_files));
  std::error_code ec;
  for(auto it = fs::recursive_directory_iterator(web, ec); !ec && it != fs::recursive_directory_iterator();
      it.increment(ec))
    if(it->is_regular_file(ec))
      outputs.push_back(it->path().lexically_relative(web).generic_string());
  for(const auto& input : options.inputs) {
    fs::path relative;
    if(input.empty() || !relative_inside(dir, input, relative))
      continue;
    const std::string r = relative.generic_string();
    if(r.rfind("data/", 0) == 0 || std::find(outputs.begin(), outputs.end(), r) != outputs.end())
      return ReSy::internal::fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, detail,
                                  "the input " + input + " is a file the viewer writes (" + r +
                                      "); choose another folder");
  }
  return ReSy::Error_code::OK;
}

ReSy::Error_code copy_web_assets(const fs::path& web, const fs::path& dir, ReSy::Error_detail* detail)
{
  std::error_code ec;
  for(auto it = fs::recursive_directory_iterator(web, ec); !ec && it != fs::recursive_directory_iterator();
      it.increment(ec))
  {
    if(!it->is_regular_file(ec))
      continue;
    const fs::path target = dir / it->path().lexically_relative(web);
    fs::create_directories(target.parent_path(), ec);
    std::ifstream in(it->path(), std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    if(!in || write_file_atomically(target.string(), content.str()) != ReSy::Error_code::OK)
      return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, detail,
                                  "cannot copy " + it->path().string() + " to " + target.string());
  }
  if(ec)
    return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, detail,
                                "cannot list " + web.string() + ": " + ec.message());
  return ReSy::Error_code::OK;
}

std::vector<std::array<std::uint32_t, 2>> triangle_edges(const ReSy::Triangle_soup& soup)
{
  std::unordered_set<std::uint64_t> seen;
  std::vector<std::array<std::uint32_t, 2>> edges;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if(a != b && seen.insert((std::uint64_t(a) << 32) | b).second)
        edges.push_back({a, b});
    }
  return edges;
}

/// a soup as packed buffers: positions, triangles as stored, edges
Json soup_buffers(const ReSy::Triangle_soup& soup, const std::vector<std::array<std::uint32_t, 2>>& edges)
{
  Json buffers;
  buffers["positions"] = packed_points(soup.points);
  std::vector<std::uint32_t> index, lines;
  index.reserve(3 * soup.triangles.size());
  for(const auto& t : soup.triangles)
    index.insert(index.end(), t.begin(), t.end());
  for(const auto& e : edges)
    lines.insert(lines.end(), e.begin(), e.end());
  buffers["index"] = packed("u32", index, 1);
  buffers["edges"] = packed("u32", lines, 1);
  return buffers;
}

/// reads `folder/prefix_NNNN.obj` for N = 0, 1, ... while they exist; writes one data script per
/// frame and returns the sequence entry of the manifest (null when there is no frame 0)
ReSy::Error_code write_sequence(const fs::path& dir, const fs::path& folder, const std::string& prefix,
                                const std::string& label, const ReSy::Surface& surface, const Surface_buffers& b,
                                std::size_t max_frames, Json& entry, ReSy::Error_detail* detail)
{
  entry = nullptr;
  Json files = Json::array(), kinds = Json::array();
  for(std::size_t i = 0; i < max_frames; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%04zu", prefix.c_str(), i);
    const fs::path input = folder / (std::string(name) + ".obj");
    std::error_code ec;
    if(!fs::is_regular_file(input, ec))
      break;
    ReSy::Triangle_soup soup;
    ReSy::Read_report read;
    if(const auto e = ReSy::read_triangle_soup(input.string(), soup, read); e != ReSy::Error_code::OK)
      return ReSy::internal::fail(e, detail, input.string() + ": " + read.error.message, read.error.line);
    Json data;
    data["name"] = name;
    // A frame with the surface's triangles moves the surface (and its seam and boundary lines).
    const bool same = soup.points.size() == surface.number_of_vertices() && soup.triangles == surface.triangles();
    data["kind"] = same ? "positions" : "soup";
    if(same) {
      std::vector<float> xyz(b.positions.size());
      for(std::size_t v = 0; v < b.base_vertex.size(); ++v)
        for(int c = 0; c < 3; ++c)
          xyz[3 * v + c] = static_cast<float>(soup.points[b.base_vertex[v]][c]);
      data["buffers"]["positions"] = packed("f32", xyz, 3);
    } else {
      data["buffers"] = soup_buffers(soup, triangle_edges(soup));
    }
    const std::string file = "data/" + std::string(name) + ".js";
    if(write_file_atomically((dir / file).string(), data_script(data)) != ReSy::Error_code::OK)
      return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, detail, (dir / file).string());
    files.push_back(file);
    kinds.push_back(data["kind"]);
  }
  if(!files.empty())
    entry = {{"name", prefix}, {"label", label}, {"count", files.size()}, {"files", files}, {"kinds", kinds}};
  return ReSy::Error_code::OK;
}

#ifndef RESY_WEB_BUILD_DIR
#define RESY_WEB_BUILD_DIR ""
#endif

bool has_assets(const fs::path& folder)
{
  std::error_code ec;
  return !folder.empty() && fs::is_regular_file(folder / "index.html", ec) &&
         fs::is_regular_file(folder / "lib" / "three.min.js", ec);
}

} // namespace

std::string base64_encode(const void* data, std::size_t size)
{
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for(; i + 2 < size; i += 3) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    out += alphabet[v >> 18];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if(i < size) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (i + 1 < size ? std::uint32_t(p[i + 1]) << 8 : 0u);
    out += alphabet[v >> 18];
    out += alphabet[(v >> 12) & 63];
    out += i + 1 < size ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

ReSy::Error_code write_file_atomically(const std::string& path, const std::string& content)
{
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if(!out) {
      std::remove(temporary.c_str());
      return ReSy::Error_code::ERROR_CANNOT_WRITE_FILE;
    }
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return ReSy::Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return ReSy::Error_code::OK;
}

std::string find_web_assets()
{
  if(const char* env = std::getenv("RESY_WEB_DIR"); env && has_assets(env))
    return env;
  if(has_assets(RESY_WEB_BUILD_DIR))
    return RESY_WEB_BUILD_DIR;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if(!ec) {
    for(const fs::path& candidate :
        {exe.parent_path() / "web", exe.parent_path().parent_path() / "share" / "resy" / "web"})
      if(has_assets(candidate))
        return candidate.string();
  }
  return std::string();
}

ReSy::Error_code viewer_field_layers(const ReSy::Reflection_field& field, const Viewer_field_options& options,
                                     Json& layers)
{
  const int n = field.symmetry();
  ReSy::Singularity_report singularities;
  if(const auto e = ReSy::compute_singularities(field, singularities); e != ReSy::Error_code::OK)
    return e;
  layers = Json::object();
  layers["n"] = n;
  Json list = Json::array();
  for(const auto& s : singularities.singularities)
    list.push_back({{"face", s.face},
                    {"position", {s.position[0], s.position[1], s.position[2]}},
                    {"index_numerator", s.index_numerator},
                    {"index_fraction", std::to_string(s.index_numerator) + "/" + std::to_string(n)}});
  layers["singularities"] = list;
  layers["index_sum_numerator"] = singularities.numerator_sum;
  layers["euler_characteristic"] = singularities.euler_characteristic;
  layers["boundary_turning_sum"] = singularities.boundary_turning_sum;

  const auto& surface = field.surface();
  double area = 0.;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    area += surface.face_area(f);
  ReSy::Streamline_placement placement;
  placement.lines = options.streamlines;
  ReSy::Streamline_options line_options;
  line_options.max_length = options.streamline_length * std::sqrt(area);
  std::vector<ReSy::Streamline> lines;
  if(options.streamlines > 0 && line_options.max_length > 0.)
    if(const auto e = ReSy::trace_streamlines(field, placement, line_options, lines); e != ReSy::Error_code::OK)
      return e;
  // Polylines as segments, keeping a point where the line has moved half a mean edge length
  // since the last kept one (the tracer's steps are a quarter of it), and every line's ends.
  const double spacing2 = 0.25 * surface.mean_edge_length() * surface.mean_edge_length();
  std::vector<ReSy::Point_3d> segments;
  std::size_t traced_points = 0;
  for(const auto& line : lines) {
    traced_points += line.points.size();
    for(std::size_t last = 0; last + 1 < line.points.size();) {
      std::size_t j = last + 1;
      const auto& p = line.points[last];
      const auto far = [&](std::size_t k) {
        const auto& q = line.points[k];
        return (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]) >=
               spacing2;
      };
      while(j + 1 < line.points.size() && !far(j))
        ++j;
      segments.push_back(line.points[last]);
      segments.push_back(line.points[j]);
      last = j;
    }
  }
  layers["streamlines"] = lines.size();
  layers["streamline_points"] = traced_points;
  layers["buffers"]["streamlines"] = packed_points(segments);

  const std::size_t used = surface.number_of_used_vertices();
  const std::size_t stride =
      options.max_glyph_vertices == 0
          ? 0
          : std::max<std::size_t>(1, (used + options.max_glyph_vertices - 1) / options.max_glyph_vertices);
  const double length = options.glyph_length * surface.mean_edge_length();
  segments.clear();
  std::size_t glyph_vertices = 0;
  for(std::uint32_t v = 0, k = 0; stride > 0 && v < surface.number_of_vertices(); ++v) {
    if(!surface.is_used_vertex(v) || (k++ % stride) != 0)
      continue;
    ++glyph_vertices;
    const auto& p = surface.soup().points[v];
    for(const auto& d : field.member_directions(v)) {
      segments.push_back(p);
      segments.push_back({p[0] + length * d[0], p[1] + length * d[1], p[2] + length * d[2]});
    }
  }
  layers["glyph_vertices"] = glyph_vertices;
  layers["buffers"]["glyphs"] = packed_points(segments);
  return ReSy::Error_code::OK;
}

bool read_viewer_soup(const std::string& path, const std::string& name, const std::string& label,
                      Viewer_soup_layer& layer, int& exit_code)
{
  layer = Viewer_soup_layer();
  layer.name = name;
  layer.label = label;
  layer.source = path;
  ReSy::Read_report read;
  if(const auto e = ReSy::read_triangle_soup(path, layer.soup, read); e != ReSy::Error_code::OK) {
    exit_code = fail(e, path,
                     (read.error.line > 0 ? "line " + std::to_string(read.error.line) + ": " : std::string()) +
                         read.error.message);
    return false;
  }
  if(read.format == ReSy::Mesh_format::OBJ && read.triangulated_polygons > 0) {
    // The polygon edges (a quad mesh shows quads, not its split diagonals), from the `f` records;
    // the reader above has already checked every index.
    std::ifstream in(path);
    std::string line;
    long points = 0;
    const long total = static_cast<long>(layer.soup.points.size());
    std::unordered_set<std::uint64_t> seen;
    bool ok = true;
    while(ok && std::getline(in, line)) {
      if(line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t'))
        ++points;
      if(line.size() < 2 || line[0] != 'f' || (line[1] != ' ' && line[1] != '\t'))
        continue;
      std::istringstream tokens(line.substr(2));
      std::vector<long> polygon;
      for(std::string token; tokens >> token;) {
        if(token[0] == '#')
          break;
        char* end = nullptr;
        const long i = std::strtol(token.c_str(), &end, 10);
        const long index = i < 0 ? points + i : i - 1;
        ok = end != token.c_str() && index >= 0 && index < total;
        if(!ok)
          break;
        polygon.push_back(index);
      }
      for(std::size_t k = 0; ok && k < polygon.size(); ++k) {
        const auto a = static_cast<std::uint32_t>(std::min(polygon[k], polygon[(k + 1) % polygon.size()]));
        const auto b = static_cast<std::uint32_t>(std::max(polygon[k], polygon[(k + 1) % polygon.size()]));
        if(a != b && seen.insert((std::uint64_t(a) << 32) | b).second)
          layer.edges.push_back({a, b});
      }
    }
    if(!ok)
      layer.edges.clear();
  }
  if(layer.edges.empty())
    layer.edges = triangle_edges(layer.soup);
  return true;
}

namespace {

/// Writes the data scripts of one page and collects the manifest's lists.
struct Page_writer
{
  fs::path out;
  ReSy::Error_detail* detail;
  Json files = Json::array(), layers = Json::array(), soups = Json::array(), sequences = Json::array();
  Json field_summary = nullptr;

  ReSy::Error_code write(const std::string& name, const std::string& content) const
  {
    if(write_file_atomically((out / name).string(), content) != ReSy::Error_code::OK)
      return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, detail,
                                  "cannot write " + (out / name).string());
    return ReSy::Error_code::OK;
  }
  /// a data script loaded at start
  ReSy::Error_code data(const std::string& file, const Json& object)
  {
    files.push_back(file);
    return write(file, data_script(object));
  }
  void layer(const std::string& name, const std::string& label, bool visible, std::size_t count = std::size_t(-1))
  {
    Json l = {{"name", name}, {"label", label}, {"visible", visible}};
    if(count != std::size_t(-1))
      l["count"] = count;
    layers.push_back(l);
  }

  ReSy::Error_code surface_layers(const Surface_buffers& b)
  {
    Json object;
    object["name"] = "surface";
    object["buffers"] = {{"positions", packed("f32", b.positions, 3)},
                         {"normals", packed("i8", b.normals, 3)},
                         {"index", packed("u32", b.index, 1)},
                         {"base_vertex", packed("u32", b.base_vertex, 1)},
                         {"reversed_bits", packed("u8", b.reversed_bits, 1)},
                         {"seam", packed("u32", b.seam, 1)},
                         {"boundary", packed("u32", b.boundary, 1)},
                         {"nonmanifold", packed("u32", b.nonmanifold, 1)}};
    layer("surface", "surface (orange: front of the shown copy, blue: back)", true);
    layer("seam", "seam (green)", true, b.seam.size() / 2);
    layer("boundary", "boundary (black)", true, b.boundary.size() / 2);
    if(!b.nonmanifold.empty())
      layer("nonmanifold", "non-manifold edges (red)", true, b.nonmanifold.size() / 2);
    return data("data/surface.js", object);
  }

  ReSy::Error_code field_layers(const ReSy::Reflection_field& field, const Viewer_field_options& options)
  {
    Json object;
    if(const auto e = viewer_field_layers(field, options, object); e != ReSy::Error_code::OK)
      return ReSy::internal::fail(e, detail, "cannot trace the streamlines of the field");
    object["name"] = "field";
    field_summary = {{"n", object["n"]},
                     {"singularities", object["singularities"].size()},
                     {"index_sum_numerator", object["index_sum_numerator"]},
                     {"streamlines", object["streamlines"]},
                     {"glyph_vertices", object["glyph_vertices"]}};
    layer("streamlines", "streamlines", true);
    layer("glyphs", "glyphs (N directions per vertex)", false);
    layer("singularities", "singularities (red +, blue -)", true);
    return data("data/field.js", object);
  }

  ReSy::Error_code soup_layer(const Viewer_soup_layer& soup)
  {
    layer(soup.name, soup.label, true);
    soups.push_back({{"name", soup.name},
                     {"source", soup.source},
                     {"vertices", soup.soup.points.size()},
                     {"faces", soup.soup.triangles.size()},
                     {"edges", soup.edges.size()}});
    return data("data/soup_" + soup.name + ".js",
                {{"name", soup.name}, {"buffers", soup_buffers(soup.soup, soup.edges)}});
  }

  Json manifest(const ReSy::Surface& surface, const Surface_buffers& b, const Viewer_options& options) const
  {
    const auto& connectivity = surface.connectivity();
    const auto& box = surface.bounding_box();
    Json m;
    m["format"] = "resy-view";
    m["version"] = 1;
    m["title"] = options.title.empty() ? options.mesh_name : options.title;
    m["mesh_name"] = options.mesh_name;
    m["mesh"] = "mesh.ply";
    m["vertices"] = surface.number_of_vertices();
    m["used_vertices"] = surface.number_of_used_vertices();
    m["faces"] = surface.number_of_faces();
    m["edges"] = connectivity.number_of_edges();
    m["euler_characteristic"] = static_cast<long>(surface.number_of_used_vertices()) -
                                static_cast<long>(connectivity.number_of_edges()) +
                                static_cast<long>(surface.number_of_faces());
    m["buffer_vertices"] = b.base_vertex.size();
    m["seam_edges"] = b.seam.size() / 2;
    m["boundary_edges"] = b.boundary.size() / 2;
    m["nonmanifold_edges"] = b.nonmanifold.size() / 2;
    m["bounding_box"] = {box[0], box[1], box[2], box[3], box[4], box[5]};
    m["n"] = field_summary.is_null() ? Json(0) : field_summary["n"];
    m["field"] = field_summary;
    m["field_options"] = {{"streamlines", options.field.streamlines},
                          {"streamline_length", options.field.streamline_length},
                          {"max_glyph_vertices", options.field.max_glyph_vertices},
                          {"glyph_length", options.field.glyph_length}};
    m["colors"] = {{"front", "#ec9646"},    {"back", "#508cd4"},        {"seam", "#00a03c"},
                   {"boundary", "#141414"}, {"nonmanifold", "#dc143c"}, {"streamlines", "#202020"},
                   {"glyphs", "#303030"},   {"positive", "#c81e1e"},    {"negative", "#1e50c8"}};
    m["layers"] = layers;
    m["soups"] = soups;
    m["sequences"] = sequences;
    m["files"] = files;
    return m;
  }
};

std::uintmax_t folder_bytes(const fs::path& dir)
{
  std::error_code ec;
  std::uintmax_t bytes = 0;
  for(auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
      it.increment(ec))
    if(it->is_regular_file(ec))
      bytes += it->file_size(ec);
  return bytes;
}

} // namespace

ReSy::Error_code write_viewer(const std::string& dir, const std::shared_ptr<const ReSy::Surface>& surface,
                              const ReSy::Reflection_field* field, const Viewer_options& options, Json& report,
                              ReSy::Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string web = options.web_folder.empty() ? find_web_assets() : options.web_folder;
  if(!has_assets(web))
    return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, detail,
                                "no viewer assets (index.html and lib/three.min.js) found" +
                                    (web.empty() ? std::string() : " in " + web) +
                                    "; build ReSy with Debian's libjs-three installed, or set RESY_WEB_DIR");
  if(field && !field->is_empty() &&
     (field->surface().number_of_vertices() != surface->number_of_vertices() ||
      field->surface().number_of_faces() != surface->number_of_faces()))
    return ReSy::internal::fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, detail, "the field belongs to another mesh");
  if(const auto e = check_inputs(dir, web, options, detail); e != ReSy::Error_code::OK)
    return e;
  Page_writer page{fs::path(dir), detail};
  std::error_code ec;
  fs::create_directories(page.out / "data", ec);
  if(ec)
    return ReSy::internal::fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, detail,
                                "cannot create " + (page.out / "data").string() + ": " + ec.message());

  const Surface_buffers b = surface_buffers(*surface, ReSy::display_section(*surface));
  if(const auto e = page.surface_layers(b); e != ReSy::Error_code::OK)
    return e;
  if(field && !field->is_empty())
    if(const auto e = page.field_layers(*field, options.field); e != ReSy::Error_code::OK)
      return e;
  for(const auto& soup : options.soups)
    if(const auto e = page.soup_layer(soup); e != ReSy::Error_code::OK)
      return e;
  const fs::path frames_folder = options.frames_folder.empty() ? page.out : fs::path(options.frames_folder);
  for(const auto& [prefix, label] :
      {std::pair<std::string, std::string>{"frame", "frames"}, {"layout", "cover layouts"}}) {
    Json entry;
    if(const auto e =
           write_sequence(page.out, frames_folder, prefix, label, *surface, b, options.max_frames, entry, detail);
       e != ReSy::Error_code::OK)
      return e;
    if(!entry.is_null())
      page.sequences.push_back(entry);
  }
  if(const auto e = ReSy::write_triangle_soup((page.out / "mesh.ply").string(), surface->soup(), {true, 17});
     e != ReSy::Error_code::OK)
    return ReSy::internal::fail(e, detail, "cannot write " + (page.out / "mesh.ply").string());
  const Json manifest = page.manifest(*surface, b, options);
  if(const auto e = page.write("scene.js", "RESY_VIEW.scene(" + manifest.dump() + ");\n"); e != ReSy::Error_code::OK)
    return e;
  if(const auto e = page.write("view.json", manifest.dump(2) + "\n"); e != ReSy::Error_code::OK)
    return e;
  if(const auto e = copy_web_assets(web, page.out, detail); e != ReSy::Error_code::OK)
    return e;

  report = Json::object();
  report["output"] = dir;
  report["index"] = (page.out / "index.html").string();
  for(const char* key : {"vertices", "faces", "euler_characteristic", "buffer_vertices", "seam_edges", "boundary_edges",
                         "nonmanifold_edges", "n", "field", "soups"})
    report[key] = manifest[key];
  report["sequences"] = Json::array();
  for(const auto& s : page.sequences)
    report["sequences"].push_back({{"name", s["name"]}, {"count", s["count"]}});
  report["bytes"] = folder_bytes(page.out);
  report["web_assets"] = web;
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ReSy::Error_code::OK;
}

} // namespace resy_cli
