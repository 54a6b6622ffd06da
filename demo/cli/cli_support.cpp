// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "cli_support.h"

#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/shapes/generate_shape.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace resy_cli {

std::vector<Command>& registry()
{
  static std::vector<Command> commands;
  return commands;
}

Cli_state& state()
{
  static Cli_state s;
  return s;
}

namespace {

bool is_stream(const std::string& path) { return path == standard_stream; }

// the format named by --format: what '-' holds (readers still tell PLY and STL flavours apart)
bool parse_stream_format(const std::string& name, ReSy::Mesh_format& format)
{
  if(name == "off")
    format = ReSy::Mesh_format::OFF;
  else if(name == "obj")
    format = ReSy::Mesh_format::OBJ;
  else if(name == "ply" || name == "ply-ascii")
    format = ReSy::Mesh_format::PLY_ASCII;
  else if(name == "ply-binary" || name == "ply-binary-le")
    format = ReSy::Mesh_format::PLY_BINARY_LITTLE_ENDIAN;
  else if(name == "stl" || name == "stl-ascii" || name == "stl-binary")
    format = ReSy::Mesh_format::STL_ASCII;
  else
    return false;
  return true;
}

std::string read_standard_input()
{
  std::string data;
  char buffer[1 << 16];
  std::size_t n = 0;
  while((n = std::fread(buffer, 1, sizeof buffer, stdin)) > 0)
    data.append(buffer, n);
  return data;
}

void warn_about_ignored(const std::string& name, const ReSy::Read_report& report)
{
  if(report.ignored_trailing_records == 0 && report.ignored_trailing_bytes == 0)
    return;
  std::cerr << "resy: " << name << ": warning: ignored what follows the declared data (";
  if(report.ignored_trailing_records > 0)
    std::cerr << report.ignored_trailing_records << " records";
  if(report.ignored_trailing_records > 0 && report.ignored_trailing_bytes > 0)
    std::cerr << ", ";
  if(report.ignored_trailing_bytes > 0)
    std::cerr << report.ignored_trailing_bytes << " bytes";
  std::cerr << "): the header's counts may be wrong\n";
}

} // namespace

ReSy::Error_code load_mesh(const std::string& path, ReSy::Triangle_soup& soup, ReSy::Read_report& report,
                           const ReSy::Read_options& options)
{
  if(path.empty()) {
    ReSy::Shape_info info;
    ReSy::Shape_options shape_options;
    shape_options.resolution = 48;
    const ReSy::Error_code code = ReSy::generate_shape("klein-figure8", soup, info, shape_options);
    if(code != ReSy::Error_code::OK)
      fail(code, builtin_mesh_name, "cannot build the default surface");
    return code;
  }
  progress("reading " + path);
  ReSy::Error_code code = ReSy::Error_code::OK;
  if(is_stream(path)) {
    ReSy::Mesh_format format = ReSy::Mesh_format::UNKNOWN;
    if(!parse_stream_format(state().stream_format, format)) {
      report = ReSy::Read_report();
      fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, "<stdin>",
           "a mesh read from standard input needs --format off|obj|ply|stl");
      return ReSy::Error_code::ERROR_UNKNOWN_FORMAT;
    }
    const std::string data = read_standard_input();
    code = ReSy::read_triangle_soup_from_buffer(data.data(), data.size(), format, soup, report, options);
  } else
    code = ReSy::read_triangle_soup(path, soup, report, options);
  const std::string name = is_stream(path) ? "<stdin>" : path;
  if(code != ReSy::Error_code::OK) {
    std::string message = report.error.message.empty() ? ReSy::get_error_message(code) : report.error.message;
    if(report.error.line > 0)
      message = "line " + std::to_string(report.error.line) + ": " + message;
    fail(code, name, message);
    return code;
  }
  warn_about_ignored(name, report);
  return code;
}

