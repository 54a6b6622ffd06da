// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/Parametric_grid_builder.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ReSy {

std::size_t Parametric_grid_builder::add_patch(int nu, int nv, const std::function<Point_3d(int, int)>& point)
{
  Patch patch;
  patch.nu = nu;
  patch.nv = nv;
  patch.first = m_positions.size();
  patch.removed.assign(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv), false);
  const std::size_t count = static_cast<std::size_t>(nu + 1) * static_cast<std::size_t>(nv + 1);
  m_positions.reserve(m_positions.size() + count);
  m_parent.reserve(m_parent.size() + count);
  for(int i = 0; i <= nu; ++i)
    for(int j = 0; j <= nv; ++j) {
      m_parent.push_back(m_positions.size());
      m_positions.push_back(point(i, j));
    }
  m_patches.push_back(std::move(patch));
  return m_patches.size() - 1;
}

Parametric_grid_builder::Node Parametric_grid_builder::node(std::size_t patch, int i, int j) const
{
  const Patch& p = m_patches[patch];
  return p.first + static_cast<std::size_t>(i) * static_cast<std::size_t>(p.nv + 1) + static_cast<std::size_t>(j);
}

Parametric_grid_builder::Node Parametric_grid_builder::find(Node n) const
{
  Node root = n;
  while(m_parent[root] != root)
    root = m_parent[root];
  while(m_parent[n] != root) {
    const Node next = m_parent[n];
    m_parent[n] = root;
    n = next;
  }
  return root;
}

void Parametric_grid_builder::identify(Node a, Node b)
{
  const Node ra = find(a), rb = find(b);
  // The smaller node stays the root, so a class is represented (and placed) by its first node.
  if(ra < rb)
    m_parent[rb] = ra;
  else if(rb < ra)
    m_parent[ra] = rb;
}

void Parametric_grid_builder::collapse_column(std::size_t patch, int i)
{
  for(int j = 1; j <= m_patches[patch].nv; ++j)
    identify(node(patch, i, 0), node(patch, i, j));
}

void Parametric_grid_builder::collapse_row(std::size_t patch, int j)
{
  for(int i = 1; i <= m_patches[patch].nu; ++i)
    identify(node(patch, 0, j), node(patch, i, j));
}

void Parametric_grid_builder::remove_cell(std::size_t patch, int i, int j)
{
  Patch& p = m_patches[patch];
  p.removed[p.cell(i, j)] = true;
}

Error_code Parametric_grid_builder::build(Triangle_soup& soup, double& max_identification_error) const
{
  const std::size_t n = m_positions.size();
  std::vector<Node> root(n);
  for(Node k = 0; k < n; ++k)
    root[k] = find(k);

  // Two passes over the cells (mark the used classes, then emit) instead of storing the
  // triangles twice: at the largest resolutions the soup is several gigabytes.
  auto for_each_triangle = [&](auto&& visit) {
    for(std::size_t pi = 0; pi < m_patches.size(); ++pi) {
      const Patch& p = m_patches[pi];
      for(int i = 0; i < p.nu; ++i)
        for(int j = 0; j < p.nv; ++j) {
          if(p.removed[p.cell(i, j)])
            continue;
          const Node a = root[node(pi, i, j)], b = root[node(pi, i + 1, j)];
          const Node c = root[node(pi, i + 1, j + 1)], d = root[node(pi, i, j + 1)];
          if(a != b && b != c && c != a)
            visit(a, b, c);
          if(a != c && c != d && d != a)
            visit(a, c, d);
        }
    }
  };

  constexpr std::size_t unused = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> vertex(n, unused);
  std::size_t number_of_triangles = 0;
  for_each_triangle([&](Node a, Node b, Node c) {
    vertex[a] = vertex[b] = vertex[c] = 0;
    ++number_of_triangles;
  });
  std::size_t used = 0;
  for(Node k = 0; k < n; ++k)
    if(vertex[k] != unused)
      vertex[k] = used++;
  if(used > std::numeric_limits<std::uint32_t>::max())
    return Error_code::ERROR_SIZE_LIMIT;

  soup.points.clear();
  soup.points.reserve(used);
  for(Node k = 0; k < n; ++k)
    if(vertex[k] != unused)
      soup.points.push_back(m_positions[k]);
  soup.triangles.clear();
  soup.triangles.reserve(number_of_triangles);
  for_each_triangle([&](Node a, Node b, Node c) {
    soup.triangles.push_back({static_cast<std::uint32_t>(vertex[a]), static_cast<std::uint32_t>(vertex[b]),
                              static_cast<std::uint32_t>(vertex[c])});
  });
  vertex = std::vector<std::size_t>();

  // Group the nodes by class (counting sort on the root) and compare all pairs in each class;
  // classes are small except collapsed poles, whose quadratic cost is still only O(n).
  std::vector<std::size_t> offset(n + 1, 0);
  for(Node k = 0; k < n; ++k)
    ++offset[root[k] + 1];
  for(Node k = 0; k < n; ++k)
    offset[k + 1] += offset[k];
  std::vector<Node> members(n);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for(Node k = 0; k < n; ++k)
      members[fill[root[k]]++] = k;
  }
  double worst = 0.;
  for(Node r = 0; r < n; ++r)
    for(std::size_t x = offset[r]; x < offset[r + 1]; ++x)
      for(std::size_t y = x + 1; y < offset[r + 1]; ++y) {
        const Point_3d& p = m_positions[members[x]];
        const Point_3d& q = m_positions[members[y]];
        const double d =
            std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
        worst = std::max(worst, d);
      }
  max_identification_error = worst;
  return Error_code::OK;
}

} // namespace ReSy
