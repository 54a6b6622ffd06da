// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_IO_IO_TEST_SUPPORT_H
#define RESY_TEST_IO_IO_TEST_SUPPORT_H

// Small helpers of the IO tests: files from bytes, binary encoders, exact soup comparison.

#include "test_data.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ReSy_test_io {

/// writes `bytes` to a fresh temporary file ending in `suffix` and returns its path
inline std::string write_temporary(const std::string& bytes, const std::string& suffix)
{
  const std::string path = ReSy_test::temporary_path(suffix);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if(f == nullptr)
    throw std::runtime_error("cannot create " + path);
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  std::fclose(f);
  if(!ok)
    throw std::runtime_error("cannot write " + path);
  return path;
}

/// the bytes of the file `path`
inline std::string file_bytes(const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if(f == nullptr)
    throw std::runtime_error("cannot open " + path);
  std::string bytes;
  char buffer[65536];
  std::size_t n = 0;
  while((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    bytes.append(buffer, n);
  std::fclose(f);
  return bytes;
}

struct Read_result
{
  ReSy::Error_code code = ReSy::Error_code::OK;
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
};

/// reads `bytes` through a temporary file, as a user would
inline Read_result read_bytes(const std::string& bytes, const std::string& suffix,
                              const ReSy::Read_options& options = ReSy::Read_options())
{
  Read_result r;
  const std::string path = write_temporary(bytes, suffix);
  r.code = ReSy::read_triangle_soup(path, r.soup, r.report, options);
  std::remove(path.c_str());
  return r;
}

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// appends the bytes of `value` in little-endian (or big-endian) order
template <class T>
void put(std::string& out, T value, bool big_endian = false)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if(big_endian == host_is_little_endian())
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  out.append(bytes, sizeof(T));
}

/// points equal bit for bit (so 0.0 and -0.0 differ) and triangles equal
inline bool identical(const ReSy::Triangle_soup& a, const ReSy::Triangle_soup& b)
{
  return a.points.size() == b.points.size() && a.triangles == b.triangles &&
         (a.points.empty() ||
          std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(a.points[0])) == 0);
}

/// Euler characteristic V - E + F of the soup as stored (edges are unordered index pairs)
inline long euler_characteristic(const ReSy::Triangle_soup& soup)
{
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      edges.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
    }
  return static_cast<long>(soup.points.size()) - static_cast<long>(edges.size()) +
         static_cast<long>(soup.triangles.size());
}

} // namespace ReSy_test_io

#endif // RESY_TEST_IO_IO_TEST_SUPPORT_H