bool make_cli_surface(ReSy::Triangle_soup soup, const std::string& name, std::shared_ptr<const ReSy::Surface>& surface,
                      int& exit_code, const ReSy::Surface_requirements& requirements)
{
  progress("building the surface of " + name);
  ReSy::Error_detail detail;
  if(const auto error = ReSy::make_surface(std::move(soup), surface, requirements, &detail);
     error != ReSy::Error_code::OK)
  {
    exit_code = fail(error, name, detail.message);
    return false;
  }
  return true;
}

bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements, ReSy::Read_report* read)
{
  return load_surface(path, surface, exit_code, requirements, Load_options(), read, nullptr);
}

bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements, const Load_options& load, ReSy::Read_report* read,
                  ReSy::Repair_report* repaired)
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report local;
  ReSy::Read_report& report = read ? *read : local;
  if(const auto error = load_mesh(path, soup, report, load.read); error != ReSy::Error_code::OK) {
    exit_code = ReSy::exit_code(error);
    return false;
  }
  const std::string name = path.empty() ? builtin_mesh_name : is_stream(path) ? "<stdin>" : path;
  if(load.repair) {
    progress("repairing " + name);
    ReSy::Repair_report local_repair;
    ReSy::Repair_report& r = repaired ? *repaired : local_repair;
    if(const auto error = ReSy::repair_triangle_soup(soup, r, load.repair_options); error != ReSy::Error_code::OK) {
      exit_code = fail(error, name,
                       error == ReSy::Error_code::ERROR_EMPTY_MESH ? "no triangle survives the repair"
                                                                   : ReSy::get_error_message(error));
      return false;
    }
    if(!r.is_unchanged() || report.dropped_degenerate_polygons > 0) {
      std::cerr << "resy " << state().command << ": repaired " << name << ":";
      const Json changes = changes_to_json(r, report.dropped_degenerate_polygons); // items() of a temporary dangle
      for(const auto& [key, value] : changes.items())
        if(value.get<std::size_t>() > 0)
          std::cerr << " " << key << " " << value.get<std::size_t>() << ",";
      std::cerr << " topology " << (r.topology_changed ? "CHANGED: " + r.topology_change : "unchanged") << "\n";
    }
  }
  return make_cli_surface(std::move(soup), name, surface, exit_code, requirements);
}

bool check_stream_output(const std::string& output, int& exit_code)
{
  if(!is_stream(output))
    return true;
  ReSy::Mesh_format format = ReSy::Mesh_format::UNKNOWN;
  std::string problem;
  if(state().json)
    problem = "-o - writes the mesh to standard output, where --json prints its object: choose one";
  else if(!parse_stream_format(state().stream_format, format) || format == ReSy::Mesh_format::STL_ASCII)
    problem = "-o - needs --format off|obj|ply|ply-binary (the format of what goes to standard output)";
  if(problem.empty())
    return true;
  exit_code = usage_fail(problem);
  return false;
}

bool write_mesh(const std::string& path, const ReSy::Triangle_soup& soup, int& exit_code)
{
  progress("writing " + path);
  ReSy::Error_code error = ReSy::Error_code::OK;
  if(is_stream(path)) {
    ReSy::Mesh_format format = ReSy::Mesh_format::UNKNOWN;
    parse_stream_format(state().stream_format, format);
    error = ReSy::write_triangle_soup(std::cout, format, soup);
    std::cout.flush();
  } else
    error = ReSy::write_triangle_soup(path, soup);
  if(error != ReSy::Error_code::OK) {
    exit_code = fail(error, is_stream(path) ? "<stdout>" : path);
    return false;
  }
  return true;
}

std::ostream& human_out(const std::string& output) { return is_stream(output) ? std::cerr : std::cout; }

int fail(ReSy::Error_code code, const std::string& what, const std::string& message)
{
  const std::string text = message.empty() ? ReSy::get_error_message(code) : message;
  std::cerr << "resy: " << what << ": " << text << " [" << ReSy::get_error_name(code) << "]\n";
  if(state().json) {
    Json j;
    j["error"] = ReSy::get_error_name(code);
    j["code"] = ReSy::exit_code(code);
    j["message"] = what + ": " + text;
    print_json(j);
  }
  return ReSy::exit_code(code);
}

