// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy smooth [MESH] --frames K --tau T -o PREFIX [--json]: a smoothing animation, PREFIX_0000.obj ...,
// one picture per frame and PREFIX.html that plays them, with per-frame self-intersection counts.
#include "cli_support.h"
#include "design_cli_support.h"
#include "render_cli_support.h"

#include <ReSy/design/smoothing.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Section.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

std::string frame_name(const std::string& prefix, int k, const char* extension)
{
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", k);
  return prefix + number + extension;
}

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

bool parse_allowed(const std::string& text, const ReSy::Surface& surface, std::vector<std::uint8_t>& allowed, int& code)
{
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if((kind == "seam" || kind == "double-curve") && colon != std::string::npos) {
    const int rings = std::atoi(text.c_str() + colon + 1);
    if(rings < 0 || rings > 1000) {
      code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--allowed", "rings in [0, 1000]");
      return false;
    }
    allowed = kind == "seam" ? ReSy::faces_near_seam(surface, ReSy::Section(surface.number_of_faces()), rings)
                             : ReSy::faces_near_double_curve(surface, rings);
    return true;
  }
  std::vector<std::uint32_t> ids;
  if(!design_cli::read_id_file(text, ids, code))
    return false;
  allowed.assign(surface.number_of_faces(), 0);
  for(auto f : ids) {
    if(f >= allowed.size()) {
      code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, text, "face " + std::to_string(f) + " is out of range");
      return false;
    }
    allowed[f] = 1;
  }
  return true;
}

std::string html_page(const std::string& title, const std::vector<std::string>& pictures,
                      const ReSy::Smoothing_report& report)
{
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << title << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1em}img{max-width:100%;border:1px solid #ccc}td,th{padding:0 "
       ".6em;text-align:right}"
       "tr.on{background:#fe8}</style></head><body>\n<h1>"
    << title << "</h1>\n"
    << "<p><button id=\"play\">play</button> <input id=\"slider\" type=\"range\" min=\"0\" max=\""
    << pictures.size() - 1 << "\" value=\"0\"> frame <span id=\"number\">0</span></p>\n<p><img id=\"frame\" src=\""
    << pictures.front() << "\" alt=\"frame\"></p>\n"
    << "<table><tr><th>frame</th><th>intersecting pairs</th><th>outside the allowed "
       "set</th><th>halvings</th><th>rejected</th>"
       "<th>double curve to seam (max)</th></tr>\n";
  for(std::size_t k = 0; k < report.frames.size(); ++k) {
    const auto& f = report.frames[k];
    h << "<tr id=\"row" << k << "\"><td>" << k << "</td><td>" << f.self_intersecting_pairs << "</td><td>"
      << (f.pairs_outside_allowed >= 0 ? std::to_string(f.pairs_outside_allowed) : "-") << "</td><td>" << f.halvings
      << "</td><td>" << (f.rejected ? "yes" : "") << "</td><td>"
      << (f.seam_distance.curve_segments ? std::to_string(f.seam_distance.curve_to_seam_max) : "-") << "</td></tr>\n";
  }
  h << "</table>\n<script>\nconst pictures = [";
  for(std::size_t k = 0; k < pictures.size(); ++k)
    h << (k ? "," : "") << "\"" << pictures[k] << "\"";
  h << "];\nconst slider = document.getElementById('slider'), img = document.getElementById('frame');\n"
       "let timer = null;\nfunction show(k){ slider.value = k; img.src = pictures[k]; "
       "document.getElementById('number').textContent = k;\n"
       "  document.querySelectorAll('tr.on').forEach(r => r.classList.remove('on'));\n"
       "  const row = document.getElementById('row' + k); if(row) row.classList.add('on'); }\n"
       "slider.oninput = () => show(+slider.value);\n"
       "document.getElementById('play').onclick = () => { if(timer){ clearInterval(timer); timer = null; return; }\n"
       "  timer = setInterval(() => show((+slider.value + 1) % pictures.length), 250); "
       "};\nshow(0);\n</script>\n</body></html>\n";
  return h.str();
}

