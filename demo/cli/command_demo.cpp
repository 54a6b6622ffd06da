// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy demo [MESH] [--out DIR]: the main job. Runs every stage the tool has on one surface (the
// built-in Klein bottle by default) through the subcommands themselves, and writes DIR/index.html,
// DIR/report.json and every stage's files (the optional stages after the field are in
// demo_stages_extra.cpp). Progress goes to stderr, a one-line summary to stdout.
#include "demo_stages.h"

#include <ReSy/Atomic_file.h>
#include <ReSy/field/solve_reflection_field.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace resy_cli {
namespace demo {
namespace {

const Command* find_command(const std::string& name)
{
  for(const auto& c : registry())
    if(c.name == name)
      return &c;
  return nullptr;
}

} // namespace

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
  const Cli_state demo_state = state(); // the stage's parse() sets its own
  const auto start = std::chrono::steady_clock::now();
  try {
    result.exit_code = c->run(args);
  } catch(const std::exception& e) {
    result.exit_code = internal_exit_code;
    std::cerr << " internal error: " << e.what();
  }
  std::cout.rdbuf(previous);
  state() = demo_state;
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

std::string command_help(const std::string& command)
{
  const Command* c = find_command(command);
  if(!c)
    return std::string();
  std::ostringstream captured;
  std::streambuf* previous = std::cout.rdbuf(captured.rdbuf());
  const Cli_state demo_state = state();
  c->run({"--help"});
  std::cout.rdbuf(previous);
  state() = demo_state;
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
  return "<figure><img src=\"" + file + "\" alt=\"" + escape_html(caption) + "\"><figcaption>" + caption +
         "</figcaption></figure>\n";
}

void Demo_run::record(const std::string& key, const Stage_result& r, bool optional)
{
  if(!r.ran)
    return;
  Json s = r.json.is_object() ? r.json : Json::object();
  s["exit_code"] = r.exit_code;
  s["stage_seconds"] = r.seconds;
  if(r.exit_code != 0) {
    s["failed"] = true;
    if(optional) {
      s["optional"] = true;
      failed_optional.push_back(key);
    } else {
      failed.push_back(key);
      if(first_failure_code == 0)
        first_failure_code = r.exit_code;
    }
  }
  stages[key] = s;
}

} // namespace demo

