#include "output_file.h"

#include "arguments.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace holes3d::cli {

namespace {

Usage_error failure(const std::string& path, const std::string& what, int error)
{
  return Usage_error(path + ": " + what + ": " + std::strerror(error));
}

} // namespace

Output_file::Output_file(std::string path) : path_(std::move(path))
{
  if (path_.empty())
    throw Usage_error("--out: empty file name");
  std::error_code error;
  if (std::filesystem::is_directory(path_, error))
    throw Usage_error(path_ + ": is a directory; --out needs a file name");
  std::vector<char> name(path_.begin(), path_.end());
  for (char c : std::string(".tmp-XXXXXX"))
    name.push_back(c);
  name.push_back('\0');
  descriptor_ = ::mkstemp(name.data());
  if (descriptor_ < 0)
    throw failure(path_, "cannot create the output file", errno);
  temporary_ = name.data();
  try {
    removed_on_interruption_.emplace(temporary_, Removed_on_interruption::Kind::file);
  } catch (...) {
    ::close(descriptor_);
    std::remove(temporary_.c_str());
    throw;
  }
  // mkstemp creates the file private (0600); give it the permissions a plain open would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(descriptor_, 0666 & ~mask);
}

Output_file::~Output_file()
{
  if (descriptor_ >= 0)
    ::close(descriptor_);
  if (!temporary_.empty())
    std::remove(temporary_.c_str());
}

void Output_file::commit(const std::string& content)
{
  write(content);
  publish();
}

void Output_file::write(const std::string& content)
{
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(descriptor_, data, left);
    if (written < 0 && errno == EINTR)
      continue;
    if (written <= 0)
      throw failure(path_, "write failed", written < 0 ? errno : EIO);
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  const int descriptor = std::exchange(descriptor_, -1);
  if (::close(descriptor) != 0)
    throw failure(path_, "write failed", errno);
}

void Output_file::publish()
{
  if (descriptor_ >= 0)
    throw std::logic_error("Output_file::publish: " + path_ + " was not written");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw failure(path_, "cannot rename the temporary file over it", errno);
  temporary_.clear();
  removed_on_interruption_.reset();
}

} // namespace holes3d::cli
