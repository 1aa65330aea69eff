// The Vietoris-Rips 2-skeleton (ALGORITHMS.md 3.1) of any point range, in the CGAL idiom.
#ifndef HOLES3D_BUILD_RIPS_COMPLEX_2_H
#define HOLES3D_BUILD_RIPS_COMPLEX_2_H

#include <holes3d/core/rips_complex_2.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/parameters.h>

#include <CGAL/tags.h>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// The Rips 2-skeleton of `points` at radius `epsilon`: the edges of `graph` no longer than
/// epsilon, in filtration order (length, then ids), and the triangles they span (enumerated on
/// demand, never stored).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids are positions in it.
/// \param graph the neighbourhood graph of the same points (build_neighborhood), whose
///        neighbourhoods hold every point within epsilon.
/// \param epsilon the radius, > 0 (usually `Neighborhood::scale.epsilon`).
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws std::invalid_argument if `graph` is not on `points` or epsilon is not finite and > 0.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Rips_complex_2 build_rips_complex_2(const PointRange& points, const Neighborhood_graph& graph,
                                    double epsilon,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "build_rips_complex_2",
                                 CGAL::internal_np::point_t);
  return build_rips_complex_2(internal::copy_point_coordinates(points, np), graph, epsilon,
                              internal::execution_of<ConcurrencyTag>());
}

} // namespace holes3d

#endif // HOLES3D_BUILD_RIPS_COMPLEX_2_H
