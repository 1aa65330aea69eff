#include "input_bytes.h"

#include <holes3d/io/input_error.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace holes3d::io {

namespace {

constexpr std::uint64_t buffer_size = std::uint64_t(1) << 20;

} // namespace

// No larger than the file: a small file costs a small buffer. A take() fits, being within the
// file.
Input_bytes::Input_bytes(const std::string& path, std::istream& in, std::uint64_t size)
    : path_(path), in_(in), size_(size),
      buffer_(static_cast<std::size_t>(std::max<std::uint64_t>(1, std::min(size, buffer_size))))
{
}

void Input_bytes::refill(std::size_t wanted)
{
  if (wanted > left() || wanted > max_take)
    throw std::logic_error("Input_bytes: " + std::to_string(wanted) + " bytes wanted at byte " +
                           std::to_string(offset_) + ", " + std::to_string(left()) + " left");
  const std::size_t kept = end_ - begin_;
  std::memmove(buffer_.data(), buffer_.data() + begin_, kept);
  begin_ = 0;
  end_ = kept;
  // What the file still holds beyond the buffer, as its size said.
  const std::uint64_t unread = left() - kept;
  const std::size_t room =
      static_cast<std::size_t>(std::min<std::uint64_t>(buffer_.size() - end_, unread));
  if (room == 0)
    return;
  in_.read(buffer_.data() + end_, static_cast<std::streamsize>(room));
  const auto got = static_cast<std::size_t>(in_.gcount());
  end_ += got;
  if (got < room) {
    Input_location location;
    location.byte_offset = offset_ + end_;
    throw Input_error(path_,
                      in_.bad() ? "read error at byte " + std::to_string(offset_ + end_)
                                : "the file ends at byte " + std::to_string(offset_ + end_) +
                                      ", before its size of " + std::to_string(size_) +
                                      " bytes (changed while being read?)",
                      location);
  }
}

void Input_bytes::skip(std::uint64_t n)
{
  while (n > 0) {
    if (begin_ == end_)
      refill(1);
    const std::size_t step = static_cast<std::size_t>(std::min<std::uint64_t>(n, end_ - begin_));
    begin_ += step;
    offset_ += step;
    n -= step;
  }
}

bool Input_bytes::next_line(std::string& line, std::size_t max_length)
{
  line.clear();
  if (left() == 0)
    return false;
  while (left() > 0 && line.size() < max_length) {
    if (begin_ == end_)
      refill(1);
    const char* first = buffer_.data() + begin_;
    const std::size_t available = std::min(end_ - begin_, max_length - line.size());
    const auto* newline = static_cast<const char*>(std::memchr(first, '\n', available));
    const std::size_t length = newline ? static_cast<std::size_t>(newline - first) : available;
    line.append(first, length);
    const std::size_t consumed = newline ? length + 1 : length;
    begin_ += consumed;
    offset_ += consumed;
    if (newline)
      break;
  }
  return true;
}

} // namespace holes3d::io