bool same_file(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  if(a == b)
    return true;
  if(is_stream(a) || is_stream(b) || a.empty() || b.empty())
    return false;
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool equivalent = fs::equivalent(a, b, ec);
    if(!ec)
      return equivalent;
  }
  const fs::path x = fs::weakly_canonical(fs::absolute(a, ec), ec), y = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ec && x == y;
}

bool check_outputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs, int& exit_code)
{
  for(std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string& out = outputs[i];
    for(const std::string& in : inputs)
      if(!in.empty() && !(is_stream(in) && is_stream(out)) && same_file(out, in)) {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, out,
                         "the output would overwrite the input " + in + " (choose another output file)");
        return false;
      }
    for(std::size_t k = 0; k < i; ++k)
      if(same_file(out, outputs[k])) {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, out, "the same file is named for two outputs");
        return false;
      }
  }
  return true;
}

int usage_fail(const std::string& message)
{
  std::cerr << "resy " << state().command << ": " << message << "\n";
  if(state().json) {
    Json j;
    j["error"] = "USAGE_ERROR";
    j["code"] = usage_exit_code;
    j["message"] = message;
    print_json(j);
  }
  return usage_exit_code;
}

namespace {

int usage_error(const std::string& message, const po::options_description& options)
{
  const int code = usage_fail(message);
  std::cerr << options;
  return code;
}

bool is_unsigned(const po::value_semantic* semantic)
{
  return dynamic_cast<const po::typed_value<unsigned int>*>(semantic) != nullptr ||
         dynamic_cast<const po::typed_value<unsigned long>*>(semantic) != nullptr ||
         dynamic_cast<const po::typed_value<unsigned long long>*>(semantic) != nullptr ||
         dynamic_cast<const po::typed_value<std::vector<unsigned int>>*>(semantic) != nullptr ||
         dynamic_cast<const po::typed_value<std::vector<unsigned long>>*>(semantic) != nullptr;
}

// the file names an option holds (a string, or a list of strings)
void collect_paths(const po::variables_map& vm, const char* name, std::vector<std::string>& paths)
{
  if(!vm.count(name))
    return;
  const auto& value = vm[name].value();
  if(const auto* one = boost::any_cast<std::string>(&value))
    paths.push_back(*one);
  else if(const auto* many = boost::any_cast<std::vector<std::string>>(&value))
    paths.insert(paths.end(), many->begin(), many->end());
}

} // namespace

bool parse(const std::vector<std::string>& args, const po::options_description& options,
           const po::positional_options_description& positional, po::variables_map& vm, const std::string& command,
           int& exit_code)
{
  Cli_state& s = state();
  s = Cli_state();
  s.command = command;
  s.json = std::find(args.begin(), args.end(), "--json") != args.end();
  po::parsed_options parsed(&options);
  try {
    parsed = po::command_line_parser(args).options(options).positional(positional).run();
    po::store(parsed, vm);
    // --help before the checks of required options: `resy generate --help` must not need a shape
    if(vm.count("help")) {
      std::cout << "usage: resy " << command << " [options]\n" << options;
      exit_code = 0;
      return false;
    }
    po::notify(vm);
  } catch(const po::error& e) {
    exit_code = usage_error(e.what(), options);
    return false;
  }
  // "--lines=-5" would wrap around to a huge count
  for(const auto& option : parsed.options) {
    const po::option_description* d = option.unregistered ? nullptr : options.find_nothrow(option.string_key, false);
    if(d == nullptr || !is_unsigned(d->semantic().get()))
      continue;
    for(const std::string& token : option.value)
      if(!token.empty() && token[0] == '-') {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--" + option.string_key,
                         "must be a non-negative integer, not '" + token + "'");
        return false;
      }
  }
  if(vm.count("format")) {
    s.stream_format = vm["format"].as<std::string>();
    ReSy::Mesh_format format = ReSy::Mesh_format::UNKNOWN;
    if(!parse_stream_format(s.stream_format, format)) {
      exit_code = fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, "--format " + s.stream_format,
                       "use off, obj, ply, ply-binary or stl");
      return false;
    }
  }
  // no output may overwrite an input or another output (house rule, checked once for every command)
  std::vector<std::string> inputs, outputs;
  for(const char* name : {"mesh", "constraints"})
    collect_paths(vm, name, inputs);
  if(vm.count("field") && vm["field"].as<std::string>() != "smooth")
    collect_paths(vm, "field", inputs);
  // `resy export` writes its edge groups into one file when their paths agree: they count once
  for(const char* name : {"seams", "boundary", "nonmanifold"})
    collect_paths(vm, name, outputs);
  std::sort(outputs.begin(), outputs.end());
  outputs.erase(std::unique(outputs.begin(), outputs.end()), outputs.end());
  for(const char* name : {"output", "glyphs", "separatrices", "preview", "colored", "picture", "repaired-mesh"})
    collect_paths(vm, name, outputs);
  outputs.erase(std::remove(outputs.begin(), outputs.end(), std::string()), outputs.end());
  return check_outputs(inputs, outputs, exit_code);
}

