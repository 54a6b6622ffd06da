// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Topology_report.h>

#include "internal/exact_predicates.h"
#include <ReSy/surface/Surface.h>

#include <CGAL/assertions.h>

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

namespace {

constexpr std::uint32_t invalid = Soup_connectivity::invalid;

/// the faces of each component, counting degenerate faces on the way
std::vector<std::vector<std::uint32_t>> component_faces(const Surface& surface, Topology_report& report,
                                                        std::vector<Component_report>& comps)
{
  const Triangle_soup& soup = surface.soup();
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::vector<std::uint32_t>> faces_of(connectivity.number_of_components());
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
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
  return faces_of;
}

/// vertices per component (a vertex may be shared by components that touch only there) and the
/// used / unreferenced vertices of the whole soup
void count_vertices(const Surface& surface, const std::vector<std::vector<std::uint32_t>>& faces_of,
                    Topology_report& report, std::vector<Component_report>& comps)
{
  const Triangle_soup& soup = surface.soup();
  const std::size_t V = soup.points.size();
  std::vector<std::uint32_t> stamp(V, invalid);
  for(std::uint32_t c = 0; c < faces_of.size(); ++c) {
    comps[c].faces = faces_of[c].size();
    for(std::uint32_t f : faces_of[c])
      for(std::uint32_t v : soup.triangles[f])
        if(stamp[v] != c) {
          stamp[v] = c;
          ++comps[c].vertices;
          // A vertex with several fans (within or across components) is non-manifold; its
          // fans may lie in different components that touch only at it.
          if(surface.number_of_fans(v) > 1)
            ++comps[c].nonmanifold_vertices;
        }
  }
  std::vector<std::uint8_t> used(V, 0);
  for(const auto& t : soup.triangles)
    for(std::uint32_t v : t)
      used[v] = 1;
  for(std::size_t v = 0; v < V; ++v)
    (used[v] ? report.vertices : report.unreferenced_vertices) += 1;
  report.nonmanifold_vertices = surface.number_of_nonmanifold_vertices();
}

void count_edges(const Surface& surface, std::vector<Component_report>& comps)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const auto& points = surface.points();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    Component_report& r = comps[connectivity.face_component(connectivity.sides_begin(e)[0] / 3)];
    ++r.edges;
    if(!connectivity.is_manifold_edge(e))
      ++r.nonmanifold_edges;
    if(connectivity.is_seam_as_stored(e)) {
      ++r.seam_edges;
      const auto [a, b] = connectivity.edge_vertices(e);
      const auto &p = points[a], &q = points[b];
      r.seam_length +=
          std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    }
  }
}

/// per component: the cover vertices (two per fan: a fan is a disk, hence orientable) and the
/// cover boundary loops (two per base loop)
void count_on_cover(const Surface& surface, std::vector<std::size_t>& fans_in_component,
                    std::vector<std::size_t>& cover_loops)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const Cover_connectivity& cover = surface.cover_connectivity();
  const std::size_t C = connectivity.number_of_components();
  fans_in_component.assign(C, 0);
  cover_loops.assign(C, 0);
  std::vector<std::uint8_t> vertex_seen(cover.number_of_vertices(), 0);
  std::vector<std::uint8_t> loop_seen(cover.number_of_boundary_loops(), 0);
  for(std::uint32_t h = 0; h < cover.number_of_halfedges(); ++h) {
    const std::uint32_t v = cover.target(h);
    const std::uint32_t component = connectivity.face_component(Cover_connectivity::base_face(h));
    if(v != invalid && !vertex_seen[v]) {
      vertex_seen[v] = 1;
      ++fans_in_component[component];
    }
    const std::uint32_t loop = cover.boundary_loop(h);
    if(loop != invalid && !loop_seen[loop]) {
      loop_seen[loop] = 1;
      ++cover_loops[component];
    }
  }
}

void classify_component(const Surface& surface, std::uint32_t first_face, std::size_t fans, std::size_t cover_loops,
                        Component_report& r)
{
  r.euler_characteristic = static_cast<long>(r.vertices) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
  r.boundary_loops = cover_loops / 2; // each base loop lifts to two cover loops
  if(r.nonmanifold_edges > 0) {
    r.orientable = Tristate::UNKNOWN;
    r.classification = "non-manifold (" + std::to_string(r.nonmanifold_edges) + " edges with 3 or more faces)";
    return;
  }
  const bool orientable = surface.cover_connectivity().lifts_to_two_components(first_face);
  r.orientable = orientable ? Tristate::YES : Tristate::NO;
  // The surface obtained by splitting non-manifold vertices has one vertex per fan.
  const long split_chi = static_cast<long>(fans / 2) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
  r.classification = classify_surface(split_chi, orientable, r.boundary_loops);
  const long twice_or_k = 2 - split_chi - static_cast<long>(r.boundary_loops);
  r.genus = r.classification == "invalid" ? -1 : static_cast<int>(orientable ? twice_or_k / 2 : twice_or_k);
  if(split_chi != r.euler_characteristic)
    r.classification += " after splitting " + std::to_string(r.nonmanifold_vertices) + " non-manifold vertices";
}

std::string summarize(const std::vector<Component_report>& comps)
{
  if(comps.empty())
    return "empty";
  if(comps.size() == 1)
    return comps[0].classification;
  std::map<std::string, int> names;
  for(const auto& r : comps)
    ++names[r.classification];
  std::ostringstream s;
  s << comps.size() << " components:";
  bool first = true;
  for(const auto& [name, count] : names) {
    s << (first ? " " : ", ") << count << " x " << name;
    first = false;
  }
  return s.str();
}

} // namespace

Topology_report compute_topology_report(const Surface& surface)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::size_t C = connectivity.number_of_components();
  Topology_report report;
  report.faces = surface.number_of_faces();
  report.components = C;
  report.edges = connectivity.number_of_edges();
  std::vector<Component_report> comps(C);
  const auto faces_of = component_faces(surface, report, comps);
  count_vertices(surface, faces_of, report, comps);
  count_edges(surface, comps);
  std::vector<std::size_t> fans_in_component, cover_loops;
  count_on_cover(surface, fans_in_component, cover_loops);

  bool any_no = false, any_unknown = false;
  for(std::uint32_t c = 0; c < C; ++c) {
    Component_report& r = comps[c];
    classify_component(surface, faces_of[c].front(), fans_in_component[c], cover_loops[c], r);
    any_no = any_no || r.orientable == Tristate::NO;
    any_unknown = any_unknown || r.orientable == Tristate::UNKNOWN;
    report.boundary_loops += r.boundary_loops;
    report.seam_edges += r.seam_edges;
    report.seam_length += r.seam_length;
    report.nonmanifold_edges += r.nonmanifold_edges;
  }
  report.euler_characteristic = static_cast<long>(report.vertices) - static_cast<long>(report.edges);
  for(const auto& r : comps)
    report.euler_characteristic += static_cast<long>(r.faces);
  report.orientable = any_no ? Tristate::NO : any_unknown ? Tristate::UNKNOWN : Tristate::YES;
  report.classification = summarize(comps);
  report.component_reports = std::move(comps);
  return report;
}

Topology_report compute_topology_report(const Triangle_soup& soup)
{
  std::shared_ptr<const Surface> surface;
  const Error_code code = make_surface(soup, surface);
  CGAL_precondition_msg(code == Error_code::OK, "compute_topology_report: indices in range and finite coordinates");
  if(code != Error_code::OK)
    return Topology_report();
  return compute_topology_report(*surface);
}

} // namespace ReSy
