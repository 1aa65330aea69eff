// The whole method in one call (ALGORITHMS.md sections 0-7) in the CGAL idiom: a point range
// read through property maps, a concurrency tag, named parameters; a Detection back.
#ifndef HOLES3D_DETECT_HOLES_H
#define HOLES3D_DETECT_HOLES_H

#include <holes3d/core/detection.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/internal/user_normals.h>
#include <holes3d/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <optional>
#include <type_traits>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// Finds the holes of `points` and the outer borders of the scan: their boundaries (point ids
/// in loop order), metrics, and whether each hole is a surface hole or a physical hole.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \tparam PointRange a random-access range; ids in the result are positions in it.
/// \param points the cloud, at least 2 points.
/// \param options every knob of the method (Detection_options; the defaults are the measured
///        ones, doc/design.md). The overload without it uses the defaults.
/// \param np an optional sequence of named parameters among the ones listed below; any other
///        does not compile.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3` of a
///                    kernel whose coordinates `CGAL::to_double` converts}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_map}
///     \cgalParamDescription{the user's normals (any non-zero length, orientation ignored),
///                           used instead of estimated ones}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Vector_3`}
///     \cgalParamDefault{none: PCA normals are estimated; a `CGAL::Point_set_3` uses its own
///                       normal map when `has_normal_map()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{neighbor_radius}
///     \cgalParamDescription{epsilon, the radius of the neighbourhoods and of the Rips complex
///                           (the neighbourhood is the epsilon-ball united with the k nearest:
///                           k is not a cap)}
///     \cgalParamType{a floating-point type; 0 means the default}
///     \cgalParamDefault{2.5 x the average spacing}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_neighbors}
///     \cgalParamDescription{k, the nearest neighbours every neighbourhood holds}
///     \cgalParamType{an integer type, at least 1}
///     \cgalParamDefault{24}
///   \cgalParamNEnd
///   \cgalParamNBegin{boundary_threshold}
///     \cgalParamDescription{tau: a point whose boundary probability and whose max-angle
///                           vertices' probabilities exceed it is a boundary candidate}
///     \cgalParamType{a floating-point type in [0, 1]}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{detection_method}
///     \cgalParamDescription{which evidence makes the loops}
///     \cgalParamType{`holes3d::Detection_method`}
///     \cgalParamDefault{`Detection_method::combined`}
///   \cgalParamNEnd
///   \cgalParamNBegin{detection_options}
///     \cgalParamDescription{all options at once; the four parameters above override it}
///     \cgalParamType{`holes3d::Detection_options`}
///     \cgalParamDefault{`options`}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{called as each stage starts with the fraction of the run done;
///                           returning false cancels the run, which then returns a Detection
///                           with `interrupted` set and no results}
///     \cgalParamType{`std::function<bool(double)>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{boundary_probability_map}
///     \cgalParamDescription{receives the boundary probability Pi of every point}
///     \cgalParamType{a model of `WritablePropertyMap` keyed by the range's value type (a
///                    `Point_set_3` index) with a floating-point value}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// What is exact: point-in-polygon and ray-crossing decisions use CGAL's exact predicates
/// (Epick) on the projected coordinates; coordinates are converted to double once, so with an
/// exact kernel they are rounded first. Everything else is double arithmetic. An Epeck range
/// gives the same result as its Epick copy. `geom_traits` is not taken (it does not compile):
/// the kernel is the point type's; holes3d/loop_geometry.h gives a loop's centre, normal and
/// plane in it.
/// \returns the loops (holes and outer borders), per-point results and diagnostics, with the
///          options used (the radius and k the data gave).
/// \throws std::invalid_argument for fewer than 2 points, a coordinate that is not finite,
///         invalid options or parameters, or a user normal that is zero or not finite.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Detection detect_holes(const PointRange& points, const Detection_options& options,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "detect_holes", CGAL::internal_np::point_t,
                                 CGAL::internal_np::normal_t, CGAL::internal_np::neighbor_radius_t,
                                 CGAL::internal_np::callback_t, internal_np::number_of_neighbors_t,
                                 internal_np::boundary_threshold_t, internal_np::detection_method_t,
                                 internal_np::detection_options_t,
                                 internal_np::boundary_probability_map_t);
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  const std::optional<Normal_vectors> normals = internal::copy_user_normals(points, np);
  Detection detection = detect_holes_in_coordinates(
      coordinates, internal::detection_options_from(np, options, "detect_holes"),
      normals ? &*normals : nullptr, internal::execution_of<ConcurrencyTag>(),
      internal::progress_from(np));
  if (!detection.interrupted)
    internal::put_probabilities(points, detection.per_point.criteria, np);
  return detection;
}

/// \ingroup PkgHoles3dFunctions
/// detect_holes with the default options (named parameters may still set them).
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!std::is_same_v<NamedParameters, Detection_options>>>
Detection detect_holes(const PointRange& points,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  return detect_holes<ConcurrencyTag>(points, Detection_options(), np);
}

} // namespace holes3d

#endif // HOLES3D_DETECT_HOLES_H
