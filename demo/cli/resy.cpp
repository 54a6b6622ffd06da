// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The `resy` tool: dispatches to the subcommands that registered themselves.
#include "cli_support.h"

#include <CGAL/exceptions.h>

#include <algorithm>
#include <exception>
#include <iostream>

namespace {

void print_usage()
{
  auto commands = resy_cli::registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::cout << "resy: N-way reflectional symmetry fields on non-orientable surfaces\n\n"
               "usage: resy COMMAND [options]   (resy COMMAND --help for the options)\n\ncommands:\n";
  for(const auto& c : commands)
    std::cout << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << "\n";
  std::cout << "\nEvery command accepts --json and then prints one JSON object on stdout.\n"
               "Exit codes: 0 success, 1 internal error, 2 usage error, 10+ input errors (see the manual).\n";
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    print_usage();
    return argc < 2 ? resy_cli::usage_exit_code : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for(const auto& command : resy_cli::registry()) {
    if(command.name != name)
      continue;
    try {
      return command.run(args);
    } catch(const CGAL::Failure_exception& e) {
      std::cerr << "resy " << name << ": internal error (CGAL " << e.what() << ")\n";
    } catch(const std::bad_alloc&) {
      std::cerr << "resy " << name << ": out of memory\n";
    } catch(const std::exception& e) {
      std::cerr << "resy " << name << ": internal error: " << e.what() << "\n";
    }
    return resy_cli::internal_exit_code;
  }
  std::cerr << "resy: unknown command '" << name << "' (run 'resy --help')\n";
  return resy_cli::usage_exit_code;
}
