// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The `resy` tool: dispatches to the subcommands that registered themselves.
#include "cli_support.h"

#include <ReSy/version.h>

#include <CGAL/exceptions.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>

namespace {

void print_usage()
{
  auto commands = resy_cli::registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::cout << "resy " RESY_VERSION ": N-way reflectional symmetry fields on non-orientable surfaces\n\n"
               "usage: resy COMMAND [options]   (resy COMMAND --help for the options)\n"
               "       resy --version\n\ncommands:\n";
  for(const auto& c : commands)
    std::cout << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << "\n";
  std::cout << "\nEvery command accepts --json and then prints one JSON object on stdout (errors too).\n"
               "Exit codes: 0 success, 1 internal error, 2 usage error, 10+ input errors (see the manual).\n";
}

// with --json, every failure is also one JSON object on stdout
int failure(const std::vector<std::string>& args, const char* name, int code, const std::string& message)
{
  if(std::find(args.begin(), args.end(), "--json") != args.end()) {
    resy_cli::Json j;
    j["error"] = name;
    j["code"] = code;
    j["message"] = message;
    std::cout << j.dump(2) << std::endl;
  }
  return code;
}

} // namespace

int main(int argc, char** argv)
{
#ifdef SIGXFSZ
  // beyond a file size limit, writes fail with EFBIG and the writers clean up; the default action
  // would kill the process and leave a temporary file behind
  std::signal(SIGXFSZ, SIG_IGN);
#endif
  if(argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    print_usage();
    return argc < 2 ? resy_cli::usage_exit_code : 0;
  }
  if(std::string(argv[1]) == "--version" || std::string(argv[1]) == "version") {
    std::cout << "resy " RESY_VERSION "\n";
    return 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for(const auto& command : resy_cli::registry()) {
    if(command.name != name)
      continue;
    std::string problem;
    try {
      const int code = command.run(args);
      resy_cli::progress_end();
      return code;
    } catch(const CGAL::Failure_exception& e) {
      problem = std::string("internal error (CGAL ") + e.what() + ")";
    } catch(const std::bad_alloc&) {
      problem = "out of memory";
    } catch(const std::exception& e) {
      problem = std::string("internal error: ") + e.what();
    }
    resy_cli::progress_end();
    std::cerr << "resy " << name << ": " << problem << "\n";
    return failure(args, "INTERNAL_ERROR", resy_cli::internal_exit_code, problem);
  }
  std::cerr << "resy: unknown command '" << name << "' (run 'resy --help')\n";
  return failure(args, "USAGE_ERROR", resy_cli::usage_exit_code, "unknown command '" + name + "'");
}
