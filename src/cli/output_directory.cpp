#include "output_directory.h"

#include "arguments.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace holes3d::cli {

namespace fs = std::filesystem;

Output_directory::Output_directory(std::string path, const std::vector<std::string>& names)
    : path_(std::move(path)), names_(names)
{
  if (path_.empty())
    throw Usage_error("--out: empty directory name");
  std::error_code error;
  const fs::file_status status = fs::status(path_, error);
  if (fs::exists(status) && !fs::is_directory(status))
    throw Usage_error(path_ + ": exists and is not a directory; --out needs a directory");
  if (!fs::exists(status)) {
    fs::path missing = fs::path(path_).lexically_normal();
    if (!missing.has_filename()) // "dir/"
      missing = missing.parent_path();
    for (; !missing.empty() && !fs::exists(missing, error); missing = missing.parent_path())
      created_.push_back(missing.string());
    // Registered before they exist: an interruption in between finds nothing to remove.
    for (const std::string& directory : created_)
      created_removed_on_interruption_.push_back(std::make_unique<Removed_on_interruption>(
          directory, Removed_on_interruption::Kind::directory));
    fs::create_directories(path_, error);
    if (error) {
      discard();
      throw Usage_error(path_ + ": cannot create the output directory: " + error.message());
    }
  }
  // A constructor that throws runs no destructor: clean up here.
  try {
    lock();
    for (const std::string& name : names_)
      files_.push_back(std::make_unique<Output_file>((fs::path(path_) / name).string()));
  } catch (...) {
    discard();
    throw;
  }
}

Output_directory::~Output_directory()
{
  if (!published_)
    discard();
  if (lock_ >= 0)
    ::close(lock_);
}

void Output_directory::lock()
{
  lock_ = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_ < 0)
    throw Usage_error(path_ + ": cannot open the output directory: " + std::strerror(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) == 0)
    return;
  const int error = errno;
  if (error != EWOULDBLOCK)
    throw Usage_error(path_ + ": cannot lock the output directory: " + std::strerror(error));
  // The other run uses the directory now, even one this run created: it stays.
  created_.clear();
  created_removed_on_interruption_.clear();
  throw Usage_error(path_ +
                    ": another holes3d run is writing into this directory; wait until it ends "
                    "or choose another --out");
}

void Output_directory::discard() noexcept
{
  files_.clear();
  for (const std::string& directory : created_) {
    std::error_code error;
    fs::remove(directory, error); // removes only an empty directory
  }
  created_.clear();
  created_removed_on_interruption_.clear();
}

Output_file& Output_directory::file(const std::string& name)
{
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name)
      return *files_[i];
  throw std::logic_error("Output_directory: no file " + name);
}

void Output_directory::write(const std::string& name, const std::string& content)
{
  file(name).write(content);
}

void Output_directory::publish()
{
  // All files or none: an interruption waits until the last is renamed.
  const Interruption_deferred deferred;
  for (const std::unique_ptr<Output_file>& output : files_)
    output->publish();
  published_ = true;
  created_removed_on_interruption_.clear();
}

} // namespace holes3d::cli
