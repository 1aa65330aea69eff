#include "arguments.h"

#include <cmath>
#include <cstdio>

namespace holes3d::python {

double positive_number(const char* name, double value)
{
  if (!(std::isfinite(value) && value > 0)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    throw std::invalid_argument(std::string(name) + ": must be positive and finite, got " + text);
  }
  return value;
}

std::size_t positive_integer(const char* name, long long value)
{
  if (value < 1)
    throw std::invalid_argument(std::string(name) + ": must be at least 1, got " +
                                std::to_string(value));
  return static_cast<std::size_t>(value);
}

} // namespace holes3d::python
