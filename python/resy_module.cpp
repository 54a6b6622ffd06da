// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
//
// The `resy` Python module: ReSy over numpy arrays. Points are (V, 3) float64 arrays, triangles
// (F, 3) integer arrays in their stored vertex order (never reoriented). Every function builds the
// one surface value (`ReSy::make_surface`) and raises `resy.Error` (a ValueError) on bad input, with
// the library's message and error name.

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/render/Image.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace py = pybind11;

namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Triangles = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

PyObject* resy_error = nullptr;

[[noreturn]] void raise(ReSy::Error_code code, const std::string& what, const std::string& message = std::string())
{
  const std::string text = (what.empty() ? "" : what + ": ") +
                           (message.empty() ? ReSy::get_error_message(code) : message) + " [" +
                           ReSy::get_error_name(code) + "]";
  PyErr_SetString(resy_error, text.c_str());
  throw py::error_already_set();
}

ReSy::Triangle_soup to_soup(const Points& points, const Triangles& triangles)
{
  if(points.ndim() != 2 || points.shape(1) != 3)
    throw py::value_error("points must be an array of shape (V, 3)");
  if(triangles.ndim() != 2 || triangles.shape(1) != 3)
    throw py::value_error("triangles must be an array of shape (F, 3)");
  ReSy::Triangle_soup soup;
  const auto p = points.unchecked<2>();
  soup.points.resize(static_cast<std::size_t>(points.shape(0)));
  for(py::ssize_t v = 0; v < points.shape(0); ++v)
    soup.points[v] = {p(v, 0), p(v, 1), p(v, 2)};
  const auto t = triangles.unchecked<2>();
  soup.triangles.resize(static_cast<std::size_t>(triangles.shape(0)));
  for(py::ssize_t f = 0; f < triangles.shape(0); ++f)
    for(int k = 0; k < 3; ++k) {
      const std::int64_t i = t(f, k);
      if(i < 0 || i >= static_cast<std::int64_t>(std::numeric_limits<std::uint32_t>::max()))
        raise(ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE, "triangles",
              "triangle " + std::to_string(f) + " has index " + std::to_string(i));
      soup.triangles[f][k] = static_cast<std::uint32_t>(i);
    }
  return soup;
}

std::shared_ptr<const ReSy::Surface> to_surface(const Points& points, const Triangles& triangles)
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Error_detail detail;
  if(const auto code = ReSy::make_surface(to_soup(points, triangles), surface, ReSy::Surface_requirements(), &detail);
     code != ReSy::Error_code::OK)
    raise(code, "surface", detail.message);
  return surface;
}

py::tuple to_arrays(const ReSy::Triangle_soup& soup)
{
  Points points({static_cast<py::ssize_t>(soup.points.size()), py::ssize_t(3)});
  Triangles triangles({static_cast<py::ssize_t>(soup.triangles.size()), py::ssize_t(3)});
  auto p = points.mutable_unchecked<2>();
  auto t = triangles.mutable_unchecked<2>();
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    for(int i = 0; i < 3; ++i)
      p(v, i) = soup.points[v][i];
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      t(f, k) = soup.triangles[f][k];
  return py::make_tuple(points, triangles);
}

py::object tristate(ReSy::Tristate t)
{
  return t == ReSy::Tristate::UNKNOWN ? py::object(py::none()) : py::object(py::bool_(t == ReSy::Tristate::YES));
}

