// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The PAIRWISE layout: layers slit along the polygonal cut graph and joined by one tube per
// transposition of each path's jump (the paper's §6.2).
#include "cover/cover_base.h"
#include "cover/cover_graph.h"
#include "cover/layout_support.h"

#include <cmath>
#include <string>
#include <unordered_map>

namespace ReSy {
namespace internal {

namespace {

// The layout vertices of the layers: one per (layer, cover vertex) off the nodes, so that a slit
// vertex of a moved layer has two (one per side) and a fixed layer keeps one; one per (layer, base
// vertex) at the inner nodes, where the slits of a layer meet. A path's end on the boundary is no
// branch point: it keeps one copy per side, and the tube is open there (a strip).
struct Layer_vertices
{
  const Branched_cover& cover;
  const Cover_cut_graph& cut;
  std::vector<std::uint8_t> node;
  std::unordered_map<std::uint64_t, std::uint32_t> id;
  std::unordered_map<std::uint32_t, Vec3> slit_offset; // by layout vertex

  Layer_vertices(const Branched_cover& c, const Cover_cut_graph& g)
    : cover(c)
    , cut(g)
    , node(c.base.surface->number_of_vertices(), 0)
  {
    const std::vector<std::uint8_t> boundary = boundary_vertices(*c.base.surface);
    for(const auto& p : cut.paths)
      if(!p.closed)
        for(std::uint32_t x : {p.vertices.front(), p.vertices.back()})
          node[x] = boundary[x] ? 0 : 1;
  }
  /// the cover face over base face f on layer `layer`
  std::uint32_t cover_face(std::uint32_t f, int layer) const
  {
    return static_cast<std::uint32_t>(cover.n) * f +
           static_cast<std::uint32_t>(apply(inverse(cut.gauge[f], cover.n), layer, cover.n));
  }
  /// the layout vertex of corner k of base face f on its layer (created at the layer's place)
  std::uint32_t of(Cover_layout& layout, const Layout_frame& frame, std::uint32_t f, int layer, int k)
  {
    const std::uint32_t x = cover.base.surface->triangles()[f][k];
    const std::uint64_t wc = cover.number_of_vertices();
    const std::uint64_t vertex = node[x] ? wc + x : cover.soup.triangles[cover_face(f, layer)][k];
    const std::uint64_t key = static_cast<std::uint64_t>(layer) * (wc + node.size()) + vertex;
    const auto found = id.find(key);
    if(found != id.end())
      return found->second;
    const std::uint32_t v = static_cast<std::uint32_t>(layout.soup.points.size());
    id.emplace(key, v);
    layout.soup.points.push_back(add(cover.base.surface->points()[x], frame.layer_offset(layer)));
    return v;
  }
  std::uint32_t at(Cover_layout& layout, const Layout_frame& frame, std::uint32_t f, int layer, std::uint32_t x)
  {
    const auto& t = cover.base.surface->triangles()[f];
    return of(layout, frame, f, layer, t[0] == x ? 0 : (t[1] == x ? 1 : 2));
  }
};

Vec3 centroid(const Surface& s, std::uint32_t f)
{
  const auto& t = s.triangles()[f];
  return scale(add(add(s.points()[t[0]], s.points()[t[1]]), s.points()[t[2]]), 1. / 3.);
}

// pulls the two copies of every slit vertex of the moved layers apart, towards their sides
void open_slits(Layer_vertices& lv, Cover_layout& layout, const Layout_frame& frame, double width)
{
  const Surface& s = *lv.cover.base.surface;
  for(const Cover_cut_path& p : lv.cut.paths) {
    const std::size_t L = p.edges.size();
    for(std::size_t t = p.closed ? 0 : 1; t < L; ++t) {
      const std::uint32_t x = p.vertices[t], in = p.edges[(t + L - 1) % L], out = p.edges[t];
      const std::uint32_t a = p.side_a[t], b = face_across(s, out, a);
      const Vec3 tangent = unit(sub(s.points()[p.vertices[t + 1]], s.points()[p.vertices[t == 0 ? L - 1 : t - 1]]));
      Vec3 d = sub(centroid(s, a), s.points()[x]);
      d = unit(sub(d, scale(tangent, dot(d, tangent))));
      auto length = [&](std::uint32_t e) {
        const auto ends = s.connectivity().edge_vertices(e);
        return distance(s.points()[ends.first], s.points()[ends.second]);
      };
      d = scale(d, width * std::min(length(in), length(out)));
      for(int layer = 0; layer < lv.cover.n; ++layer)
        if(p.jump[layer] != layer) {
          lv.slit_offset[lv.at(layout, frame, a, layer, x)] = d;
          lv.slit_offset[lv.at(layout, frame, b, layer, x)] = scale(d, -1.);
        }
    }
  }
}

// the unit normal of base face f (stored order)
Vec3 face_normal(const Surface& s, std::uint32_t f)
{
  const auto& t = s.triangles()[f];
  return unit(triangle_normal(s.points()[t[0]], s.points()[t[1]], s.points()[t[2]]));
}

// One end of a tube: the layout vertices around the opening of `layer` along path p, side A of
// vertex t first (or side B when `swap`), with the normal used to turn the opening over.
struct Ring
{
  std::vector<std::uint32_t> vertices;
  std::vector<Vec3> normal;
  std::vector<std::uint8_t> open_after; ///< no tube face between positions k and k+1 (a path's end on the boundary)
};

void push(Ring& r, Layer_vertices& lv, Cover_layout& layout, const Layout_frame& frame, std::uint32_t f, int layer,
          std::uint32_t x, bool open = false)
{
  r.vertices.push_back(lv.at(layout, frame, f, layer, x));
  r.normal.push_back(face_normal(*lv.cover.base.surface, f));
  r.open_after.push_back(open ? 1 : 0);
}

// open path: A side from the first node to the last, B side back; closed: one side (`side` 0 = A,
// 1 = B) or, for a one-sided loop, A then B
Ring ring(Layer_vertices& lv, Cover_layout& layout, const Layout_frame& frame, const Cover_cut_path& p, int layer,
          bool swap, int side)
{
  const Surface& s = *lv.cover.base.surface;
  const std::size_t L = p.edges.size();
  auto face_of = [&](std::size_t t, bool a) { return a ? p.side_a[t] : face_across(s, p.edges[t], p.side_a[t]); };
  Ring r;
  if(!p.closed) {
    // an end on the boundary has a copy per side with a gap between them
    const bool open_first = !lv.node[p.vertices.front()], open_last = !lv.node[p.vertices.back()];
    for(std::size_t t = 0; t <= L; ++t)
      push(r, lv, layout, frame, face_of(t == L ? L - 1 : t, !swap), layer, p.vertices[t], t == L && open_last);
    if(open_last)
      push(r, lv, layout, frame, face_of(L - 1, swap), layer, p.vertices[L]);
    for(std::size_t t = L - 1; t >= 1; --t)
      push(r, lv, layout, frame, face_of(t, swap), layer, p.vertices[t]);
    if(open_first)
      push(r, lv, layout, frame, face_of(0, swap), layer, p.vertices[0], true);
    return r;
  }
  for(int pass = 0; pass < (p.one_sided ? 2 : 1); ++pass) {
    const bool a = ((side + pass) % 2 == 0) != swap;
    for(std::size_t t = 0; t < L; ++t)
      push(r, lv, layout, frame, face_of(t, a), layer, p.vertices[t]);
  }
  return r;
}

std::size_t add_tube(Cover_layout& layout, const Layer_vertices& lv, const Ring& from, const Ring& to, int segments,
                     std::uint32_t part)
{
  const std::vector<Point_3d> start_points = [&] {
    std::vector<Point_3d> out;
    for(std::uint32_t v : from.vertices)
      out.push_back(layout.soup.points[v]);
    return out;
  }();
  auto offset_of = [&](std::uint32_t v) {
    const auto it = lv.slit_offset.find(v);
    return it == lv.slit_offset.end() ? Vec3{0., 0., 0.} : it->second;
  };
  auto position = [&](std::size_t k, double t) {
    const Vec3 d0 = offset_of(from.vertices[k]), d1 = offset_of(to.vertices[k]);
    const Vec3 c0 = sub(start_points[k], d0), c1 = sub(layout.soup.points[to.vertices[k]], d1);
    // the opening turns over about the path while it travels (side A of one layer meets side B of
    // the other), and widens on the way
    const double turn = pi * t, widen = 1. + 3. * std::sin(pi * t);
    const Vec3 radial =
        add(scale(lerp(d0, scale(d1, -1.), t), std::cos(turn)), scale(from.normal[k], norm(d0) * std::sin(turn)));
    return add(lerp(c0, c1, t), scale(radial, widen));
  };
  return add_cylinder(layout, from.vertices, to.vertices, segments, Cover_piece_kind::TUBE, part, position,
                      from.open_after);
}

/*!
 * Where the slits of a layer meet (a node), tubes join the layer copies of the node two by two
 * (one column per transposition of each path there). Glued so, the copies form the node's lifts
 * exactly when the graph of the columns is a forest with one tree per lift of the node in the
 * cover; otherwise (a cone of higher order whose two polygon jumps generate larger orbits than their
 * product's cycles) tubes cannot give the cover: returns the first such node, or invalid.
 */
std::uint32_t node_without_tube_model(const Layer_vertices& lv)
{
  const int n = lv.cover.n;
  std::vector<std::uint32_t> lifts(lv.node.size(), 0);
  for(std::uint32_t x : lv.cover.base_vertex)
    ++lifts[x];
  std::vector<std::vector<std::pair<int, int>>> columns(lv.node.size());
  for(const Cover_cut_path& p : lv.cut.paths)
    if(!p.closed)
      for(std::uint32_t x : {p.vertices.front(), p.vertices.back()})
        if(lv.node[x])
          for(int i = 0; i < n; ++i)
            if(p.jump[i] > i)
              columns[x].push_back({i, p.jump[i]});
  for(std::uint32_t x = 0; x < lv.node.size(); ++x) {
    if(!lv.node[x])
      continue;
    std::vector<int> root(n);
    for(int i = 0; i < n; ++i)
      root[i] = i;
    auto find = [&](int i) {
      while(root[i] != i)
        i = root[i] = root[root[i]];
      return i;
    };
    int trees = n;
    bool forest = true;
    for(const auto& [i, j] : columns[x]) {
      const int a = find(i), b = find(j);
      if(a == b)
        forest = false;
      else {
        root[a] = b;
        --trees;
      }
    }
    if(!forest || static_cast<std::uint32_t>(trees) != lifts[x])
      return x;
  }
  return Cover_layout::invalid;
}

} // namespace

Error_code pairwise_layout(const Branched_cover& cover, const Cover_cut_graph& cut, const Cover_layout_options& options,
                           Cover_layout& layout, Error_detail* detail)
{
  for(std::size_t i = 0; i < cut.paths.size(); ++i)
    if(!cut.paths[i].is_involution())
      return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                  "the pairwise layout needs every jump to be an involution; path " + std::to_string(i) +
                      " has a cycle of length " + std::to_string(cut.paths[i].longest_cycle) +
                      (cut.notes.empty() ? std::string() : " (" + cut.notes.front() + ")"));
  const Surface& base = *cover.base.surface;
  const Layout_frame frame = layout_frame(base, options);
  Layer_vertices lv(cover, cut);
  if(const std::uint32_t x = node_without_tube_model(lv); x != Cover_layout::invalid)
    return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                "pairwise tubes cannot join the layers at vertex " + std::to_string(x) + " (index " +
                    std::to_string(cover.base.matchings.vertex_numerator[x]) + "/" + std::to_string(cover.n) +
                    "): the tubes' columns there do not form one tree per lift of the vertex; use the docking layout");
  for(std::uint32_t f = 0; f < base.number_of_faces(); ++f)
    for(int layer = 0; layer < cover.n; ++layer) {
      const Triangle_indices t{lv.of(layout, frame, f, layer, 0), lv.of(layout, frame, f, layer, 1),
                               lv.of(layout, frame, f, layer, 2)};
      add_layout_face(layout, t, Cover_piece_kind::LAYER, layer, static_cast<std::uint32_t>(layer),
                      lv.cover_face(f, layer));
    }
  open_slits(lv, layout, frame, options.slit_width);
  for(const auto& [v, d] : lv.slit_offset)
    layout.soup.points[v] = add(layout.soup.points[v], d);
  for(std::uint32_t p = 0; p < cut.paths.size(); ++p) {
    const Cover_cut_path& path = cut.paths[p];
    for(int i = 0; i < cover.n; ++i) {
      const int j = path.jump[i];
      if(j != i)
        layout.openings += path.closed && !path.one_sided ? 2 : 1;
      if(j <= i)
        continue;
      auto tube = [&](const Ring& from, const Ring& to) {
        const std::uint32_t part = static_cast<std::uint32_t>(layout.tubes.size());
        const std::size_t faces = add_tube(layout, lv, from, to, options.tube_segments, part);
        layout.tubes.push_back({p, i, j, faces});
      };
      if(path.closed && !path.one_sided) {
        // two tubes: side A of i to side B of j, side A of j to side B of i
        tube(ring(lv, layout, frame, path, i, false, 0), ring(lv, layout, frame, path, j, false, 1));
        tube(ring(lv, layout, frame, path, j, false, 0), ring(lv, layout, frame, path, i, false, 1));
      } else {
        tube(ring(lv, layout, frame, path, i, false, 0), ring(lv, layout, frame, path, j, true, 0));
      }
    }
  }
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy
