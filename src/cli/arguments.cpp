#include "arguments.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>
#include <utility>

namespace holes3d::cli {

namespace {

std::string quoted(const std::string& text)
{
  return "'" + text + "'";
}

} // namespace

double parse_finite_number(const std::string& option, const std::string& text)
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
  return value;
}

double parse_positive_number(const std::string& option, const std::string& text)
{
  const double value = parse_finite_number(option, text);
  if (!(value > 0))
    throw Usage_error(option + ": must be positive, got " + quoted(text));
  return value;
}

double parse_non_negative_number(const std::string& option, const std::string& text)
{
  const double value = parse_finite_number(option, text);
  if (!(value >= 0))
    throw Usage_error(option + ": must be at least 0, got " + quoted(text));
  return value;
}

double parse_byte_count(const std::string& option, const std::string& text)
{
  static const std::pair<char, double> units[] = {
      {'k', 1e3}, {'K', 1e3}, {'M', 1e6}, {'G', 1e9}, {'T', 1e12}};
  std::string number = text;
  if (number.size() > 1 && number.back() == 'B')
    number.pop_back();
  double unit = 1;
  for (const auto& [suffix, factor] : units)
    if (number.size() > 1 && number.back() == suffix) {
      number.pop_back();
      unit = factor;
      break;
    }
  const auto refuse = [&] {
    return Usage_error(option + ": expected a positive number of bytes such as 8G, 500M or 2e9, " +
                       "got " + quoted(text));
  };
  double bytes = 0;
  try {
    bytes = parse_positive_number(option, number) * unit;
  } catch (const Usage_error&) {
    throw refuse();
  }
  if (!std::isfinite(bytes))
    throw refuse();
  return bytes;
}

double parse_fraction(const std::string& option, const std::string& text)
{
  const double value = parse_finite_number(option, text);
  if (!(value >= 0 && value <= 1))
    throw Usage_error(option + ": must be between 0 and 1, got " + quoted(text));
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

std::size_t parse_choice(const std::string& option, const std::string& text,
                         const std::vector<std::string>& names)
{
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == text)
      return i;
    list += (i == 0 ? "" : ", ") + names[i];
  }
  throw Usage_error(option + ": must be one of " + list + "; got " + quoted(text));
}

} // namespace holes3d::cli
