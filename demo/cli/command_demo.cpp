// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy demo [MESH] [--out DIR]: the main job. Runs every stage the tool has on one surface (the
// built-in Klein bottle by default) through the subcommands themselves, and writes DIR/index.html,
// DIR/report.json and every stage's files. Progress goes to stderr, a one-line summary to stdout.
#include "cli_support.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

const Command* find_command(const std::string& name)
{
  for(const auto& c : registry())
    if(c.name == name)
      return &c;
  return nullptr;
}

/// One stage: a subcommand run in-process with its stdout captured (the JSON object it prints).
struct Stage_result
{
  bool ran = false;
  int exit_code = 0;
  Json json;
  double seconds = 0.;
};

Stage_result run_stage(const std::string& title, const std::string& command, std::vector<std::string> args)
{
  Stage_result result;
  const Command* c = find_command(command);
  if(!c) {
    std::cerr << "resy demo: [skip] " << title << " (no '" << command << "' command in this build)\n";
    return result;
  }
  std::cerr << "resy demo: [run ] " << title << " ..." << std::flush;
  std::ostringstream captured;
  std::streambuf* previous = std::cout.rdbuf(captured.rdbuf());
  const auto start = std::chrono::steady_clock::now();
  try {
    result.exit_code = c->run(args);
  } catch(const std::exception& e) {
    result.exit_code = internal_exit_code;
    std::cerr << " internal error: " << e.what();
  }
  std::cout.rdbuf(previous);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.ran = true;
  if(!captured.str().empty()) {
    try {
      result.json = Json::parse(captured.str());
    } catch(const std::exception&) {
      result.json = Json::object();
    }
  }
  std::cerr << (result.exit_code == 0 ? " done" : " FAILED (exit " + std::to_string(result.exit_code) + ")") << " in "
            << static_cast<int>(result.seconds * 1000) << " ms\n";
  return result;
}

/// the --help text of a command (empty if there is none), to see which options this build has
std::string command_help(const std::string& command)
{
  const Command* c = find_command(command);
  if(!c)
    return std::string();
  std::ostringstream captured;
  std::streambuf* previous = std::cout.rdbuf(captured.rdbuf());
  c->run({"--help"});
  std::cout.rdbuf(previous);
  return captured.str();
}

