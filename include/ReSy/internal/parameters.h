// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_PARAMETERS_H
#define RESY_INTERNAL_PARAMETERS_H

// ReSy's named parameters, and the one place where ReSy touches CGAL's named-parameter machinery
// (`CGAL::internal_np`, `CGAL::Get*`): a CGAL upgrade changes this file only.
//
// CGAL 5.5.1 has no way to register names outside CGAL (no `combine()`), so ReSy derives its own
// class from `CGAL::Named_function_parameters`. Its members return ReSy's class again, both for the
// ReSy names and for the CGAL names ReSy's functions read (re-declared below, same tags as CGAL's),
// so a chain of those may come in any order: `ReSy::parameters::symmetry_order(4).vertex_point_map(vpm)`
// and `ReSy::parameters::vertex_point_map(vpm).symmetry_order(4)` are the same. A chain started
// from `CGAL::parameters::` is CGAL's own class and knows no ReSy name; it can still be passed alone.

#include <ReSy/Error_code.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/iterator.h>
#include <CGAL/property_map.h>

#include <functional>
#include <iterator>
#include <type_traits>
#include <utility>

namespace ReSy {

/// Tags of ReSy's named parameters (one enum per name, as CGAL's).
namespace internal_np {
enum field_options_t
{
  field_options
};
enum symmetry_order_t
{
  symmetry_order
};
enum boundary_condition_t
{
  boundary_condition
};
enum laplacian_weights_t
{
  laplacian_weights
};
enum linear_solver_t
{
  linear_solver
};
enum eigen_tolerance_t
{
  eigen_tolerance
};
enum linear_tolerance_t
{
  linear_tolerance
};
enum design_elements_t
{
  design_elements
};
enum singularity_output_iterator_t
{
  singularity_output_iterator
};
enum solver_report_t
{
  solver_report
};
enum singularity_report_t
{
  singularity_report
};
enum reflection_field_t
{
  reflection_field
};
enum error_detail_t
{
  error_detail
};

// CGAL's tags for the CGAL names ReSy reads, under ReSy's roof
using CGAL::internal_np::face_index;
using CGAL::internal_np::face_index_t;
using CGAL::internal_np::geom_traits;
using CGAL::internal_np::geom_traits_t;
using CGAL::internal_np::number_of_iterations;
using CGAL::internal_np::number_of_iterations_t;
using CGAL::internal_np::point_map;
using CGAL::internal_np::point_t;
using CGAL::internal_np::random_seed;
using CGAL::internal_np::random_seed_t;
using CGAL::internal_np::vertex_index;
using CGAL::internal_np::vertex_index_t;
using CGAL::internal_np::vertex_normal_map;
using CGAL::internal_np::vertex_normal_map_t;
using CGAL::internal_np::vertex_point;
using CGAL::internal_np::vertex_point_t;
} // namespace internal_np

/*!
 * \ingroup PkgReSyClasses
 * A sequence of named parameters that knows ReSy's names as well as the CGAL names ReSy's
 * functions read; made by the functions of `ReSy::parameters` and chained with `.`. It is a
 * `CGAL::Named_function_parameters`, so CGAL's functions accept it too. See "ReSy for CGAL users"
 * (doc/cgal_users.md) for what chains with what.
 */
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using CGAL_parameters = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_function_parameters<T, Tag, Base>;
  template <typename K, typename KTag>
  using next = Named_function_parameters<K, KTag, self>;

  Named_function_parameters() = default;
  explicit Named_function_parameters(const T& value)
    : CGAL_parameters(value)
  {}
  Named_function_parameters(const T& value, const Base& rest)
    : CGAL_parameters(value, rest)
  {}

