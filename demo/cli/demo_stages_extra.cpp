// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The optional stages of `resy demo` after the field: the seamless map, the quad mesh, texture,
// displacement and stripes, the branched cover and the interactive viewer. Each is a subcommand run
// in-process; a failure is recorded and the next stage still runs.
#include "demo_stages.h"
#include "synthesis_cli_support.h"

#include <sstream>

namespace resy_cli {
namespace demo {
namespace {

/// the picture side of `--size WxH` for the commands that draw square pictures (`--size S`)
std::string square_size(const std::string& size)
{
  const std::string width = size.substr(0, size.find('x'));
  return width.empty() ? std::string("700") : width;
}

bool run_ok(const Stage_result& r) { return r.ran && r.exit_code == 0; }

/// `args` after the mesh (none for the built-in surface)
std::vector<std::string> with_mesh(const std::string& mesh, std::vector<std::string> args)
{
  if(!mesh.empty())
    args.insert(args.begin(), mesh);
  return args;
}

/// the value of `j[a][b]` (null when either is missing)
Json at(const Json& j, const std::string& a, const std::string& b = std::string())
{
  if(!j.is_object() || !j.contains(a))
    return Json();
  if(b.empty())
    return j[a];
  return j[a].is_object() && j[a].contains(b) ? j[a][b] : Json();
}

/// a row whose value cell carries the exact JSON value in `data-value` (for scripts and tests)
std::string value_row(const std::string& id, const std::string& name, const Json& value, const std::string& meaning)
{
  return "<tr id=\"" + id + "\"><th>" + name + "</th><td data-value=\"" + escape_html(value.dump()) + "\">" +
         escape_html(number(value)) + "</td><td>" + meaning + "</td></tr>\n";
}

/// `resy param`, `resy remesh` and the synthesis stages, all on the coarse map `param.obj`
void run_map_stages(const Demo_settings& settings, Demo_run& run, const std::string& field_mesh, bool closed)
{
  const auto in_out = [&](const std::string& file) { return (settings.out / file).string(); };
  const std::string side = square_size(settings.size);
  std::vector<Synthesis_demo_stage> stages = synthesis_demo_stages(field_mesh, settings.out.string(), settings.size);
  auto run_synthesis = [&](const Synthesis_demo_stage& stage) {
    const Stage_result r = run_stage(stage.title, stage.command, stage.args);
    run.record_optional(stage.key, r);
    if(run_ok(r) && !stage.picture.empty())
      run.pictures.emplace_back(stage.picture, stage.caption);
    return run_ok(r);
  };
  bool have_map = false;
  for(auto& stage : stages) {
    const bool needs_map = stage.command != "stripes" && stage.command != "param";
    if(stage.command == "param") {
      if(!closed) {
        run.skip(stage.key, "the surface has a boundary: resy param maps closed surfaces");
        continue;
      }
      // the demo's own field (the one in the pictures) when it is a 4-field; then the grid picture
      if(settings.n == 4)
        stage.args.insert(stage.args.end(), {"--field", in_out("field_smooth.txt")});
      stage.args.insert(stage.args.end(), {"--picture", in_out("param.png"), "--size", side});
      stage.picture = "param.png";
      stage.caption =
          "The seamless integer-grid map: its grid lines u, v &isin; Z drawn on the surface run on across the seam "
          "(green), where the map's transitions reflect; the dots are its cones (red positive, blue negative).";
      have_map = run_synthesis(stage);
      if(!have_map)
        continue;
      // the quad mesh along the map, with its own picture (polygon edges, irregular vertices)
      const Stage_result quads = run_stage("quad remesh along the map", "remesh",
                                           {"--json", "--param", in_out("param.obj"), "-o", in_out("quads.obj"),
                                            "--picture", in_out("quads.png"), "--size", side});
      run.record_optional("remesh", quads);
      if(run_ok(quads))
        run.pictures.emplace_back("quads.png",
                                  "The quad mesh extracted from the map: one quad per grid cell, the seam (green) "
                                  "as stored, irregular vertices at the cones (red: valence 3, blue: valence 5).");
    } else if(needs_map && !have_map)
      run.skip(stage.key,
               closed ? "no seamless map (the param_map stage failed)" : "no seamless map on a surface with boundary");
    else
      run_synthesis(stage);
  }
  if(!have_map)
    run.skip("remesh",
             closed ? "no seamless map (the param_map stage failed)" : "no seamless map on a surface with boundary");
}

} // namespace

const std::vector<std::string>& extra_demo_files()
{
  static const std::vector<std::string> files = {"param.obj",
                                                 "param.png",
                                                 "quads.obj",
                                                 "quads.png",
                                                 "synthesis_texture.png",
                                                 "textured.obj",
                                                 "textured.mtl",
                                                 "textured_texture.png",
                                                 "displaced.obj",
                                                 "synthesis_displaced.png",
                                                 "stripes.obj",
                                                 "stripes_phases.obj",
                                                 "stripes_phases.mtl",
                                                 "stripes_phases_texture.png",
                                                 "synthesis_stripes.png",
                                                 "cover.obj",
                                                 "cover.mtl",
                                                 "cover.png",
                                                 "view/mesh.ply"};
  return files;
}

void run_extra_stages(const Demo_settings& settings, Demo_run& run, const std::string& field_mesh)
{
  if(!run.succeeded("smoothest_field"))
    return;
  const auto in_out = [&](const std::string& file) { return (settings.out / file).string(); };
  const std::string N = std::to_string(settings.n), field = in_out("field_smooth.txt");
  const Json topology = run.stages["topology"]; // a copy: recording stages moves the elements
  const bool closed = topology.value("boundary_loops", 1L) == 0;
  // 6. The seamless map, the quads, texture, displacement and stripes.
  run_map_stages(settings, run, field_mesh, closed);
  // 7. The branched N-fold cover of the field, its layers apart and joined by tubes at docking stations.
  const Stage_result cover =
      run_stage("branched " + N + "-fold cover", "cover",
                with_mesh(field_mesh, {"--json", "--field", field, "-N", N, "--layout", "docking",
                                       "--no-self-intersections", "-o", in_out("cover.obj"), "--picture",
                                       in_out("cover.png"), "--size", square_size(settings.size)}));
  run.record_optional("cover", cover);
  if(run_ok(cover))
    run.pictures.emplace_back("cover.png",
                              "The branched " + N + "-fold cover of the field: one colour per sheet (the " + N +
                                  " directions lifted apart), joined by grey tubes and docking stations where the "
                                  "directions are exchanged around the singularities.");
  // 8. The interactive page, with the quads and the cover as extra layers.
  std::vector<std::string> view =
      with_mesh(field_mesh, {"--json", "-o", in_out("view"), "--field", field, "-N", N, "--title",
                             "ReSy demo: " + topology.value("classification", std::string("surface"))});
  if(run_ok(cover))
    view.insert(view.end(), {"--cover", in_out("cover.obj")});
  if(run.succeeded("remesh"))
    view.insert(view.end(), {"--remesh", in_out("quads.obj")});
  run.record_optional("viewer", run_stage("interactive viewer (view/)", "view", view));
}

std::string extra_html_sections(const Demo_run& run, const Demo_settings& settings)
{
  const Json& stages = run.stages;
  const Json chi = at(stages, "topology", "euler_characteristic");
  std::ostringstream html;
  if(run.succeeded("viewer"))
    html << "<h2>Interactive viewer</h2>\n<p><a id=\"viewer-link\" href=\"view/index.html\">open the interactive "
            "viewer</a>: the "
         << "surface two-sided, its seam, the field's streamlines and singularities"
         << (run.succeeded("remesh") ? ", the quad mesh" : "") << (run.succeeded("cover") ? ", the branched cover" : "")
         << " (three.js, opens from the file system; doc/viewer.md).</p>\n";
  if(run.succeeded("param_map")) {
    const Json& p = stages["param_map"];
    html << "<h2>Seamless integer-grid map</h2>\n<table>\n"
         << value_row("param-seamless", "seamless", p["seamless"],
                      "every transition across a cut edge is a grid symmetry, checked in integers")
         << value_row("param-cells", "grid cells", p["grid_cells"], "the uv area in cells")
         << row("cones", std::to_string(at(p, "cones").size()),
                "vertices where the map turns by a multiple of a quarter")
         << value_row("param-reflections", "reflection transitions", p["reflection_transitions"],
                      "cut edges whose transition reflects: the map crosses the seam")
         << value_row("param-flips", "flipped triangles", p["flipped_triangles"], "a quad mesh needs 0")
         << "</table>\n";
  }
  if(run.succeeded("remesh")) {
    const Json& r = stages["remesh"];
    const Json out = at(r, "output");
    const Json v = at(out, "vertices"), quads = at(r, "faces_by_degree", "4");
    html << "<h2>Quad mesh</h2>\n<table>\n"
         << value_row("quads-count", "quads", quads, "written to quads.obj as polygons, one per grid cell")
         << value_row("quads-vertices", "vertices", v, "")
         << value_row(
                "quads-chi", "&chi; of the quad mesh", at(out, "euler_characteristic"),
                "V &minus; E + F; on a closed quad mesh E = 2F, so &chi; = V &minus; F; the surface has &chi; = " +
                    number(chi))
         << value_row("quads-orientable", "orientable", at(out, "orientable"), "")
         << value_row("quads-classification", "classification", at(out, "classification"), "")
         << value_row("quads-topology-preserved", "topology preserved", r["topology_preserved"], "")
         << row("irregular vertices", at(r, "irregular_vertices").dump(), "interior vertices by valence (4 excluded)")
         << value_row("quads-hausdorff", "Hausdorff distance", r["hausdorff_distance"],
                      "quad mesh &rarr; surface, on samples")
         << "</table>\n";
  }
  if(run.succeeded("texture") || run.succeeded("displace") || run.succeeded("stripes")) {
    html << "<h2>Synthesis</h2>\n<table>\n";
    if(run.succeeded("texture"))
      html << value_row("texture-jump", "largest colour jump across a cut edge", stages["texture"]["max_color_jump"],
                        "0 up to rounding");
    if(run.succeeded("displace"))
      html << value_row("displace-faces", "displaced triangles", stages["displace"]["faces"],
                        "written to displaced.obj")
           << value_row("displace-topology", "same topology", stages["displace"]["same_topology"], "")
           << value_row("displace-gap", "largest corner gap", stages["displace"]["max_corner_gap"],
                        "corners of a vertex agree to 1e-12");
    if(run.succeeded("stripes"))
      html << value_row("stripes-branch", "stripe branch triangles", stages["stripes"]["branch_faces"],
                        "where the stripes fork");
    html << "</table>\n";
  }
  if(run.succeeded("cover")) {
    const Json& c = stages["cover"];
    const Json rh = at(c, "riemann_hurwitz");
    html << "<h2>Branched cover</h2>\n<p>Each point of the surface has " << settings.n
         << " preimages, one per direction of the field, except at the singularities, where sheets meet. "
            "Riemann&ndash;Hurwitz: "
         << "&chi;(cover) = N&chi;(S) &minus; &Sigma;(N &minus; #preimages).</p>\n<table>\n"
         << value_row("cover-sheets", "sheets N", c["n"], "")
         << value_row("cover-branch-points", "branch points", at(rh, "branch_points"),
                      "vertices with fewer than N preimages")
         << value_row("cover-branching", "&Sigma;(N &minus; #preimages)", at(rh, "branching"), "")
         << value_row("cover-chi", "&chi; of the cover", at(c, "cover", "euler_characteristic"),
                      "measured V &minus; E + F; predicted N&chi;(S) &minus; branching = " +
                          number(at(rh, "predicted")))
         << value_row("cover-rh-holds", "Riemann&ndash;Hurwitz holds", at(rh, "holds"), "")
         << value_row("cover-components", "components", at(c, "cover", "components"), "")
         << value_row("cover-orientable", "orientable", at(c, "cover", "orientable"), "")
         << value_row("cover-tubes", "tubes / docking stations",
                      Json(number(c["tubes"]) + " / " + number(c["docking_stations"])), "of the layout in cover.obj")
         << "</table>\n";
  }
  if(!run.skipped.empty()) {
    html << "<h2>Stages not run</h2>\n<ul id=\"skipped-stages\">\n";
    for(const auto& [key, reason] : run.skipped.items())
      html << "<li><b>" << escape_html(key) << "</b>: " << escape_html(reason.get<std::string>()) << "</li>\n";
    html << "</ul>\n";
  }
  return html.str();
}

std::string extra_summary(const Demo_run& run)
{
  std::ostringstream summary;
  if(run.succeeded("remesh"))
    summary << ", " << number(at(run.stages["remesh"], "faces_by_degree", "4")) << " quads (chi "
            << number(at(run.stages["remesh"], "output", "euler_characteristic")) << ")";
  if(run.succeeded("cover")) {
    const Json& c = run.stages["cover"];
    summary << ", " << number(c["n"]) << "-fold cover (chi " << number(at(c, "cover", "euler_characteristic")) << ", "
            << number(at(c, "riemann_hurwitz", "branch_points")) << " branch points)";
  }
  if(run.succeeded("viewer"))
    summary << ", viewer in view/";
  return summary.str();
}

} // namespace demo
} // namespace resy_cli