/// the topology report with the keys of `resy info --json`
py::dict report_dict(const ReSy::Topology_report& r)
{
  py::dict d;
  d["vertices"] = r.vertices;
  d["unreferenced_vertices"] = r.unreferenced_vertices;
  d["faces"] = r.faces;
  d["edges"] = r.edges;
  d["components"] = r.components;
  d["boundary_loops"] = r.boundary_loops;
  d["euler_characteristic"] = r.euler_characteristic;
  d["orientable"] = tristate(r.orientable);
  d["seam_edges"] = r.seam_edges;
  d["seam_length"] = r.seam_length;
  d["nonmanifold_edges"] = r.nonmanifold_edges;
  d["nonmanifold_vertices"] = r.nonmanifold_vertices;
  d["degenerate_faces"] = r.degenerate_faces;
  d["classification"] = r.classification;
  py::list components;
  for(const auto& c : r.component_reports) {
    py::dict k;
    k["vertices"] = c.vertices;
    k["faces"] = c.faces;
    k["edges"] = c.edges;
    k["boundary_loops"] = c.boundary_loops;
    k["euler_characteristic"] = c.euler_characteristic;
    k["orientable"] = tristate(c.orientable);
    k["genus"] = c.genus >= 0 ? py::object(py::int_(c.genus)) : py::object(py::none());
    k["classification"] = c.classification;
    components.append(k);
  }
  d["component_reports"] = components;
  return d;
}

ReSy::Field_options field_options(int n, const std::string& weights, const std::string& boundary, double tolerance)
{
  ReSy::Field_options o;
  o.n = n;
  if(weights != "cotan" && weights != "uniform")
    throw py::value_error("weights must be 'cotan' or 'uniform'");
  if(boundary != "free" && boundary != "aligned")
    throw py::value_error("boundary must be 'free' or 'aligned'");
  o.weights = weights == "uniform" ? ReSy::Laplacian_weights::UNIFORM : ReSy::Laplacian_weights::COTAN;
  o.boundary = boundary == "aligned" ? ReSy::Boundary_condition::ALIGNED : ReSy::Boundary_condition::FREE;
  o.tolerance = tolerance;
  return o;
}

/// the field as numpy arrays and its singularities, with the keys of `resy field --json`
py::dict field_dict(const ReSy::Reflection_field& field, const ReSy::Field_report& report)
{
  const ReSy::Field_surface& surface = field.surface();
  const std::size_t V = surface.number_of_vertices();
  Points directions({static_cast<py::ssize_t>(V), py::ssize_t(3)});
  py::array_t<std::complex<double>> representatives(static_cast<py::ssize_t>(V));
  auto d = directions.mutable_unchecked<2>();
  auto u = representatives.mutable_unchecked<1>();
  for(std::uint32_t v = 0; v < V; ++v) {
    const auto members = field.member_directions(v);
    for(int i = 0; i < 3; ++i)
      d(v, i) = members.empty() ? std::nan("") : members[0][i];
    u(v) = field.representative(v);
  }
  ReSy::Singularity_report singularities;
  if(const auto code = ReSy::compute_singularities(field, singularities); code != ReSy::Error_code::OK)
    raise(code, "singularities");
  py::list list;
  for(const auto& s : singularities.singularities) {
    py::dict x;
    x["face"] = s.face;
    x["barycentric"] = s.barycentric;
    x["position"] = s.position;
    x["index_numerator"] = s.index_numerator;
    x["index"] = static_cast<double>(s.index_numerator) / field.symmetry();
    list.append(x);
  }
  py::dict out;
  out["n"] = field.symmetry();
  out["directions"] = directions;
  out["representatives"] = representatives;
  out["singularities"] = list;
  out["index_sum"] = singularities.numerator_sum;
  out["boundary_turning_sum"] = singularities.boundary_turning_sum;
  out["euler_characteristic"] = singularities.euler_characteristic;
  out["energy"] = report.energy;
  out["eigenvalue"] = report.eigenvalue;
  out["iterations"] = report.iterations;
  out["converged"] = report.converged;
  out["near_zero_fraction"] = report.near_zero_fraction;
  out["normalization_iterations"] = report.normalization_iterations;
  return out;
}

std::shared_ptr<const ReSy::Field_surface> field_surface(const Points& points, const Triangles& triangles)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  if(const auto code = ReSy::make_field_surface(to_surface(points, triangles), surface, &detail);
     code != ReSy::Error_code::OK)
    raise(code, "surface", detail.message);
  return surface;
}

