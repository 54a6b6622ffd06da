// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/cover_layout.h>

#include <ReSy/surface/self_intersections.h>

#include "cover/cover_graph.h"
#include "cover/layout_support.h"
#include "internal/Union_find.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

namespace ReSy {
namespace internal {

Layout_frame layout_frame(const Surface& base, const Cover_layout_options& options)
{
  const std::array<double, 6>& box = base.bounding_box();
  const double extent[3] = {box[3] - box[0], box[4] - box[1], box[5] - box[2]};
  int least = 0, most = 0;
  for(int d = 1; d < 3; ++d) {
    least = extent[d] < extent[least] ? d : least;
    most = extent[d] > extent[most] ? d : most;
  }
  if(most == least)
    most = (least + 1) % 3;
  Layout_frame frame;
  frame.stack = {0., 0., 0.};
  frame.across = {0., 0., 0.};
  frame.stack[least] = 1.;
  frame.across[most] = 1.;
  const double largest = extent[most] > 0. ? extent[most] : 1.;
  frame.spacing = options.spacing > 0. ? options.spacing : extent[least] + 0.5 * largest;
  frame.side = 1.3 * largest;
  return frame;
}

void add_layout_face(Cover_layout& layout, const Triangle_indices& t, Cover_piece_kind piece, int layer,
                     std::uint32_t part, std::uint32_t cover_face)
{
  layout.soup.triangles.push_back(t);
  layout.face_piece.push_back(static_cast<std::uint8_t>(piece));
  layout.face_layer.push_back(layer);
  layout.face_part.push_back(part);
  layout.cover_face.push_back(cover_face);
}

Error_code finish_layout(const Branched_cover& cover, const Cover_layout_options& options, Cover_layout& layout,
                         Error_detail* detail)
{
  layout.topology = compute_topology_report(layout.soup);
  const Topology_report& a = layout.topology;
  const Topology_report& b = cover.topology;
  layout.matches_cover = a.euler_characteristic == b.euler_characteristic && a.components == b.components &&
                         a.orientable == b.orientable && a.nonmanifold_edges == 0 && a.nonmanifold_vertices == 0;
  if(options.count_self_intersections) {
    layout.self_intersecting_pairs = count_self_intersections(layout.soup).intersecting_pairs;
    layout.self_intersections_counted = true;
  }
  if(!layout.matches_cover)
    return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                "the layout glued by index has chi " + std::to_string(a.euler_characteristic) + ", " +
                    std::to_string(a.components) + " components, " +
                    (a.orientable == Tristate::YES ? "orientable" : "non-orientable") + ", " +
                    std::to_string(a.nonmanifold_edges) + " non-manifold edges and " +
                    std::to_string(a.nonmanifold_vertices) + " non-manifold vertices; the cover has chi " +
                    std::to_string(b.euler_characteristic) + ", " + std::to_string(b.components) + " components, " +
                    (b.orientable == Tristate::YES ? "orientable" : "non-orientable"));
  return Error_code::OK;
}

namespace {

std::size_t sealed_openings(const Cover_cut_graph& cut)
{
  std::size_t sealed = 0;
  for(const auto& p : cut.paths)
    sealed += p.fixed_sheets;
  return sealed;
}

void coincident_layout(const Branched_cover& cover, const Cover_cut_graph& cut, const Cover_layout_options& options,
                       Cover_layout& layout)
{
  const Surface& base = *cover.base.surface;
  layout.soup.points = cover.soup.points;
  std::vector<Vec3> shift(cover.number_of_vertices(), Vec3{0., 0., 0.});
  std::vector<int> count(cover.number_of_vertices(), 0);
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c) {
    const std::uint32_t f = cover.base_face[c];
    const int layer = cut.layer_of(c);
    add_layout_face(layout, cover.soup.triangles[c], Cover_piece_kind::LAYER, layer, static_cast<std::uint32_t>(layer),
                    c);
    if(options.offset == 0.)
      continue;
    const auto& t = base.triangles()[f];
    Vec3 normal = unit(triangle_normal(base.points()[t[0]], base.points()[t[1]], base.points()[t[2]]));
    if(cut.section.is_reversed(f))
      normal = scale(normal, -1.);
    for(std::uint32_t w : cover.soup.triangles[c]) {
      shift[w] = add(shift[w], scale(normal, layer * options.offset));
      ++count[w];
    }
  }
  for(std::uint32_t w = 0; w < shift.size(); ++w)
    if(count[w] > 0)
      layout.soup.points[w] = add(layout.soup.points[w], scale(shift[w], 1. / count[w]));
}

// the faces of the fan of v in order (open at a boundary)
std::vector<std::uint32_t> fan_faces(const Surface& s, std::uint32_t v, bool& closed)
{
  std::vector<Surface::Oriented_corner> corners;
  s.oriented_fan(*s.lifts_begin(v), corners, closed);
  std::vector<std::uint32_t> out;
  for(const auto& c : corners)
    out.push_back(c.corner / 3);
  return out;
}

// the faces touching the cut, widened until every vertex on the region's border sees one run of it
std::vector<std::uint8_t> docking_region(const Surface& s, const Cover_cut_graph& cut)
{
  const Soup_connectivity& c = s.connectivity();
  std::vector<std::uint8_t> on_cut(s.number_of_vertices(), 0), region(s.number_of_faces(), 0);
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e)
    if(cut.path_of_edge[e] != Cover_cut_graph::invalid)
      on_cut[c.edge_vertices(e).first] = on_cut[c.edge_vertices(e).second] = 1;
  for(std::uint32_t f = 0; f < s.number_of_faces(); ++f)
    for(std::uint32_t v : s.triangles()[f])
      region[f] = region[f] || on_cut[v];
  for(bool changed = true; changed;) {
    changed = false;
    for(std::uint32_t v = 0; v < s.number_of_vertices(); ++v) {
      if(s.number_of_fans(v) != 1)
        continue;
      bool closed = false;
      const std::vector<std::uint32_t> fan = fan_faces(s, v, closed);
      std::size_t runs = 0, inside = 0;
      for(std::size_t i = 0; i < fan.size(); ++i) {
        inside += region[fan[i]];
        const bool starts = region[fan[i]] && (i > 0 ? !region[fan[i - 1]] : (!closed || !region[fan.back()]));
        runs += starts ? 1 : 0;
      }
      if(inside > 0 && inside < fan.size() && runs > 1) {
        for(std::uint32_t f : fan)
          region[f] = 1;
        changed = true;
      }
    }
  }
  return region;
}

