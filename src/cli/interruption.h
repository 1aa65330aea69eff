// SIGINT and SIGTERM: an interrupted run leaves no output behind. The handler removes the
// temporaries and the directories a run has registered, prints "holes3d: interrupted" and ends
// the process by the signal (exit status 128 + signal: 130, 143). While a set of files is being
// renamed into place the signal waits, so that an interruption never leaves half a set.
#ifndef HOLES3D_CLI_INTERRUPTION_H
#define HOLES3D_CLI_INTERRUPTION_H

#include <cstddef>
#include <string>

namespace holes3d::cli {

/// Installs the handlers (once, at the start of main), and ignores SIGXFSZ so that a write
/// beyond the file-size limit fails like a full disk.
void install_interruption_handlers();

/// A path removed if the process is interrupted, until released: a file, or a directory
/// (removed only when empty, after the files). Registered from the main thread only.
class Removed_on_interruption
{
public:
  enum class Kind { file, directory };
  /// \throws std::logic_error if too many paths are registered at once or the path is too long
  ///         (neither happens with file names the system accepts).
  Removed_on_interruption(const std::string& path, Kind kind);
  Removed_on_interruption(const Removed_on_interruption&) = delete;
  Removed_on_interruption& operator=(const Removed_on_interruption&) = delete;
  ~Removed_on_interruption() { release(); }
  /// The path is no longer removed (it was published, or removed by its owner).
  void release() noexcept;

private:
  std::size_t slot_;
  bool released_ = false;
};

/// Writes `message` to stderr and ends the process with `status`, after removing what is
/// registered as an interruption does; from any thread. Returns false, doing nothing, while a
/// set of files is being published (Interruption_deferred): the caller may try again later.
bool end_run(int status, const std::string& message) noexcept;

/// While alive, a signal only is noted; the destructor then acts on it.
class Interruption_deferred
{
public:
  Interruption_deferred();
  Interruption_deferred(const Interruption_deferred&) = delete;
  Interruption_deferred& operator=(const Interruption_deferred&) = delete;
  ~Interruption_deferred();
};

} // namespace holes3d::cli

#endif // HOLES3D_CLI_INTERRUPTION_H
