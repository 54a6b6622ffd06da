// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Shared by the design subcommands (loop, attach, cut-handle, link, seam, smooth): loop files,
// output checks and atomic writes, and the design report as JSON.
#ifndef RESY_DEMO_CLI_DESIGN_CLI_SUPPORT_H
#define RESY_DEMO_CLI_DESIGN_CLI_SUPPORT_H

#include "cli_support.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/design/Edge_loop.h>
#include <ReSy/design/attach_part.h>
#include <ReSy/design/design_io.h>
#include <ReSy/render/Image.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace resy_cli {
namespace design_cli {

inline Json tristate_json(ReSy::Tristate t)
{
  return t == ReSy::Tristate::UNKNOWN ? Json(nullptr) : Json(t == ReSy::Tristate::YES);
}

/// reads a loop file for `surface` (printing `resy: PATH: problem` on failure)
inline bool read_loop(const std::string& path, const ReSy::Surface& surface, ReSy::Edge_loop& loop, int& exit_code)
{
  ReSy::Error_detail detail;
  ReSy::Loop_build_report build;
  const ReSy::Error_code code = ReSy::read_loop_file(path, surface, loop, &build, &detail);
  if(code != ReSy::Error_code::OK) {
    exit_code = fail(code, path,
                     detail.line > 0 ? "line " + std::to_string(detail.line) + ": " + detail.message : detail.message);
    return false;
  }
  return true;
}

/// refuses an output that is not a mesh format ReSy writes, or that names an input
inline bool check_mesh_output(const std::string& output, const std::vector<std::string>& inputs, int& exit_code)
{
  const auto format = ReSy::format_from_extension(output);
  if(format == ReSy::Mesh_format::UNKNOWN || format == ReSy::Mesh_format::STL_ASCII) {
    exit_code =
        fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "write .off, .obj or .ply (STL cannot keep the indices)");
    return false;
  }
  ReSy::Error_detail detail;
  if(ReSy::check_output_path(output, inputs, &detail) != ReSy::Error_code::OK) {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, output, detail.message);
    return false;
  }
  return true;
}

inline bool write_mesh(const std::string& output, const ReSy::Triangle_soup& soup, int& exit_code)
{
  ReSy::Error_detail detail;
  if(const auto code = ReSy::write_soup_atomically(output, soup, &detail); code != ReSy::Error_code::OK) {
    exit_code = fail(code, output, detail.message);
    return false;
  }
  return true;
}

/// writes a PNG to a temporary name in the same folder and renames it
inline ReSy::Error_code write_png_atomically(const std::string& path, const ReSy::Image& image)
{
  const std::string temporary = path + ".resy-tmp.png";
  if(const auto code = ReSy::write_png(temporary, image); code != ReSy::Error_code::OK) {
    std::remove(temporary.c_str());
    return code;
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return ReSy::Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return ReSy::Error_code::OK;
}

/// parses "a,b,c" (commas or spaces) into unsigned integers; false on anything else
inline bool parse_ids(const std::string& text, std::vector<std::uint32_t>& ids)
{
  std::string s = text;
  for(char& c : s)
    if(c == ',')
      c = ' ';
  std::istringstream in(s);
  std::string word;
  ids.clear();
  while(in >> word) {
    if(word.find_first_not_of("0123456789") != std::string::npos || word.size() > 10)
      return false;
    const unsigned long long v = std::stoull(word);
    if(v >= 0xffffffffull)
      return false;
    ids.push_back(static_cast<std::uint32_t>(v));
  }
  return true;
}

/// reads a file of ids (one or more per line, `#` comments), e.g. a face list
inline bool read_id_file(const std::string& path, std::vector<std::uint32_t>& ids, int& exit_code)
{
  std::ifstream in(path);
  if(!in) {
    exit_code = fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, path);
    return false;
  }
  ids.clear();
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::vector<std::uint32_t> more;
    if(!parse_ids(line.substr(0, line.find('#')), more)) {
      exit_code =
          fail(ReSy::Error_code::ERROR_MALFORMED_FILE, path, "line " + std::to_string(number) + ": not a list of ids");
      return false;
    }
    ids.insert(ids.end(), more.begin(), more.end());
  }
  return true;
}

inline std::string topology_change(const ReSy::Topology_report& before, const ReSy::Topology_report& after)
{
  auto name = [](ReSy::Tristate t) {
    return t == ReSy::Tristate::YES ? "orientable" : t == ReSy::Tristate::NO ? "non-orientable" : "unknown";
  };
  return "chi " + std::to_string(before.euler_characteristic) + " -> " + std::to_string(after.euler_characteristic) +
         ", " + name(before.orientable) + " -> " + name(after.orientable) + ", " + before.classification + " -> " +
         after.classification;
}

/// the design report: the result's `info` keys at the top level, the input's under `before`
inline Json to_json(const ReSy::Design_report& r)
{
  Json j;
  j["operation"] = r.operation;
  j["part"] = r.part;
  j["loop_vertices"] = r.loop_vertices;
  j["expected_euler_characteristic"] = r.expected_euler_characteristic;
  j["expected_orientable"] = tristate_json(r.expected_orientable);
  j["topology_change"] = topology_change(r.before, r.after);
  j["part_euler_characteristic"] = r.part_euler_characteristic;
  j["removed_faces"] = r.removed_faces;
  j["removed_euler_characteristic"] = r.removed_euler_characteristic;
  j["added_faces"] = r.added_faces;
  j["placement"] = {{"shift", r.placement_shift},       {"reversed", r.placement_reversed},
                    {"mirrored", r.placement_mirrored}, {"rms", r.placement_rms},
                    {"scale", r.placement_scale},       {"halvings", r.placement_halvings}};
  j["collar_vertices"] = r.collar_vertices;
  j["relaxation"] = {{"iterations", r.relaxation_iterations},
                     {"halvings", r.relaxation_halvings},
                     {"rejected", r.relaxation_rejected}};
  j["self_intersecting_pairs_before"] =
      r.self_intersecting_pairs_before >= 0 ? Json(r.self_intersecting_pairs_before) : Json(nullptr);
  j["self_intersecting_pairs"] =
      r.self_intersecting_pairs_after >= 0 ? Json(r.self_intersecting_pairs_after) : Json(nullptr);
  j["pairs_outside_allowed"] = r.pairs_outside_allowed >= 0 ? Json(r.pairs_outside_allowed) : Json(nullptr);
  j["before"] = resy_cli::to_json(r.before);
  const Json after = resy_cli::to_json(r.after);
  merge_into(j, after);
  j["seconds"] = r.seconds;
  return j;
}

} // namespace design_cli
} // namespace resy_cli

#endif // RESY_DEMO_CLI_DESIGN_CLI_SUPPORT_H
