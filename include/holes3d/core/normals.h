// Unoriented point normals by PCA of the symmetric k-epsilon-NN (ALGORITHMS.md section 2), and
// the tangent frame the boundary criteria measure in.
#ifndef HOLES3D_CORE_NORMALS_H
#define HOLES3D_CORE_NORMALS_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/types.h>

#include <array>
#include <vector>

namespace holes3d {

/// One vector per point id.
using Normal_vectors = std::vector<std::array<double, 3>>;

/// A right-handed orthonormal frame: u x v = normal.
struct Tangent_frame
{
  std::array<double, 3> normal; ///< unit normal
  std::array<double, 3> u;      ///< first unit axis of the plane
  std::array<double, 3> v;      ///< second unit axis, normal x u
};

/// The frame of the plane orthogonal to `normal` (any length). u is a function of the normal
/// alone: the normalised cross product of the normal with the coordinate axis it is least
/// aligned with (the first such axis on ties).
/// \throws std::invalid_argument if `normal` is zero or not finite.
Tangent_frame make_tangent_frame(const std::array<double, 3>& normal);

/// Per point p: the unit eigenvector of the smallest eigenvalue of the covariance of p and its
/// neighbours in `graph` about their centroid. Unoriented; the sign is fixed so that the
/// coordinate of largest magnitude is positive (the first one on ties), which makes the result
/// a function of the neighbourhood alone.
/// With fewer than 2 neighbours, or collinear ones, the plane is not determined: the result is
/// still a unit vector (orthogonal to the line when there is one) but otherwise arbitrary; the
/// boundary criteria give such points their own convention.
/// \throws std::invalid_argument if graph.number_of_points() != points.size().
Normal_vectors estimate_normals(const Point_coordinates& points, const Neighborhood_graph& graph,
                                Execution execution = Execution::sequential);

} // namespace holes3d

#endif // HOLES3D_CORE_NORMALS_H
