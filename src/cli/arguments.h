// Command-line values checked with messages that name the option: CLI11 would accept "nan" for a
// double and print its own wording for the rest.
#ifndef HOLES3D_CLI_ARGUMENTS_H
#define HOLES3D_CLI_ARGUMENTS_H

#include <holes3d/core/option_choices.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace holes3d::cli {

/// Bad parameters or an unusable output path: exit code 2, what() is printed after
/// "holes3d: error: ".
class Usage_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Any finite number (a leading '+' allowed): rejects NaN, infinities and trailing text.
/// \throws Usage_error naming `option`.
double parse_finite_number(const std::string& option, const std::string& text);

/// A positive finite number: rejects 0, negatives, NaN, infinities and trailing text.
/// \throws Usage_error naming `option`.
double parse_positive_number(const std::string& option, const std::string& text);

/// A finite number >= 0: rejects negatives, NaN, infinities and trailing text.
/// \throws Usage_error naming `option`.
double parse_non_negative_number(const std::string& option, const std::string& text);

/// An integer >= 1 (no sign, no fraction, no exponent).
/// \throws Usage_error naming `option`.
std::size_t parse_positive_integer(const std::string& option, const std::string& text);

/// A positive number of bytes, with an optional decimal suffix k, M, G or T (x 1e3, 1e6, 1e9,
/// 1e12; "B" after it allowed): "8G", "500MB", "2e9".
/// \throws Usage_error naming `option`.
double parse_byte_count(const std::string& option, const std::string& text);

/// A finite number in [0, 1].
/// \throws Usage_error naming `option`.
double parse_fraction(const std::string& option, const std::string& text);

/// The position of `text` in `names` (exact match).
/// \throws Usage_error naming `option` and listing the names.
std::size_t parse_choice(const std::string& option, const std::string& text,
                         const std::vector<std::string>& names);

/// The choice of an enum option (Option_choices) named `text`.
/// \throws Usage_error naming `option` and listing the names.
template <class Enum>
Enum parse_option_choice(const std::string& option, const std::string& text)
{
  std::vector<std::string> names;
  for (const Option_choice<Enum>& choice : Option_choices<Enum>::all)
    names.emplace_back(choice.name);
  return Option_choices<Enum>::all[parse_choice(option, text, names)].value;
}

} // namespace holes3d::cli

#endif // HOLES3D_CLI_ARGUMENTS_H
