// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// libFuzzer target for one reader (RESY_FUZZ_FORMAT), then the surface core on what it accepts:
// a reader must either fail cleanly (empty soup, a message) or return indices in range, and the
// connectivity, double cover and topology report must survive whatever it returned.
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1)
    return 0;
  // The first byte chooses the options, so strict, dropping and keeping readers are explored.
  ReSy::Read_options options;
  options.drop_degenerate_polygons = (data[0] & 1) != 0;
  options.keep_repeated_vertex_triangles = (data[0] & 2) != 0;
  options.max_vertices = std::size_t(1) << 16;
  options.max_faces = std::size_t(1) << 16;
  const std::vector<char> buffer(data + 1, data + size);
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
  const auto code = ReSy::read_triangle_soup_from_buffer(buffer.data(), buffer.size(),
                                                         ReSy::Mesh_format::RESY_FUZZ_FORMAT, soup, report, options);
  if(code != ReSy::Error_code::OK) {
    if(!soup.points.empty() || !soup.triangles.empty() || report.error.message.empty())
      __builtin_trap();
    return 0;
  }
  for(const auto& t : soup.triangles)
    for(auto v : t)
      if(v >= soup.points.size())
        __builtin_trap();
  // what the reader says it ignored or kept lies within the file and the options
  if(report.ignored_trailing_bytes > buffer.size() || report.ignored_trailing_records > buffer.size() ||
     (!options.keep_repeated_vertex_triangles && report.repeated_vertex_triangles > 0) ||
     report.repeated_vertex_triangles > soup.triangles.size())
    __builtin_trap();
  std::shared_ptr<const ReSy::Surface> surface;
  if(ReSy::make_surface(soup, surface) != ReSy::Error_code::OK)
    __builtin_trap(); // the reader accepted it: indices are in range and coordinates finite
  const auto topology = ReSy::compute_topology_report(*surface);
  // chi(cover) = 2 chi(split surface) is not checked here (non-manifold input); the count of
  // faces must always match.
  if(topology.faces != soup.triangles.size())
    __builtin_trap();
  return 0;
}
