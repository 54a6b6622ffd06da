// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_FIELD_GAUGE_H
#define RESY_FIELD_FIELD_GAUGE_H

// The global gauge of the smoothest field, fixed from the geometry (issue 20 item 6). Private.

#include <ReSy/field/Field_surface.h>

#include <complex>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/*
 * An eigenvector of the connection Laplacian is determined only up to a global factor: a sign
 * on a component whose frames cannot be made of one handedness (non-orientable), a unit complex
 * number e^{iθ} on an orientable one (after conjugating the values of the vertices whose frame
 * has the other handedness). This picks the factor that best aligns the field with an axis of the
 * component's geometry: the principal axis of its vertex cloud (mass-weighted) whose variance is
 * the most separated from the other two, oriented by the third moment along it (the world z axis
 * when the cloud has no distinct axis): maximize Re Σ_v m_v w_v conj(a_v) u_v, a_v = e^{iNψ_v}
 * with ψ_v the axis' angle in the frame of v and w_v the squared length of its tangent part. The
 * sum does not depend on the stored vertex order, triangle orientation or frames, so the same
 * surface gives the same directions however it is stored (ties, a sum of zero, keep the factor).
 * `u[v]` are the values of the component's vertices `vertices`, changed in place.
 */
void fix_global_gauge(const Field_surface& surface, int n, const std::vector<std::uint32_t>& vertices,
                      std::vector<std::complex<double>>& u);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_FIELD_GAUGE_H