  // ReSy's names
  template <typename K>
  next<K, internal_np::field_options_t> field_options(const K& k) const
  {
    return {k, *this};
  }
  next<int, internal_np::symmetry_order_t> symmetry_order(int n) const { return {n, *this}; }
  template <typename K>
  next<K, internal_np::boundary_condition_t> boundary_condition(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::laplacian_weights_t> laplacian_weights(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::linear_solver_t> linear_solver(const K& k) const
  {
    return {k, *this};
  }
  next<double, internal_np::eigen_tolerance_t> eigen_tolerance(double t) const { return {t, *this}; }
  next<double, internal_np::linear_tolerance_t> linear_tolerance(double t) const { return {t, *this}; }
  template <typename K>
  next<K, internal_np::design_elements_t> design_elements(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::singularity_output_iterator_t> singularity_output_iterator(const K& k) const
  {
    return {k, *this};
  }
  // outputs are kept by reference
  template <typename K>
  next<std::reference_wrapper<K>, internal_np::solver_report_t> solver_report(K& k) const
  {
    return {std::ref(k), *this};
  }
  template <typename K>
  next<std::reference_wrapper<K>, internal_np::singularity_report_t> singularity_report(K& k) const
  {
    return {std::ref(k), *this};
  }
  template <typename K>
  next<std::reference_wrapper<K>, internal_np::reflection_field_t> reflection_field(K& k) const
  {
    return {std::ref(k), *this};
  }
  next<std::reference_wrapper<Error_detail>, internal_np::error_detail_t> error_detail(Error_detail& d) const
  {
    return {std::ref(d), *this};
  }

  // CGAL's names that ReSy reads, re-declared so that the chain stays ReSy's
  template <typename K>
  next<K, internal_np::vertex_point_t> vertex_point_map(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::point_t> point_map(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::geom_traits_t> geom_traits(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::vertex_index_t> vertex_index_map(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::face_index_t> face_index_map(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::vertex_normal_map_t> vertex_normal_map(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::number_of_iterations_t> number_of_iterations(const K& k) const
  {
    return {k, *this};
  }
  template <typename K>
  next<K, internal_np::random_seed_t> random_seed(const K& k) const
  {
    return {k, *this};
  }
};

namespace internal {
template <typename K, typename Tag>
using np_start = ReSy::Named_function_parameters<K, Tag>;
struct No_traits_given
{};
} // namespace internal

/// The functions that start a chain of ReSy named parameters (each is also a member of the chain).
namespace parameters {

using Default_named_parameters = CGAL::parameters::Default_named_parameters;
inline Default_named_parameters default_values() { return CGAL::parameters::default_values(); }

inline ReSy::internal::np_start<int, ReSy::internal_np::symmetry_order_t> symmetry_order(int n)
{
  return ReSy::internal::np_start<int, ReSy::internal_np::symmetry_order_t>(n);
}
inline ReSy::internal::np_start<double, ReSy::internal_np::eigen_tolerance_t> eigen_tolerance(double t)
{
  return ReSy::internal::np_start<double, ReSy::internal_np::eigen_tolerance_t>(t);
}
inline ReSy::internal::np_start<double, ReSy::internal_np::linear_tolerance_t> linear_tolerance(double t)
{
  return ReSy::internal::np_start<double, ReSy::internal_np::linear_tolerance_t>(t);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::field_options_t> field_options(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::field_options_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::boundary_condition_t> boundary_condition(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::boundary_condition_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::laplacian_weights_t> laplacian_weights(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::laplacian_weights_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::linear_solver_t> linear_solver(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::linear_solver_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::design_elements_t> design_elements(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::design_elements_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::singularity_output_iterator_t> singularity_output_iterator(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::singularity_output_iterator_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::vertex_point_t> vertex_point_map(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::vertex_point_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::point_t> point_map(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::point_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::geom_traits_t> geom_traits(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::geom_traits_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::vertex_index_t> vertex_index_map(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::vertex_index_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::face_index_t> face_index_map(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::face_index_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::vertex_normal_map_t> vertex_normal_map(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::vertex_normal_map_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::number_of_iterations_t> number_of_iterations(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::number_of_iterations_t>(k);
}
template <typename K>
ReSy::internal::np_start<K, ReSy::internal_np::random_seed_t> random_seed(const K& k)
{
  return ReSy::internal::np_start<K, ReSy::internal_np::random_seed_t>(k);
}
template <typename K>
ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::solver_report_t> solver_report(K& k)
{
  return ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::solver_report_t>(std::ref(k));
}
template <typename K>
ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::singularity_report_t> singularity_report(K& k)
{
  return ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::singularity_report_t>(std::ref(k));
}
template <typename K>
ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::reflection_field_t> reflection_field(K& k)
{
  return ReSy::internal::np_start<std::reference_wrapper<K>, ReSy::internal_np::reflection_field_t>(std::ref(k));
}
inline ReSy::internal::np_start<std::reference_wrapper<Error_detail>, ReSy::internal_np::error_detail_t> error_detail(
    Error_detail& d)
{
  return ReSy::internal::np_start<std::reference_wrapper<Error_detail>, ReSy::internal_np::error_detail_t>(std::ref(d));
}

} // namespace parameters

namespace internal {

// ---- what a sequence is ----------------------------------------------------------------------

template <typename T, typename Tag, typename Base>
std::true_type is_named_parameters_test(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type is_named_parameters_test(...);

/// true for CGAL's and ReSy's named parameter sequences (keeps the facades' overloads apart)
template <typename X>
struct is_named_parameters : decltype(is_named_parameters_test(std::declval<const std::decay_t<X>*>()))
{};

/// true when `np` holds `Tag`
template <typename NamedParameters, typename Tag>
constexpr bool has_parameter()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value;
}

// ---- values ---------------------------------------------------------------------------------

/// the value of `tag` in `np` converted to `D`, or `fallback`
template <typename D, typename NamedParameters, typename Tag>
D get_parameter_or(const NamedParameters& np, Tag tag, const D& fallback)
{
  return static_cast<D>(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), fallback));
}

/// the value of `tag` in `np` (a copy), or a default-constructed `D`
template <typename D, typename NamedParameters, typename Tag>
auto get_parameter_or_default(const NamedParameters& np, Tag tag)
{
  return CGAL::parameters::choose_parameter<D>(CGAL::parameters::get_parameter(np, tag));
}

template <typename T>
T* to_pointer(const CGAL::internal_np::Param_not_found&)
{
  return nullptr;
}
template <typename T>
T* to_pointer(const std::reference_wrapper<T>& r)
{
  return &r.get();
}

/// an output given by reference (`solver_report(r)`, `error_detail(d)`, ...), or null
template <typename T, typename NamedParameters, typename Tag>
T* get_output(const NamedParameters& np, Tag tag)
{
  return to_pointer<T>(CGAL::parameters::get_parameter(np, tag));
}

/// the type of `tag` in `NamedParameters`, or `D`
template <typename NamedParameters, typename Tag, typename D>
using parameter_type = typename CGAL::internal_np::Lookup_named_param_def<Tag, NamedParameters, D>::type;

/// the output iterator of singularities, or one that discards
template <typename NamedParameters>
using Singularity_output_iterator =
    parameter_type<NamedParameters, internal_np::singularity_output_iterator_t, CGAL::Emptyset_iterator>;

template <typename NamedParameters>
Singularity_output_iterator<NamedParameters> singularity_output(const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter<CGAL::Emptyset_iterator>(
      CGAL::parameters::get_parameter(np, internal_np::singularity_output_iterator));
}

/// a writable property map that discards what is put (it holds no value, so nothing in it is
/// uninitialized: a `CGAL::Constant_property_map` would hold a default-constructed `Vector_3`)
template <typename Key, typename Value>
struct Discarding_property_map
{
  using key_type = Key;
  using value_type = Value;
  using reference = void;
  using category = boost::writable_property_map_tag;
  friend void put(const Discarding_property_map&, const Key&, const Value&) {}
};

/// the vertex normal output map, or one that discards (`put` does nothing)
template <typename NamedParameters, typename Key, typename Vector>
using Vertex_normal_map =
    parameter_type<NamedParameters, internal_np::vertex_normal_map_t, Discarding_property_map<Key, Vector>>;

template <typename Key, typename Vector, typename NamedParameters>
Vertex_normal_map<NamedParameters, Key, Vector> vertex_normal_output(const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::vertex_normal_map),
                                            Discarding_property_map<Key, Vector>());
}

// ---- geometry of a mesh -----------------------------------------------------------------------

/// the point map and traits of a triangle mesh: `vertex_point_map` (default the internal one) and
/// `geom_traits` (default the kernel of the point type, looked up only when no traits are given)
template <typename TriangleMesh, typename NamedParameters>
struct Mesh_geometry
{
  using Vertex_point_map = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using Point = typename boost::property_traits<Vertex_point_map>::value_type;

private:
  struct Point_kernel
  {
    using type = typename CGAL::Kernel_traits<Point>::Kernel;
  };
  struct Given_traits
  {
    using type = parameter_type<NamedParameters, internal_np::geom_traits_t, No_traits_given>;
  };

public:
  using Geom_traits = typename std::conditional_t<has_parameter<NamedParameters, internal_np::geom_traits_t>(),
                                                  Given_traits, Point_kernel>::type;

  static Vertex_point_map point_map(const TriangleMesh& tmesh, const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::vertex_point),
                                              CGAL::get_const_property_map(CGAL::vertex_point, tmesh));
  }
  static Geom_traits traits(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter<Geom_traits>(
        CGAL::parameters::get_parameter(np, internal_np::geom_traits));
  }
};

/// the vertex and face index maps of `tmesh` (`vertex_index_map`, `face_index_map`, else initialized ones)
template <typename TriangleMesh, typename NamedParameters>
auto vertex_index_map(const TriangleMesh& tmesh, const NamedParameters& np)
{
  return CGAL::get_initialized_vertex_index_map(tmesh, np);
}
template <typename TriangleMesh, typename NamedParameters>
auto face_index_map(const TriangleMesh& tmesh, const NamedParameters& np)
{
  return CGAL::get_initialized_face_index_map(tmesh, np);
}

// ---- geometry of a soup -----------------------------------------------------------------------

/// the point map and traits of a polygon soup: `point_map` (key: the value type of the point
/// range; default the identity) and `geom_traits` (default the kernel of the mapped point type)
template <typename PointRange, typename NamedParameters>
struct Soup_geometry
{
  using Point_map = typename CGAL::GetPointMap<PointRange, NamedParameters>::const_type;
  using Point = std::decay_t<typename boost::property_traits<Point_map>::value_type>;

private:
  struct Point_kernel
  {
    using type = typename CGAL::Kernel_traits<Point>::Kernel;
  };
  struct Given_traits
  {
    using type = parameter_type<NamedParameters, internal_np::geom_traits_t, No_traits_given>;
  };

public:
  using Geom_traits = typename std::conditional_t<has_parameter<NamedParameters, internal_np::geom_traits_t>(),
                                                  Given_traits, Point_kernel>::type;

  static Point_map point_map(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter<Point_map>(CGAL::parameters::get_parameter(np, internal_np::point_map));
  }
  static Geom_traits traits(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter<Geom_traits>(
        CGAL::parameters::get_parameter(np, internal_np::geom_traits));
  }
};

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_PARAMETERS_H
