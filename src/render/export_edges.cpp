// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/export_edges.h>

#include "render/render_support.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace ReSy {

std::vector<std::uint32_t> select_edges(const Surface& surface, const Section& section, Edge_class kind)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::uint32_t> edges;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const std::uint32_t degree = connectivity.edge_degree(e);
    const bool selected = kind == Edge_class::BOUNDARY       ? degree == 1
                          : kind == Edge_class::NON_MANIFOLD ? degree >= 3
                                                             : section.size() == connectivity.number_of_faces() &&
                                                                   section.is_seam_edge(connectivity, e);
    if(selected)
      edges.push_back(e);
  }
  return edges;
}

namespace internal {

std::vector<std::vector<std::uint32_t>> chain_segments(std::size_t nodes,
                                                       const std::vector<std::array<std::uint32_t, 2>>& segments)
{
  std::vector<std::uint32_t> offset(nodes + 1, 0), incident(2 * segments.size());
  for(const auto& s : segments) {
    ++offset[s[0] + 1];
    ++offset[s[1] + 1];
  }
  for(std::size_t v = 0; v < nodes; ++v)
    offset[v + 1] += offset[v];
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for(std::uint32_t k = 0; k < segments.size(); ++k) {
    incident[fill[segments[k][0]]++] = k;
    incident[fill[segments[k][1]]++] = k;
  }
  std::vector<std::uint8_t> used(segments.size(), 0);
  const auto degree = [&](std::uint32_t v) { return offset[v + 1] - offset[v]; };
  const auto walk = [&](std::uint32_t start, std::uint32_t k) {
    std::vector<std::uint32_t> chain{start};
    std::uint32_t v = start;
    while(true) {
      used[k] = 1;
      v = segments[k][0] == v ? segments[k][1] : segments[k][0];
      chain.push_back(v);
      if(degree(v) != 2)
        break;
      std::uint32_t next = Soup_connectivity::invalid;
      for(std::uint32_t i = offset[v]; i < offset[v + 1]; ++i)
        if(!used[incident[i]])
          next = incident[i];
      if(next == Soup_connectivity::invalid)
        break;
      k = next;
    }
    return chain;
  };
  std::vector<std::vector<std::uint32_t>> chains;
  for(std::uint32_t v = 0; v < nodes; ++v)
    if(degree(v) != 0 && degree(v) != 2)
      for(std::uint32_t i = offset[v]; i < offset[v + 1]; ++i)
        if(!used[incident[i]])
          chains.push_back(walk(v, incident[i]));
  for(std::uint32_t k = 0; k < segments.size(); ++k)
    if(!used[k])
      chains.push_back(walk(segments[k][0], k));
  return chains;
}

} // namespace internal

std::vector<Vertex_chain> chain_edges(const Surface& surface, const std::vector<std::uint32_t>& edges)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::array<std::uint32_t, 2>> segments(edges.size());
  for(std::size_t k = 0; k < edges.size(); ++k) {
    const auto [a, b] = connectivity.edge_vertices(edges[k]);
    segments[k] = {std::min(a, b), std::max(a, b)};
  }
  return internal::chain_segments(connectivity.soup().points.size(), segments);
}

Error_code write_edges_obj(const std::string& path, const Surface& surface, const std::vector<Edge_group>& groups,
                           bool segments)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  for(const auto& g : groups)
    for(const std::uint32_t e : g.edges)
      if(e >= connectivity.number_of_edges())
        return Error_code::ERROR_INVALID_ARGUMENT;
  const Triangle_soup& soup = connectivity.soup();
  std::vector<std::uint32_t> number(soup.points.size(), 0);
  for(const auto& g : groups)
    for(const std::uint32_t e : g.edges) {
      number[connectivity.edge_vertices(e).first] = 1;
      number[connectivity.edge_vertices(e).second] = 1;
    }
  std::FILE* file = std::fopen(path.c_str(), "w");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  bool ok = std::fprintf(file, "# ReSy edge export: polylines of seam / boundary / non-manifold edges\n") > 0;
  std::uint32_t next = 1;
  for(std::size_t v = 0; v < soup.points.size() && ok; ++v)
    if(number[v]) {
      number[v] = next++;
      const auto& p = soup.points[v];
      ok = std::fprintf(file, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]) > 0;
    }
  for(const auto& g : groups) {
    if(!ok)
      break;
    const auto chains = chain_edges(surface, g.edges);
    ok = std::fprintf(file, "g %s\n# %zu edges in %zu polylines\n", g.name.c_str(), g.edges.size(), chains.size()) > 0;
    for(const auto& chain : chains) {
      if(segments) {
        for(std::size_t k = 0; k + 1 < chain.size(); ++k)
          ok = ok && std::fprintf(file, "l %u %u\n", number[chain[k]], number[chain[k + 1]]) > 0;
        continue;
      }
      ok = ok && std::fputc('l', file) != EOF;
      for(const std::uint32_t v : chain)
        ok = ok && std::fprintf(file, " %u", number[v]) > 0;
      ok = ok && std::fputc('\n', file) != EOF;
    }
  }
  const bool closed = std::fclose(file) == 0;
  if(!ok || !closed) {
    std::remove(path.c_str());
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return Error_code::OK;
}

