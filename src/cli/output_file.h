// An output file written atomically: a temporary beside the target, renamed over it on commit,
// removed otherwise (also when the process is interrupted). Creating the temporary first proves the
// path writable before any work.
#ifndef HOLES3D_CLI_OUTPUT_FILE_H
#define HOLES3D_CLI_OUTPUT_FILE_H

#include "interruption.h"

#include <optional>
#include <string>

namespace holes3d::cli {

class Output_file
{
public:
  /// Creates the temporary "<path>.tmp-XXXXXX".
  /// \throws Usage_error if the path is a directory or its directory is not writable.
  explicit Output_file(std::string path);
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  /// Removes the temporary unless committed.
  ~Output_file();

  const std::string& path() const { return path_; }
  /// write(content), then publish().
  void commit(const std::string& content);
  /// Writes `content` to the temporary and closes it (once).
  /// \throws Usage_error on a write failure (disk full, ...).
  void write(const std::string& content);
  /// Renames the written temporary to path(): apart, so that several files can all be written
  /// before any replaces an earlier result.
  /// \throws Usage_error on a rename failure.
  void publish();

private:
  std::string path_;
  std::string temporary_;
  int descriptor_ = -1;
  std::optional<Removed_on_interruption> removed_on_interruption_;
};

} // namespace holes3d::cli

#endif // HOLES3D_CLI_OUTPUT_FILE_H
