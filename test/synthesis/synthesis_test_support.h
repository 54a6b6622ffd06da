// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_SYNTHESIS_SYNTHESIS_TEST_SUPPORT_H
#define RESY_TEST_SYNTHESIS_SYNTHESIS_TEST_SUPPORT_H

#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/render/Image.h>
#include <ReSy/synthesis/Corner_uv_map.h>

#include <memory>
#include <string>

namespace synthesis_test {

/// a phase-1 shape (`generate_shape`) at `resolution` (the test fails if it cannot be made)
ReSy::Triangle_soup shape(const std::string& name, int resolution);

/// A surface with the smoothest N-field's seamless map (resy param's defaults).
struct Mapped
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Seamless_map map;
  ReSy::Corner_uv_map uv;
  const ReSy::Surface& base() const { return surface->surface(); }
};

/// the map of `soup` for N = `n` (the test fails unless it is exactly seamless)
Mapped mapped(const ReSy::Triangle_soup& soup, int n, std::size_t target_faces = 0);
/// the map of a given field
Mapped mapped(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field);
/// `field` carried to `surface` (the same soup with other stored orders) by the 3D direction of its first member
ReSy::Reflection_field transferred(const ReSy::Reflection_field& field,
                                   const std::shared_ptr<const ReSy::Field_surface>& surface);

/// an image of random bytes (no symmetry at all)
ReSy::Image random_image(int width, int height, std::uint32_t seed);

} // namespace synthesis_test

#endif // RESY_TEST_SYNTHESIS_SYNTHESIS_TEST_SUPPORT_H
