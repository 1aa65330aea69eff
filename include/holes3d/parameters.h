// Named parameters in the CGAL idiom for every holes3d entry point.
//
//   holes3d::detect_holes(points, holes3d::parameters::neighbor_radius(0.2)
//                                     .number_of_neighbors(24)
//                                     .normal_map(normals)
//                                     .callback(progress));
//
// CGAL 5.5 generates its named parameters from one fixed list, so a chain started with
// CGAL::parameters cannot take holes3d's own (number_of_neighbors, boundary_threshold, ...).
// Start the chain with holes3d::parameters: it takes CGAL's names that holes3d honours
// (point_map, normal_map, neighbor_radius, callback, geom_traits) and holes3d's. A chain of
// CGAL's own parameters alone (CGAL::parameters::point_map(...)) is accepted too.
//
// Every entry point checks at compile time that it honours each parameter it is given: a
// parameter it would ignore does not compile.
#ifndef HOLES3D_PARAMETERS_H
#define HOLES3D_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace holes3d {

namespace internal_np {
// Tags of holes3d's own named parameters.
enum number_of_neighbors_t { number_of_neighbors };
enum boundary_threshold_t { boundary_threshold };
enum detection_method_t { detection_method };
enum detection_options_t { detection_options };
enum boundary_probability_map_t { boundary_probability_map };
} // namespace internal_np

/// A chain of named parameters: CGAL's class (so CGAL's helpers read it), with holes3d's names.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using CGAL::Named_function_parameters<T, Tag, Base>::Named_function_parameters;

#define HOLES3D_NAMED_PARAMETER(NAME, TAG)                                                         \
  template <class Value>                                                                           \
  Named_function_parameters<Value, TAG, Named_function_parameters> NAME(const Value& value) const  \
  {                                                                                                \
    return {value, *this};                                                                         \
  }
  /// Appends point_map: the position of an element (a readable property map to a Point_3).
  HOLES3D_NAMED_PARAMETER(point_map, CGAL::internal_np::point_t)
  /// Appends normal_map: the user's normals (a readable property map to a Vector_3).
  HOLES3D_NAMED_PARAMETER(normal_map, CGAL::internal_np::normal_t)
  /// Appends neighbor_radius: epsilon, the neighbourhood and Rips radius (0: the default).
  HOLES3D_NAMED_PARAMETER(neighbor_radius, CGAL::internal_np::neighbor_radius_t)
  /// Appends callback: `bool(double fraction)` called as each stage starts (and as the minimal
  /// cycles advance); false cancels.
  HOLES3D_NAMED_PARAMETER(callback, CGAL::internal_np::callback_t)
  /// Appends geom_traits: taken by no holes3d function: a call with it does not compile.
  HOLES3D_NAMED_PARAMETER(geom_traits, CGAL::internal_np::geom_traits_t)
  /// Appends number_of_neighbors: k, the nearest neighbours every neighbourhood holds.
  HOLES3D_NAMED_PARAMETER(number_of_neighbors, internal_np::number_of_neighbors_t)
  /// Appends boundary_threshold: tau of the boundary candidates.
  HOLES3D_NAMED_PARAMETER(boundary_threshold, internal_np::boundary_threshold_t)
  /// Appends detection_method: a holes3d::Detection_method.
  HOLES3D_NAMED_PARAMETER(detection_method, internal_np::detection_method_t)
  /// Appends detection_options: a whole holes3d::Detection_options (the parameters above override
  /// it).
  HOLES3D_NAMED_PARAMETER(detection_options, internal_np::detection_options_t)
  /// Appends boundary_probability_map: a writable property map that receives Pi per point.
  HOLES3D_NAMED_PARAMETER(boundary_probability_map, internal_np::boundary_probability_map_t)
#undef HOLES3D_NAMED_PARAMETER
};

/// The first named parameter of a chain. Meanings (each entry point's documentation says which
/// it takes):
/// - point_map: the position of an element (default: the identity, or a Point_set_3's own map);
/// - normal_map: the user's normals, used instead of estimated ones;
/// - neighbor_radius: epsilon, the radius of the neighbourhoods and of the Rips complex
///   (default 2.5 x the average spacing). Unlike CGAL's, k is not a cap: the neighbourhood is
///   the union of the epsilon-ball and the k nearest (ALGORITHMS.md section 1);
/// - number_of_neighbors: k (default 24);
/// - boundary_threshold: tau of the boundary candidates (default 0.3);
/// - detection_method: holes3d::Detection_method (default combined);
/// - detection_options: a whole holes3d::Detection_options; the parameters above override it;
/// - callback: `bool(double fraction)`, called as each stage starts and as the minimal cycles
///   advance; returning false cancels;
/// - boundary_probability_map: a writable map that receives Pi per point;
/// - geom_traits: not taken by any holes3d function (see detect_holes.h): it does not compile.
namespace parameters {

#define HOLES3D_FIRST_NAMED_PARAMETER(NAME, TAG)                                                   \
  template <class Value>                                                                           \
  Named_function_parameters<Value, TAG> NAME(const Value& value)                                   \
  {                                                                                                \
    return Named_function_parameters<Value, TAG>(value);                                           \
  }
/// Starts a chain with point_map: the position of an element (a readable property map to a
/// Point_3).
HOLES3D_FIRST_NAMED_PARAMETER(point_map, CGAL::internal_np::point_t)
/// Starts a chain with normal_map: the user's normals (a readable property map to a Vector_3).
HOLES3D_FIRST_NAMED_PARAMETER(normal_map, CGAL::internal_np::normal_t)
/// Starts a chain with neighbor_radius: epsilon, the neighbourhood and Rips radius (0: the
/// default).
HOLES3D_FIRST_NAMED_PARAMETER(neighbor_radius, CGAL::internal_np::neighbor_radius_t)
/// Starts a chain with callback: `bool(double fraction)` called as each stage starts; false
/// cancels.
HOLES3D_FIRST_NAMED_PARAMETER(callback, CGAL::internal_np::callback_t)
/// Starts a chain with geom_traits: taken by no holes3d function: a call with it does not compile.
HOLES3D_FIRST_NAMED_PARAMETER(geom_traits, CGAL::internal_np::geom_traits_t)
/// Starts a chain with number_of_neighbors: k, the nearest neighbours every neighbourhood holds.
HOLES3D_FIRST_NAMED_PARAMETER(number_of_neighbors, internal_np::number_of_neighbors_t)
/// Starts a chain with boundary_threshold: tau of the boundary candidates.
HOLES3D_FIRST_NAMED_PARAMETER(boundary_threshold, internal_np::boundary_threshold_t)
/// Starts a chain with detection_method: a holes3d::Detection_method.
HOLES3D_FIRST_NAMED_PARAMETER(detection_method, internal_np::detection_method_t)
/// Starts a chain with detection_options: a whole holes3d::Detection_options (the parameters above
/// override it).
HOLES3D_FIRST_NAMED_PARAMETER(detection_options, internal_np::detection_options_t)
/// Starts a chain with boundary_probability_map: a writable property map that receives Pi per
/// point.
HOLES3D_FIRST_NAMED_PARAMETER(boundary_probability_map, internal_np::boundary_probability_map_t)
#undef HOLES3D_FIRST_NAMED_PARAMETER

using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;

} // namespace parameters

} // namespace holes3d

#endif // HOLES3D_PARAMETERS_H