// Writes every frame's mesh (and picture, when `width` > 0) and lists them as JSON.
bool write_frames(const ReSy::Surface& input, const std::vector<std::vector<ReSy::Point_3d>>& frames,
                  const ReSy::Smoothing_report& report, const std::string& prefix, int width, int height, bool measured,
                  Json& list, std::vector<std::string>& picture_names, int& code)
{
  for(std::size_t k = 0; k < frames.size(); ++k) {
    ReSy::Triangle_soup soup{frames[k], input.triangles()};
    const std::string mesh_file = frame_name(prefix, static_cast<int>(k), ".obj");
    if(!design_cli::write_mesh(mesh_file, soup, code))
      return false;
    std::string picture_file;
    if(width > 0) {
      picture_file = frame_name(prefix, static_cast<int>(k), ".png");
      std::shared_ptr<const ReSy::Surface> moved;
      if(!make_cli_surface(std::move(soup), mesh_file, moved, code))
        return false;
      ReSy::Render_options render;
      render.width = width;
      render.height = height;
      render.draw_seams = true;
      render.draw_boundary = true;
      ReSy::Image image;
      const ReSy::Section shown(moved->number_of_faces());
      if(const auto e = ReSy::render_surface(*moved, shown, render, image); e != ReSy::Error_code::OK) {
        code = fail(e, picture_file, "cannot render the frame");
        return false;
      }
      if(const auto e = design_cli::write_png_atomically(picture_file, image); e != ReSy::Error_code::OK) {
        code = fail(e, picture_file);
        return false;
      }
      picture_names.push_back(base_name(picture_file));
    }
    const auto& f = report.frames[k];
    Json frame{{"frame", k},
               {"mesh", mesh_file},
               {"picture", picture_file.empty() ? Json(nullptr) : Json(picture_file)},
               {"self_intersecting_pairs", f.self_intersecting_pairs},
               {"pairs_outside_allowed", f.pairs_outside_allowed >= 0 ? Json(f.pairs_outside_allowed) : Json(nullptr)},
               {"halvings", f.halvings},
               {"rejected", f.rejected},
               {"area", f.area}};
    if(measured)
      frame["double_curve_to_seam"] = {{"curve_segments", f.seam_distance.curve_segments},
                                       {"seam_edges", f.seam_distance.seam_edges},
                                       {"curve_to_seam_max", f.seam_distance.curve_to_seam_max},
                                       {"curve_to_seam_mean", f.seam_distance.curve_to_seam_mean},
                                       {"seam_to_curve_max", f.seam_distance.seam_to_curve_max},
                                       {"seam_to_curve_mean", f.seam_distance.seam_to_curve_mean},
                                       {"hausdorff", f.seam_distance.hausdorff},
                                       {"bounding_diagonal", f.seam_distance.bounding_diagonal}};
    list.push_back(frame);
  }
  return true;
}