namespace {

using namespace demo;

/// the picture axis for `--up auto`: the one of y and z on whose lowest value the model stands (its
/// minimum at 0 while the other two coordinates straddle 0, as exporters place a scan on the
/// ground), else z
std::string guess_up(const Json& box, std::string& reason)
{
  reason = "no bounding box";
  if(!box.is_array() || box.size() != 6)
    return "z";
  double lo[3], hi[3];
  for(int k = 0; k < 3; ++k) {
    lo[k] = box[k].get<double>();
    hi[k] = box[k + 3].get<double>();
  }
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  auto stands_on = [&](int a) {
    bool others_straddle = true;
    for(int k = 0; k < 3; ++k)
      if(k != a)
        others_straddle = others_straddle && lo[k] < -0.05 * size && hi[k] > 0.05 * size;
    return std::abs(lo[a]) <= 1e-3 * size && hi[a] > 0.1 * size && others_straddle;
  };
  const bool y = stands_on(1), z = stands_on(2);
  if(y && !z) {
    reason = "the model stands on y = 0 and is centred in x and z";
    return "y";
  }
  reason = z ? "the model stands on z = 0" : "no axis stands out: z, the default";
  return "z";
}

/// the stage whose field the later stages use: the normalized field when it replaced a localized smoothest one
std::string used_field_key(const Demo_run& run)
{
  return run.succeeded("normalized_field") ? "normalized_field" : "smoothest_field";
}

/// When the smoothest field is localized (its near_zero_fraction above ReSy::localized_field_threshold:
/// no streamlines where |u| is tiny, singularities that depend on the tolerance), keeps it as
/// field_eigenvector.txt and writes the normalized field (resy field --method normalized) as
/// field_smooth.txt, the file of the later stages; stage `normalized_field`.
void normalize_localized_field(const Demo_settings& settings, Demo_run& run, const std::string& field_mesh)
{
  const Json& smooth = run.stages["smoothest_field"];
  const double fraction = smooth.value("near_zero_fraction", 0.);
  if(!(fraction > ReSy::localized_field_threshold))
    return;
  auto in_out = [&](const std::string& file) { return (settings.out / file).string(); };
  std::error_code ec;
  std::filesystem::copy_file(in_out("field_smooth.txt"), in_out("field_eigenvector.txt"),
                             std::filesystem::copy_options::overwrite_existing, ec);
  std::vector<std::string> a = {"--json",
                                "-N",
                                std::to_string(settings.n),
                                "--method",
                                "normalized",
                                "-o",
                                in_out("field_smooth.txt"),
                                "--glyphs",
                                in_out("field_smooth_glyphs.obj")};
  if(!field_mesh.empty())
    a.insert(a.begin(), field_mesh);
  std::cerr << "resy demo: the smoothest field is nearly zero on " << fraction * 100
            << "% of the vertices (localized): the normalized field replaces it\n";
  run.record_optional("normalized_field",
                      run_stage("normalized " + std::to_string(settings.n) + "-ReSy field", "field", a));
}

/// runs every stage on `settings.mesh` (the repaired copy with --repair); the fields and pictures on
/// the mesh written by the orientation stage, so that every file of the folder belongs to one mesh
void run_pipeline(const Demo_settings& settings, Demo_run& run, std::string& field_mesh)
{
  auto in_out = [&](const std::string& file) { return (settings.out / file).string(); };
  const std::string N = std::to_string(settings.n);
  std::string mesh = settings.mesh;
  auto with = [](const std::string& m, std::vector<std::string> a) {
    if(!m.empty())
      a.insert(a.begin(), m);
    return a;
  };
  // 0. Repair, on request: scans often have non-manifold vertices or unwelded seams.
  if(settings.repair) {
    const auto repaired = run_stage("repair", "repair", with(mesh, {"--json", "-o", in_out("repaired.off")}));
    run.record("repair", repaired);
    if(repaired.exit_code == 0)
      mesh = in_out("repaired.off");
  }
  // 1. Topology: what the surface is, and whether it meets itself.
  const auto topology = run_stage("topology report", "info", with(mesh, {"--json", "--self-intersections"}));
  run.record("topology", topology);
  if(topology.exit_code != 0) {
    std::cerr << "resy demo: the mesh cannot be read; nothing else to do\n";
    return;
  }
  // 2. Orientation: a short seam instead of the stored one. The rest works on the oriented copy.
  const auto orientation =
      run_stage("orientation with a short seam", "orient", with(mesh, {"--json", "-o", in_out("oriented.off")}));
  run.record("orientation", orientation);
  field_mesh = orientation.exit_code == 0 ? in_out("oriented.off") : mesh;
  // 3. Fields: the smoothest N-ReSy field and, where the tool has it, the curvature-aligned one.
  const auto smooth = run_stage("smoothest " + N + "-ReSy field", "field",
                                with(field_mesh, {"--json", "-N", N, "-o", in_out("field_smooth.txt"), "--glyphs",
                                                  in_out("field_smooth_glyphs.obj")}));
  run.record("smoothest_field", smooth);
  const bool have_field = smooth.ran && smooth.exit_code == 0;
  if(have_field)
    normalize_localized_field(settings, run, field_mesh);
  const std::string which = run.succeeded("normalized_field") ? "normalized" : "smoothest";
  Stage_result curvature;
  if(have_field && settings.n % 2 != 0) {
    std::cerr << "resy demo: [skip] curvature-aligned field (principal directions need an even N)\n";
    run.skip("curvature_field", "principal directions are a 2-field: resy field --method curvature needs an even N");
  } else if(have_field && command_help("field").find("curvature") != std::string::npos) {
    curvature =
        run_stage("curvature-aligned " + N + "-ReSy field", "field",
                  with(field_mesh, {"--json", "-N", N, "--method", "curvature", "-o", in_out("field_curvature.txt")}));
    run.record("curvature_field", curvature);
  } else if(have_field)
    std::cerr << "resy demo: [skip] curvature-aligned field (not available in this build)\n";
  // 4. Field topology: streamlines and separatrices, where the tool has them.
  if(have_field)
    run.record("streamlines",
               run_stage("streamlines and separatrices", "streamlines",
                         with(field_mesh, {"--json", "--field", in_out("field_smooth.txt"), "-o",
                                           in_out("streamlines.obj"), "--separatrices", in_out("separatrices.obj")})));
  // 5. Pictures, with the chosen axis up.
  auto picture = [&](const std::string& key, const std::string& file, const std::string& caption,
                     std::vector<std::string> extra) {
    std::vector<std::string> a =
        with(field_mesh, {"--json", "-o", in_out(file), "--size", settings.size, "--up", settings.up});
    a.insert(a.end(), extra.begin(), extra.end());
    const auto r = run_stage("picture: " + file, "render", a);
    run.record(key, r);
    if(r.ran && r.exit_code == 0)
      run.pictures.emplace_back(file, caption);
  };
  picture(
      "picture_surface", "surface.png",
      "The surface with two-sided shading: orange is the side the shown copy of each triangle faces, blue the other. "
      "On a one-sided surface both colours appear and meet at the seam (green); black lines are boundary edges.",
      {"--seams", "--boundary"});
  picture("picture_surface_back", "surface_back.png", "The same from the opposite side.",
          {"--seams", "--boundary", "--view", "210,-25"});
  if(!have_field)
    return;
  picture("picture_field", "field.png",
          "Evenly spaced streamlines of the " + which + " " + N +
              "-ReSy field, with its singularities: red dots have positive index, "
              "blue dots negative; the dot size grows with |index|. Lines cross the seam without a kink: the field "
              "does not see it.",
          {"--field", in_out("field_smooth.txt"), "-N", N, "--streamlines", "--singularities", "--seams"});
  picture("picture_lic", "field_lic.png",
          "Line integral convolution of the same field: the texture is smeared along the field's directions.",
          {"--field", in_out("field_smooth.txt"), "-N", N, "--lic", "--singularities"});
  if(curvature.ran && curvature.exit_code == 0)
    picture("picture_curvature", "field_curvature.png",
            "Streamlines of the curvature-aligned field and its singularities.",
            {"--field", in_out("field_curvature.txt"), "-N", N, "--streamlines", "--singularities"});
  const auto hatch = run_stage(
      "pen-and-ink hatching", "hatch",
      with(field_mesh, {"--json", "--field", in_out("field_smooth.txt"), "-N", N, "-o", in_out("hatching.svg"),
                        "--preview", in_out("hatching.png"), "--size", settings.size, "--up", settings.up}));
  run.record("hatching", hatch);
  if(hatch.ran && hatch.exit_code == 0)
    run.pictures.emplace_back("hatching.svg",
                              "Pen-and-ink illustration: hatching strokes along the field, denser where the surface is "
                              "darker, with silhouettes and hidden lines removed (SVG, prints crisp).");
  // 6.-8. Optional stages on the field: map, quads, synthesis, cover, viewer (demo_stages_extra.cpp).
  run_extra_stages(settings, run, field_mesh);
}

/// the smallest of the per-component eigenvalues of a field stage (NaN when there is none)
double smallest_eigenvalue(const Json& field)
{
  double smallest = std::numeric_limits<double>::quiet_NaN();
  if(field.contains("component_eigenvalues"))
    for(const auto& lambda : field["component_eigenvalues"])
      if(lambda.is_number() && !(lambda.get<double>() >= smallest))
        smallest = lambda.get<double>();
  return smallest;
}

std::string html_page(const Json& report, const Demo_run& run, const Demo_settings& settings, double seconds)
{
  const Json& stages = run.stages;
  // a mutable copy: a failed topology stage has none of the keys, and a const operator[] on a missing key
  // is undefined behaviour
  Json t = stages.contains("topology") ? stages["topology"] : Json::object();
  const int n = settings.n;
  const std::string N = std::to_string(n);
  const bool poincare_hopf = report.value("poincare_hopf_holds", false);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ReSy demo: "
       << escape_html(number(t["classification"]))
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
          "figure{display:inline-block;width:48%;margin:0 1% 1.5em 0;vertical-align:top}figure "
          "img{width:100%;border:1px solid #ddd}"
          "figcaption{font-size:90%;color:#444}table{border-collapse:collapse;margin:1em 0}th,td{border-bottom:1px "
          "solid #ddd;"
          "padding:.3em "
          ".8em;text-align:left;vertical-align:top}th{white-space:nowrap}td:last-child{color:#555;font-size:90%}"
          ".ok{color:#070}.bad{color:#a00}</style></head><body>\n";
  html << "<h1>ReSy demo: " << escape_html(number(t["classification"])) << "</h1>\n<p>Input: <code>"
       << escape_html(report["mesh"].get<std::string>()) << "</code>. "
       << escape_html(report["summary"].get<std::string>()) << "</p>\n";
  if(report.contains("field_mesh"))
    html << "<p>Fields, streamlines and pictures belong to <code>"
         << escape_html(report["field_mesh"].get<std::string>())
         << "</code> (their files are bound to it by its fingerprint). Pictures are drawn with "
         << escape_html(settings.up) << " up (" << escape_html(settings.up_reason) << ").</p>\n";
  if(!run.failed.empty() || !run.failed_optional.empty()) {
    html << "<h2 class=\"bad\">Stages that failed</h2>\n<ul class=\"bad\" id=\"failed-stages\">\n";
    for(const auto* keys : {&run.failed, &run.failed_optional})
      for(const auto& key : *keys) {
        const Json& s = stages[key];
        html << "<li><b>" << escape_html(key) << "</b>" << (keys == &run.failed ? "" : " (optional)") << " (exit code "
             << s.value("exit_code", 0) << "): " << escape_html(s.value("message", std::string("see report.json")))
             << "</li>\n";
      }
    html << "</ul>\n";
  }
  html << "<h2>Pictures</h2>\n";
  for(const auto& [file, caption] : run.pictures)
    html << figure(file, caption);
  if(stages.contains("topology") && !stages["topology"].value("failed", false))
    html << "<h2>Topology</h2>\n<table>\n"
         << row("classification", number(t["classification"]),
                "the surface's name in the classification of compact surfaces")
         << row("Euler characteristic", number(t["euler_characteristic"]), "&chi; = V &minus; E + F")
         << row("orientable", number(t["orientable"]),
                "decided on the orientation double cover (each triangle twice, once per vertex order): orientable "
                "exactly when the "
                "cover falls apart into two copies; independent of how the triangles were stored")
         << row("vertices / edges / faces",
                number(t["vertices"]) + " / " + number(t["edges"]) + " / " + number(t["faces"]), "")
         << row("components", number(t["components"]), "") << row("boundary loops", number(t["boundary_loops"]), "")
         << row("seam edges as stored", number(t["seam_edges"]),
                "edges whose two triangles traverse them in the same direction")
         << row("non-manifold edges / vertices",
                number(t["nonmanifold_edges"]) + " / " + number(t["nonmanifold_vertices"]),
                "edges with three or more triangles have no double cover, vertices with several fans no tangent plane "
                "('resy repair' or 'resy demo --repair' splits them)")
         << row("self-intersecting pairs", number(t["self_intersecting_pairs"]),
                "pairs of triangles sharing no vertex that intersect, by exact predicates; embedded: " +
                    number(t["embedded"]))
         << row("diagnosis", number(t["diagnosis"]), "") << "</table>\n";
  if(run.succeeded("orientation")) {
    const Json& o = stages["orientation"];
    html << "<h2>Orientation</h2>\n<table>\n"
         << row("seam edges", number(o["seam_edges_before"]) + " stored -> " + number(o["seam_edges_after"]),
                "a <em>section</em> picks one copy of each triangle; the seam is where the picked copies are not "
                "neighbours in the "
                "cover. Orientable surfaces get no seam; a non-orientable one keeps one that no choice removes. "
                "Nothing is cut.")
         << row("reversed triangles", number(o["reversed_faces"]),
                "written to oriented.off with their vertex order reversed")
         << "</table>\n";
  }
  if(run.succeeded("smoothest_field")) {
    const Json& f = stages[used_field_key(run)];
    const bool normalized = used_field_key(run) == "normalized_field";
    const double smallest = smallest_eigenvalue(f);
    std::string per_component;
    if(f.contains("component_eigenvalues") && f["component_eigenvalues"].size() > 1)
      for(const auto& lambda : f["component_eigenvalues"])
        per_component += (per_component.empty() ? "per component: " : ", ") + number(lambda);
    html << "<h2>The " << (normalized ? "normalized" : "smoothest") << " " << N << "-ReSy field</h2>\n";
    if(normalized)
      html << "<p id=\"normalized-field\">The smoothest field (the eigenvector of the smallest eigenvalue) is nearly "
              "zero "
           << "(|u| &lt; " << ReSy::near_zero_threshold << " of its largest value) on "
           << number(f["eigenvector_near_zero_fraction"]) << " of the vertices, more than "
           << ReSy::localized_field_threshold << ": it is localized, and there its "
           << "directions and singularities depend on rounding. The fields, streamlines and pictures below use the "
           << "<em>normalized</em> field instead: " << number(f["normalization_iterations"])
           << " steps of normalizing every "
           << "value to unit length and one inverse-iteration solve (Kn&ouml;ppel et al. 2013), so it has a direction "
           << "everywhere. Its energy " << number(f["energy"]) << " is above the eigenvector's "
           << number(f["eigenvector_energy"]) << "; the eigenvector is kept as field_eigenvector.txt.</p>\n";
    html << "<p>An N-ReSy field assigns to every point N directions that form a "
         << "regular star; it needs no orientation, so it lives on one-sided surfaces. It is stored as one value per "
            "vertex in the "
         << "frame of one lift of the vertex to the double cover, and transported across a seam by a rotation composed "
            "with a "
         << "reflection. A <em>singularity</em> is a triangle around which the directions turn by k/N of a full turn: "
            "its index is "
         << "k/N with the integer k computed exactly. Poincar&eacute;&ndash;Hopf: the indices add up to &chi;, so the "
            "numerators add "
         << "up to N&chi;.</p>\n<table>\n"
         << row("singularities", std::to_string(f["singularities"].size()), "triangles with nonzero index")
         << row("index numerators sum", number(f["index_sum_numerator"]),
                std::string("<span class=\"") +
                    (poincare_hopf ? "ok\">= N&chi;: Poincar&eacute;&ndash;Hopf holds" : "bad\">differs from N&chi;") +
                    "</span>")
         << "<tr id=\"smallest-eigenvalue\"><th>smallest eigenvalue</th><td data-value=\""
         << (std::isfinite(smallest) ? Json(smallest).dump() : std::string("null")) << "\">"
         << escape_html(number(std::isfinite(smallest) ? Json(smallest) : Json(nullptr))) << "</td><td>"
         << "of the connection Laplacian, the energy of the smoothest field: 0 only for a parallel field"
         << (per_component.empty() ? std::string()
                                   : "; " + escape_html(per_component) + " (each component has its own field)")
         << "</td></tr>\n"
         << row("solver", number(f["iterations"]) + " iterations, residual " + number(f["residual"]),
                "inverse iteration on one factorization")
         << row("time", number(f["seconds"]) + " s", "") << "</table>\n";
  }
  html << extra_html_sections(run, settings);
  html << "<h2>Files</h2>\n<ul>\n";
  std::vector<std::string> files;
  std::error_code ec;
  for(const auto& entry : std::filesystem::directory_iterator(settings.out, ec))
    if(entry.is_regular_file() && entry.path().filename().string()[0] != '.' &&
       entry.path().filename() != "index.html" && entry.path().filename() != "report.json")
      files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  for(const auto& file : files)
    html << "<li><a href=\"" << file << "\">" << file << "</a></li>\n";
  html << "<li><a href=\"report.json\">report.json</a>: every number above, stage by stage</li>\n</ul>\n"
       << "<p>Made by <code>resy demo</code> in " << static_cast<int>(seconds + 0.5) << " s.</p>\n</body></html>\n";
  return html.str();
}

std::string summary_line(const Demo_run& run, const Demo_settings& settings, Json& report, double seconds)
{
  const Json& stages = run.stages;
  // a mutable copy: a failed topology stage has none of the keys, and a const operator[] on a missing key
  // is undefined behaviour
  Json t = stages.contains("topology") ? stages["topology"] : Json::object();
  std::ostringstream summary;
  summary << "resy demo: " << number(t["classification"]) << " (chi " << number(t["euler_characteristic"]) << ", "
          << (t["orientable"].is_boolean() ? (t["orientable"].get<bool>() ? "orientable" : "non-orientable")
                                           : "orientability unknown")
          << ")";
  if(run.succeeded("orientation"))
    summary << ", seam " << number(stages["orientation"]["seam_edges_before"]) << " -> "
            << number(stages["orientation"]["seam_edges_after"]) << " edges";
  if(run.succeeded("smoothest_field")) {
    const Json& f = stages[used_field_key(run)];
    const long sum = f.value("index_sum_numerator", 0L), chi = f.value("euler_characteristic", 0L);
    const long turning = f.value("boundary_turning_sum", 0L);
    const bool poincare_hopf = sum == settings.n * chi + turning;
    summary << ", " << settings.n << "-ReSy field"
            << (used_field_key(run) == "normalized_field" ? " (normalized: the smoothest is localized)" : "")
            << " with " << f["singularities"].size() << " singularities (index numerators sum to " << sum
            << (poincare_hopf ? " = N chi" : " != N chi") << (turning != 0 ? " + boundary turning" : "") << ")";
    report["poincare_hopf_holds"] = poincare_hopf;
  }
  summary << extra_summary(run);
  if(!run.failed.empty())
    summary << ", " << run.failed.size() << " stages FAILED (" << run.failed.front() << " first)";
  if(!run.failed_optional.empty())
    summary << ", " << run.failed_optional.size() << " optional stages failed (" << run.failed_optional.front()
            << " first)";
  summary << ", " << run.pictures.size() << " pictures; open " << (settings.out / "index.html").string() << " ("
          << static_cast<int>(seconds + 0.5) << " s)";
  return summary.str();
}

/// the files the demo writes in its folder (an input among them would be overwritten)
std::vector<std::string> demo_files()
{
  std::vector<std::string> files = {"repaired.off",
                                    "oriented.off",
                                    "field_smooth.txt",
                                    "field_eigenvector.txt",
                                    "field_smooth_glyphs.obj",
                                    "field_curvature.txt",
                                    "streamlines.obj",
                                    "separatrices.obj",
                                    "surface.png",
                                    "surface_back.png",
                                    "field.png",
                                    "field_lic.png",
                                    "field_curvature.png",
                                    "hatching.svg",
                                    "hatching.png",
                                    "report.json",
                                    "index.html"};
  files.insert(files.end(), extra_demo_files().begin(), extra_demo_files().end());
  return files;
}

int run_demo(const std::vector<std::string>& args)
{
  po::options_description options("resy demo [MESH] [--out DIR] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "out", po::value<std::string>()->default_value("resy-demo"),
      "output folder (created)")("symmetry,N", po::value<int>()->default_value(4), "symmetry order N of the fields")(
      "size", po::value<std::string>()->default_value("700x700"),
      "picture size WIDTHxHEIGHT")("up", po::value<std::string>()->default_value("auto"),
                                   "the axis drawn upwards: x, y, z, or auto (guessed from the bounding box)")(
      "repair",
      "repair the mesh first ('resy repair': merge equal points, drop degenerate faces, split non-manifold parts)")(
      "json", "print report.json on stdout instead of the summary line");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "demo", code))
    return code;
  Demo_settings settings;
  settings.mesh = vm["mesh"].as<std::string>();
  settings.out = vm["out"].as<std::string>();
  settings.n = vm["symmetry"].as<int>();
  settings.size = vm["size"].as<std::string>();
  settings.up = vm["up"].as<std::string>();
  settings.repair = vm.count("repair") > 0;
  const bool json = vm.count("json") > 0;
  if(settings.n < 1)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N", "must be >= 1");
  if(settings.up != "auto" && settings.up != "x" && settings.up != "y" && settings.up != "z")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--up " + settings.up, "use x, y, z or auto");
  for(const std::string& file : demo_files())
    if(!settings.mesh.empty() && same_file(settings.mesh, (settings.out / file).string()))
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, settings.mesh,
                  "the demo writes " + file + " in " + settings.out.string() +
                      ": it would overwrite its input (choose another --out)");
  std::error_code fs_error;
  std::filesystem::create_directories(settings.out, fs_error);
  if(fs_error)
    return fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, settings.out.string(), fs_error.message());
  const auto start = std::chrono::steady_clock::now();

  Demo_run run;
  std::string field_mesh;
  {
    Progress_silence quiet; // the demo's own stage lines are its progress
    if(settings.up == "auto") {
      // the axis is needed before the pictures: guess it from the input's bounding box
      const auto probe = run_stage("bounding box for --up auto", "info",
                                   settings.mesh.empty() ? std::vector<std::string>{"--json"}
                                                         : std::vector<std::string>{settings.mesh, "--json"});
      settings.up =
          guess_up(probe.json.is_object() ? probe.json.value("bounding_box", Json()) : Json(), settings.up_reason);
    } else
      settings.up_reason = "--up " + settings.up;
    run_pipeline(settings, run, field_mesh);
  }
  state() = Cli_state();
  state().command = "demo";
  state().json = json;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Json report;
  report["mesh"] = settings.mesh.empty() ? builtin_mesh_name : settings.mesh;
  report["symmetry"] = settings.n;
  if(!field_mesh.empty())
    report["field_mesh"] = field_mesh; // the mesh every field file of the folder belongs to
  report["up"] = settings.up;
  report["up_reason"] = settings.up_reason;
  report["repair"] = settings.repair;
  report["stages"] = run.stages;
  report["failed_stages"] = run.failed;
  report["failed_optional_stages"] = run.failed_optional;
  report["skipped_stages"] = run.skipped;
  report["seconds"] = seconds;
  if(run.succeeded("smoothest_field")) {
    const bool normalized = used_field_key(run) == "normalized_field";
    report["field_used"] = {
        {"stage", used_field_key(run)},
        {"method", normalized ? "normalized" : "smooth"},
        {"near_zero_fraction", run.stages["smoothest_field"].value("near_zero_fraction", 0.)},
        {"localized_threshold", ReSy::localized_field_threshold},
        {"reason", normalized ? "the smoothest field is localized: near_zero_fraction above localized_threshold"
                              : "the smoothest field is not localized"}};
  }
  report["summary"] = summary_line(run, settings, report, seconds);
  if(run.succeeded("smoothest_field")) {
    const double smallest = smallest_eigenvalue(run.stages["smoothest_field"]);
    report["smallest_eigenvalue"] = std::isfinite(smallest) ? Json(smallest) : Json(nullptr);
  }

  ReSy::Error_detail detail;
  if(const auto e =
         ReSy::write_file_atomically((settings.out / "report.json").string(), report.dump(2) + "\n", &detail);
     e != ReSy::Error_code::OK)
    return fail(e, (settings.out / "report.json").string(), detail.message);
  if(const auto e = ReSy::write_file_atomically((settings.out / "index.html").string(),
                                                html_page(report, run, settings, seconds), &detail);
     e != ReSy::Error_code::OK)
    return fail(e, (settings.out / "index.html").string(), detail.message);

  if(json)
    print_json(report);
  else
    std::cout << report["summary"].get<std::string>() << std::endl;
  if(run.failed.empty())
    return 0;
  // a stage that refused the input (a non-manifold vertex, an unreadable file) gives its own input
  // error code; anything else (a usage slip of the demo itself, a crash) is internal
  return run.first_failure_code >= 10 ? run.first_failure_code : internal_exit_code;
}

const Registration registration({"demo", "the main job: every stage on one surface, pictures and index.html",
                                 run_demo});

} // namespace
} // namespace resy_cli
