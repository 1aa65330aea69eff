#include <holes3d/tools/detection_files.h>

#include <holes3d/io/input_file.h>
#include <holes3d/tools/ground_truth.h>

#include <holes3d/io/read_point_cloud.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace holes3d::tools {

namespace {

/// The tokens of each line (comments stripped, blanks and commas separating), with line numbers.
std::vector<std::pair<std::size_t, std::vector<std::string>>> read_lines(const std::string& path)
{
  std::ifstream in = open_input_file(path);
  std::vector<std::pair<std::size_t, std::vector<std::string>>> lines;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find('\0') != std::string::npos)
      throw Input_error(path, "line " + std::to_string(number) + " holds NUL bytes; expected text");
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::vector<std::string> tokens;
    std::string token;
    for (char c : line) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (!token.empty())
          tokens.push_back(std::move(token));
        token.clear();
      } else {
        token += c;
      }
    }
    if (!token.empty())
      tokens.push_back(std::move(token));
    if (!tokens.empty())
      lines.emplace_back(number, std::move(tokens));
  }
  return lines;
}

/// An index: optional sign, digits, optionally a point and zeros ("12.0").
Point_id parse_index(const std::string& token, std::size_t point_count, const std::string& path,
                     std::size_t line)
{
  const std::string where = "line " + std::to_string(line) + ": ";
  std::size_t position = 0;
  bool negative = false;
  if (position < token.size() && (token[position] == '+' || token[position] == '-'))
    negative = token[position++] == '-';
  const std::size_t first_digit = position;
  // Saturates far above any point count, so overflow cannot happen.
  constexpr std::size_t saturation = std::size_t(1) << 40;
  std::size_t value = 0;
  while (position < token.size() && std::isdigit(static_cast<unsigned char>(token[position]))) {
    value = std::min(saturation, value * 10 + static_cast<std::size_t>(token[position] - '0'));
    ++position;
  }
  bool valid = position > first_digit;
  if (valid && position < token.size() && token[position] == '.') {
    ++position;
    while (position < token.size() && token[position] == '0')
      ++position;
  }
  valid = valid && position == token.size();
  if (!valid)
    throw Input_error(path, where + "'" + token.substr(0, 40) + "' is not an integer index");
  if ((negative && value > 0) || value >= point_count)
    throw Input_error(
        path, where + "index " + (negative ? "-" : "") +
                  (value == saturation ? token.substr(first_digit, 40) : std::to_string(value)) +
                  " is out of range [0, " + std::to_string(point_count - 1) + "]");
  return static_cast<Point_id>(value);
}

} // namespace

std::vector<Point_id> read_boundary_file(const std::string& path, std::size_t point_count,
                                         std::vector<std::string>& warnings)
{
  std::vector<Point_id> ids;
  for (const auto& [line, tokens] : read_lines(path))
    for (const std::string& token : tokens)
      ids.push_back(parse_index(token, point_count, path, line));
  if (ids.empty())
    warnings.push_back(path + ": no indices (empty detection)");
  const std::size_t read = ids.size();
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() < read)
    warnings.push_back(path + ": " + std::to_string(read - ids.size()) +
                       " duplicate indices ignored");
  return ids;
}

std::vector<Scored_loop> loops_file_lines(const Detection& detection)
{
  std::vector<Scored_loop> lines;
  for (const Detected_loop& loop : detection.loops)
    lines.push_back({loop.type, loop.boundary().vertices});
  for (const std::vector<Point_id>& border : detection.open_outer_borders)
    lines.push_back({Loop_type::outer, border});
  return lines;
}

std::vector<Scored_loop> read_loops_file(const std::string& path, std::size_t point_count,
                                         std::vector<std::string>& warnings)
{
  std::vector<Scored_loop> loops;
  for (const auto& [line, tokens] : read_lines(path)) {
    std::string name = tokens.front();
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    Scored_loop loop;
    if (!parse_loop_type(name, loop.type))
      throw Input_error(path, "line " + std::to_string(line) + ": first token '" +
                                  tokens.front().substr(0, 40) +
                                  "' is not a loop type (surface|physical|outer|unknown)");
    for (std::size_t i = 1; i < tokens.size(); ++i)
      loop.vertices.push_back(parse_index(tokens[i], point_count, path, line));
    if (loop.vertices.size() >= 2 && loop.vertices.back() == loop.vertices.front())
      loop.vertices.pop_back();
    if (loop.vertices.empty())
      throw Input_error(path, "line " + std::to_string(line) + ": the loop has no point indices");
    if (loop.vertices.size() < 3)
      warnings.push_back(path + ": line " + std::to_string(line) + ": loop with only " +
                         std::to_string(loop.vertices.size()) + " point(s)");
    loops.push_back(std::move(loop));
  }
  if (loops.empty())
    warnings.push_back(path + ": no loops (empty detection)");
  return loops;
}

Detection_files read_detection_directory(const std::string& directory, std::size_t point_count,
                                         std::vector<std::string>& warnings)
{
  const std::filesystem::path path(directory);
  std::error_code error;
  if (!std::filesystem::is_directory(path, error))
    throw Input_error(directory, "not a directory");
  const std::string boundary_path = (path / boundary_file_name).string();
  const std::string loops_path = (path / loops_file_name).string();
  const bool has_boundary = std::filesystem::exists(boundary_path, error);
  const bool has_loops = std::filesystem::exists(loops_path, error);
  if (!has_boundary && !has_loops)
    throw Input_error(directory, std::string("holds neither ") + boundary_file_name + " nor " +
                                     loops_file_name);
  Detection_files files;
  if (has_boundary)
    files.boundary = read_boundary_file(boundary_path, point_count, warnings);
  if (has_loops)
    files.loops = read_loops_file(loops_path, point_count, warnings);
  return files;
}

} // namespace holes3d::tools
