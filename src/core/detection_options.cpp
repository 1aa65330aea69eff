#include <holes3d/core/detection_options.h>
#include <holes3d/core/option_choices.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace holes3d {

const char* to_string(Detection_method method)
{
  return choice_name(method);
}
const char* to_string(Boundary_kind kind)
{
  return choice_name(kind);
}
const char* to_string(Hole_plane plane)
{
  return choice_name(plane);
}
const char* to_string(Patch_rule rule)
{
  return choice_name(rule);
}
const char* to_string(Chain_rule rule)
{
  return choice_name(rule);
}
const char* to_string(Rim_normals normals)
{
  return choice_name(normals);
}

void check_detection_options(const Detection_options& options, const char* function)
{
  const auto check = [function](bool valid, const char* name, const char* range, double value) {
    if (!valid)
      throw std::invalid_argument(std::string(function) + ": " + name + " must be " + range +
                                  ", got " + std::to_string(value));
  };
  check(options.threshold >= 0 && options.threshold <= 1, "threshold", "in [0, 1]",
        options.threshold);
  check(options.outer_occupancy >= 0 && options.outer_occupancy <= 1, "outer_occupancy",
        "in [0, 1]", options.outer_occupancy);
  check(options.structured_link_threshold >= 0 && options.structured_link_threshold <= 1,
        "structured_link_threshold", "in [0, 1]", options.structured_link_threshold);
  check(options.notch_fraction >= 0 && options.notch_fraction <= 1, "notch_fraction", "in [0, 1]",
        options.notch_fraction);
  for (const auto& [value, name] :
       {std::pair{options.min_hole_radius_factor, "min_hole_radius_factor"},
        std::pair{options.rimless_min_radius_factor, "rimless_min_radius_factor"},
        std::pair{options.open_chain_factor, "open_chain_factor"},
        std::pair{options.chain_cover_factor, "chain_cover_factor"},
        std::pair{options.rim_band_factor, "rim_band_factor"},
        std::pair{options.structured_sampling_irregularity, "structured_sampling_irregularity"}})
    check(std::isfinite(value) && value >= 0, name, "finite and >= 0", value);
}

} // namespace holes3d
