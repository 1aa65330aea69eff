// The evaluate command: boundary, hole, classification and closure scores of a detection
// against ground truth, either a holebench ground-truth file and a detect output directory, or
// a reference mesh whose border cycles are the truth (the detection is then run here).
#ifndef HOLES3D_CLI_EVALUATE_H
#define HOLES3D_CLI_EVALUATE_H

#include <holes3d/core/detection_options.h>
#include <holes3d/tools/evaluation.h>

#include <cstddef>
#include <string>

namespace holes3d::cli {

struct Evaluate_options
{
  /// --gt mode: the ground-truth file, the detection's directory (boundary.txt and / or
  /// loops.txt) and the cloud (empty: the one the ground truth names).
  std::string ground_truth;
  std::string detected;
  std::string cloud;
  /// --reference mode: the mesh, and the cloud made from it (0 samples: its vertices).
  std::string reference;
  std::size_t samples = 0;
  /// The detection run on the reference cloud (neighborhood.epsilon 0: the default radius).
  Detection_options detection;
  tools::Evaluation_options evaluation;
  bool quiet = false;
};

/// Runs evaluate: a table on stderr (unless quiet), one JSON line on stdout with the keys of
/// ../shared/eval/score.py's summary.
/// \throws holes3d::Input_error or Usage_error for bad input (exit code 2).
void run_evaluate(const Evaluate_options& options);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_EVALUATE_H
