// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_CGAL_COMPAT_H
#define RESY_INTERNAL_CGAL_COMPAT_H

#include <optional>
#include <utility>

namespace ReSy {
namespace internal {

// CGAL 5.5 returns std::pair<Map, bool> from add_property_map/property_map, CGAL 6 returns
// std::pair from add_property_map and std::optional from property_map: unwrap both here.
template <typename Map>
Map access_property_map(const std::pair<Map, bool>& result)
{
  return result.first;
}

template <typename Map>
Map access_property_map(const std::optional<Map>& result)
{
  return *result;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_CGAL_COMPAT_H
