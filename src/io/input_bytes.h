// A file read forwards through one buffer. The offset of every byte and the number of bytes left
// are known, so that a count read from the file is checked against what is left before anything
// is allocated for it, and every error can say where it is.
#ifndef HOLES3D_IO_INPUT_BYTES_H
#define HOLES3D_IO_INPUT_BYTES_H

#include <cstddef>
#include <cstdint>
#include <istream>
#include <limits>
#include <string>
#include <vector>

namespace holes3d::io {

class Input_bytes
{
public:
  /// The largest take().
  static constexpr std::size_t max_take = 1 << 16;

  /// `in` at offset 0 of the file `path` of `size` bytes.
  Input_bytes(const std::string& path, std::istream& in, std::uint64_t size);

  const std::string& path() const { return path_; }
  /// Offset of the next byte from the start of the file.
  std::uint64_t offset() const { return offset_; }
  /// Bytes from offset() to the end of the file.
  std::uint64_t left() const { return size_ - offset_; }

  /// The next n <= max_take bytes, valid until the next call; the caller has checked that
  /// left() >= n.
  const unsigned char* take(std::size_t n)
  {
    if (end_ - begin_ < n)
      refill(n);
    const auto* bytes = reinterpret_cast<const unsigned char*>(buffer_.data() + begin_);
    begin_ += n;
    offset_ += n;
    return bytes;
  }
  /// Skips n <= left() bytes.
  void skip(std::uint64_t n);
  /// The next line without its '\n' (a '\r' before it stays: the tokenizer drops it), or its
  /// first `max_length` bytes, the rest being the next line; false when no byte is left.
  bool next_line(std::string& line,
                 std::size_t max_length = std::numeric_limits<std::size_t>::max());

private:
  // Keeps the unread bytes and reads until at least `wanted` are buffered (or none is left).
  // \throws Input_error if the file ends before its size said.
  void refill(std::size_t wanted);

  std::string path_;
  std::istream& in_;
  std::uint64_t size_;
  std::uint64_t offset_ = 0;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
};

} // namespace holes3d::io

#endif // HOLES3D_IO_INPUT_BYTES_H