py::dict smoothest_field(const Points& points, const Triangles& triangles, int n, const std::string& weights,
                         const std::string& boundary, double tolerance, int normalization_iterations)
{
  const auto surface = field_surface(points, triangles);
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  ReSy::Field_options options = field_options(n, weights, boundary, tolerance);
  if(normalization_iterations < 0 || normalization_iterations > ReSy::max_normalization_iterations)
    throw py::value_error("normalization_iterations must be between 0 and " +
                          std::to_string(ReSy::max_normalization_iterations));
  options.normalization_iterations = normalization_iterations;
  if(const auto code = ReSy::compute_smoothest_field(surface, options, field, report, &detail);
     code != ReSy::Error_code::OK)
    raise(code, "smoothest field", detail.message);
  return field_dict(field, report);
}

ReSy::Design_element design_element(const py::dict& e)
{
  if(!e.contains("vertex"))
    throw py::value_error("a design element needs 'vertex' and either 'direction' or 'index_numerator'");
  const auto location = ReSy::Surface_location::at_vertex(e["vertex"].cast<std::uint32_t>());
  const double weight = e.contains("weight") ? e["weight"].cast<double>() : 0.;
  if(e.contains("direction"))
    return ReSy::Design_element::regular(location, e["direction"].cast<std::array<double, 3>>(), weight);
  if(e.contains("index_numerator"))
    return ReSy::Design_element::singular(location, e["index_numerator"].cast<int>(), weight);
  throw py::value_error("a design element needs 'direction' or 'index_numerator'");
}

py::dict designed_field(const Points& points, const Triangles& triangles, const py::list& elements, int n,
                        const std::string& weights, const std::string& boundary)
{
  const auto surface = field_surface(points, triangles);
  std::vector<ReSy::Design_element> design;
  for(const auto& e : elements)
    design.push_back(design_element(e.cast<py::dict>()));
  for(const auto& e : design)
    if(e.location.index >= surface->number_of_vertices())
      raise(ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE, "elements",
            "vertex " + std::to_string(e.location.index) + " does not exist");
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  if(const auto code = ReSy::compute_designed_field(surface, design, field_options(n, weights, boundary, 1e-8), field,
                                                    report, &detail);
     code != ReSy::Error_code::OK)
    raise(code, "designed field", detail.message);
  return field_dict(field, report);
}

py::dict render(const Points& points, const Triangles& triangles, const std::string& path, int width, int height,
                bool seams, bool boundary, const py::object& singularities, double azimuth, double elevation)
{
  const auto surface = to_surface(points, triangles);
  const ReSy::Section section = ReSy::display_section(*surface);
  ReSy::Render_options o;
  o.width = width;
  o.height = height;
  o.draw_seams = seams;
  o.draw_boundary = boundary;
  o.view.azimuth_degrees = azimuth;
  o.view.elevation_degrees = elevation;
  ReSy::Surface_renderer renderer(*surface, section, o);
  if(const auto code = renderer.rasterize(); code != ReSy::Error_code::OK)
    raise(code, "render");
  if(!singularities.is_none())
    for(const auto& s : singularities.cast<py::list>()) {
      const auto d = s.cast<py::dict>();
      ReSy::Render_marker marker;
      marker.position = d["position"].cast<std::array<double, 3>>();
      const int k = d["index_numerator"].cast<int>();
      marker.color = k > 0 ? ReSy::Color_rgba8{200, 30, 30, 255} : ReSy::Color_rgba8{30, 60, 200, 255};
      marker.radius = 3. + 2. * std::abs(k);
      renderer.add_marker(marker);
    }
  ReSy::Image image;
  ReSy::Render_report report;
  if(const auto code = renderer.finish(image, &report); code != ReSy::Error_code::OK)
    raise(code, "render");
  if(const auto code = ReSy::write_png(path, image); code != ReSy::Error_code::OK)
    raise(code, path);
  py::dict d;
  d["width"] = report.width;
  d["height"] = report.height;
  d["covered_fraction"] = report.covered_fraction;
  d["front_fraction"] = report.front_fraction;
  d["seam_edges"] = report.seam_edges;
  return d;
}

} // namespace

