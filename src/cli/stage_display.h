// Progress for a person watching a long run: each stage's name on stderr as it starts.
#ifndef HOLES3D_CLI_STAGE_DISPLAY_H
#define HOLES3D_CLI_STAGE_DISPLAY_H

#include <holes3d/core/stage_clock.h>

namespace holes3d::cli {

/// A progress callback that prints "holes3d: building the neighbourhood graph (12 %)..." per
/// stage when stderr is a terminal and not `quiet`, and never cancels (signals interrupt a
/// run: interruption.h).
Progress_callback stage_display(bool quiet);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_STAGE_DISPLAY_H
