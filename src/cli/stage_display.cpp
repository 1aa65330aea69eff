#include "stage_display.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>

#include <unistd.h>

namespace holes3d::cli {

namespace {

std::string describe(const std::string& stage)
{
  static const std::map<std::string, std::string> descriptions = {
      {"read", "reading the cloud"},
      {"order", "ordering the points along a Hilbert curve"},
      {"nearest", "finding the nearest neighbours"},
      {"estimate", "checking the size of the graph"},
      {"neighborhood", "building the neighbourhood graph"},
      {"normals", "estimating normals"},
      {"criteria", "computing the boundary probabilities"},
      {"rips", "building the Rips complex"},
      {"persistence", "computing persistence"},
      {"cycles", "extracting the minimal cycles"},
      {"boundaries", "extracting the minimal cycles"},
      {"boundary_graph", "building the boundary graph"},
      {"loops", "extracting the boundary loops"},
      {"metrics", "measuring the loops"},
      {"classification", "classifying the holes"},
      {"write", "writing the results"}};
  const auto found = descriptions.find(stage);
  return found == descriptions.end() ? stage : found->second;
}

} // namespace

Progress_callback stage_display(bool quiet)
{
  if (quiet || !::isatty(STDERR_FILENO))
    return {};
  // A line per stage and per percent it advances (a long stage reports as it goes).
  return [last = std::string(), last_percent = -1L](const std::string& stage,
                                                    double fraction) mutable {
    const long percent = std::lround(100 * fraction);
    if (stage != "done" && (stage != last || percent != last_percent))
      std::cerr << "holes3d: " << describe(stage) << " (" << percent << " %)..." << std::endl;
    last = stage;
    last_percent = percent;
    return true;
  };
}

} // namespace holes3d::cli
