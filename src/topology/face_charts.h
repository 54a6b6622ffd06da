// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H
#define RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H

// The face charts moved to the field layer (one core for the streamline tracer of topology/ and
// the surface tracer of render/). This forwarding header keeps the sources that include it under
// its old name building; include "field/face_charts.h" instead.
#include "field/face_charts.h"

#endif // RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H