struct Docking_pieces
{
  std::vector<std::uint32_t> code;       // per cover face: its layer i (< N), or N + station piece
  std::vector<std::vector<int>> layers;  // per station piece: its layers
  std::vector<std::uint32_t> first_face; // per station piece
};

Docking_pieces docking_pieces(const Branched_cover& cover, const Cover_cut_graph& cut,
                              const std::vector<std::uint8_t>& region)
{
  const std::uint32_t n = static_cast<std::uint32_t>(cover.n);
  const std::size_t C = cover.number_of_faces();
  const Soup_connectivity& cc = cover.surface->connectivity();
  Union_find pieces(C);
  for(std::uint32_t e = 0; e < cc.number_of_edges(); ++e)
    if(cc.edge_degree(e) == 2) {
      const std::uint32_t a = cc.sides_begin(e)[0] / 3, b = cc.sides_begin(e)[1] / 3;
      if(region[cover.base_face[a]] && region[cover.base_face[b]])
        pieces.unite(a, b);
    }
  std::map<std::uint32_t, std::vector<int>> layers_of;
  for(std::uint32_t c = 0; c < C; ++c)
    if(region[cover.base_face[c]])
      layers_of[pieces.find(c)].push_back(cut.layer_of(c));
  Docking_pieces out;
  out.code.resize(C);
  std::map<std::uint32_t, std::uint32_t> station_of_root;
  for(std::uint32_t c = 0; c < C; ++c) {
    out.code[c] = static_cast<std::uint32_t>(cut.layer_of(c));
    if(!region[cover.base_face[c]])
      continue;
    std::vector<int>& layers = layers_of[pieces.find(c)];
    std::sort(layers.begin(), layers.end());
    layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
    if(layers.size() < 2)
      continue; // a sealed sheet: stays on its layer
    auto it = station_of_root.find(pieces.find(c));
    if(it == station_of_root.end()) {
      it = station_of_root.emplace(pieces.find(c), static_cast<std::uint32_t>(out.layers.size())).first;
      out.layers.push_back(layers);
      out.first_face.push_back(c);
    }
    out.code[c] = n + it->second;
  }
  return out;
}

