// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/seam_editing.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "design/loop_analysis.h"
#include "internal/geometry.h"

#include <deque>

namespace ReSy {

Error_code flip_region(const Surface& surface, const std::vector<std::uint32_t>& faces, Triangle_soup& result,
                       Seam_edit_report& report, Error_detail* detail)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  Section stored(surface.number_of_faces()), edited(surface.number_of_faces());
  for(std::uint32_t f : faces) {
    if(f >= surface.number_of_faces())
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "face " + std::to_string(f) + " is out of range (the mesh has " +
                                std::to_string(surface.number_of_faces()) + ")");
    if(edited.is_reversed(f))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "face " + std::to_string(f) + " is listed twice");
    edited.flip(f);
  }
  Seam_edit_report r;
  r.flipped_faces = faces.size();
  r.seam_edges_before = stored.number_of_seam_edges(connectivity);
  r.seam_length_before = stored.seam_length(connectivity);
  r.seam_edges_after = edited.number_of_seam_edges(connectivity);
  r.seam_length_after = edited.seam_length(connectivity);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.edge_degree(e) == 2) {
      const std::uint32_t* s = connectivity.sides_begin(e);
      if(edited.is_reversed(s[0] / 3) != edited.is_reversed(s[1] / 3))
        ++r.region_boundary_edges;
    }
  result = edited.applied_to(surface.soup());
  report = r;
  return Error_code::OK;
}

Error_code faces_on_side(const Surface& surface, const Edge_loop& loop, bool side_b, std::vector<std::uint32_t>& faces,
                         Error_detail* detail)
{
  if(const Error_code status = check_loop(surface, loop, detail); status != Error_code::OK)
    return status;
  design_internal::Loop_analysis analysis;
  design_internal::analyze_loop(surface, loop, analysis);
  if(!analysis.separating)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the loop does not separate the surface: it has no sides to choose");
  faces.clear();
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    if(analysis.face_side[f] == (side_b ? 1 : 0))
      faces.push_back(f);
  return Error_code::OK;
}

std::vector<std::uint32_t> faces_within(const Surface& surface, const Point_3d& center, double radius)
{
  std::vector<std::uint32_t> faces;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto& t = surface.triangles()[f];
    const Point_3d c = internal::scale(
        internal::add(internal::add(surface.points()[t[0]], surface.points()[t[1]]), surface.points()[t[2]]), 1. / 3.);
    if(internal::distance(c, center) <= radius)
      faces.push_back(f);
  }
  return faces;
}

std::size_t section_avoiding(const Surface& surface, const std::vector<std::uint8_t>& region, Section& section)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const auto F = static_cast<std::uint32_t>(surface.number_of_faces());
  Section result(F);
  std::vector<std::uint8_t> visited(F, 0);
  std::deque<std::uint32_t> queue, outer;
  // Walks from `queue`, setting each new face's bit so that the edge it was reached by is no seam;
  // with `inside`, only through triangles of the region.
  auto walk = [&](bool inside) {
    while(!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop_front();
      if(inside)
        outer.push_back(f);
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t side = 3 * f + k, other = connectivity.opposite_side(side);
        if(other == Soup_connectivity::invalid)
          continue;
        const std::uint32_t g = other / 3;
        if(visited[g] || (inside && !region[g]))
          continue;
        visited[g] = 1;
        result.set_reversed(g,
                            result.is_reversed(f) != connectivity.is_seam_as_stored(connectivity.edge_of_side(side)));
        queue.push_back(g);
      }
    }
  };
  for(std::uint32_t f = 0; f < F; ++f)
    if(region[f] && !visited[f] && !connectivity.is_degenerate_indexing(f)) {
      visited[f] = 1;
      queue.push_back(f);
      walk(true);
    }
  // then outwards from everything the region reached, then any component it did not touch
  queue.swap(outer);
  outer.clear();
  walk(false);
  for(std::uint32_t f = 0; f < F; ++f)
    if(!visited[f] && !connectivity.is_degenerate_indexing(f)) {
      visited[f] = 1;
      queue.push_back(f);
      walk(false);
    }
  // Shorten: flip a triangle outside the region while two or three of its edges are seams.
  for(bool changed = true; changed;) {
    changed = false;
    for(std::uint32_t f = 0; f < F; ++f) {
      if(region[f] || connectivity.is_degenerate_indexing(f))
        continue;
      int seams = 0;
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
        seams += result.is_seam_edge(connectivity, e) ? 1 : 0;
      }
      if(seams >= 2) {
        result.flip(f);
        changed = true;
      }
    }
  }
  std::size_t inside = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(result.is_seam_edge(connectivity, e)) {
      const std::uint32_t* s = connectivity.sides_begin(e);
      if(region[s[0] / 3] && region[s[1] / 3])
        ++inside;
    }
  section = std::move(result);
  return inside;
}

} // namespace ReSy
