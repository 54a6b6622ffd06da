// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_CHOLMOD_SUPPORT_H
#define RESY_FIELD_CHOLMOD_SUPPORT_H

// What the CHOLMOD factorizations of the field layer share: views of the caller's arrays as
// CHOLMOD matrices, and the fill-reducing order of a graph. Private to src/field (CHOLMOD builds only).

#include <cholmod.h>

#include <cstddef>
#include <vector>

namespace ReSy {
namespace internal {

/// a symmetric CHOLMOD matrix (lower triangle stored, compressed columns) on the caller's arrays;
/// `xtype` CHOLMOD_COMPLEX reads `values` as interleaved real and imaginary parts
inline cholmod_sparse cholmod_view(std::size_t n, int* column_begin, int* rows, double* values, std::size_t nonzeros,
                                   int xtype = CHOLMOD_REAL)
{
  cholmod_sparse A{};
  A.nrow = A.ncol = n;
  A.nzmax = nonzeros;
  A.p = column_begin;
  A.i = rows;
  A.x = values;
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = xtype;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

/// METIS (else AMD, else the identity) on the graph of the lower-triangle pattern (`column_begin`,
/// `rows`) of n nodes; `postorder` asks METIS to postorder its result
inline std::vector<int> graph_order(std::size_t n, std::vector<int>& column_begin, std::vector<int>& rows,
                                    bool postorder, cholmod_common& common)
{
  std::vector<double> ones(rows.size(), 1.);
  cholmod_sparse graph = cholmod_view(n, column_begin.data(), rows.data(), ones.data(), rows.size());
  std::vector<int> order(n);
  bool ordered = n > 1 && cholmod_metis(&graph, nullptr, 0, postorder ? 1 : 0, order.data(), &common) != 0;
  if(!ordered)
    ordered = n > 0 && cholmod_amd(&graph, nullptr, 0, order.data(), &common) != 0;
  if(!ordered)
    for(std::size_t v = 0; v < n; ++v)
      order[v] = static_cast<int>(v);
  return order;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_CHOLMOD_SUPPORT_H
