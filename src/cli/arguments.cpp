#include "arguments.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace holes3d::cli {

namespace {

std::string quoted(const std::string& text)
{
  return "'" + text + "'";
}

} // namespace

double parse_positive_number(const std::string& option, const std::string& text)
{
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+')
    ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    throw Usage_error(option + ": " + quoted(text) + " is out of the range of a double");
  if (error != std::errc() || end != last || first == last)
    throw Usage_error(option + ": " + quoted(text) + " is not a number");
  if (!std::isfinite(value))
    throw Usage_error(option + ": must be a finite number, got " + quoted(text));
  if (!(value > 0))
    throw Usage_error(option + ": must be positive, got " + quoted(text));
  return value;
}

std::size_t parse_positive_integer(const std::string& option, const std::string& text)
{
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+')
    ++first;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    throw Usage_error(option + ": " + quoted(text) + " is too large");
  if (error != std::errc() || end != last || first == last)
    throw Usage_error(option + ": must be an integer >= 1, got " + quoted(text));
  if (value == 0)
    throw Usage_error(option + ": must be at least 1, got " + quoted(text));
  return static_cast<std::size_t>(value);
}

} // namespace holes3d::cli
