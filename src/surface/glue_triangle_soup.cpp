// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/glue_triangle_soup.h>

#include "internal/Union_find.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

namespace ReSy {

namespace {

using Edge_key = std::pair<std::uint32_t, std::uint32_t>;

Edge_key key_of(const std::array<std::uint32_t, 2>& e) { return std::minmax(e[0], e[1]); }

std::string name_of(const std::array<std::uint32_t, 2>& e)
{
  return "(" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ")";
}

/// the gluing written with its smaller edge first, that edge's smaller point first
Edge_gluing normalized(Edge_gluing g)
{
  if(key_of(g.second) < key_of(g.first))
    std::swap(g.first, g.second);
  if(g.first[0] > g.first[1]) {
    std::swap(g.first[0], g.first[1]);
    std::swap(g.second[0], g.second[1]);
  }
  return g;
}

bool same(const Edge_gluing& a, const Edge_gluing& b) { return a.first == b.first && a.second == b.second; }

/// Identifying points identifies every edge between them: refuses a gluing that merges edges of
/// `cut` other than the pairs it names (soups know an edge by its two points only).
Error_code check_merged_edges(const std::map<Edge_key, int>& degree, const std::map<Edge_key, Edge_gluing>& glued_by,
                              const std::vector<std::uint32_t>& point_of, Error_detail* detail)
{
  std::map<Edge_key, std::vector<Edge_key>> cut_edges_of;
  for(const auto& [e, d] : degree) {
    (void)d;
    cut_edges_of[std::minmax(point_of[e.first], point_of[e.second])].push_back(e);
  }
  for(const auto& [glued_edge, cut_edges] : cut_edges_of) {
    (void)glued_edge;
    if(cut_edges.size() == 1)
      continue;
    const auto it = glued_by.find(cut_edges[0]);
    const bool named_pair = cut_edges.size() == 2 && it != glued_by.end() &&
                            (key_of(it->second.first) == cut_edges[1] || key_of(it->second.second) == cut_edges[1]);
    if(!named_pair)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the gluing merges edges it does not name: (" + std::to_string(cut_edges[0].first) + ", " +
                                std::to_string(cut_edges[0].second) + ") and (" + std::to_string(cut_edges[1].first) +
                                ", " + std::to_string(cut_edges[1].second) + ") become one edge");
  }
  return Error_code::OK;
}

} // namespace

Error_code glue_triangle_soup(const Triangle_soup& cut, const std::vector<Edge_gluing>& gluings, Triangle_soup& glued,
                              std::vector<std::uint32_t>& point_of, Error_detail* detail)
{
  const std::size_t n = cut.points.size();
  std::map<Edge_key, int> degree;
  for(const auto& t : cut.triangles)
    for(int k = 0; k < 3; ++k) {
      if(t[k] >= n)
        return internal::fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                              "a triangle refers to point " + std::to_string(t[k]) + " of " + std::to_string(n));
      ++degree[std::minmax(t[k], t[(k + 1) % 3])];
    }
  std::map<Edge_key, Edge_gluing> glued_by;
  internal::Union_find classes(n);
  for(const Edge_gluing& given : gluings) {
    for(const auto& e : {given.first, given.second}) {
      if(e[0] >= n || e[1] >= n)
        return internal::fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                              "the gluing of edge " + name_of(given.first) + " refers to a point past the " +
                                  std::to_string(n) + " points");
      const auto it = degree.find(key_of(e));
      if(it == degree.end() || it->second != 1)
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "edge " + name_of(e) + " is not a boundary edge (it has " +
                                  std::to_string(it == degree.end() ? 0 : it->second) + " triangles)");
    }
    if(key_of(given.first) == key_of(given.second))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "edge " + name_of(given.first) + " is glued to itself");
    const Edge_gluing g = normalized(given);
    for(const auto& e : {g.first, g.second}) {
      const auto [it, inserted] = glued_by.emplace(key_of(e), g);
      if(!inserted && !same(it->second, g))
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "edge " + name_of(e) + " is glued twice, in two different ways");
    }
    classes.unite(g.first[0], g.second[0]);
    classes.unite(g.first[1], g.second[1]);
  }
  const std::size_t k = classes.compact(point_of);
  glued.points.clear();
  glued.points.reserve(k);
  for(std::uint32_t x = 0; x < n; ++x)
    if(point_of[x] == glued.points.size()) // first appearance: the class's smallest member
      glued.points.push_back(cut.points[x]);
  glued.triangles.resize(cut.triangles.size());
  for(std::size_t f = 0; f < cut.triangles.size(); ++f)
    for(int c = 0; c < 3; ++c)
      glued.triangles[f][c] = point_of[cut.triangles[f][c]];
  return check_merged_edges(degree, glued_by, point_of, detail);
}

} // namespace ReSy
