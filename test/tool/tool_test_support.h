// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H
#define RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H

// Runs the resy binary (RESY_BINARY) as a user would, and reads what it printed.

#include "command_run.h"
#include "test_data.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace resy_tool_test {

using ReSy_test::Run;
using ReSy_test::slurp;

inline std::string resy_binary()
{
  const char* path = std::getenv("RESY_BINARY");
  return path ? path : "resy";
}

/// runs `prefix resy arguments` through the shell; `input` is a file for stdin (default /dev/null)
inline Run run(const std::string& arguments, const std::string& input = "/dev/null", const std::string& prefix = "")
{
  return ReSy_test::run(resy_binary(), arguments, input, prefix);
}

inline std::string write_file(const std::string& suffix, const std::string& content)
{
  const std::string path = ReSy_test::temporary_path(suffix);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

} // namespace resy_tool_test

#endif // RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H
