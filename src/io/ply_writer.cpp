#include <holes3d/io/ply_writer.h>

#include <cstring>
#include <stdexcept>

namespace holes3d {

namespace {

const char* type_name(Ply_writer::Type type)
{
  switch (type) {
  case Ply_writer::Type::float32:
    return "float";
  case Ply_writer::Type::uint8:
    return "uchar";
  case Ply_writer::Type::int32:
    return "int";
  }
  return "?";
}

std::size_t type_size(Ply_writer::Type type)
{
  return type == Ply_writer::Type::uint8 ? 1 : 4;
}

void append_little_endian(std::string& data, std::uint32_t value)
{
  for (int shift = 0; shift < 32; shift += 8)
    data += static_cast<char>((value >> shift) & 0xffu);
}

} // namespace

Ply_writer::Ply_writer(std::size_t vertices, const std::vector<std::string>& comments,
                       std::vector<Property> properties)
    : properties_(std::move(properties)), vertices_(vertices)
{
  data_ = "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& comment : comments)
    data_ += "comment " + comment + "\n";
  data_ += "element vertex " + std::to_string(vertices) + "\n";
  std::size_t row_bytes = 0;
  for (const Property& property : properties_) {
    data_ += std::string("property ") + type_name(property.type) + " " + property.name + "\n";
    row_bytes += type_size(property.type);
  }
  data_ += "end_header\n";
  data_.reserve(data_.size() + vertices * row_bytes);
}

void Ply_writer::check_next(Type type)
{
  if (properties_.empty() || values_ >= vertices_ * properties_.size() ||
      properties_[values_ % properties_.size()].type != type)
    throw std::logic_error("Ply_writer: value " + std::to_string(values_) +
                           " does not match the declared properties");
  ++values_;
}

void Ply_writer::add_float(float value)
{
  check_next(Type::float32);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  append_little_endian(data_, bits);
}

void Ply_writer::add_uint8(std::uint8_t value)
{
  check_next(Type::uint8);
  data_ += static_cast<char>(value);
}

void Ply_writer::add_int32(std::int32_t value)
{
  check_next(Type::int32);
  append_little_endian(data_, static_cast<std::uint32_t>(value));
}

std::string Ply_writer::bytes() const
{
  if (values_ != vertices_ * properties_.size())
    throw std::logic_error("Ply_writer: " + std::to_string(values_) + " values for " +
                           std::to_string(vertices_) + " rows of " +
                           std::to_string(properties_.size()) + " properties");
  return data_;
}

} // namespace holes3d
