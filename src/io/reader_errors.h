// The errors the readers raise about a place in a file, and the checks of the values they read.
#ifndef HOLES3D_IO_READER_ERRORS_H
#define HOLES3D_IO_READER_ERRORS_H

#include <holes3d/io/input_error.h>

#include <array>
#include <cstdint>
#include <string>

namespace holes3d::io {

using Coordinates = std::array<double, 3>;

extern const char* const axis_names[3];   // x, y, z
extern const char* const normal_names[3]; // nx, ny, nz

/// The place as a message gives it: "vertex 3 (line 12)", "point 2 (byte 80)",
/// "element 'face' item 3 (byte 200)", "line 5" or "byte 7" (the line when there is one).
std::string place(const Input_location& location);

/// Throws Input_error(path, place(location) + ": " + problem, location).
[[noreturn]] void fail_at(const std::string& path, const Input_location& location,
                          const std::string& problem);

/// "<place>: coordinate y is NaN" unless all three coordinates are finite.
void check_finite(const std::string& path, const Input_location& location, const Coordinates& p);

/// A normal must give a direction: finite and not zero.
void check_normal(const std::string& path, const Input_location& location, const Coordinates& n);

/// At most 2^32 - 1 points: 32-bit point ids name them all.
void check_point_count(const std::string& path, std::uint64_t count);

} // namespace holes3d::io

#endif // HOLES3D_IO_READER_ERRORS_H
