// The picture of a detect run (result_view.h) from its Detection: the one place that knows both.
#ifndef HOLES3D_CLI_DETECT_VIEW_H
#define HOLES3D_CLI_DETECT_VIEW_H

#include "result_view.h"
#include "run_record.h"

#include <holes3d/core/detection.h>

namespace holes3d::cli {

/// Refers to `points`, which must outlive the scene.
View_scene detect_view_scene(const Point_coordinates& points, const Run_record& record,
                             const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_VIEW_H
