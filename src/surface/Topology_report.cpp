// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Topology_report.h>

#include <ReSy/internal/exact_predicates.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <cmath>
#include <map>
#include <sstream>

namespace ReSy {

std::string classify_surface(long chi, bool orientable, std::size_t b)
{
  const long holes = static_cast<long>(b);
  auto with_boundary = [&](const std::string& base) {
    return b == 0 ? base : base + " with " + std::to_string(b) + (b == 1 ? " boundary loop" : " boundary loops");
  };
  if(orientable) {
    const long twice_genus = 2 - chi - holes;
    if(twice_genus < 0 || twice_genus % 2 != 0)
      return "invalid";
    const long g = twice_genus / 2;
    if(g == 0)
      return b == 0 ? "sphere" : b == 1 ? "disk" : b == 2 ? "annulus" : with_boundary("sphere");
    if(g == 1)
      return with_boundary("torus");
    return with_boundary("genus-" + std::to_string(g) + " surface");
  }
  const long k = 2 - chi - holes; // number of cross-caps
  if(k <= 0)
    return "invalid";
  if(k == 1 && b == 0)
    return "projective plane";
  if(k == 1 && b == 1)
    return "Moebius band";
  if(k == 2 && b == 0)
    return "Klein bottle";
  return with_boundary("non-orientable genus " + std::to_string(k));
}

Topology_report compute_topology_report(const Triangle_soup& soup)
{
  const Soup_connectivity connectivity(soup);
  return compute_topology_report(soup, connectivity);
}

Topology_report compute_topology_report(const Triangle_soup& soup, const Soup_connectivity& connectivity)
{
  const Cover_connectivity cover(connectivity);
  return compute_topology_report(soup, connectivity, cover);
}

Topology_report compute_topology_report(const Triangle_soup& soup,
                                        const Soup_connectivity& connectivity,
                                        const Cover_connectivity& cover)
{
  constexpr std::uint32_t invalid = Soup_connectivity::invalid;
  const std::size_t F = soup.triangles.size();
  const std::size_t V = soup.points.size();
  const std::size_t C = connectivity.number_of_components();

  Topology_report report;
  report.faces = F;
  report.components = C;
  report.edges = connectivity.number_of_edges();
  std::vector<Component_report> comps(C);

  // Faces per component, then vertices per component with a stamp (a vertex may be shared by
  // components that touch only there).
  std::vector<std::vector<std::uint32_t>> faces_of(C);
  for(std::uint32_t f = 0; f < F; ++f) {
    const std::uint32_t c = connectivity.face_component(f);
    const auto& t = soup.triangles[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
    if(repeated || internal::are_collinear(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]])) {
      ++report.degenerate_faces;
      if(c != invalid)
        ++comps[c].degenerate_faces;
    }
    if(c != invalid)
      faces_of[c].push_back(f);
  }
  std::vector<std::uint32_t> stamp(V, invalid);
  std::vector<std::uint8_t> used(V, 0);
  for(std::uint32_t c = 0; c < C; ++c) {
    comps[c].faces = faces_of[c].size();
    for(std::uint32_t f : faces_of[c])
      for(std::uint32_t v : soup.triangles[f])
        if(stamp[v] != c) {
          stamp[v] = c;
          ++comps[c].vertices;
          used[v] = 1;
        }
  }
  for(std::uint32_t f = 0; f < F; ++f)
    for(std::uint32_t v : soup.triangles[f])
      used[v] = 1;
  for(std::size_t v = 0; v < V; ++v)
    (used[v] ? report.vertices : report.unreferenced_vertices) += 1;

