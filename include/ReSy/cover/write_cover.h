// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_COVER_WRITE_COVER_H
#define RESY_COVER_WRITE_COVER_H

#include <ReSy/Error_code.h>
#include <ReSy/cover/cover_layout.h>

#include <array>
#include <cstdint>
#include <string>

namespace ReSy {

/// the display colour (RGB) of a layout face: layers from a palette of 10, tubes, stations and collars greys
std::array<std::uint8_t, 3> cover_piece_color(const Cover_layout& layout, std::uint32_t face);

/*!
 * \ingroup PkgReSyFunctions
 * writes a placed cover as a triangle soup glued by index, so that viewers show its layers:
 * - `.obj`: one group per layer (`g sheet_j`, the faces of layer j), tube (`g tube_k`), station
 *   (`g station_k`) and their collars (`g collar_k`), each with a material of the same name in a
 *   `.mtl` file beside it (its name is the OBJ's with the extension replaced, `mtllib` points to it);
 * - `.ply` (ASCII): per-face `red green blue` (and an integer `layer`, −1 off the layers).
 * Triangles keep their vertex order. Each file is written to a temporary file in the same folder
 * and renamed.
 * \returns `OK`, `ERROR_UNKNOWN_FORMAT` for another extension, `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_cover_layout(const std::string& path, const Cover_layout& layout, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_COVER_WRITE_COVER_H