namespace {

Json tristate(ReSy::Tristate t)
{
  if(t == ReSy::Tristate::UNKNOWN)
    return nullptr;
  return t == ReSy::Tristate::YES;
}

} // namespace

Json to_json(const ReSy::Topology_report& r)
{
  Json j;
  j["vertices"] = r.vertices;
  j["unreferenced_vertices"] = r.unreferenced_vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["components"] = r.components;
  j["boundary_loops"] = r.boundary_loops;
  j["euler_characteristic"] = r.euler_characteristic;
  j["orientable"] = tristate(r.orientable);
  j["seam_edges"] = r.seam_edges;
  j["seam_length"] = r.seam_length;
  j["nonmanifold_edges"] = r.nonmanifold_edges;
  j["nonmanifold_vertices"] = r.nonmanifold_vertices;
  j["degenerate_faces"] = r.degenerate_faces;
  j["classification"] = r.classification;
  j["diagnosis"] = diagnose(r);
  Json components = Json::array();
  for(const auto& c : r.component_reports) {
    Json k;
    k["vertices"] = c.vertices;
    k["faces"] = c.faces;
    k["edges"] = c.edges;
    k["boundary_loops"] = c.boundary_loops;
    k["euler_characteristic"] = c.euler_characteristic;
    k["orientable"] = tristate(c.orientable);
    k["genus"] = c.genus >= 0 ? Json(c.genus) : Json(nullptr);
    k["seam_edges"] = c.seam_edges;
    k["nonmanifold_edges"] = c.nonmanifold_edges;
    k["nonmanifold_vertices"] = c.nonmanifold_vertices;
    k["degenerate_faces"] = c.degenerate_faces;
    k["classification"] = c.classification;
    components.push_back(k);
  }
  j["component_reports"] = components;
  return j;
}

std::string diagnose(const ReSy::Topology_report& r)
{
  std::ostringstream s;
  if(r.faces == 0)
    return "empty mesh";
  if(r.nonmanifold_edges > 0) {
    s << "non-manifold: " << r.nonmanifold_edges
      << " edges have 3 or more faces, so no orientation double cover exists; "
      << "run 'resy repair' to split them";
    return s.str();
  }
  if(r.orientable == ReSy::Tristate::NO)
    s << "non-orientable: no choice of vertex orders removes every seam; ReSy processes it as it is"
      << " ('resy orient' chooses vertex orders with a short seam)";
  else if(r.seam_edges > 0)
    s << "misoriented but orientable: " << r.seam_edges << " edges are stored with inconsistent vertex orders;"
      << " 'resy orient' removes every seam";
  else
    s << "orientable and consistently oriented";
  if(r.nonmanifold_vertices > 0)
    s << "; " << r.nonmanifold_vertices
      << " non-manifold vertices (their triangles form several fans: the topology counts "
      << "each fan on its own, but fields need one tangent plane per vertex, so 'resy field' refuses them; 'resy "
         "repair', "
      << "or 'resy field --repair', splits them)";
  if(r.degenerate_faces > 0)
    s << "; " << r.degenerate_faces << " degenerate faces ('resy repair' drops them)";
  return s.str();
}

