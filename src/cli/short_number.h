// A figure for a message: a few significant digits, no trailing noise.
#ifndef HOLES3D_CLI_SHORT_NUMBER_H
#define HOLES3D_CLI_SHORT_NUMBER_H

#include <cstdio>
#include <string>

namespace holes3d::cli {

/// `value` with `significant` significant digits (printf's %g).
inline std::string short_number(double value, int significant = 3)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", significant, value);
  return text;
}

} // namespace holes3d::cli

#endif // HOLES3D_CLI_SHORT_NUMBER_H