PYBIND11_MODULE(resy, m)
{
  m.doc() = "ReSy: N-way reflectional symmetry fields on non-orientable surfaces (points: (V,3) float64, "
            "triangles: (F,3) integers in their stored vertex order)";
  resy_error = PyErr_NewException("resy.Error", PyExc_ValueError, nullptr);
  m.attr("Error") = py::handle(resy_error);
  m.attr("__version__") = RESY_PROJECT_VERSION;

  m.def(
      "read_soup",
      [](const std::string& path) {
        ReSy::Triangle_soup soup;
        ReSy::Read_report report;
        if(const auto code = ReSy::read_triangle_soup(path, soup, report); code != ReSy::Error_code::OK)
          raise(code, path,
                (report.error.line > 0 ? "line " + std::to_string(report.error.line) + ": " : std::string()) +
                    report.error.message);
        return to_arrays(soup);
      },
      py::arg("path"), "reads OFF, OBJ, PLY or STL exactly as stored; returns (points, triangles)");
  m.def(
      "generate",
      [](const std::string& shape, int resolution) {
        ReSy::Triangle_soup soup;
        ReSy::Shape_info info;
        ReSy::Shape_options options;
        options.resolution = resolution;
        if(const auto code = ReSy::generate_shape(shape, soup, info, options); code != ReSy::Error_code::OK)
          raise(code, shape, "unknown shape or resolution outside [4, 4096]");
        return to_arrays(soup);
      },
      py::arg("shape"), py::arg("resolution") = 32,
      "a canonical surface (klein-figure8, boy, mobius, ...); returns (points, triangles)");
  m.def("shape_names", &ReSy::shape_names);
  m.def(
      "topology_report",
      [](const Points& p, const Triangles& t) { return report_dict(ReSy::compute_topology_report(*to_surface(p, t))); },
      py::arg("points"), py::arg("triangles"),
      "the report of `resy info --json`: chi, orientability (from the double cover), seams, ...");
  m.def(
      "orient",
      [](const Points& p, const Triangles& t) {
        const auto surface = to_surface(p, t);
        ReSy::Section section;
        const auto report = ReSy::orient_with_few_seams(surface->connectivity(), section);
        py::dict d;
        d["triangles"] = to_arrays(section.applied_to(surface->soup()))[1];
        d["seam_edges_before"] = report.seam_edges_before;
        d["seam_edges_after"] = report.seam_edges_after;
        d["reversed_faces"] = report.reversed_faces;
        return d;
      },
      py::arg("points"), py::arg("triangles"), "vertex orders with a short seam (nothing cut or welded)");
  m.def("smoothest_field", &smoothest_field, py::arg("points"), py::arg("triangles"), py::arg("n") = 4,
        py::arg("weights") = "cotan", py::arg("boundary") = "free", py::arg("tolerance") = 1e-8,
        py::arg("normalization_iterations") = 0,
        "the smoothest N-ReSy field: first direction per vertex (V,3), representatives, singularities; with "
        "normalization_iterations = k > 0 the normalized field (unit length everywhere, for localized eigenvectors)");
  m.def(
      "designed_field", &designed_field, py::arg("points"), py::arg("triangles"), py::arg("elements"), py::arg("n") = 4,
      py::arg("weights") = "cotan", py::arg("boundary") = "free",
      "a designed field; elements: dicts {'vertex': v, 'direction': (x, y, z)} or {'vertex': v, 'index_numerator': k}");
  m.def("render", &render, py::arg("points"), py::arg("triangles"), py::arg("path"), py::arg("width") = 800,
        py::arg("height") = 800, py::arg("seams") = true, py::arg("boundary") = true,
        py::arg("singularities") = py::none(), py::arg("azimuth") = 30., py::arg("elevation") = 25.,
        "a PNG with two-sided shading (orange/blue), the seam (green), boundary and singularity dots");
}