std::vector<Color_rgba8> edge_class_vertex_colors(const Surface& surface, const Section& section,
                                                  const Vertex_color_options& options)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::uint8_t> rank(connectivity.soup().points.size(), 0);
  const auto mark = [&](Edge_class kind, std::uint8_t r) {
    for(const std::uint32_t e : select_edges(surface, section, kind)) {
      auto& a = rank[connectivity.edge_vertices(e).first];
      auto& b = rank[connectivity.edge_vertices(e).second];
      a = std::max(a, r);
      b = std::max(b, r);
    }
  };
  mark(Edge_class::SEAM, 1);
  mark(Edge_class::BOUNDARY, 2);
  mark(Edge_class::NON_MANIFOLD, 3);
  const Color_rgba8 palette[4] = {options.plain, options.seam, options.boundary, options.nonmanifold};
  std::vector<Color_rgba8> colors(rank.size());
  for(std::size_t v = 0; v < rank.size(); ++v)
    colors[v] = palette[rank[v]];
  return colors;
}

namespace {

void put_le32(std::vector<unsigned char>& out, std::uint32_t x)
{
  for(int k = 0; k < 4; ++k)
    out.push_back(static_cast<unsigned char>(x >> (8 * k)));
}

void put_float(std::vector<unsigned char>& out, float f)
{
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  put_le32(out, x);
}

} // namespace

Error_code write_colored_ply(const std::string& path, const Triangle_soup& soup, const Section& section,
                             const std::vector<Color_rgba8>& colors)
{
  if(colors.size() != soup.points.size() || section.size() != soup.triangles.size())
    return Error_code::ERROR_INVALID_ARGUMENT;
  for(const auto& t : soup.triangles)
    for(const auto v : t)
      if(v >= soup.points.size())
        return Error_code::ERROR_INDEX_OUT_OF_RANGE;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if(file == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  bool ok = std::fprintf(file,
                         "ply\nformat binary_little_endian 1.0\ncomment ReSy: faces in the section's vertex orders\n"
                         "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
                         "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
                         "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                         soup.points.size(), soup.triangles.size()) > 0;
  // Little-endian by construction, whatever the host byte order; written in blocks.
  std::vector<unsigned char> buffer;
  const auto flush = [&] {
    ok = ok && std::fwrite(buffer.data(), 1, buffer.size(), file) == buffer.size();
    buffer.clear();
  };
  for(std::size_t v = 0; v < soup.points.size(); ++v) {
    for(int c = 0; c < 3; ++c)
      put_float(buffer, static_cast<float>(soup.points[v][c]));
    buffer.insert(buffer.end(), colors[v].begin(), colors[v].end());
    if(buffer.size() > (1u << 20))
      flush();
  }
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
    Triangle_indices t = soup.triangles[f];
    if(section.is_reversed(f))
      std::swap(t[1], t[2]);
    buffer.push_back(3);
    for(const auto v : t)
      put_le32(buffer, v);
    if(buffer.size() > (1u << 20))
      flush();
  }
  flush();
  const bool closed = std::fclose(file) == 0;
  if(!ok || !closed) {
    std::remove(path.c_str());
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  }
  return Error_code::OK;
}

} // namespace ReSy
