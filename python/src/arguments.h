// Keyword arguments checked with the command line's words, named as in Python.
#ifndef HOLES3D_PYTHON_ARGUMENTS_H
#define HOLES3D_PYTHON_ARGUMENTS_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace holes3d::python {

/// \throws std::invalid_argument (ValueError) naming `name` unless value is finite and > 0.
double positive_number(const char* name, double value);

/// \throws std::invalid_argument (ValueError) naming `name` unless value >= 1.
std::size_t positive_integer(const char* name, long long value);

/// The value of `values` whose name (as the core's to_string spells it) is `text`.
/// \throws std::invalid_argument (ValueError) naming `name` and listing the names.
template <class Enum>
Enum parse_choice(const char* name, const std::string& text, const std::vector<Enum>& values)
{
  std::string list;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (text == to_string(values[i]))
      return values[i];
    list += (i == 0 ? "" : ", ") + std::string(to_string(values[i]));
  }
  throw std::invalid_argument(std::string(name) + ": must be one of " + list + "; got '" + text +
                              "'");
}

} // namespace holes3d::python

#endif // HOLES3D_PYTHON_ARGUMENTS_H
