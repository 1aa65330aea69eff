#include <holes3d/core/detection.h>

#include <algorithm>
#include <stdexcept>

namespace holes3d {

const Loop_boundary& Detected_loop::boundary() const
{
  const std::optional<Loop_boundary>& chosen_boundary = chosen == Boundary_kind::minimal ? minimal
                                                        : chosen == Boundary_kind::constricted
                                                            ? constricted
                                                            : search;
  if (!chosen_boundary)
    throw std::logic_error(std::string("Detected_loop::boundary: the loop has no ") +
                           to_string(chosen) + " boundary");
  return *chosen_boundary;
}

std::size_t count_holes(const Detection& detection)
{
  return static_cast<std::size_t>(
      std::count_if(detection.loops.begin(), detection.loops.end(),
                    [](const Detected_loop& loop) { return loop.is_hole(); }));
}

} // namespace holes3d
