// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_DEMO_STAGES_H
#define RESY_DEMO_CLI_DEMO_STAGES_H
// Private to `resy demo` (command_demo.cpp, demo_stages_extra.cpp): a stage is a subcommand run
// in-process with its stdout captured; the run collects their JSON objects, failures and pictures.

#include "cli_support.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace resy_cli {
namespace demo {

/// One stage: a subcommand run in-process with its stdout captured (the JSON object it prints).
struct Stage_result
{
  bool ran = false;
  int exit_code = 0;
  Json json;
  double seconds = 0.;
};

/// runs `command` with `args` as a stage titled `title` (progress on stderr); not run (`ran` false)
/// when this build has no such command
Stage_result run_stage(const std::string& title, const std::string& command, std::vector<std::string> args);

/// the --help text of a command (empty if there is none), to see which options this build has
std::string command_help(const std::string& command);

struct Demo_settings
{
  std::string mesh; // the input as given (empty: the built-in surface)
  std::filesystem::path out;
  int n = 4;
  std::string size, up, up_reason;
  bool repair = false;
};

/// The stages run so far, their JSON objects and what failed.
struct Demo_run
{
  Json stages = Json::object();
  std::vector<std::string> failed;          // stages of the core pipeline that failed: they set the exit code
  std::vector<std::string> failed_optional; // optional stages (after the field) that failed: reported only
  Json skipped = Json::object();            // optional stages not run: key -> reason
  int first_failure_code = 0;
  std::vector<std::pair<std::string, std::string>> pictures; // file, caption

  /// a stage of the core pipeline: a failure gives the demo its exit code
  void record(const std::string& key, const Stage_result& r) { record(key, r, false); }
  /// an optional stage: a failure is marked (`failed`, `optional`, its own `exit_code`) and listed
  /// under `failed_optional_stages`, but leaves the demo's exit code to the core stages
  void record_optional(const std::string& key, const Stage_result& r) { record(key, r, true); }
  void skip(const std::string& key, const std::string& reason) { skipped[key] = reason; }
  bool succeeded(const std::string& key) const
  {
    return stages.contains(key) && stages[key].value("exit_code", 1) == 0;
  }

private:
  void record(const std::string& key, const Stage_result& r, bool optional);
};

std::string escape_html(const std::string& s);
/// a JSON value as the page shows it ("unknown" for null, "yes"/"no", 4 digits)
std::string number(const Json& j);
std::string row(const std::string& name, const std::string& value, const std::string& meaning);
std::string figure(const std::string& file, const std::string& caption);

// ---- the optional stages after the field (demo_stages_extra.cpp) --------------------------------

/// the files and folders the optional stages write in the demo folder
const std::vector<std::string>& extra_demo_files();

/*!
 * runs, after a successful field stage, the optional stages on `field_mesh` with the field file
 * `field_smooth.txt` of the folder: `param` (a coarse seamless 4-map and its picture), `remesh`
 * (the quad mesh and its picture), the synthesis stages of `synthesis_demo_stages()` (texture,
 * displacement, stripes), `cover` (the branched N-fold cover, docking layout) and `view` (the
 * interactive page in `view/`). A stage whose input a failed stage should have written is skipped
 * with the reason; none aborts the others.
 */
void run_extra_stages(const Demo_settings& settings, Demo_run& run, const std::string& field_mesh);

/// the sections of index.html about the optional stages (their key numbers, the viewer link)
std::string extra_html_sections(const Demo_run& run, const Demo_settings& settings);

/// the clause of the summary line about them (empty when none ran)
std::string extra_summary(const Demo_run& run);

} // namespace demo
} // namespace resy_cli

#endif // RESY_DEMO_CLI_DEMO_STAGES_H
