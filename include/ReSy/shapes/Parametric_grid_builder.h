// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SHAPES_PARAMETRIC_GRID_BUILDER_H
#define RESY_SHAPES_PARAMETRIC_GRID_BUILDER_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * Builds a triangle soup from one or more rectangular parameter grids ("patches") whose nodes are
 * glued by *index* with a union-find, never by comparing positions: an immersion meets itself,
 * so positions coincide along double curves where the surface must stay apart.
 *
 * A patch of `nu` x `nv` cells has the nodes `(i, j)`, `0 <= i <= nu`, `0 <= j <= nv`. Every
 * cell `(i, j)` that was not removed is split into the two triangles
 * `(i,j) (i+1,j) (i+1,j+1)` and `(i,j) (i+1,j+1) (i,j+1)`: counter-clockwise in the parameter
 * plane, so all triangles of a patch are consistently ordered and seams appear only where an
 * identification reverses orientation. Triangles with a repeated vertex after the
 * identification (pole collapses) are dropped.
 */
class Parametric_grid_builder
{
public:
  /// a grid node, numbered over all patches
  using Node = std::size_t;

  /// adds a patch of `nu` x `nv` cells (`nu, nv >= 1`) whose node `(i, j)` lies at `point(i, j)`;
  /// returns the patch number (0, 1, ...)
  std::size_t add_patch(int nu, int nv, const std::function<Point_3d(int, int)>& point);

  /// the node `(i, j)` of `patch`
  Node node(std::size_t patch, int i, int j) const;

  /// the position the patch function gave to `n`
  const Point_3d& position(Node n) const { return m_positions[n]; }

  int cells_u(std::size_t patch) const { return m_patches[patch].nu; }
  int cells_v(std::size_t patch) const { return m_patches[patch].nv; }
  std::size_t number_of_nodes() const { return m_positions.size(); }

  /// declares that `a` and `b` are the same vertex of the surface
  void identify(Node a, Node b);

  /// identifies all nodes of column `i` of `patch` (a pole of the parametrization)
  void collapse_column(std::size_t patch, int i);

  /// identifies all nodes of row `j` of `patch` (a pole of the parametrization)
  void collapse_row(std::size_t patch, int j);

  /// removes cell `(i, j)` of `patch` (for holes); its nodes stay, unused nodes are not emitted
  void remove_cell(std::size_t patch, int i, int j);

  /*!
   * writes the surface into `soup` (previous content is replaced): one point per class of
   * identified nodes that some triangle uses, at the position of the class's first node.
   * `max_identification_error` receives the largest distance between two identified nodes.
   * \returns `ERROR_SIZE_LIMIT` when the vertices do not fit in 32-bit indices, else `OK`
   */
  Error_code build(Triangle_soup& soup, double& max_identification_error) const;

private:
  struct Patch
  {
    int nu = 0, nv = 0;
    Node first = 0;
    std::vector<bool> removed; // per cell, i-major

    std::size_t cell(int i, int j) const
    {
      return static_cast<std::size_t>(i) * static_cast<std::size_t>(nv) + static_cast<std::size_t>(j);
    }
  };

  Node find(Node n) const;

  std::vector<Patch> m_patches;
  std::vector<Point_3d> m_positions;
  mutable std::vector<Node> m_parent; // union-find forest; find() compresses paths
};

} // namespace ReSy

#endif // RESY_SHAPES_PARAMETRIC_GRID_BUILDER_H
