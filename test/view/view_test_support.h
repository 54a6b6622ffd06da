// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Running the resy binary and headless Chromium from the viewer tests.
#ifndef RESY_TEST_VIEW_VIEW_TEST_SUPPORT_H
#define RESY_TEST_VIEW_VIEW_TEST_SUPPORT_H

#include "command_run.h"
#include "test_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ReSy_view_test {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using ReSy_test::Run;
using ReSy_test::slurp;

inline std::string resy_binary()
{
  const char* path = std::getenv("RESY_BINARY");
  return path ? path : "resy";
}

/// runs `command` through the shell with stdout and stderr captured
inline Run run_shell(const std::string& command) { return ReSy_test::run(command, ""); }

inline Run resy(const std::string& arguments) { return run_shell(resy_binary() + " " + arguments); }

/// a fresh empty folder
inline fs::path temporary_folder(const std::string& name)
{
  const fs::path p = ReSy_test::temporary_path("-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// the headless browser (Debian's chromium), or empty when it is not installed
inline std::string chromium()
{
  if(const char* env = std::getenv("RESY_CHROMIUM"))
    return env;
  for(const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if(::access(p, X_OK) == 0)
      return p;
  return std::string();
}

/// runs headless Chromium on `url` with `mode` (`--dump-dom` or `--screenshot=FILE`); the flags of
/// doc/viewer.md (no network, a fresh profile, software WebGL), virtual time so the page settles
inline Run run_chromium(const std::string& url, const std::string& mode, int budget_ms = 20000)
{
  const fs::path profile = temporary_folder("chromium-profile");
  const std::string command =
      "timeout 180 " + chromium() +
      " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars"
      " --window-size=900,700 --user-data-dir=" +
      profile.string() + " --virtual-time-budget=" + std::to_string(budget_ms) + " " + mode + " '" + url + "'";
  Run r = run_shell(command);
  fs::remove_all(profile);
  return r;
}

/// the page's test result: the document title and the JSON in `<pre id="resy-output">`
struct Page_result
{
  std::string title;
  Json output;
};

inline std::string html_unescape(std::string s)
{
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for(const auto& [from, to] : entities)
    for(std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + std::strlen(to)))
      s.replace(at, std::strlen(from), to);
  return s;
}

inline Page_result page_result(const std::string& url, int budget_ms = 20000)
{
  const Run r = run_chromium(url, "--dump-dom", budget_ms);
  Page_result p;
  std::smatch m;
  if(std::regex_search(r.out, m, std::regex("<title>([^<]*)</title>")))
    p.title = m[1];
  const auto begin = r.out.find("<pre id=\"resy-output\">"), end = r.out.find("</pre>", begin);
  if(begin != std::string::npos && end != std::string::npos) {
    const std::string text = html_unescape(r.out.substr(begin + 22, end - begin - 22));
    try {
      p.output = Json::parse(text);
    } catch(const std::exception&) {
      p.output = text;
    }
  }
  INFO("chromium exit " << r.exit_code << ", title '" << p.title
                        << "', stderr tail: " << r.err.substr(r.err.size() > 800 ? r.err.size() - 800 : 0));
  CHECK(r.exit_code == 0);
  return p;
}

} // namespace ReSy_view_test

/// Skips the test with a message where Chromium is not installed, but fails it in CI (where
/// RESY_REQUIRE_EXTERNAL_DATA is set and .ci/packages installs chromium).
#define RESY_REQUIRE_CHROMIUM()                                                                                        \
  if(ReSy_view_test::chromium().empty()) {                                                                             \
    if(ReSy_test::external_data_required())                                                                            \
      FAIL("chromium not found, and RESY_REQUIRE_EXTERNAL_DATA is set (.ci/packages installs it)");                    \
    WARN("skipped: chromium not found (apt-get install chromium, or set RESY_CHROMIUM)");                              \
    return;                                                                                                            \
  }

#endif // RESY_TEST_VIEW_VIEW_TEST_SUPPORT_H