std::string to_text(const ReSy::Topology_report& r)
{
  auto yes_no = [](ReSy::Tristate t) {
    return t == ReSy::Tristate::YES ? "yes" : t == ReSy::Tristate::NO ? "no" : "unknown";
  };
  std::ostringstream s;
  s << "classification:       " << r.classification << "\n"
    << "vertices/edges/faces: " << r.vertices << " / " << r.edges << " / " << r.faces << "\n"
    << "Euler characteristic: " << r.euler_characteristic << "\n"
    << "orientable:           " << yes_no(r.orientable) << "\n"
    << "components:           " << r.components << "\n"
    << "boundary loops:       " << r.boundary_loops << "\n"
    << "seam edges (stored):  " << r.seam_edges << "\n"
    << "non-manifold:         " << r.nonmanifold_edges << " edges, " << r.nonmanifold_vertices << " vertices\n"
    << "degenerate faces:     " << r.degenerate_faces << "\n"
    << "diagnosis:            " << diagnose(r) << "\n";
  // a scan has thousands of specks: the first ones in full, then a count per kind
  constexpr std::size_t listed = 20;
  const auto& components = r.component_reports;
  if(components.size() > 1)
    for(std::size_t i = 0; i < std::min(components.size(), listed); ++i) {
      const auto& c = components[i];
      s << "  component " << i << ": " << c.classification << " (chi " << c.euler_characteristic << ", " << c.faces
        << " faces, " << c.boundary_loops << " boundary loops)\n";
    }
  if(components.size() > listed) {
    std::vector<std::pair<std::string, std::size_t>> kinds; // in order of first appearance
    std::size_t faces = 0;
    for(std::size_t i = listed; i < components.size(); ++i) {
      faces += components[i].faces;
      auto it = std::find_if(kinds.begin(), kinds.end(),
                             [&](const auto& k) { return k.first == components[i].classification; });
      if(it == kinds.end())
        kinds.emplace_back(components[i].classification, 1);
      else
        ++it->second;
    }
    s << "  ... and " << components.size() - listed << " more components (" << faces << " faces):";
    for(std::size_t k = 0; k < kinds.size(); ++k)
      s << (k ? "," : "") << " " << kinds[k].second << " x " << kinds[k].first;
    s << " ('resy info --json' lists them all)\n";
  }
  return s.str();
}

Json changes_to_json(const ReSy::Repair_report& report, std::size_t dropped_degenerate_polygons)
{
  Json changes;
  changes["dropped_degenerate_polygons"] = dropped_degenerate_polygons;
  changes["merged_points"] = report.merged_points;
  changes["dropped_degenerate_faces"] = report.dropped_degenerate_faces;
  changes["dropped_zero_area_faces"] = report.dropped_zero_area_faces;
  changes["collapsed_faces"] = report.collapsed_faces;
  changes["dropped_duplicate_faces"] = report.dropped_duplicate_faces;
  changes["dropped_unreferenced_vertices"] = report.dropped_unreferenced_vertices;
  changes["split_nonmanifold_edges"] = report.split_nonmanifold_edges;
  changes["added_edges"] = report.added_edges;
  changes["unpaired_sides"] = report.unpaired_sides;
  changes["cut_edges"] = report.cut_edges;
  changes["split_nonmanifold_vertices"] = report.split_nonmanifold_vertices;
  changes["added_vertices"] = report.added_vertices;
  return changes;
}

void merge_into(Json& target, const Json& source)
{
  for(const auto& [key, value] : source.items())
    target[key] = value;
}

void print_json(const Json& json) { std::cout << (state().json_lines ? json.dump() : json.dump(2)) << std::endl; }

} // namespace resy_cli
