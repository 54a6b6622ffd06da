// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "synthesis_test_support.h"

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/shapes/generate_shape.h>

#include <catch2/catch.hpp>

#include <random>

namespace synthesis_test {

ReSy::Triangle_soup shape(const std::string& name, int resolution)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = resolution;
  REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
  return soup;
}

namespace {

Mapped map_of(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field,
              std::size_t target_faces)
{
  Mapped m;
  m.surface = surface;
  ReSy::Face_matchings matchings;
  ReSy::Error_detail detail;
  REQUIRE(ReSy::compute_face_matchings(*m.surface, field, matchings, &detail) == ReSy::Error_code::OK);
  ReSy::Param_options options;
  options.target_faces = target_faces;
  const ReSy::Error_code code =
      ReSy::compute_seamless_map(m.base(), ReSy::corner_geometry(m.base()), matchings, options, m.map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  REQUIRE(m.map.is_seamless());
  m.uv = ReSy::corner_uv_map(m.map);
  return m;
}

} // namespace

Mapped mapped(const ReSy::Triangle_soup& soup, int n, std::size_t target_faces)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(soup, surface) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  field_options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, field_options, field, report) == ReSy::Error_code::OK);
  return map_of(surface, field, target_faces);
}

Mapped mapped(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field)
{
  return map_of(surface, field, 0);
}

ReSy::Reflection_field transferred(const ReSy::Reflection_field& field,
                                   const std::shared_ptr<const ReSy::Field_surface>& surface)
{
  ReSy::Reflection_field out(surface, field.symmetry());
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v)
    if(field.surface().is_used_vertex(v)) {
      const auto d = field.surface().vertex_direction(v, field.first_direction_angle(v));
      out.set_representative(v, std::abs(field.representative(v)) *
                                    ReSy::power_of_angle(surface->vertex_angle_of_direction(v, d), field.symmetry()));
    }
  return out;
}

ReSy::Image random_image(int width, int height, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  ReSy::Image image(width, height);
  for(int y = 0; y < height; ++y)
    for(int x = 0; x < width; ++x)
      image.set(x, y,
                {static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                 static_cast<std::uint8_t>(byte(rng)), 255});
  return image;
}

} // namespace synthesis_test
