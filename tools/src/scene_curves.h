// Dense samples of the true rim curves: the ground truth's rim points are the cloud points near
// them.
#ifndef HOLES3D_TOOLS_SCENE_CURVES_H
#define HOLES3D_TOOLS_SCENE_CURVES_H

#include "scene_geometry.h"

#include <holes3d/core/types.h>

#include <functional>
#include <vector>

namespace holes3d::tools::scenes {

/// `f` on [t0, t1] at equal parameter steps, as many as the length (estimated on 1000 chords)
/// needs for steps of `step` at constant speed. For curves of nearly constant speed.
Point_coordinates parametric_curve(const std::function<Vector_3(double)>& f, double t0, double t1,
                                   double step);

/// `f` on [t0, t1] with consecutive samples at most `step` apart wherever `f` is continuous:
/// 1000 equal parameter steps, each halved until its chord is short enough (at most 2^20
/// pieces per step). For curves whose speed varies.
Point_coordinates adaptive_curve(const std::function<Vector_3(double)>& f, double t0, double t1,
                                 double step);

/// A closed circle (the closing sample not repeated).
Point_coordinates circle_curve(const Vector_3& center, const Vector_3& axis, double radius,
                               double step);

/// The closed polygon through `corners`.
Point_coordinates polygon_curve(const std::vector<Vector_3>& corners, double step);

void append(Point_coordinates& curve, const Point_coordinates& piece);

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_CURVES_H
