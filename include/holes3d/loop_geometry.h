// A detected loop in the user's kernel: its centre, its hole's normal and plane as Point_3,
// Vector_3 and Plane_3 of any CGAL kernel (the point type's, for detect_holes' results).
#ifndef HOLES3D_LOOP_GEOMETRY_H
#define HOLES3D_LOOP_GEOMETRY_H

#include <holes3d/core/detection.h>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// The middle of the hole: the centre of the largest empty circle inside the reported boundary,
/// on its least-squares plane; for an outer border (no gap of its own), the centroid of the
/// boundary's vertices.
template <class Kernel>
typename Kernel::Point_3 loop_centre(const Detected_loop& loop)
{
  const std::array<double, 3>& c = loop.boundary().metrics.centre;
  return typename Kernel::Point_3(c[0], c[1], c[2]);
}

/// \ingroup PkgHoles3dFunctions
/// The unit normal of the hole's plane the classification used (Detection_options::hole_plane:
/// the opening's plane, or the reported boundary's own). Unoriented.
template <class Kernel>
typename Kernel::Vector_3 loop_normal(const Detected_loop& loop)
{
  const std::array<double, 3>& n = loop.classification.hole_normal;
  return typename Kernel::Vector_3(n[0], n[1], n[2]);
}

/// \ingroup PkgHoles3dFunctions
/// The plane through loop_centre orthogonal to loop_normal.
template <class Kernel>
typename Kernel::Plane_3 loop_plane(const Detected_loop& loop)
{
  return typename Kernel::Plane_3(loop_centre<Kernel>(loop), loop_normal<Kernel>(loop));
}

} // namespace holes3d

#endif // HOLES3D_LOOP_GEOMETRY_H
