// The neighbourhood graph (ALGORITHMS.md section 1) of any point range, in the CGAL idiom.
#ifndef HOLES3D_BUILD_NEIGHBORHOOD_H
#define HOLES3D_BUILD_NEIGHBORHOOD_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/parameters.h>

#include <CGAL/tags.h>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// The symmetric k-epsilon-NN graph of `points` (the union of the epsilon-ball and the k
/// nearest, made symmetric) as CSR, with the scale it measured (average spacing, epsilon, k).
/// Ties in the k-th distance are broken by smaller id: the result depends on the coordinates
/// alone, whatever the thread count.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range of at least 2 points; ids are positions in it.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{neighbor_radius}
///     \cgalParamDescription{epsilon}
///     \cgalParamType{a floating-point type; 0 means the default}
///     \cgalParamDefault{2.5 x the average spacing}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_neighbors}
///     \cgalParamDescription{k}
///     \cgalParamType{an integer type, at least 1}
///     \cgalParamDefault{24}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws std::invalid_argument for fewer than 2 points or a bad radius or k.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Neighborhood build_neighborhood(const PointRange& points,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "build_neighborhood", CGAL::internal_np::point_t,
                                 CGAL::internal_np::neighbor_radius_t,
                                 internal_np::number_of_neighbors_t);
  return build_neighborhood(
      internal::copy_point_coordinates(points, np),
      internal::detection_options_from(np, {}, "build_neighborhood").neighborhood,
      internal::execution_of<ConcurrencyTag>());
}

} // namespace holes3d

#endif // HOLES3D_BUILD_NEIGHBORHOOD_H