std::string escape_html(const std::string& s)
{
  std::string out;
  for(char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string number(const Json& j)
{
  if(j.is_null())
    return "unknown";
  if(j.is_boolean())
    return j.get<bool>() ? "yes" : "no";
  if(j.is_number_float()) {
    std::ostringstream s;
    s.precision(4);
    s << j.get<double>();
    return s.str();
  }
  return j.is_string() ? j.get<std::string>() : j.dump();
}

std::string row(const std::string& name, const std::string& value, const std::string& meaning)
{
  return "<tr><th>" + name + "</th><td>" + escape_html(value) + "</td><td>" + meaning + "</td></tr>\n";
}

std::string figure(const std::string& file, const std::string& caption)
{
  return "<figure><img src=\"" + file + "\" alt=\"" + escape_html(caption) + "\"><figcaption>" + caption + "</figcaption></figure>\n";
}

int run_demo(const std::vector<std::string>& args)
{
  po::options_description options("resy demo [MESH] [--out DIR] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
    "out", po::value<std::string>()->default_value("resy-demo"), "output folder (created)")(
    "symmetry,N", po::value<int>()->default_value(4), "symmetry order N of the fields")(
    "size", po::value<std::string>()->default_value("700x700"), "picture size WIDTHxHEIGHT")(
    "json", "print report.json on stdout instead of the summary line");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "demo", code))
    return code;
  const std::string mesh = vm["mesh"].as<std::string>();
  const std::filesystem::path out = vm["out"].as<std::string>();
  const int n = vm["symmetry"].as<int>();
  const std::string size = vm["size"].as<std::string>();
  if(n < 1)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N", "must be >= 1");
  std::error_code fs_error;
  std::filesystem::create_directories(out, fs_error);
  if(fs_error)
    return fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, out.string(), fs_error.message());
  auto in_out = [&](const std::string& file) { return (out / file).string(); };
  std::vector<std::string> mesh_args;
  if(!mesh.empty())
    mesh_args.push_back(mesh);
  auto with_mesh = [&](std::vector<std::string> a) {
    a.insert(a.begin(), mesh_args.begin(), mesh_args.end());
    return a;
  };
  const auto start = std::chrono::steady_clock::now();
  const std::string N = std::to_string(n);

  Json report;
  report["mesh"] = mesh.empty() ? builtin_mesh_name : mesh;
  report["symmetry"] = n;
  Json stages = Json::object();
  std::vector<std::string> failed;
  auto record = [&](const std::string& key, const Stage_result& r) {
    if(!r.ran)
      return;
    Json s = r.json.is_null() ? Json::object() : r.json;
    s["exit_code"] = r.exit_code;
    s["stage_seconds"] = r.seconds;
    stages[key] = s;
    if(r.exit_code != 0)
      failed.push_back(key);
  };

  // 1. Topology: what the surface is, and whether it meets itself.
  const auto topology = run_stage("topology report", "info", with_mesh({"--json", "--self-intersections"}));
  record("topology", topology);
  if(topology.exit_code != 0) {
    std::cerr << "resy demo: the mesh cannot be read; nothing else to do\n";
    return topology.exit_code;
  }
  // 2. Orientation: a short seam instead of the stored one.
  record("orientation", run_stage("orientation with a short seam", "orient", with_mesh({"--json", "-o", in_out("oriented.off")})));
  // 3. Fields: the smoothest N-ReSy field and, where the tool has it, the curvature-aligned one.
  const auto smooth = run_stage("smoothest " + N + "-ReSy field", "field",
                                with_mesh({"--json", "-N", N, "-o", in_out("field_smooth.txt"), "--glyphs", in_out("field_smooth_glyphs.obj")}));
  record("smoothest_field", smooth);
  const bool have_field = smooth.ran && smooth.exit_code == 0;
  Stage_result curvature;
  if(have_field && command_help("field").find("curvature") != std::string::npos) {
    curvature = run_stage("curvature-aligned " + N + "-ReSy field", "field",
                          with_mesh({"--json", "-N", N, "--method", "curvature", "-o", in_out("field_curvature.txt")}));
    record("curvature_field", curvature);
  } else if(have_field) {
    std::cerr << "resy demo: [skip] curvature-aligned field (not available in this build)\n";
  }
  // 4. Field topology: streamlines and separatrices, where the tool has them.
  if(have_field)
    record("streamlines", run_stage("streamlines and separatrices", "streamlines",
                                    with_mesh({"--json", "--field", in_out("field_smooth.txt"), "-o", in_out("streamlines.obj"),
                                               "--separatrices", in_out("separatrices.obj")})));
  // 5. Pictures.
  std::vector<std::pair<std::string, std::string>> pictures;
  auto picture = [&](const std::string& key, const std::string& file, const std::string& caption, std::vector<std::string> extra) {
    std::vector<std::string> a = with_mesh({"--json", "-o", in_out(file), "--size", size});
    a.insert(a.end(), extra.begin(), extra.end());
    const auto r = run_stage("picture: " + file, "render", a);
    record(key, r);
    if(r.ran && r.exit_code == 0)
      pictures.emplace_back(file, caption);
  };
  picture("picture_surface", "surface.png",
          "The surface with two-sided shading: orange is the side the shown copy of each triangle faces, blue the other. "
          "On a one-sided surface both colours appear and meet at the seam (green); black lines are boundary edges.",
          {"--seams", "--boundary"});
  picture("picture_surface_back", "surface_back.png", "The same from the opposite side.", {"--seams", "--boundary", "--view", "210,-25"});
  if(have_field) {
    picture("picture_field", "field.png",
            "Evenly spaced streamlines of the smoothest " + N + "-ReSy field, with its singularities: red dots have positive index, "
            "blue dots negative; the dot size grows with |index|. Lines cross the seam without a kink: the field does not see it.",
            {"--field", in_out("field_smooth.txt"), "-N", N, "--streamlines", "--singularities", "--seams"});
    picture("picture_lic", "field_lic.png",
            "Line integral convolution of the same field: the texture is smeared along the field's directions.",
            {"--field", in_out("field_smooth.txt"), "-N", N, "--lic", "--singularities"});
    if(curvature.ran && curvature.exit_code == 0)
      picture("picture_curvature", "field_curvature.png", "Streamlines of the curvature-aligned field and its singularities.",
              {"--field", in_out("field_curvature.txt"), "-N", N, "--streamlines", "--singularities"});
    const auto hatch = run_stage("pen-and-ink hatching", "hatch",
                                 with_mesh({"--json", "--field", in_out("field_smooth.txt"), "-N", N, "-o", in_out("hatching.svg"),
                                            "--preview", in_out("hatching.png"), "--size", size}));
    record("hatching", hatch);
    if(hatch.ran && hatch.exit_code == 0)
      pictures.emplace_back("hatching.svg", "Pen-and-ink illustration: hatching strokes along the field, denser where the surface is darker, "
                                            "with silhouettes and hidden lines removed (SVG, prints crisp).");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report["stages"] = stages;
  report["failed_stages"] = failed;
  report["seconds"] = seconds;

  // The numbers a reader wants first.
  const Json& t = stages["topology"];
  std::ostringstream summary;
  summary << "resy demo: " << number(t["classification"]) << " (chi " << number(t["euler_characteristic"]) << ", "
          << (t["orientable"].is_boolean() ? (t["orientable"].get<bool>() ? "orientable" : "non-orientable") : "orientability unknown")
          << ")";
  bool poincare_hopf = false;
  if(stages.contains("orientation"))
    summary << ", seam " << number(stages["orientation"]["seam_edges_before"]) << " -> " << number(stages["orientation"]["seam_edges_after"])
            << " edges";
  if(have_field) {
    const Json& f = stages["smoothest_field"];
    const long sum = f.value("index_sum_numerator", 0L), chi = f.value("euler_characteristic", 0L);
    const long turning = f.value("boundary_turning_sum", 0L);
    poincare_hopf = sum == n * chi + turning;
    summary << ", " << N << "-ReSy field with " << f["singularities"].size() << " singularities (index numerators sum to " << sum
            << (poincare_hopf ? " = N chi" : " != N chi") << (turning != 0 ? " + boundary turning" : "") << ")";
    report["poincare_hopf_holds"] = poincare_hopf;
  }
  summary << ", " << pictures.size() << " pictures; open " << (out / "index.html").string() << " (" << static_cast<int>(seconds + 0.5)
          << " s)";
  report["summary"] = summary.str();

  {
    std::ofstream json_file(out / "report.json");
    json_file << report.dump(2) << "\n";
    if(!json_file)
      return fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, in_out("report.json"));
  }

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ReSy demo: " << escape_html(number(t["classification"]))
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
          "figure{display:inline-block;width:48%;margin:0 1% 1.5em 0;vertical-align:top}figure img{width:100%;border:1px solid #ddd}"
          "figcaption{font-size:90%;color:#444}table{border-collapse:collapse;margin:1em 0}th,td{border-bottom:1px solid #ddd;"
          "padding:.3em .8em;text-align:left;vertical-align:top}th{white-space:nowrap}td:last-child{color:#555;font-size:90%}"
          ".ok{color:#070}.bad{color:#a00}</style></head><body>\n";
  html << "<h1>ReSy demo: " << escape_html(number(t["classification"])) << "</h1>\n<p>Input: <code>"
       << escape_html(report["mesh"].get<std::string>()) << "</code>. " << escape_html(summary.str()) << "</p>\n";
  if(!failed.empty()) {
    html << "<p class=\"bad\">Stages that failed:";
    for(const auto& f : failed)
      html << " " << escape_html(f);
    html << " (see report.json)</p>\n";
  }
  html << "<h2>Pictures</h2>\n";
  for(const auto& [file, caption] : pictures)
    html << figure(file == "hatching.svg" ? "hatching.svg" : file, caption);
  html << "<h2>Topology</h2>\n<table>\n"
       << row("classification", number(t["classification"]), "the surface's name in the classification of compact surfaces")
       << row("Euler characteristic", number(t["euler_characteristic"]), "&chi; = V &minus; E + F")
       << row("orientable", number(t["orientable"]),
              "decided on the orientation double cover (each triangle twice, once per vertex order): orientable exactly when the "
              "cover falls apart into two copies; independent of how the triangles were stored")
       << row("vertices / edges / faces", number(t["vertices"]) + " / " + number(t["edges"]) + " / " + number(t["faces"]), "")
       << row("boundary loops", number(t["boundary_loops"]), "")
       << row("seam edges as stored", number(t["seam_edges"]), "edges whose two triangles traverse them in the same direction")
       << row("non-manifold edges / vertices", number(t["nonmanifold_edges"]) + " / " + number(t["nonmanifold_vertices"]),
              "edges with three or more triangles have no double cover ('resy repair' splits them)")
       << row("self-intersecting pairs", number(t["self_intersecting_pairs"]),
              "pairs of triangles sharing no vertex that intersect, by exact predicates; embedded: " + number(t["embedded"]))
       << row("diagnosis", number(t["diagnosis"]), "") << "</table>\n";
  if(stages.contains("orientation")) {
    const Json& o = stages["orientation"];
    html << "<h2>Orientation</h2>\n<table>\n"
         << row("seam edges", number(o["seam_edges_before"]) + " stored -> " + number(o["seam_edges_after"]),
                "a <em>section</em> picks one copy of each triangle; the seam is where the picked copies are not neighbours in the "
                "cover. Orientable surfaces get no seam; a non-orientable one keeps one that no choice removes. Nothing is cut.")
         << row("reversed triangles", number(o["reversed_faces"]), "written to oriented.off with their vertex order reversed")
         << "</table>\n";
  }
  if(have_field) {
    const Json& f = stages["smoothest_field"];
    html << "<h2>The smoothest " << N << "-ReSy field</h2>\n<p>An N-ReSy field assigns to every point N directions that form a "
         << "regular star; it needs no orientation, so it lives on one-sided surfaces. It is stored as one value per vertex in the "
         << "frame of one lift of the vertex to the double cover, and transported across a seam by a rotation composed with a "
         << "reflection. A <em>singularity</em> is a triangle around which the directions turn by k/N of a full turn: its index is "
         << "k/N with the integer k computed exactly. Poincar&eacute;&ndash;Hopf: the indices add up to &chi;, so the numerators add "
         << "up to N&chi;.</p>\n<table>\n"
         << row("singularities", std::to_string(f["singularities"].size()), "triangles with nonzero index")
         << row("index numerators sum", number(f["index_sum_numerator"]),
                std::string("<span class=\"") + (poincare_hopf ? "ok\">= N&chi;: Poincar&eacute;&ndash;Hopf holds" : "bad\">differs from N&chi;") + "</span>")
         << row("energy (eigenvalue)", number(f["eigenvalue"]), "smallest eigenvalue of the connection Laplacian: 0 only for a parallel field")
         << row("solver", number(f["iterations"]) + " iterations, residual " + number(f["residual"]), "inverse iteration on one factorization")
         << row("time", number(f["seconds"]) + " s", "") << "</table>\n";
  }
  html << "<h2>Files</h2>\n<ul>\n";
  for(const auto& entry : std::filesystem::directory_iterator(out))
    if(entry.is_regular_file() && entry.path().filename() != "index.html")
      html << "<li><a href=\"" << entry.path().filename().string() << "\">" << entry.path().filename().string() << "</a></li>\n";
  html << "<li><a href=\"report.json\">report.json</a>: every number above, stage by stage</li>\n</ul>\n"
       << "<p>Made by <code>resy demo</code> in " << static_cast<int>(seconds + 0.5) << " s.</p>\n</body></html>\n";
  {
    std::ofstream html_file(out / "index.html");
    html_file << html.str();
    if(!html_file)
      return fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, in_out("index.html"));
  }

  if(vm.count("json"))
    print_json(report);
  else
    std::cout << summary.str() << std::endl;
  return failed.empty() ? 0 : internal_exit_code;
}

const Registration registration({"demo", "the main job: every stage on one surface, pictures and index.html", run_demo});

} // namespace
} // namespace resy_cli
