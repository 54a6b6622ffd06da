// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/cover_cut_graph.h>

#include "cover/cut_builder.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

namespace ReSy {

bool Cover_cut_graph::all_involutions() const
{
  return std::all_of(paths.begin(), paths.end(), [](const Cover_cut_path& p) { return p.is_involution(); });
}

namespace internal {

Cut_builder::Cut_builder(const Cover_base& b, Cover_cut_graph& c)
  : base(b)
  , surface(*b.surface)
  , matchings(b.matchings)
  , n(b.matchings.n)
  , graph(*b.surface, b.geometry)
  , cut(c)
{
  const std::size_t V = surface.number_of_vertices(), E = surface.number_of_edges();
  branch.assign(V, 0);
  residue.assign(V, 0);
  for(std::uint32_t v = 0; v < V; ++v) {
    residue[v] = ((matchings.vertex_numerator[v] % n) + n) % n;
    branch[v] = residue[v] != 0 && !graph.is_boundary_vertex(v) ? 1 : 0;
  }
  edge_kind.assign(E, edge_source_none);
  edge_group.assign(E, -1);
  chain_group.assign(E, -1);
  cut_vertex.assign(V, 0);
  in_gauge_cut.assign(E, 0);
}

namespace {

// appends the cone nearest to `from` (by path length) among `candidate`, or returns false
bool extend_nearest(const Base_graph& graph, std::uint32_t from, const std::vector<std::uint8_t>& candidate,
                    std::uint32_t& next)
{
  const std::vector<std::uint8_t> none(candidate.size(), 0);
  const Vertex_path path = graph.shortest_path(from, candidate, none);
  if(path.empty())
    return false;
  next = path.vertices.back();
  return true;
}

} // namespace

void Cut_builder::group_cones()
{
  const std::size_t V = surface.number_of_vertices();
  std::vector<std::uint8_t> remaining(branch);
  auto add_group = [&](Cover_group_kind kind, const std::vector<std::uint32_t>& cones) {
    Cover_group g;
    g.kind = kind;
    g.cones = cones;
    for(std::uint32_t v : cones) {
      g.numerators.push_back(matchings.vertex_numerator[v]);
      remaining[v] = 0;
    }
    cut.groups.push_back(std::move(g));
  };
  // 1. opposite residues, nearest pairs first (candidates: the 8 nearest opposites of every cone)
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> candidates;
  for(std::uint32_t u = 0; u < V; ++u) {
    if(!branch[u])
      continue;
    std::vector<std::uint8_t> opposite(V, 0);
    bool any = false;
    for(std::uint32_t v = 0; v < V; ++v)
      if(branch[v] && (residue[u] + residue[v]) % n == 0 && v != u) {
        opposite[v] = 1;
        any = true;
      }
    if(!any)
      continue;
    for(const auto& [d, v] : graph.nearest(u, opposite, 8))
      candidates.emplace_back(d, std::min(u, v), std::max(u, v));
  }
  std::sort(candidates.begin(), candidates.end());
  for(const auto& [d, u, v] : candidates)
    if(remaining[u] && remaining[v])
      add_group(Cover_group_kind::PAIR, {u, v});
  // 2. equal residues chained, nearest first, into groups of N / gcd(r, N)
  for(int r = 1; r < n; ++r) {
    const std::size_t size = static_cast<std::size_t>(n / std::gcd(r, n));
    std::vector<std::uint8_t> same(V, 0);
    std::size_t count = 0;
    for(std::uint32_t v = 0; v < V; ++v)
      if(remaining[v] && residue[v] == r) {
        same[v] = 1;
        ++count;
      }
    while(count >= size) {
      std::vector<std::uint32_t> members{
          static_cast<std::uint32_t>(std::find(same.begin(), same.end(), 1) - same.begin())};
      same[members.back()] = 0;
      std::uint32_t next = 0;
      while(members.size() < size && extend_nearest(graph, members.back(), same, next)) {
        members.push_back(next);
        same[next] = 0;
      }
      count -= members.size();
      if(members.size() < size) { // the rest of this residue is out of reach (another component)
        for(std::uint32_t v : members)
          same[v] = 0;
        continue;
      }
      add_group(Cover_group_kind::CHAIN, members);
    }
  }
  // 3. the rest, one mixed linear graph per component (nearest first)
  std::vector<std::uint8_t> rest(remaining);
  for(std::uint32_t v = 0; v < V; ++v) {
    if(!rest[v])
      continue;
    std::vector<std::uint32_t> members{v};
    rest[v] = 0;
    std::uint32_t next = 0;
    while(extend_nearest(graph, members.back(), rest, next)) {
      members.push_back(next);
      rest[next] = 0;
    }
    for(std::uint32_t w : members)
      cut.ungrouped.push_back(w);
    add_group(Cover_group_kind::MIXED, members);
  }
  std::sort(cut.ungrouped.begin(), cut.ungrouped.end());
  to_boundary.assign(cut.groups.size(), 0);
  for(std::size_t g = 0; g < cut.groups.size(); ++g) {
    long sum = 0;
    for(std::uint32_t v : cut.groups[g].cones)
      sum += residue[v];
    to_boundary[g] = sum % n != 0 ? 1 : 0;
  }
  group_vertices.assign(cut.groups.size(), {});
  group_inside.assign(cut.groups.size(), {});
}

namespace {

// the shortest path from `a` to one of `targets` avoiding `blocked` (then only the branch points,
// then nothing); records it as routed edges of `kind` for group `g`
bool route(Cut_builder& b, std::uint32_t a, const std::vector<std::uint8_t>& targets, int kind, int g,
           std::vector<std::uint8_t> blocked, Vertex_path* out = nullptr,
           const std::vector<std::uint8_t>* clear = nullptr)
{
  Vertex_path path = clear ? b.graph.shortest_path(a, targets, *clear) : Vertex_path();
  if(path.empty())
    path = b.graph.shortest_path(a, targets, blocked);
  if(path.empty())
    path = b.graph.shortest_path(a, targets, b.branch);
  if(path.empty())
    path = b.graph.shortest_path(a, targets, std::vector<std::uint8_t>(b.branch.size(), 0));
  if(path.empty())
    return false;
  for(std::uint32_t e : path.edges) {
    if(b.edge_kind[e] == edge_source_none) {
      b.edge_kind[e] = kind;
      b.edge_group[e] = g;
    }
    if(b.chain_group[e] < 0)
      b.chain_group[e] = g;
  }
  for(std::uint32_t v : path.vertices) {
    b.cut_vertex[v] = 1;
    b.group_vertices[g].push_back(v);
  }
  if(out)
    *out = std::move(path);
  return true;
}

// `blocked` and every vertex next to one, except next to the group's own cones: a path through the
// rest keeps one vertex of room on both sides for the closing path of a polygon
std::vector<std::uint8_t> with_clearance(const Cut_builder& b, const std::vector<std::uint8_t>& blocked,
                                         const std::vector<std::uint32_t>& own)
{
  std::vector<std::uint8_t> out(blocked), mine(blocked.size(), 0);
  for(std::uint32_t v : own)
    mine[v] = 1;
  for(std::uint32_t v = 0; v < blocked.size(); ++v)
    if(blocked[v] && !mine[v])
      for(const std::uint32_t* it = b.graph.edges_begin(v); it != b.graph.edges_end(v); ++it)
        out[b.graph.other_end(*it, v)] = 1;
  for(std::uint32_t v : own)
    out[v] = blocked[v];
  return out;
}

// what a group path must avoid: other cones, the boundary and earlier cut vertices
std::vector<std::uint8_t> obstacles(const Cut_builder& b, bool boundary)
{
  std::vector<std::uint8_t> blocked(b.branch);
  for(std::size_t v = 0; v < blocked.size(); ++v)
    blocked[v] =
        blocked[v] || b.cut_vertex[v] || (boundary && b.graph.is_boundary_vertex(static_cast<std::uint32_t>(v)));
  return blocked;
}

} // namespace

void Cut_builder::route_groups(bool polygonal)
{
  const std::size_t V = surface.number_of_vertices();
  chain.assign(cut.groups.size(), Vertex_path());
  chain_vertices.assign(cut.groups.size(), {});
  for(std::size_t g = 0; g < cut.groups.size(); ++g) {
    const auto& cones = cut.groups[g].cones;
    bool complete = true;
    for(std::size_t t = 0; t + 1 < cones.size(); ++t) {
      std::vector<std::uint8_t> target(V, 0);
      target[cones[t + 1]] = 1;
      Vertex_path piece;
      const std::vector<std::uint8_t> blocked = obstacles(*this, true);
      const std::vector<std::uint8_t> clear =
          polygonal ? with_clearance(*this, blocked, cones) : std::vector<std::uint8_t>();
      if(!route(*this, cones[t], target, int(Cover_path_kind::GROUP), int(g), blocked, &piece,
                polygonal ? &clear : nullptr)) {
        cut.notes.push_back("group " + std::to_string(g) + ": cones " + std::to_string(cones[t]) + " and " +
                            std::to_string(cones[t + 1]) + " are not connected");
        complete = false;
        continue;
      }
      if(chain[g].vertices.empty())
        chain[g].vertices.push_back(piece.vertices.front());
      chain[g].vertices.insert(chain[g].vertices.end(), piece.vertices.begin() + 1, piece.vertices.end());
      chain[g].edges.insert(chain[g].edges.end(), piece.edges.begin(), piece.edges.end());
    }
    if(!complete)
      chain[g] = Vertex_path();
    if(cones.size() == 1)
      group_vertices[g].push_back(cones[0]);
    if(to_boundary[g]) {
      std::vector<std::uint8_t> target(V, 0);
      for(std::uint32_t v = 0; v < V; ++v)
        target[v] = graph.is_boundary_vertex(v) ? 1 : 0;
      if(!route(*this, cones.back(), target, int(Cover_path_kind::BOUNDARY), int(g), obstacles(*this, false)))
        cut.notes.push_back("group " + std::to_string(g) +
                            ": its residues do not sum to 0 mod N and no boundary is reachable");
    }
    for(std::uint32_t v : cones)
      cut_vertex[v] = 1;
    // the polygon right away, so that the groups routed later keep off it
    chain_vertices[g] = group_vertices[g];
    if(polygonal)
      close_polygon(g);
  }
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
    in_gauge_cut[e] = chain_group[e] >= 0 ? 1 : 0;
}

namespace {

// the faces inside the closed polygon `polygon` (edges) if one side is a disk without other
// cones or cut vertices; empty otherwise
std::vector<std::uint32_t> polygon_inside(const Cut_builder& b, const std::vector<std::uint32_t>& polygon,
                                          const std::vector<std::uint32_t>& polygon_vertices)
{
  const Surface& s = b.surface;
  std::vector<std::uint8_t> wall(s.number_of_edges(), 0), on_polygon(s.number_of_vertices(), 0);
  for(std::uint32_t e : polygon)
    wall[e] = 1;
  for(std::uint32_t v : polygon_vertices)
    on_polygon[v] = 1;
  const auto faces = edge_faces(s, polygon.front());
  const std::vector<std::uint8_t> one = flood_faces(s, {faces.first}, wall);
  if(one[faces.second])
    return {}; // the polygon does not separate
  const std::vector<std::uint8_t> other = flood_faces(s, {faces.second}, wall);
  std::vector<std::uint32_t> best;
  for(const auto* side : {&one, &other}) {
    std::vector<std::uint32_t> inside;
    bool valid = euler_characteristic_of_faces(s, *side) == 1;
    for(std::uint32_t f = 0; f < side->size() && valid; ++f)
      if((*side)[f]) {
        inside.push_back(f);
        for(std::uint32_t v : s.triangles()[f])
          if(!on_polygon[v] && (b.branch[v] || b.cut_vertex[v] || b.graph.is_boundary_vertex(v)))
            valid = false;
      }
    if(valid && (best.empty() || inside.size() < best.size()))
      best = std::move(inside);
  }
  return best;
}

} // namespace

namespace {

// closing paths from the last cone of group g to its first: along the ring of vertices beside its
// linear graph on either side (a thin polygon), then the shortest path avoiding every cut vertex
std::vector<Vertex_path> closing_candidates(const Cut_builder& b, std::size_t g)
{
  const std::size_t V = b.surface.number_of_vertices();
  const Vertex_path& c = b.chain[g];
  const std::uint32_t first = c.vertices.front(), last = c.vertices.back();
  std::vector<std::uint8_t> target(V, 0);
  target[first] = 1;
  const std::vector<std::uint8_t> blocked = obstacles(b, true);
  std::vector<Vertex_path> out;
  const auto faces = edge_faces(b.surface, c.edges.front());
  for(std::uint32_t a0 : {faces.first, faces.second}) {
    const std::vector<std::uint32_t> side = carry_along(b.graph, c.vertices, c.edges, a0);
    if(side.empty())
      continue;
    std::vector<std::uint8_t> ring(V, 1);
    for(std::uint32_t f : side_faces(b.graph, c.vertices, c.edges, side, false))
      for(std::uint32_t v : b.surface.triangles()[f])
        ring[v] = blocked[v];
    ring[first] = 1;
    Vertex_path p = b.graph.shortest_path(last, target, ring);
    if(!p.empty())
      out.push_back(std::move(p));
  }
  Vertex_path p = b.graph.shortest_path(last, target, blocked);
  if(!p.empty())
    out.push_back(std::move(p));
  return out;
}

} // namespace

void Cut_builder::close_polygon(std::size_t g)
{
  const std::size_t V = surface.number_of_vertices();
  {
    Cover_group& group = cut.groups[g];
    if(group.cones.size() < 2 || to_boundary[g] || chain[g].edges.empty())
      return;
    std::vector<std::uint8_t> target(V, 0);
    target[group.cones.front()] = 1;
    std::vector<std::uint32_t> inside;
    Vertex_path closing;
    for(const Vertex_path& candidate : closing_candidates(*this, g)) {
      std::vector<std::uint32_t> polygon(chain[g].edges), vertices(chain[g].vertices);
      polygon.insert(polygon.end(), candidate.edges.begin(), candidate.edges.end());
      vertices.insert(vertices.end(), candidate.vertices.begin(), candidate.vertices.end());
      inside = polygon_inside(*this, polygon, vertices);
      if(!inside.empty()) {
        closing = candidate;
        break;
      }
    }
    if(inside.empty()) {
      cut.notes.push_back("group " + std::to_string(g) +
                          ": no closing path bounds a disk without other cones; left linear");
      return;
    }
    for(std::uint32_t e : closing.edges)
      if(edge_kind[e] == edge_source_none) {
        edge_kind[e] = int(Cover_path_kind::CLOSING);
        edge_group[e] = int(g);
      }
    for(std::uint32_t v : closing.vertices) {
      cut_vertex[v] = 1;
      group_vertices[g].push_back(v);
    }
    for(std::uint32_t f : inside)
      for(std::uint32_t v : surface.triangles()[f]) {
        cut_vertex[v] = 1;
        group_vertices[g].push_back(v);
      }
    group_inside[g] = std::move(inside);
    group.polygon = true;
    group.inside_faces = group_inside[g].size();
  }
}

bool Cut_builder::drop_touched_polygons()
{
  const Soup_connectivity& c = surface.connectivity();
  std::vector<std::uint8_t> on_chain(surface.number_of_vertices(), 0);
  bool dropped = false;
  for(std::size_t g = 0; g < cut.groups.size(); ++g) {
    if(!cut.groups[g].polygon)
      continue;
    std::fill(on_chain.begin(), on_chain.end(), 0);
    for(std::uint32_t v : chain_vertices[g])
      on_chain[v] = 1;
    std::vector<std::uint8_t> polygon(surface.number_of_vertices(), 0);
    for(std::uint32_t v : group_vertices[g])
      polygon[v] = !on_chain[v];
    // a loop, or the path of another group (routed across it when nothing else was left), that
    // meets the polygon off its linear graph would leave a region around the group's cones uncut
    bool touched = false;
    for(std::uint32_t e = 0; e < surface.number_of_edges() && !touched; ++e)
      touched = (edge_kind[e] == int(Cover_path_kind::LOOP) || (chain_group[e] >= 0 && chain_group[e] != int(g))) &&
                (polygon[c.edge_vertices(e).first] || polygon[c.edge_vertices(e).second]);
    if(!touched)
      continue;
    for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
      if(edge_group[e] == int(g) && edge_kind[e] == int(Cover_path_kind::CLOSING)) {
        // an edge another group's linear graph shares stays that group's
        edge_kind[e] = chain_group[e] >= 0 ? int(Cover_path_kind::GROUP) : edge_source_none;
        edge_group[e] = chain_group[e];
      }
    for(std::uint32_t v : group_vertices[g])
      cut_vertex[v] = on_chain[v];
    group_vertices[g] = chain_vertices[g];
    group_inside[g].clear();
    cut.groups[g].polygon = false;
    cut.groups[g].inside_faces = 0;
    cut.notes.push_back("group " + std::to_string(g) +
                        ": a generator loop or another group's path meets its polygon; left linear");
    dropped = true;
  }
  return dropped;
}

} // namespace internal

Error_code compute_cover_cut_graph(const Cover_base& base, Cover_cut_graph& cut, const Cover_cut_options& options,
                                   Error_detail* detail)
{
  cut = Cover_cut_graph();
  if(!base.surface || base.matchings.n < 1 || base.matchings.matching.size() != base.surface->number_of_edges() ||
     base.geometry.corners.size() != base.surface->number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the cover base is incomplete");
  cut.n = base.matchings.n;
  cut.polygonal = options.polygonal;
  internal::Cut_builder b(base, cut);
  b.group_cones();
  b.route_groups(options.polygonal);
  b.build_loops();
  while(options.polygonal && b.drop_touched_polygons())
    b.build_loops();
  if(const Error_code code = b.compute_gauge(detail); code != Error_code::OK)
    return code;
  if(const Error_code code = b.split_paths(detail); code != Error_code::OK)
    return code;
  if(options.polygonal) {
    b.annulus_trick();
    for(std::size_t i = 0; i < cut.paths.size(); ++i)
      if(!cut.paths[i].is_involution())
        cut.notes.push_back("path " + std::to_string(i) + ": its jump has a cycle of length " +
                            std::to_string(cut.paths[i].longest_cycle) + " (not an involution)");
  }
  return Error_code::OK;
}

Face_matchings relabelled_matchings(const Cover_base& base, const Cover_cut_graph& cut)
{
  Face_matchings m = base.matchings;
  for(std::uint32_t e = 0; e < m.matching.size(); ++e)
    if(m.edge_from[e] != Face_matchings::invalid)
      m.matching[e] = cut.jump[e];
  return m;
}

} // namespace ReSy
