// A directory of output files replaced together: every file is first written under a temporary
// name, and only when all are written are they renamed over the previous results. A failed run
// leaves no temporary, no half-written set, and no directory it created; nor does an interrupted
// one (interruption.h). One run at a time writes a directory: a second one is refused (a lock on
// the directory, released when the process ends however it ends), so sets never mix.
#ifndef HOLES3D_CLI_OUTPUT_DIRECTORY_H
#define HOLES3D_CLI_OUTPUT_DIRECTORY_H

#include "output_file.h"

#include <memory>
#include <string>
#include <vector>

namespace holes3d::cli {

class Output_directory
{
public:
  /// Creates `path` (and missing parents) unless it is a directory, locks it, and creates the
  /// temporaries of `names` in it: a path that cannot be written, or that another run is
  /// writing, fails here, before any work.
  /// \throws Usage_error
  Output_directory(std::string path, const std::vector<std::string>& names);
  Output_directory(const Output_directory&) = delete;
  Output_directory& operator=(const Output_directory&) = delete;
  /// Unless published: removes the temporaries, then the directories this object created if
  /// they are empty.
  ~Output_directory();

  const std::string& path() const { return path_; }
  /// Writes the file `name` (one of the constructor's names) to its temporary.
  /// \throws Usage_error on a write failure.
  void write(const std::string& name, const std::string& content);
  /// Renames every temporary to its file.
  /// \throws std::logic_error if a file was not written, Usage_error on a rename failure.
  void publish();

private:
  Output_file& file(const std::string& name);
  // Takes the directory's lock, without waiting.
  void lock();
  void discard() noexcept;

  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<Output_file>> files_;
  // Deepest first.
  std::vector<std::string> created_;
  std::vector<std::unique_ptr<Removed_on_interruption>> created_removed_on_interruption_;
  int lock_ = -1; // descriptor of the directory, holding its flock
  bool published_ = false;
};

} // namespace holes3d::cli

#endif // HOLES3D_CLI_OUTPUT_DIRECTORY_H