  const Section as_stored(F);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    Component_report& r = comps[connectivity.face_component(connectivity.sides_begin(e)[0] / 3)];
    ++r.edges;
    if(!connectivity.is_manifold_edge(e))
      ++r.nonmanifold_edges;
    if(connectivity.is_seam_as_stored(e)) {
      ++r.seam_edges;
      const auto [a, b] = connectivity.edge_vertices(e);
      const auto &p = soup.points[a], &q = soup.points[b];
      r.seam_length += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    }
  }

  // Fans: every fan of a base vertex lifts to two cover vertices (a fan is a disk, hence orientable).
  std::vector<std::uint32_t> fans(V, 0);
  std::vector<std::size_t> fans_in_component(C, 0);
  for(std::uint32_t v = 0; v < cover.number_of_vertices(); ++v)
    ++fans[cover.base_vertex(v)];
  std::vector<std::uint32_t> vertex_cover_component(cover.number_of_vertices(), invalid);
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
    const std::uint32_t v = cover.target(h);
    if(v != invalid && vertex_cover_component[v] == invalid) {
      vertex_cover_component[v] = connectivity.face_component(Cover_connectivity::base_face(h));
      ++fans_in_component[vertex_cover_component[v]];
    }
  }
  std::fill(stamp.begin(), stamp.end(), invalid);
  for(std::uint32_t c = 0; c < C; ++c)
    for(std::uint32_t f : faces_of[c])
      for(std::uint32_t v : soup.triangles[f])
        if(stamp[v] != c) {
          stamp[v] = c;
          // A vertex with several fans (within or across components) is non-manifold; its
          // fans may lie in different components that touch only at it.
          if(fans[v] > 2)
            ++comps[c].nonmanifold_vertices;
        }
  for(std::size_t v = 0; v < V; ++v)
    report.nonmanifold_vertices += fans[v] > 2;

  std::vector<std::size_t> cover_loops(C, 0);
  std::vector<std::uint8_t> loop_seen(cover.number_of_boundary_loops(), 0);
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
    const std::uint32_t loop = cover.boundary_loop(h);
    if(loop != invalid && !loop_seen[loop]) {
      loop_seen[loop] = 1;
      ++cover_loops[connectivity.face_component(Cover_connectivity::base_face(h))];
    }
  }

  bool any_no = false, any_unknown = false;
  for(std::uint32_t c = 0; c < C; ++c) {
    Component_report& r = comps[c];
    r.euler_characteristic = static_cast<long>(r.vertices) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
    r.boundary_loops = cover_loops[c] / 2; // each base loop lifts to two cover loops
    if(r.nonmanifold_edges > 0) {
      r.orientable = Tristate::UNKNOWN;
      r.classification = "non-manifold (" + std::to_string(r.nonmanifold_edges) + " edges with 3 or more faces)";
      any_unknown = true;
    } else {
      const bool orientable = cover.lifts_to_two_components(faces_of[c].front());
      r.orientable = orientable ? Tristate::YES : Tristate::NO;
      any_no = any_no || !orientable;
      // The surface obtained by splitting non-manifold vertices has one vertex per fan.
      const long split_chi = static_cast<long>(fans_in_component[c] / 2) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
      r.classification = classify_surface(split_chi, orientable, r.boundary_loops);
      const long twice_or_k = 2 - split_chi - static_cast<long>(r.boundary_loops);
      r.genus = r.classification == "invalid" ? -1 : static_cast<int>(orientable ? twice_or_k / 2 : twice_or_k);
      if(split_chi != r.euler_characteristic)
        r.classification += " after splitting " + std::to_string(r.nonmanifold_vertices) + " non-manifold vertices";
    }
    report.boundary_loops += r.boundary_loops;
    report.seam_edges += r.seam_edges;
    report.seam_length += r.seam_length;
    report.nonmanifold_edges += r.nonmanifold_edges;
  }
  report.euler_characteristic = static_cast<long>(report.vertices) - static_cast<long>(report.edges);
  for(const auto& r : comps)
    report.euler_characteristic += static_cast<long>(r.faces);
  report.orientable = any_no ? Tristate::NO : any_unknown ? Tristate::UNKNOWN : Tristate::YES;

  if(C == 0)
    report.classification = "empty";
  else if(C == 1)
    report.classification = comps[0].classification;
  else {
    std::map<std::string, int> names;
    for(const auto& r : comps)
      ++names[r.classification];
    std::ostringstream s;
    s << C << " components:";
    bool first = true;
    for(const auto& [name, count] : names) {
      s << (first ? " " : ", ") << count << " x " << name;
      first = false;
    }
    report.classification = s.str();
  }
  report.component_reports = std::move(comps);
  return report;
}

} // namespace ReSy
