// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Section.h>

#include <cmath>
#include <deque>

namespace ReSy {

namespace {

double edge_length(const Soup_connectivity& c, std::uint32_t e)
{
  const auto [a, b] = c.edge_vertices(e);
  const auto& p = c.soup().points[a];
  const auto& q = c.soup().points[b];
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

} // namespace

bool Section::is_seam_edge(const Soup_connectivity& connectivity, std::uint32_t e) const
{
  if(connectivity.edge_degree(e) != 2)
    return false;
  const std::uint32_t f = connectivity.sides_begin(e)[0] / 3, g = connectivity.sides_begin(e)[1] / 3;
  return connectivity.is_seam_as_stored(e) != (is_reversed(f) != is_reversed(g));
}

std::size_t Section::number_of_seam_edges(const Soup_connectivity& connectivity) const
{
  std::size_t n = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    n += is_seam_edge(connectivity, e);
  return n;
}

double Section::seam_length(const Soup_connectivity& connectivity) const
{
  double length = 0.;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(is_seam_edge(connectivity, e))
      length += edge_length(connectivity, e);
  return length;
}

Triangle_soup Section::applied_to(const Triangle_soup& soup) const
{
  Triangle_soup out = soup;
  for(std::uint32_t f = 0; f < out.triangles.size(); ++f)
    if(is_reversed(f))
      std::swap(out.triangles[f][1], out.triangles[f][2]);
  return out;
}

Orientation_report orient_with_few_seams(const Soup_connectivity& connectivity, Section& section,
                                         const Orientation_options& options)
{
  const std::uint32_t F = static_cast<std::uint32_t>(connectivity.number_of_faces());
  Orientation_report report;
  section = Section(F);
  report.seam_edges_before = section.number_of_seam_edges(connectivity);
  report.seam_length_before = section.seam_length(connectivity);

  // Breadth-first search from the first face of every component: tree edges become consistent,
  // so all remaining seam edges are non-tree edges where the fronts meet.
  std::vector<std::uint8_t> visited(F, 0);
  std::deque<std::uint32_t> queue;
  for(std::uint32_t root = 0; root < F; ++root) {
    if(visited[root] || connectivity.is_degenerate_indexing(root))
      continue;
    visited[root] = 1;
    queue.push_back(root);
    while(!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop_front();
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t o = connectivity.opposite_side(3 * f + k);
        if(o == Soup_connectivity::invalid || visited[o / 3])
          continue;
        const std::uint32_t g = o / 3;
        const bool seam_as_stored = connectivity.is_seam_as_stored(connectivity.edge_of_side(o));
        section.set_reversed(g, section.is_reversed(f) != seam_as_stored);
        visited[g] = 1;
        queue.push_back(g);
      }
    }
  }

  // Local improvement: flipping a face swaps seam and non-seam among its edges, so flip whenever
  // its seam edges are longer than its consistent ones. The seam length strictly decreases.
  for(int pass = 0; pass < options.max_improvement_passes; ++pass) {
    bool changed = false;
    for(std::uint32_t f = 0; f < F; ++f) {
      if(connectivity.is_degenerate_indexing(f))
        continue;
      double seam = 0., consistent = 0.;
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
        if(connectivity.edge_degree(e) != 2)
          continue;
        (section.is_seam_edge(connectivity, e) ? seam : consistent) += edge_length(connectivity, e);
      }
      if(seam > consistent * (1. + 1e-12)) {
        section.flip(f);
        changed = true;
      }
    }
    report.improvement_passes = pass + 1;
    if(!changed)
      break;
  }

  report.seam_edges_after = section.number_of_seam_edges(connectivity);
  report.seam_length_after = section.seam_length(connectivity);
  for(std::uint32_t f = 0; f < F; ++f)
    report.reversed_faces += section.is_reversed(f);
  return report;
}

} // namespace ReSy
