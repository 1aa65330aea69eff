// The picture of a detect run (result_view.h) from its Detection: the one place that knows both.
#ifndef HOLES3D_CLI_DETECT_VIEW_H
#define HOLES3D_CLI_DETECT_VIEW_H

#include "detect_report.h"
#include "result_view.h"

#include <holes3d/core/hole_detection.h>

namespace holes3d::cli {

/// Refers to `points`, which must outlive the scene.
View_scene detect_view_scene(const Point_coordinates& points, const Detect_report& report,
                             const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_VIEW_H
