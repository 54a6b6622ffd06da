// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/write_cover.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <string>
#include <unordered_map>
#include <vector>

namespace ReSy {

namespace {

constexpr std::uint8_t palette[10][3] = {{228, 26, 28},  {55, 126, 184}, {77, 175, 74}, {152, 78, 163},
                                         {255, 127, 0},  {230, 200, 40}, {166, 86, 40}, {247, 129, 191},
                                         {40, 190, 190}, {120, 120, 200}};

std::string lower_extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos)
    return std::string();
  std::string e = path.substr(dot);
  for(char& c : e)
    c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return e;
}

// the group (and material) name of a face
std::string group_of(const Cover_layout& layout, std::uint32_t f)
{
  switch(Cover_piece_kind(layout.face_piece[f])) {
  case Cover_piece_kind::LAYER: return "sheet_" + std::to_string(layout.face_layer[f]);
  case Cover_piece_kind::TUBE: return "tube_" + std::to_string(layout.face_part[f]);
  case Cover_piece_kind::STATION: return "station_" + std::to_string(layout.face_part[f]);
  case Cover_piece_kind::COLLAR: return "collar_" + std::to_string(layout.face_part[f]);
  }
  return "other";
}

// writes `body` to a temporary file beside `path` and renames it
template <typename Body>
Error_code write_atomically(const std::string& path, const Body& body, Error_detail* detail)
{
  const std::string temporary = path + ".resy-tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out)
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot open " + temporary + " for writing");
    out << std::setprecision(17);
    body(out);
    out.flush();
    if(!out) {
      out.close();
      std::remove(temporary.c_str());
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "writing " + temporary + " failed");
    }
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

std::string file_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Error_code write_obj(const std::string& path, const Cover_layout& layout, Error_detail* detail)
{
  const std::string mtl = path.substr(0, path.find_last_of('.')) + ".mtl";
  // the faces grouped, in order of first appearance of their group
  std::vector<std::string> names;
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<std::uint32_t> first;
  std::unordered_map<std::string, std::size_t> index;
  for(std::uint32_t f = 0; f < layout.soup.triangles.size(); ++f) {
    const std::string g = group_of(layout, f);
    const std::size_t i = index.emplace(g, names.size()).first->second;
    if(i == names.size()) {
      names.push_back(g);
      members.emplace_back();
      first.push_back(f);
    }
    members[i].push_back(f);
  }
  const Error_code code = write_atomically(
      mtl,
      [&](std::ostream& out) {
        out << "# resy cover: one material per layer, tube, station and collar\n";
        for(std::size_t i = 0; i < names.size(); ++i) {
          const auto c = cover_piece_color(layout, first[i]);
          out << "newmtl " << names[i] << "\nKd " << c[0] / 255. << ' ' << c[1] / 255. << ' ' << c[2] / 255. << "\n";
        }
      },
      detail);
  if(code != Error_code::OK)
    return code;
  return write_atomically(
      path,
      [&](std::ostream& out) {
        out << "# resy cover: N = " << layout.n << ", " << layout.tubes.size() << " tubes, " << layout.stations.size()
            << " docking stations; glued by index\n";
        out << "mtllib " << file_name(mtl) << "\n";
        for(const auto& p : layout.soup.points)
          out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
        for(std::size_t i = 0; i < names.size(); ++i) {
          out << "g " << names[i] << "\nusemtl " << names[i] << "\n";
          for(std::uint32_t f : members[i]) {
            const auto& t = layout.soup.triangles[f];
            out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
          }
        }
      },
      detail);
}

Error_code write_ply(const std::string& path, const Cover_layout& layout, Error_detail* detail)
{
  return write_atomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat ascii 1.0\ncomment resy cover: N = " << layout.n << "\nelement vertex "
            << layout.soup.points.size() << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
            << layout.soup.triangles.size()
            << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar "
               "blue\n"
               "property int layer\nend_header\n";
        for(const auto& p : layout.soup.points)
          out << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
        for(std::uint32_t f = 0; f < layout.soup.triangles.size(); ++f) {
          const auto& t = layout.soup.triangles[f];
          const auto c = cover_piece_color(layout, f);
          out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2])
              << ' ' << layout.face_layer[f] << "\n";
        }
      },
      detail);
}

} // namespace

std::array<std::uint8_t, 3> cover_piece_color(const Cover_layout& layout, std::uint32_t f)
{
  switch(Cover_piece_kind(layout.face_piece[f])) {
  case Cover_piece_kind::LAYER: {
    const auto& c = palette[static_cast<std::size_t>(layout.face_layer[f]) % 10];
    return {c[0], c[1], c[2]};
  }
  case Cover_piece_kind::TUBE: return {150, 150, 150};
  case Cover_piece_kind::STATION: return {90, 90, 90};
  case Cover_piece_kind::COLLAR: return {200, 200, 200};
  }
  return {0, 0, 0};
}

Error_code write_cover_layout(const std::string& path, const Cover_layout& layout, Error_detail* detail)
{
  const std::string extension = lower_extension(path);
  if(extension == ".obj")
    return write_obj(path, layout, detail);
  if(extension == ".ply")
    return write_ply(path, layout, detail);
  return internal::fail(Error_code::ERROR_UNKNOWN_FORMAT, detail,
                        "a cover is written as .obj (with a .mtl beside it) or .ply");
}

} // namespace ReSy