int run_smooth(const std::vector<std::string>& args)
{
  po::options_description options("resy smooth [MESH] --frames K --tau T -o PREFIX [options]");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "frames", po::value<int>()->default_value(10),
      "frames after the first")("tau", po::value<double>()->default_value(1e-3),
                                "time step")("steps", po::value<int>()->default_value(1), "steps per frame")(
      "weights", po::value<std::string>()->default_value("cotan"),
      "cotan or uniform")("seam-term", po::value<std::string>()->default_value("none"),
                          "none, reflect or pressure (experimental, uses the stored orders)")(
      "seam-weight", po::value<double>()->default_value(1.),
      "factor of the seam term")("control", "self-intersection control (needs --allowed)")(
      "allowed", po::value<std::string>(), "seam:R, double-curve:R (rings around them) or a file of face ids")(
      "keep-area", po::value<bool>()->default_value(true), "scale back to the initial area after each step")(
      "measure", "the distance between the double curve and the seam in every frame")(
      "size", po::value<std::string>()->default_value("360x360"), "picture size WxH")("no-pictures",
                                                                                      "write the meshes only")(
      "output,o", po::value<std::string>(),
      "PREFIX (a folder: FOLDER/frame, the viewer's names)")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "smooth", code))
    return code;
  if(!vm.count("output")) {
    std::cerr << "resy smooth: --output PREFIX is required\n" << options;
    return usage_exit_code;
  }
  const std::string path = vm["mesh"].as<std::string>();
  std::string prefix = vm["output"].as<std::string>();
  std::error_code ec;
  if(std::filesystem::is_directory(prefix, ec) || (!prefix.empty() && prefix.back() == '/'))
    prefix = (std::filesystem::path(prefix) / "frame").string();
  ReSy::Smoothing_options smoothing;
  smoothing.frames = vm["frames"].as<int>();
  smoothing.tau = vm["tau"].as<double>();
  smoothing.steps_per_frame = vm["steps"].as<int>();
  const std::string weights = vm["weights"].as<std::string>(), term = vm["seam-term"].as<std::string>();
  if((weights != "cotan" && weights != "uniform") || (term != "none" && term != "reflect" && term != "pressure"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--weights/--seam-term",
                "weights cotan|uniform, seam term none|reflect|pressure");
  smoothing.weights = weights == "cotan" ? ReSy::Smoothing_weights::COTANGENT : ReSy::Smoothing_weights::UNIFORM;
  smoothing.seam_term = term == "none"      ? ReSy::Seam_term::NONE
                        : term == "reflect" ? ReSy::Seam_term::REFLECT
                                            : ReSy::Seam_term::PRESSURE;
  smoothing.seam_weight = vm["seam-weight"].as<double>();
  smoothing.control = vm.count("control") > 0;
  smoothing.preserve_area = vm["keep-area"].as<bool>();
  smoothing.measure_seam_distance = vm.count("measure") > 0;
  if(smoothing.control && !vm.count("allowed"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--control",
                "needs --allowed seam:R, double-curve:R or a face file");
  double width = 0., height = 0.;
  if(!parse_pair(vm["size"].as<std::string>(), 'x', width, height) || width < 16 || height < 16 || width > 4096 ||
     height > 4096)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--size", "expected WxH in [16, 4096]");
  const bool pictures = vm.count("no-pictures") == 0;
  std::vector<std::string> inputs{path};
  if(vm.count("allowed"))
    inputs.push_back(vm["allowed"].as<std::string>());
  for(int k = 0; k <= std::max(0, smoothing.frames); ++k)
    for(const char* ext : {".obj", ".png"})
      if(ReSy::check_output_path(frame_name(prefix, k, ext), inputs) != ReSy::Error_code::OK)
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, frame_name(prefix, k, ext),
                    "the output would overwrite an input");

  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;
  if(vm.count("allowed") && !parse_allowed(vm["allowed"].as<std::string>(), *surface, smoothing.allowed, code))
    return code;
  const ReSy::Section stored(surface->number_of_faces());
  std::vector<std::vector<ReSy::Point_3d>> frames;
  ReSy::Smoothing_report report;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::smooth_surface(*surface, stored, smoothing, frames, report, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, path.empty() ? builtin_mesh_name : path, detail.message);

  Json list = Json::array();
  std::vector<std::string> picture_names;
  if(!write_frames(*surface, frames, report, prefix, pictures ? static_cast<int>(width) : 0, static_cast<int>(height),
                   smoothing.measure_seam_distance, list, picture_names, code))
    return code;
  std::string page;
  if(pictures) {
    page = prefix + ".html";
    const std::string title = "resy smooth: " + (path.empty() ? std::string(builtin_mesh_name) : base_name(path));
    if(const auto e = ReSy::write_text_atomically(page, html_page(title, picture_names, report), &detail);
       e != ReSy::Error_code::OK)
      return fail(e, page, detail.message);
  }
  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["prefix"] = prefix;
    j["html"] = page.empty() ? Json(nullptr) : Json(page);
    j["tau"] = smoothing.tau;
    j["weights"] = weights;
    j["seam_term"] = term;
    j["control"] = smoothing.control;
    j["allowed_faces"] = std::count(smoothing.allowed.begin(), smoothing.allowed.end(), 1);
    j["frames"] = list;
    const Json info = to_json(ReSy::compute_topology_report(*surface));
    merge_into(j, info); // every frame has these: the triangles never change
    j["seconds"] = report.seconds;
    print_json(j);
  } else
    std::cout << "wrote " << frames.size() << " frames " << frame_name(prefix, 0, ".obj") << " ..."
              << (page.empty() ? "" : ", " + page) << "\n";
  return 0;
}

const Registration registration(
    {"smooth", "a Laplacian smoothing animation with per-frame self-intersection counts (and an HTML page)",
     run_smooth});

} // namespace
} // namespace resy_cli