// the topology of one station piece (its cover faces as a soup)
Topology_report piece_topology(const Branched_cover& cover, const Docking_pieces& pieces, std::uint32_t code)
{
  Triangle_soup soup;
  std::unordered_map<std::uint32_t, std::uint32_t> index;
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c) {
    if(pieces.code[c] != code)
      continue;
    Triangle_indices t{};
    for(int k = 0; k < 3; ++k) {
      const auto it = index.emplace(cover.soup.triangles[c][k], static_cast<std::uint32_t>(index.size())).first;
      t[k] = it->second;
    }
    soup.triangles.push_back(t);
  }
  soup.points.assign(index.size(), Point_3d{0., 0., 0.});
  return compute_topology_report(soup);
}

// collars: a strip of cylinder along every cover edge between a layer piece (code a < N) and a tube
// or station (code b >= N), from the layer's copy of the edge to the piece's; the strips of
// neighbouring edges share their columns (new vertices keyed by cover vertex, layer, piece, step)
template <typename Vertex>
void add_collars(const Branched_cover& cover, const Docking_pieces& pieces, int segments,
                 const std::vector<std::uint32_t>& part, Vertex& vertex, Cover_layout& layout)
{
  const std::uint32_t n = static_cast<std::uint32_t>(cover.n);
  const Soup_connectivity& cc = cover.surface->connectivity();
  std::map<std::array<std::uint32_t, 4>, std::uint32_t> ring;
  for(std::uint32_t e = 0; e < cc.number_of_edges(); ++e) {
    if(cc.edge_degree(e) != 2)
      continue;
    std::uint32_t a = pieces.code[cc.sides_begin(e)[0] / 3], b = pieces.code[cc.sides_begin(e)[1] / 3];
    if(a == b)
      continue;
    if(a > b)
      std::swap(a, b);
    const auto ends = cc.edge_vertices(e);
    const std::vector<std::uint32_t> from{vertex(ends.first, a), vertex(ends.second, a)};
    const std::vector<std::uint32_t> to{vertex(ends.first, b), vertex(ends.second, b)};
    std::vector<std::uint32_t> previous = from;
    for(int s = 1; s <= segments; ++s) {
      std::vector<std::uint32_t> current = to;
      if(s < segments)
        for(int k = 0; k < 2; ++k) {
          const std::array<std::uint32_t, 4> key{k == 0 ? ends.first : ends.second, a, b,
                                                 static_cast<std::uint32_t>(s)};
          const auto found = ring.find(key);
          if(found != ring.end()) {
            current[k] = found->second;
            continue;
          }
          current[k] = static_cast<std::uint32_t>(layout.soup.points.size());
          ring.emplace(key, current[k]);
          layout.soup.points.push_back(
              lerp(layout.soup.points[from[k]], layout.soup.points[to[k]], double(s) / segments));
        }
      add_layout_face(layout, {previous[0], previous[1], current[1]}, Cover_piece_kind::COLLAR, -1, part[b - n],
                      Cover_layout::invalid);
      add_layout_face(layout, {previous[0], current[1], current[0]}, Cover_piece_kind::COLLAR, -1, part[b - n],
                      Cover_layout::invalid);
      previous = current;
    }
  }
}

