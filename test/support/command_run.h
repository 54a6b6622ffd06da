// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_SUPPORT_COMMAND_RUN_H
#define RESY_TEST_SUPPORT_COMMAND_RUN_H

// Runs the resy binary (RESY_BINARY, set by ctest) as a user would, and reads what it printed: the
// tool tests of every layer share this.

#include <ReSy/Error_code.h>

#include "test_data.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace ReSy_test {

/// what a command printed and how it ended
struct Run
{
  int exit_code = -1;
  bool signaled = false; ///< killed by a signal (or a shell exit status of 128 + signal)
  std::string out, err;
};

/// the whole content of the file at `path` (empty when it cannot be read)
inline std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// the resy binary named by RESY_BINARY into `path`; false when it is not set or not there
inline bool have_binary(std::string& path)
{
  const char* p = std::getenv("RESY_BINARY");
  if(!p || !std::ifstream(p))
    return false;
  path = p;
  return true;
}

/// runs `prefix binary arguments` through the shell, standard input from the file `input`
inline Run run(const std::string& binary, const std::string& arguments, const std::string& input = "/dev/null",
               const std::string& prefix = "")
{
  const std::string out = temporary_path(".out"), err = temporary_path(".err");
  const int status = std::system((prefix + binary + " " + arguments + " >" + out + " 2>" + err + " <" + input).c_str());
  Run r;
  r.signaled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) >= 128);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

/// the exit status of resy for an input error `code` (doc/cli.md)
inline int exit_code_of(ReSy::Error_code code) { return 10 + static_cast<int>(code); }

} // namespace ReSy_test

#endif // RESY_TEST_SUPPORT_COMMAND_RUN_H
