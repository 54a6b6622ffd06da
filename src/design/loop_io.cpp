// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The loop file of the ReSy viewer (doc/design.md, "Loop files"), read and written exactly.
#include <ReSy/design/Edge_loop.h>

#include <ReSy/design/design_io.h>
#include <ReSy/surface/Surface.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ReSy {

namespace {

constexpr std::size_t max_loop_ids = std::size_t(1) << 26;

// The line without its comment and surrounding white space.
std::string strip(const std::string& line)
{
  std::string s = line.substr(0, line.find('#'));
  const auto first = s.find_first_not_of(" \t\r\n");
  if(first == std::string::npos)
    return std::string();
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

bool parse_count(const std::string& text, unsigned long long& value)
{
  if(text.empty() || text[0] == '-' || text[0] == '+')
    return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtoull(text.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}

} // namespace

Error_code read_loop_file(const std::string& path, Edge_loop& loop, Loop_file_info& info, Error_detail* detail)
{
  std::ifstream in(path);
  if(!in)
    return internal::fail(Error_code::ERROR_CANNOT_OPEN_FILE, detail, "cannot open the loop file");
  std::string line;
  std::size_t number = 0;
  bool magic = false, have_count = false, have_vertices = false, have_faces = false;
  unsigned long long count = 0;
  Loop_file_info header;
  while(!have_count && std::getline(in, line)) {
    ++number;
    const std::string s = strip(line);
    if(s.empty())
      continue;
    std::istringstream words(s);
    std::string key, value, extra;
    words >> key >> value;
    if(words >> extra)
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "a header line has more than a key and a value",
                            number);
    if(!magic) {
      if(key != "RESY_LOOP" || value != "1")
        return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail,
                              "not a loop file (the first line must be RESY_LOOP 1)", number);
      magic = true;
      continue;
    }
    unsigned long long n = 0;
    if(!parse_count(value, n))
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "'" + key + "' needs a non-negative integer",
                            number);
    if(key == "vertices") {
      header.mesh_vertices = static_cast<std::size_t>(n);
      have_vertices = true;
    } else if(key == "faces") {
      header.mesh_faces = static_cast<std::size_t>(n);
      have_faces = true;
    } else if(key == "closed") {
      if(n > 1)
        return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "'closed' must be 0 or 1", number);
      header.closed = n == 1;
    } else if(key == "count") {
      if(n > max_loop_ids)
        return internal::fail(Error_code::ERROR_SIZE_LIMIT, detail, "more than 2^26 loop vertices", number);
      count = n;
      have_count = true;
    } else
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "unknown key '" + key + "'", number);
  }
  if(!magic)
    return internal::fail(Error_code::ERROR_TRUNCATED_FILE, detail, "the file is empty", number);
  if(!have_count)
    return internal::fail(Error_code::ERROR_TRUNCATED_FILE, detail, "the header ends without 'count'", number);
  if(!have_vertices || !have_faces)
    return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "the header needs 'vertices' and 'faces'", number);
  Edge_loop result;
  result.vertices.reserve(static_cast<std::size_t>(count));
  while(std::getline(in, line)) {
    ++number;
    const std::string s = strip(line);
    if(s.empty())
      continue;
    unsigned long long id = 0;
    if(!parse_count(s, id) || id >= 0xffffffffull)
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "'" + s + "' is not a vertex id", number);
    if(result.vertices.size() == count)
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, "more ids than 'count' announces", number);
    result.vertices.push_back(static_cast<std::uint32_t>(id));
  }
  if(result.vertices.size() != count)
    return internal::fail(Error_code::ERROR_TRUNCATED_FILE, detail,
                          "the file ends after " + std::to_string(result.vertices.size()) + " of " +
                              std::to_string(count) + " ids",
                          number);
  loop = std::move(result);
  info = header;
  return Error_code::OK;
}

Error_code read_loop_file(const std::string& path, const Surface& surface, Edge_loop& loop, Loop_build_report* report,
                          Error_detail* detail)
{
  Edge_loop raw;
  Loop_file_info info;
  if(const Error_code status = read_loop_file(path, raw, info, detail); status != Error_code::OK)
    return status;
  if(info.mesh_vertices != surface.number_of_vertices() || info.mesh_faces != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the loop was drawn on a mesh with " + std::to_string(info.mesh_vertices) + " vertices and " +
                              std::to_string(info.mesh_faces) + " faces, this one has " +
                              std::to_string(surface.number_of_vertices()) + " and " +
                              std::to_string(surface.number_of_faces()));
  if(!info.closed)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the file holds an open path ('closed 0'), not a loop");
  return make_loop_from_vertices(surface, raw.vertices, loop, Loop_options(), report, detail);
}

Error_code write_loop_file(const std::string& path, const Surface& surface, const Edge_loop& loop,
                           const std::string& comment, Error_detail* detail)
{
  std::ostringstream out;
  out << "RESY_LOOP 1\n";
  std::istringstream lines(comment);
  for(std::string line; std::getline(lines, line);)
    out << "# " << line << "\n";
  out << "vertices " << surface.number_of_vertices() << "\n"
      << "faces " << surface.number_of_faces() << "\n"
      << "closed 1\n"
      << "count " << loop.vertices.size() << "\n";
  for(std::uint32_t v : loop.vertices)
    out << v << "\n";
  return write_text_atomically(path, out.str(), detail);
}

} // namespace ReSy
