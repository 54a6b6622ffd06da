// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/seam_editing.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "design/loop_analysis.h"
#include "internal/geometry.h"

namespace ReSy {

Error_code flip_region(const Surface& surface,
                       const std::vector<std::uint32_t>& faces,
                       Triangle_soup& result,
                       Seam_edit_report& report,
                       Error_detail* detail)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  Section stored(surface.number_of_faces()), edited(surface.number_of_faces());
  for(std::uint32_t f : faces) {
    if(f >= surface.number_of_faces())
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "face " + std::to_string(f) + " is out of range (the mesh has " + std::to_string(surface.number_of_faces()) + ")");
    if(edited.is_reversed(f))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "face " + std::to_string(f) + " is listed twice");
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

Error_code faces_on_side(const Surface& surface, const Edge_loop& loop, bool side_b, std::vector<std::uint32_t>& faces, Error_detail* detail)
{
  if(const Error_code status = check_loop(surface, loop, detail); status != Error_code::OK)
    return status;
  design_internal::Loop_analysis analysis;
  design_internal::analyze_loop(surface, loop, analysis);
  if(!analysis.separating)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the loop does not separate the surface: it has no sides to choose");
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
    const Point_3d c = internal::scale(internal::add(internal::add(surface.points()[t[0]], surface.points()[t[1]]), surface.points()[t[2]]), 1. / 3.);
    if(internal::distance(c, center) <= radius)
      faces.push_back(f);
  }
  return faces;
}

} // namespace ReSy
