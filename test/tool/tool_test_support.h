// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H
#define RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H

// Runs the resy binary (RESY_BINARY) as a user would, and reads what it printed.

#include "test_data.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace resy_tool_test {

struct Run
{
  int exit_code = -1;
  bool signaled = false;
  std::string out, err;
};

inline std::string resy_binary()
{
  const char* path = std::getenv("RESY_BINARY");
  return path ? path : "resy";
}

inline std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// runs `prefix resy arguments` through the shell; `input` is a file for stdin (default /dev/null)
inline Run run(const std::string& arguments, const std::string& input = "/dev/null", const std::string& prefix = "")
{
  const std::string out = ReSy_test::temporary_path(".out"), err = ReSy_test::temporary_path(".err");
  const int status =
      std::system((prefix + resy_binary() + " " + arguments + " >" + out + " 2>" + err + " <" + input).c_str());
  Run r;
  r.signaled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) >= 128);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

inline std::string write_file(const std::string& suffix, const std::string& content)
{
  const std::string path = ReSy_test::temporary_path(suffix);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

} // namespace resy_tool_test

#endif // RESY_TEST_TOOL_TOOL_TEST_SUPPORT_H
