// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy field [MESH] -N n --method smooth|normalized|design|curvature [--constraints FILE] [--boundary free|aligned]
//            -o FIELD [--glyphs OUT.obj|.ply] [--json]: an N-ReSy direction field and its singularities.
#include "field_cli_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/curvature_field.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace resy_cli {
namespace {

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string fraction(long numerator, int n) { return std::to_string(numerator) + "/" + std::to_string(n); }

/// the options of `resy field`
po::options_description field_command_options()
{
  po::options_description options("resy field [MESH] -N n [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "symmetry,N", po::value<int>(), "symmetry order N >= 1 (default 4, or the constraint file's 'symmetry')")(
      "method", po::value<std::string>()->default_value("smooth"),
      "smooth (smallest eigenvector), normalized (the smallest eigenvector made unit-length everywhere by a few "
      "normalized inverse-iteration steps: directions where the eigenvector nearly vanishes), design (constraints) or "
      "curvature "
      "(aligned with principal directions; N even)")(
      "normalization-iterations", po::value<int>()->default_value(ReSy::default_normalization_iterations),
      "--method normalized: normalize-and-solve steps (1..1000)")(
      "constraints", po::value<std::string>(), "design elements file (doc/field_file_format.md), for --method design")(
      "boundary", po::value<std::string>()->default_value("free"),
      "free, or aligned (one direction along the boundary)")(
      "weights", po::value<std::string>()->default_value("cotan"), "cotan (clamped) or uniform edge weights")(
      "tolerance", po::value<double>()->default_value(ReSy::Field_options().tolerance), "relative eigen-residual")(
      "max-iterations", po::value<int>()->default_value(ReSy::Field_options().max_iterations),
      "eigensolver iteration cap")("block-size", po::value<int>()->default_value(ReSy::Field_options().block_size),
                                   "eigensolver block size (1..32)")(
      "multilevel", po::value<std::size_t>()->default_value(ReSy::Field_options().multilevel_vertices),
      "start the eigensolver from aggregated coarser levels on meshes of at least this many free vertices (0: "
      "never)")("solver", po::value<std::string>()->default_value("auto"),
                "auto, direct (LDLT) or iterative (conjugate gradients)")(
      "output,o", po::value<std::string>(), "write the field (text format, doc/field_file_format.md)")(
      "glyphs", po::value<std::string>(), "write N segments per vertex (.obj or .ply)")(
      "glyph-length", po::value<double>()->default_value(0.4), "glyph length as a fraction of the mean edge length")(
      "repair", "repair the mesh first, as 'resy repair' does (merge equal points, drop degenerate faces, split "
                "non-manifold parts)")("repaired-mesh", po::value<std::string>(),
                                       "with --repair: also write the repaired mesh, the one the field belongs to")(
      "format", po::value<std::string>(), "the format of a mesh read from - (standard input): off, obj, ply or stl")(
      "json", "print one JSON object on stdout");
  return options;
}

/// the checks of the option values that need no mesh; 0 when they pass, else the exit code
int check_field_arguments(const po::variables_map& vm, const std::string& method, const std::string& boundary,
                          const std::string& weights, const std::string& solver)
{
  if(method != "smooth" && method != "normalized" && method != "design" && method != "curvature")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--method",
                "must be 'smooth', 'normalized', 'design' or 'curvature', not '" + method + "'");
  const int normalization = vm["normalization-iterations"].as<int>();
  if(normalization < 1 || normalization > ReSy::max_normalization_iterations)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--normalization-iterations",
                "must be between 1 and " + std::to_string(ReSy::max_normalization_iterations));
  if(method != "normalized" && !vm["normalization-iterations"].defaulted())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--normalization-iterations",
                "is only used with --method normalized");
  if(boundary != "free" && boundary != "aligned")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--boundary",
                "must be 'free' or 'aligned', not '" + boundary + "'");
  if(weights != "cotan" && weights != "uniform")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--weights",
                "must be 'cotan' or 'uniform', not '" + weights + "'");
  if(solver != "auto" && solver != "direct" && solver != "iterative")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--solver",
                "must be 'auto', 'direct' or 'iterative', not '" + solver + "'");
  if(method == "design" && !vm.count("constraints"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--method design", "needs --constraints FILE");
  if(method != "design" && vm.count("constraints"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--constraints", "is only used with --method design");
  if(vm.count("glyphs")) {
    const std::string g = vm["glyphs"].as<std::string>();
    const std::string ext = g.size() >= 4 ? g.substr(g.size() - 4) : "";
    if(ext != ".obj" && ext != ".ply" && ext != ".OBJ" && ext != ".PLY")
      return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, g, "glyphs are written as .obj or .ply");
  }
  if(vm.count("symmetry") &&
     (vm["symmetry"].as<int>() < 1 || vm["symmetry"].as<int>() > ReSy::Field_options::max_symmetry))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N",
                "the symmetry order must be between 1 and " + std::to_string(ReSy::Field_options::max_symmetry));
  if(!(vm["glyph-length"].as<double>() > 0.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--glyph-length", "must be positive");

  return 0;
}

/// the solver options the command line asks for (progress lines on stderr included)
ReSy::Field_options field_options_from(const po::variables_map& vm, const std::string& method,
                                       const std::string& boundary, const std::string& weights,
                                       const std::string& solver)
{
  ReSy::Field_options field_options;
  field_options.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
  field_options.boundary = boundary == "aligned" ? ReSy::Boundary_condition::ALIGNED : ReSy::Boundary_condition::FREE;
  field_options.weights = weights == "uniform" ? ReSy::Laplacian_weights::UNIFORM : ReSy::Laplacian_weights::COTAN;
  field_options.tolerance = vm["tolerance"].as<double>();
  field_options.max_iterations = vm["max-iterations"].as<int>();
  field_options.block_size = vm["block-size"].as<int>();
  field_options.multilevel_vertices = vm["multilevel"].as<std::size_t>();
  field_options.solver = solver == "direct"      ? ReSy::Linear_solver_kind::DIRECT
                         : solver == "iterative" ? ReSy::Linear_solver_kind::ITERATIVE
                                                 : ReSy::Linear_solver_kind::AUTOMATIC;
  if(method == "normalized")
    field_options.normalization_iterations = vm["normalization-iterations"].as<int>();

  // Progress on stderr once a solve has run for ~2 s, at most one line a second.
  const auto progress_start = std::chrono::steady_clock::now();
  auto last_progress = std::make_shared<double>(0.);
  field_options.progress = [progress_start, last_progress](const ReSy::Field_progress& p) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - progress_start).count();
    if(elapsed < 2. || elapsed - *last_progress < 1.)
      return;
    *last_progress = elapsed;
    if(std::string(p.stage) == "iterations")
      std::cerr << "resy field: eigensolver iteration " << p.iteration << ", residual " << p.residual << " ("
                << std::fixed << std::setprecision(1) << elapsed << " s)" << std::defaultfloat << std::setprecision(6)
                << std::endl;
    else
      std::cerr << "resy field: " << p.stage << " done (" << std::fixed << std::setprecision(1) << elapsed << " s)"
                << std::defaultfloat << std::setprecision(6) << std::endl;
  };

  return field_options;
}

/// what the field command computed, for its JSON and text output
struct Field_run
{
  std::string mesh_name, method, boundary, weights;
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Field_report report;
  ReSy::Singularity_report singularities;
  std::size_t design_elements = 0;
  int n = 0;
  bool repair = false;
  ReSy::Repair_report repaired;
  double seconds = 0.;
};

Json field_json(const Field_run& r, const po::variables_map& vm)
{
  const auto& report = r.report;
  const auto& singularities = r.singularities;
  const auto& surface = r.surface;
  const int n = r.n;
  Json j;
  j["mesh"] = r.mesh_name;
  j["vertices"] = surface->number_of_used_vertices();
  j["faces"] = surface->number_of_faces();
  j["n"] = n;
  j["method"] = r.method;
  j["boundary"] = r.boundary;
  j["weights"] = r.weights;
  j["energy"] = report.energy;
  j["eigenvalue"] = number_or_null(report.eigenvalue);
  Json eigenvalues = Json::array();
  for(double lambda : report.component_eigenvalues)
    eigenvalues.push_back(number_or_null(lambda));
  j["component_eigenvalues"] = eigenvalues;
  j["iterations"] = report.iterations;
  j["coarse_levels"] = report.coarse_levels;
  j["residual"] = report.residual;
  j["converged"] = report.converged;
  j["solver"] = report.direct_solver ? "direct" : "iterative";
  j["factorization"] = report.factorization;
  j["near_zero_fraction"] = report.near_zero_fraction;
  j["normalization_iterations"] = report.normalization_iterations;
  j["eigenvector_energy"] = number_or_null(report.eigenvector_energy);
  j["eigenvector_near_zero_fraction"] = number_or_null(report.eigenvector_near_zero_fraction);
  j["blas"] = ReSy::field_blas_library();
  j["linear_iterations"] = report.linear_iterations;
  j["constrained_vertices"] = report.constrained_vertices;
  j["design_elements"] = r.design_elements;
  Json list = Json::array();
  for(const auto& s : singularities.singularities) {
    Json k;
    k["face"] = s.face;
    k["position"] = {s.position[0], s.position[1], s.position[2]};
    k["barycentric"] = {s.barycentric[0], s.barycentric[1], s.barycentric[2]};
    k["index_numerator"] = s.index_numerator;
    k["index"] = static_cast<double>(s.index_numerator) / n;
    k["index_fraction"] = fraction(s.index_numerator, n);
    list.push_back(k);
  }
  j["singularities"] = list;
  j["index_sum"] = {{"numerator", singularities.numerator_sum},
                    {"denominator", n},
                    {"fraction", fraction(singularities.numerator_sum, n)},
                    {"value", static_cast<double>(singularities.numerator_sum) / n}};
  j["index_sum_numerator"] = singularities.numerator_sum;
  j["euler_characteristic"] = singularities.euler_characteristic;
  j["boundary_loops"] = surface->number_of_boundary_loops();
  j["boundary_turning"] = singularities.boundary_turning;
  j["boundary_turning_sum"] = singularities.boundary_turning_sum;
  j["max_rounding_residual"] = singularities.max_rounding_residual;
  j["output"] = vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
  j["glyphs"] = vm.count("glyphs") ? Json(vm["glyphs"].as<std::string>()) : Json(nullptr);
  if(r.repair) {
    j["repair"] = {
        {"changes", changes_to_json(r.repaired)},
        {"topology_changed", r.repaired.topology_changed},
        {"topology_change", r.repaired.topology_change},
        {"repaired_mesh", vm.count("repaired-mesh") ? Json(vm["repaired-mesh"].as<std::string>()) : Json(nullptr)}};
  }
  j["seconds_assembly"] = report.seconds_assembly;
  j["seconds_factorization"] = report.seconds_factorization;
  j["seconds_ordering"] = report.seconds_ordering;
  j["seconds_solve"] = report.seconds_solve;
  j["seconds_normalization"] = report.seconds_normalization;
  j["seconds_coarse_start"] = report.seconds_coarse_start;
  j["seconds"] = r.seconds;
  return j;
}

void print_field_text(const Field_run& r, const po::variables_map& vm)
{
  const auto& report = r.report;
  const auto& singularities = r.singularities;
  const auto& surface = r.surface;
  const int n = r.n;
  std::cout << "mesh:                 " << r.mesh_name << " (" << surface->number_of_used_vertices() << " vertices, "
            << surface->number_of_faces() << " faces, chi " << singularities.euler_characteristic << ")\n"
            << "field:                N = " << n << ", " << r.method << ", boundary " << r.boundary << "\n"
            << "energy:               " << report.energy << "\n";
  if(std::isfinite(report.eigenvalue))
    std::cout << "eigenvalue:           " << report.eigenvalue << " (" << report.iterations << " iterations, residual "
              << report.residual << ")\n";
  if(report.normalization_iterations > 0)
    std::cout << "normalized:           " << report.normalization_iterations << " steps; near-zero vertices "
              << report.eigenvector_near_zero_fraction << " -> " << report.near_zero_fraction << ", energy "
              << report.eigenvector_energy << " -> " << report.energy << "\n";
  std::cout << "singular triangles:   " << singularities.singularities.size() << ", index sum "
            << fraction(singularities.numerator_sum, n) << " (N chi = " << n * singularities.euler_characteristic;
  if(surface->number_of_boundary_loops() > 0)
    std::cout << ", boundary turning " << singularities.boundary_turning_sum;
  std::cout << ")\n";
  if(vm.count("output"))
    std::cout << "wrote " << vm["output"].as<std::string>() << "\n";
  if(vm.count("glyphs"))
    std::cout << "wrote " << vm["glyphs"].as<std::string>() << "\n";
}

int run_field(const std::vector<std::string>& args)
{
  const po::options_description options = field_command_options();
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "field", code))
    return code;
  const auto start = std::chrono::steady_clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;
  const std::string method = vm["method"].as<std::string>(), boundary = vm["boundary"].as<std::string>();
  const std::string weights = vm["weights"].as<std::string>(), solver = vm["solver"].as<std::string>();
  if(const int bad = check_field_arguments(vm, method, boundary, weights, solver); bad != 0)
    return bad;
  std::shared_ptr<const ReSy::Field_surface> surface;
  Load_options load;
  load.repair = vm.count("repair") > 0;
  load.read.drop_degenerate_polygons = load.repair; // as 'resy repair' reads
  ReSy::Repair_report repaired;
  {
    std::shared_ptr<const ReSy::Surface> base;
    if(!load_surface(path, base, code, ReSy::Surface_requirements(), load, nullptr, &repaired) ||
       !make_cli_field_surface(base, mesh_name, surface, code))
      return code;
  }
  if(vm.count("repaired-mesh") && !load.repair)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--repaired-mesh", "is only written with --repair");
  if(vm.count("repaired-mesh") && !write_mesh(vm["repaired-mesh"].as<std::string>(), surface->soup(), code))
    return code;
  if(load.repair && !repaired.is_unchanged() && vm.count("output") && !vm.count("repaired-mesh"))
    std::cerr << "resy field: warning: the field belongs to the repaired mesh, not to " << mesh_name
              << " (write it with --repaired-mesh FILE to use the field later)\n";
  ReSy::Error_detail detail;

  ReSy::Field_options field_options = field_options_from(vm, method, boundary, weights, solver);

  std::vector<ReSy::Design_element> elements;
  if(method == "design") {
    const std::string file = vm["constraints"].as<std::string>();
    int file_symmetry = 0;
    ReSy::Error_detail text;
    if(const auto error = ReSy::read_design_elements(file, *surface, elements, file_symmetry, text);
       error != ReSy::Error_code::OK)
      return fail(error, file,
                  (text.line > 0 ? "line " + std::to_string(text.line) + ": " : std::string()) + text.message);
    if(file_symmetry > 0) {
      if(vm.count("symmetry") && file_symmetry != field_options.n)
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, file,
                    "the file says 'symmetry " + std::to_string(file_symmetry) + "' but -N is " +
                        std::to_string(field_options.n));
      field_options.n = file_symmetry;
    }
  }

  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_code error = ReSy::Error_code::OK;
  if(method == "curvature") {
    ReSy::Curvature_field_options curvature;
    curvature.field = field_options;
    ReSy::Curvature_field_report curvature_report;
    error = ReSy::compute_curvature_aligned_field(surface, curvature, field, curvature_report, &detail);
    report = curvature_report.solve;
  } else {
    error = method != "design" ? ReSy::compute_smoothest_field(surface, field_options, field, report, &detail)
                               : ReSy::compute_designed_field(surface, elements, field_options, field, report, &detail);
  }
  if(error != ReSy::Error_code::OK)
    return fail(error, method == "design" ? vm["constraints"].as<std::string>() : mesh_name, detail.message);
  if(!report.converged)
    std::cerr << "resy field: warning: the eigensolver stopped after " << report.iterations
              << " iterations with relative residual " << report.residual << " (tolerance " << field_options.tolerance
              << "); the field is usable but not an eigenvector to that accuracy\n";
  ReSy::Singularity_report singularities;
  if(const auto e = ReSy::compute_singularities(field, singularities); e != ReSy::Error_code::OK)
    return fail(e, mesh_name, "the field is empty");
  if(singularities.inexact_faces > 0)
    std::cerr << "resy field: warning: " << singularities.inexact_faces
              << " triangle indices were far from integers (max residual " << singularities.max_rounding_residual
              << ")\n";

  if(vm.count("output")) {
    const std::string out = vm["output"].as<std::string>();
    if(const auto e = ReSy::write_reflection_field(out, field, &singularities); e != ReSy::Error_code::OK)
      return fail(e, out);
  }
  if(vm.count("glyphs")) {
    const std::string out = vm["glyphs"].as<std::string>();
    if(const auto e = ReSy::write_field_glyphs(out, field, vm["glyph-length"].as<double>()); e != ReSy::Error_code::OK)
      return fail(e, out);
  }
  Field_run run;
  run.mesh_name = mesh_name;
  run.method = method;
  run.boundary = boundary;
  run.weights = weights;
  run.surface = surface;
  run.report = report;
  run.singularities = singularities;
  run.design_elements = elements.size();
  run.n = field_options.n;
  run.repair = load.repair;
  run.repaired = repaired;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(vm.count("json"))
    print_json(field_json(run, vm));
  else
    print_field_text(run, vm);
  return 0;
}

const Registration registration({"field", "N-ReSy direction field: smoothest or designed, with its singularities",
                                 run_field});

} // namespace
} // namespace resy_cli
