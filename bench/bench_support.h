// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_BENCH_SUPPORT_H
#define RESY_BENCH_SUPPORT_H

// What the benchmarks share. A failed step ends the benchmark: its figures would time nothing.

#include <ReSy/Error_code.h>

#include <cstdio>
#include <cstdlib>

namespace ReSy_bench {

/// exits with a message naming `what` unless `code` is OK
inline void require_ok(ReSy::Error_code code, const char* what)
{
  if(code != ReSy::Error_code::OK) {
    std::fprintf(stderr, "benchmark: %s failed: %s\n", what, ReSy::get_error_message(code));
    std::exit(EXIT_FAILURE);
  }
}

} // namespace ReSy_bench

#endif // RESY_BENCH_SUPPORT_H
