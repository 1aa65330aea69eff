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

/// Replaces normals[p] of each p in `ids` by the normal at p of the least-squares quadric
/// z = a x^2 + b xy + c y^2 + d x + e y + f over p and its neighbours in `graph`, x, y, z taken
/// in the frame of the normal given (unit; its sign is kept), where the quadric fits
/// significantly better than a plane: the F statistic of the nested fits (3 and m - 6 degrees of
/// freedom, m the points fitted) above 10. A plane's normal is the mean orientation of the
/// neighbourhood: where the neighbourhood is one-sided on a curved surface (a border on a
/// silhouette), it tilts towards the surface inside by half the turn the neighbourhood spans;
/// the quadric's normal is the surface's at the point itself. On a noisy flat patch the plane's
/// is the steadier, and is kept. A normal is also kept when p has fewer than 7 neighbours or
/// they do not determine a quadric (collinear).
/// \throws std::invalid_argument if graph.number_of_points() != points.size() or
///         normals.size() != points.size(), or an id is not a point id.
void refine_normals_by_quadric(const Point_coordinates& points, const Neighborhood_graph& graph,
                               const std::vector<Point_id>& ids, Normal_vectors& normals);

} // namespace holes3d

#endif // HOLES3D_CORE_NORMALS_H
