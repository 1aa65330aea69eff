// The initial boundaries and minimal 1-cycles (ALGORITHMS.md 3.5-3.6, section 5) of any point
// range, in the CGAL idiom.
#ifndef HOLES3D_EXTRACT_TOPOLOGICAL_BOUNDARIES_H
#define HOLES3D_EXTRACT_TOPOLOGICAL_BOUNDARIES_H

#include <holes3d/core/topological_boundary.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/parameters.h>

#include <CGAL/tags.h>

#include <vector>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// B_initial, P_interior and B_min of every essential edge of `persistence`, in the order of
/// `persistence.essential_edges` (see Topological_boundary; `is_hole` is false for a class that
/// surrounds no gap, a handle or tunnel loop).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids are positions in it.
/// \param complex the Rips complex of the same points (build_rips_complex_2).
/// \param persistence its persistence (compute_persistence).
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws std::invalid_argument if the complex or the persistence is not of these points.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Topological_boundary>
extract_topological_boundaries(const PointRange& points, const Rips_complex_2& complex,
                               const Persistence& persistence,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "extract_topological_boundaries",
                                 CGAL::internal_np::point_t);
  return extract_topological_boundaries(internal::copy_point_coordinates(points, np), complex,
                                        persistence, internal::execution_of<ConcurrencyTag>());
}

} // namespace holes3d

#endif // HOLES3D_EXTRACT_TOPOLOGICAL_BOUNDARIES_H
