// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_SUPPORT_HAND_MADE_H
#define RESY_TEST_SUPPORT_HAND_MADE_H

#include <ReSy/Triangle_soup.h>

namespace ReSy_test {

/// a Möbius band from a strip of 2n triangles whose last edge is glued to the first reversed
ReSy::Triangle_soup moebius_strip(int n);
/// the 6-vertex, 10-triangle projective plane (hemi-icosahedron), positions in general position
ReSy::Triangle_soup projective_plane_6();
/// the octahedron (a sphere, consistently ordered)
ReSy::Triangle_soup octahedron();
/// a UV sphere (nu longitudes, nv latitude bands, single-vertex poles) ordered counter-clockwise seen from outside
ReSy::Triangle_soup outward_uv_sphere(int nu, int nv);

} // namespace ReSy_test

#endif // RESY_TEST_SUPPORT_HAND_MADE_H