void docking_layout(const Branched_cover& cover, const Cover_cut_graph& cut, const Cover_layout_options& options,
                    Cover_layout& layout)
{
  const Surface& base = *cover.base.surface;
  const std::uint32_t n = static_cast<std::uint32_t>(cover.n);
  const Layout_frame frame = layout_frame(base, options);
  const Docking_pieces pieces = docking_pieces(cover, cut, docking_region(base, cut));
  const std::size_t S = pieces.layers.size();
  // tubes and stations, and where each goes: beside the stack, at the mean height of its layers
  std::vector<Vec3> offset(S);
  std::vector<Cover_piece_kind> kind(S);
  std::vector<std::uint32_t> part(S);
  std::map<std::vector<int>, int> same_layers;
  for(std::size_t p = 0; p < S; ++p) {
    const Topology_report r = piece_topology(cover, pieces, n + static_cast<std::uint32_t>(p));
    const std::vector<int>& layers = pieces.layers[p];
    double mean = 0.;
    for(int i : layers)
      mean += double(i) / layers.size();
    offset[p] = add(frame.layer_offset(mean + 0.3 * same_layers[layers]++), scale(frame.across, frame.side));
    layout.openings += r.boundary_loops;
    if(layers.size() == 2 && r.euler_characteristic == 0 && r.boundary_loops == 2 && r.orientable == Tristate::YES) {
      kind[p] = Cover_piece_kind::TUBE;
      part[p] = static_cast<std::uint32_t>(layout.tubes.size());
      layout.tubes.push_back({Cover_tube::invalid, layers[0], layers[1], 0});
    } else {
      kind[p] = Cover_piece_kind::STATION;
      part[p] = static_cast<std::uint32_t>(layout.stations.size());
      Cover_station station;
      station.layers = layers;
      station.holes = r.boundary_loops;
      station.euler_characteristic = r.euler_characteristic;
      station.orientable = r.orientable == Tristate::YES;
      station.genus = r.component_reports.empty() ? -1 : r.component_reports.front().genus;
      layout.stations.push_back(station);
    }
  }
  // one layout vertex per (cover vertex, piece); station vertices spread by the layers of their faces
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> copy;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<double, int>> station_layer;
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c)
    if(pieces.code[c] >= n)
      for(std::uint32_t w : cover.soup.triangles[c]) {
        auto& acc = station_layer[{w, pieces.code[c]}];
        acc.first += cut.layer_of(c);
        ++acc.second;
      }
  auto vertex = [&](std::uint32_t w, std::uint32_t code) {
    const auto found = copy.find({w, code});
    if(found != copy.end())
      return found->second;
    const std::uint32_t id = static_cast<std::uint32_t>(layout.soup.points.size());
    copy.emplace(std::make_pair(w, code), id);
    Vec3 p = cover.soup.points[w];
    if(code < n) {
      p = add(p, frame.layer_offset(code));
    } else {
      const auto& layers = pieces.layers[code - n];
      const auto& acc = station_layer[{w, code}];
      const double centre = 0.5 * (layers.front() + layers.back());
      p = add(add(p, offset[code - n]),
              scale(frame.stack, (acc.first / acc.second - centre) * 0.5 * frame.spacing / n));
    }
    layout.soup.points.push_back(p);
    return id;
  };
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c) {
    Triangle_indices t{};
    for(int k = 0; k < 3; ++k)
      t[k] = vertex(cover.soup.triangles[c][k], pieces.code[c]);
    const std::uint32_t code = pieces.code[c];
    if(code < n)
      add_layout_face(layout, t, Cover_piece_kind::LAYER, int(code), code, c);
    else
      add_layout_face(layout, t, kind[code - n], -1, part[code - n], c);
  }
  add_collars(cover, pieces, options.tube_segments, part, vertex, layout);
  for(std::size_t p = 0; p < S; ++p) {
    std::size_t faces = 0;
    for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c)
      faces += pieces.code[c] == n + p ? 1 : 0;
    (kind[p] == Cover_piece_kind::TUBE ? layout.tubes[part[p]].faces : layout.stations[part[p]].faces) = faces;
  }
}

} // namespace
} // namespace internal

Error_code compute_cover_layout(const Branched_cover& cover, const Cover_cut_graph& cut,
                                const Cover_layout_options& options, Cover_layout& layout, Error_detail* detail)
{
  layout = Cover_layout();
  if(!cover.surface || !cover.base.surface || cut.n != cover.n ||
     cut.gauge.size() != cover.base.surface->number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the cut graph does not belong to this cover");
  if(options.tube_segments < 1 || !(options.slit_width > 0. && options.slit_width < 0.5) ||
     !std::isfinite(options.offset) || !(options.spacing >= 0. && std::isfinite(options.spacing)))
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "layout options out of range (tube_segments >= 1, 0 < slit_width < 0.5, finite offset, spacing >= 0)");
  layout.kind = options.kind;
  layout.n = cover.n;
  layout.sealed_openings = internal::sealed_openings(cut);
  switch(options.kind) {
  case Cover_layout_kind::COINCIDENT: internal::coincident_layout(cover, cut, options, layout); break;
  case Cover_layout_kind::DOCKING: internal::docking_layout(cover, cut, options, layout); break;
  case Cover_layout_kind::PAIRWISE:
    if(const Error_code code = internal::pairwise_layout(cover, cut, options, layout, detail); code != Error_code::OK)
      return code;
    break;
  }
  return internal::finish_layout(cover, options, layout, detail);
}

} // namespace ReSy
