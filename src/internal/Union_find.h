// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_UNION_FIND_H
#define RESY_INTERNAL_UNION_FIND_H

#include <cstdint>
#include <numeric>
#include <vector>

namespace ReSy {
namespace internal {

/// Disjoint sets over 0..n-1 with path halving, the smaller root index kept as the root of a union;
/// `compact()` numbers the classes densely by first appearance (independent of the roots chosen).
class Union_find
{
public:
  explicit Union_find(std::size_t n)
    : m_parent(n)
  {
    std::iota(m_parent.begin(), m_parent.end(), 0u);
  }

  std::uint32_t find(std::uint32_t x)
  {
    while(m_parent[x] != x) {
      m_parent[x] = m_parent[m_parent[x]];
      x = m_parent[x];
    }
    return x;
  }

  void unite(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b)
      return;
    if(a > b)
      std::swap(a, b);
    m_parent[b] = a;
  }

  /// writes a dense class id (0..k-1, numbered by first appearance) per element and returns k
  std::size_t compact(std::vector<std::uint32_t>& class_of)
  {
    const std::uint32_t unset = ~0u;
    std::vector<std::uint32_t> id(m_parent.size(), unset);
    class_of.resize(m_parent.size());
    std::uint32_t k = 0;
    for(std::uint32_t x = 0; x < m_parent.size(); ++x) {
      const std::uint32_t r = find(x);
      if(id[r] == unset)
        id[r] = k++;
      class_of[x] = id[r];
    }
    return k;
  }

private:
  std::vector<std::uint32_t> m_parent;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_UNION_FIND_H
