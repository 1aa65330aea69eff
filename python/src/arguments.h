// Keyword arguments checked with the command line's words, named as in Python.
#ifndef HOLES3D_PYTHON_ARGUMENTS_H
#define HOLES3D_PYTHON_ARGUMENTS_H

#include <holes3d/core/option_choices.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace holes3d::python {

/// \throws std::invalid_argument (ValueError) naming `name` unless value is finite and > 0.
double positive_number(const char* name, double value);

/// \throws std::invalid_argument (ValueError) naming `name` unless value >= 1.
std::size_t positive_integer(const char* name, long long value);

/// The choice of an enum option (Option_choices) named `text`.
/// \throws std::invalid_argument (ValueError) naming `name` and listing the names.
template <class Enum>
Enum parse_choice(const char* name, const std::string& text)
{
  if (const std::optional<Enum> value = choice_value<Enum>(text))
    return *value;
  throw std::invalid_argument(std::string(name) + ": must be one of " + choice_names<Enum>(", ") +
                              "; got '" + text + "'");
}

} // namespace holes3d::python

#endif // HOLES3D_PYTHON_ARGUMENTS_H
