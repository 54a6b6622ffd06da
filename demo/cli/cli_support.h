// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_CLI_SUPPORT_H
#define RESY_DEMO_CLI_CLI_SUPPORT_H

#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace resy_cli {

namespace po = boost::program_options;
using Json = nlohmann::ordered_json;

/// exit code of command-line usage errors (unknown flag, missing argument)
constexpr int usage_exit_code = 2;
/// exit code of unexpected internal failures (caught exceptions)
constexpr int internal_exit_code = 1;

/// One subcommand of `resy`. Each command file registers itself with a static `Registration`.
struct Command
{
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>& args)> run;
};

std::vector<Command>& registry();

struct Registration
{
  explicit Registration(Command command) { registry().push_back(std::move(command)); }
};

/// the name used for the built-in default surface when a command is given no mesh
constexpr const char* builtin_mesh_name = "<built-in Klein bottle>";

/// Reads `path` (or, when it is empty, builds the built-in figure-8 Klein bottle). On failure prints
/// one line `resy: PATH: problem` on stderr and returns the error.
ReSy::Error_code load_mesh(const std::string& path, ReSy::Triangle_soup& soup, ReSy::Read_report& report,
                           const ReSy::Read_options& options = ReSy::Read_options());

/// The one loader of every subcommand that takes a mesh: reads `path` (or builds the built-in
/// surface) with `load_mesh()` and makes the one `ReSy::Surface` of it (validated once, with
/// `requirements`). Prints `resy: PATH: problem` and returns false (with `exit_code` set) on failure.
bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements = ReSy::Surface_requirements(),
                  ReSy::Read_report* read = nullptr);

/// makes the one `ReSy::Surface` of a soup already loaded (or generated) under the name `name`
bool make_cli_surface(ReSy::Triangle_soup soup, const std::string& name, std::shared_ptr<const ReSy::Surface>& surface,
                      int& exit_code, const ReSy::Surface_requirements& requirements = ReSy::Surface_requirements());

/// prints `resy: WHAT: MESSAGE` on stderr and returns the exit code of `code`
int fail(ReSy::Error_code code, const std::string& what, const std::string& message = std::string());

/// parses `args` with `options` (and the positional names) or prints a usage error; returns false on error
bool parse(const std::vector<std::string>& args, const po::options_description& options,
           const po::positional_options_description& positional, po::variables_map& vm,
           const std::string& command, int& exit_code);

/// the topology report as JSON, with the keys of architecture.md section 4
Json to_json(const ReSy::Topology_report& report);
/// one line that tells non-manifold from misoriented from non-orientable input, and what to run next
std::string diagnose(const ReSy::Topology_report& report);
/// a short human-readable report for the terminal
std::string to_text(const ReSy::Topology_report& report);

/// copies every key of `source` into `target` (source must outlive the loop: never iterate a temporary's items())
void merge_into(Json& target, const Json& source);

/// prints `json` (one object) on stdout
void print_json(const Json& json);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_CLI_SUPPORT_H
