// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_CLI_SUPPORT_H
#define RESY_DEMO_CLI_CLI_SUPPORT_H

#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/repair/repair_triangle_soup.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <iosfwd>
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

/// What the running subcommand told `parse()`: shared by the helpers below.
struct Cli_state
{
  std::string command;       ///< the subcommand's name (for messages)
  bool json = false;         ///< `--json`: errors are also one JSON object on stdout
  bool json_lines = false;   ///< several results (`resy info A B`): `print_json` writes one compact line each
  std::string stream_format; ///< `--format`: the format of a mesh read from or written to `-`
};
Cli_state& state();

/// the name used for the built-in default surface when a command is given no mesh
constexpr const char* builtin_mesh_name = "<built-in Klein bottle>";
/// the path that means standard input (as a mesh) or standard output (as an output)
constexpr const char* standard_stream = "-";

/// How a subcommand loads its mesh beyond reading it.
struct Load_options
{
  ReSy::Read_options read;
  bool repair = false; ///< run `repair_triangle_soup()` on the soup before building the surface
  ReSy::Repair_options repair_options;
};

/// Reads `path` (`-`: standard input in `state().stream_format`; empty: builds the built-in
/// figure-8 Klein bottle). On failure prints one line `resy: PATH: problem` on stderr (and the JSON
/// error with `--json`) and returns the error; what a reader ignored is told as a warning.
ReSy::Error_code load_mesh(const std::string& path, ReSy::Triangle_soup& soup, ReSy::Read_report& report,
                           const ReSy::Read_options& options = ReSy::Read_options());

/// The one loader of every subcommand that takes a mesh: reads `path` (or builds the built-in
/// surface) with `load_mesh()` and makes the one `ReSy::Surface` of it (validated once, with
/// `requirements`). Prints `resy: PATH: problem` and returns false (with `exit_code` set) on failure.
bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements = ReSy::Surface_requirements(),
                  ReSy::Read_report* read = nullptr);

/// the same with `load` (`--repair`): the repair report goes to `repaired` and what changed is
/// told on stderr
bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements, const Load_options& load, ReSy::Read_report* read,
                  ReSy::Repair_report* repaired);

/// makes the one `ReSy::Surface` of a soup already loaded (or generated) under the name `name`
bool make_cli_surface(ReSy::Triangle_soup soup, const std::string& name, std::shared_ptr<const ReSy::Surface>& surface,
                      int& exit_code, const ReSy::Surface_requirements& requirements = ReSy::Surface_requirements());

/// writes a mesh to `path`, or to standard output in `state().stream_format` when `path` is `-`;
/// prints the error and returns false on failure
bool write_mesh(const std::string& path, const ReSy::Triangle_soup& soup, int& exit_code);
/// where the human-readable summary goes: stdout, or stderr when stdout carries a mesh (`-o -`)
std::ostream& human_out(const std::string& output);
/// refuses `-o -` together with `--json` (both need stdout) and `-o -` without `--format`
bool check_stream_output(const std::string& output, int& exit_code);

/// prints `resy: WHAT: MESSAGE [NAME]` on stderr (and, with `--json`, the JSON object
/// `{"error": NAME, "code": N, "message": ...}` on stdout) and returns the exit code of `code`
int fail(ReSy::Error_code code, const std::string& what, const std::string& message = std::string());

/// prints `resy COMMAND: MESSAGE` on stderr (and, with `--json`, `{"error": "USAGE_ERROR", "code": 2,
/// "message": ...}` on stdout) and returns the usage exit code
int usage_fail(const std::string& message);

/// true when `a` and `b` name the same file (the same inode when both exist, else the same
/// absolute path after resolving `.`, `..` and symbolic links)
bool same_file(const std::string& a, const std::string& b);
/// refuses (`ERROR_INVALID_ARGUMENT`) an output that is one of the inputs or another output
bool check_outputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs, int& exit_code);

/*!
 * parses `args` with `options` (and the positional names) or prints a usage error; returns false on
 * error or after `--help` (`exit_code` 0). It also, for every subcommand: sets `state()`; refuses a
 * negative number for an unsigned option; and refuses an output option (`--output`, `--glyphs`,
 * `--separatrices`, `--preview`, `--seams`, `--boundary`, `--nonmanifold`, `--colored`, `--picture`,
 * `--repaired-mesh`) that names an input (`MESH`, `--field`, `--constraints`) or another output
 * (`resy export`'s edge groups may share one file: it writes them together).
 */
bool parse(const std::vector<std::string>& args, const po::options_description& options,
           const po::positional_options_description& positional, po::variables_map& vm, const std::string& command,
           int& exit_code);

/// the topology report as JSON, with the keys of architecture.md section 4
Json to_json(const ReSy::Topology_report& report);
/// one line that tells non-manifold from misoriented from non-orientable input, and what to run next
std::string diagnose(const ReSy::Topology_report& report);
/// a short human-readable report for the terminal (components after the first 20 are summarized)
std::string to_text(const ReSy::Topology_report& report);
/// the repair report's changes by kind as JSON (the `changes` of `resy repair`)
Json changes_to_json(const ReSy::Repair_report& report, std::size_t dropped_degenerate_polygons = 0);

/// copies every key of `source` into `target` (source must outlive the loop: never iterate a temporary's items())
void merge_into(Json& target, const Json& source);

/// prints `json` (one object) on stdout: indented, or on one line in `state().json_lines` mode
void print_json(const Json& json);

/// Progress on stderr for long work: a stage that is still running after a delay (2 s; the
/// environment variable RESY_PROGRESS_DELAY sets it in seconds, 0 announces every stage) is
/// announced as `resy COMMAND: WHAT ...`, and its end is then told with its duration. Quick stages
/// print nothing. Starting a stage ends the previous one.
void progress(const std::string& what);
/// ends the current stage
void progress_end();
/// no announcements while it lives (the demo prints its own stage lines)
class Progress_silence
{
public:
  Progress_silence();
  ~Progress_silence();
  Progress_silence(const Progress_silence&) = delete;
  Progress_silence& operator=(const Progress_silence&) = delete;

private:
  bool m_previous;
};

} // namespace resy_cli

#endif // RESY_DEMO_CLI_CLI_SUPPORT_H
