// Opening a file the user names as input, with the reason when it cannot be read.
#ifndef HOLES3D_IO_INPUT_FILE_H
#define HOLES3D_IO_INPUT_FILE_H

#include <fstream>
#include <string>

namespace holes3d {

/// The regular file at `path`, opened in binary mode.
/// \throws holes3d::Input_error "no such file", "not a regular file" or "cannot be opened".
std::ifstream open_input_file(const std::string& path);

} // namespace holes3d

#endif // HOLES3D_IO_INPUT_FILE_H
