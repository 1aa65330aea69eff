#include <holes3d/tools/ground_truth.h>

#include <holes3d/io/input_file.h>

#include <holes3d/io/read_point_cloud.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace holes3d::tools {

namespace {

using Json = nlohmann::json;

constexpr const char* format_tag = "holebench-gt/1";

/// Field access that names the file and the field in every error.
class Reader
{
public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& detail) const { throw Input_error(path_, detail); }

  const Json& required(const Json& object, const char* key, const std::string& where) const
  {
    const auto found = object.find(key);
    if (found == object.end() || found->is_null())
      fail(where + "has no '" + key + "'");
    return *found;
  }

  /// The field, or null when absent.
  const Json& optional(const Json& object, const char* key) const
  {
    static const Json null;
    const auto found = object.find(key);
    return found == object.end() ? null : *found;
  }

  std::int64_t integer(const Json& value, const std::string& what) const
  {
    if (value.is_number_integer())
      return value.get<std::int64_t>();
    if (value.is_number_float()) {
      const double number = value.get<double>();
      if (number == std::floor(number) && std::abs(number) < 9e15)
        return static_cast<std::int64_t>(number);
    }
    fail(what + " is not an integer: " + value.dump());
  }

  double number(const Json& value, const std::string& what) const
  {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      fail(what + " is not a finite number: " + value.dump());
    return value.get<double>();
  }

  bool boolean(const Json& value, const std::string& what, bool absent) const
  {
    if (value.is_null())
      return absent;
    if (!value.is_boolean())
      fail(what + " is not true or false: " + value.dump());
    return value.get<bool>();
  }

  std::string text(const Json& value, const std::string& what) const
  {
    if (!value.is_string())
      fail(what + " is not a string: " + value.dump());
    return value.get<std::string>();
  }

  std::array<double, 3> vector(const Json& value, const std::string& what) const
  {
    if (!value.is_array() || value.size() != 3)
      fail(what + " is not an array of 3 numbers: " + value.dump());
    return {number(value[0], what), number(value[1], what), number(value[2], what)};
  }

private:
  std::string path_;
};

Json parse_file(const std::string& path)
{
  std::ifstream in = open_input_file(path);
  std::ostringstream content;
  content << in.rdbuf();
  try {
    return Json::parse(content.str());
  } catch (const Json::parse_error& parse_error) {
    throw Input_error(path, std::string("not valid JSON: ") + parse_error.what());
  }
}

Loop_type hole_type(const Reader& reader, const Json& value, const std::string& what)
{
  const std::string name = reader.text(value, what);
  Loop_type type = Loop_type::unknown;
  if (!parse_loop_type(name, type) || type == Loop_type::unknown)
    reader.fail(what + " is '" + name + "', not surface, physical or outer");
  return type;
}

Rim_role rim_role(const Reader& reader, const Json& value, const std::string& what)
{
  if (value.is_null())
    return Rim_role::boundary;
  const std::string name = reader.text(value, what);
  for (Rim_role role : {Rim_role::boundary, Rim_role::crease, Rim_role::optional, Rim_role::none})
    if (name == to_string(role))
      return role;
  reader.fail(what + " is '" + name + "', not boundary, crease, optional or none");
}

Ground_truth_hole read_hole(const Reader& reader, const Json& entry, std::size_t position,
                            std::size_t point_count)
{
  const std::string where = "holes[" + std::to_string(position) + "] ";
  if (!entry.is_object())
    reader.fail(where + "is not an object");
  Ground_truth_hole hole;
  hole.id = reader.integer(reader.required(entry, "id", where), where + "id");
  const std::string named = "hole " + std::to_string(hole.id) + " ";
  hole.type = hole_type(reader, reader.required(entry, "type", where), named + "type");

  const Json& rim = reader.required(entry, "rim", named);
  if (!rim.is_array())
    reader.fail(named + "rim is not an array");
  for (const Json& value : rim) {
    const std::int64_t id = reader.integer(value, named + "rim index");
    if (id < 0 || static_cast<std::size_t>(id) >= point_count)
      reader.fail(named + "rim index " + std::to_string(id) + " is out of range [0, " +
                  std::to_string(point_count - 1) + "]");
    hole.rim.push_back(static_cast<Point_id>(id));
  }

  const Json& accept = reader.optional(entry, "accept_types");
  if (!accept.is_null()) {
    if (!accept.is_array())
      reader.fail(named + "accept_types is not an array");
    for (const Json& value : accept) {
      Loop_type type = Loop_type::unknown;
      const std::string name = reader.text(value, named + "accept_types entry");
      if (!parse_loop_type(name, type))
        reader.fail(named + "accept_types has '" + name +
                    "', not surface, physical, outer or unknown");
      hole.accept_types.push_back(type);
    }
  }
  hole.rim_role = rim_role(reader, reader.optional(entry, "rim_role"), named + "rim_role");
  hole.optional = reader.boolean(reader.optional(entry, "optional"), named + "optional", false);
  const Json& shape = reader.optional(entry, "shape");
  if (shape.is_string())
    hole.shape = shape.get<std::string>();

  const Json& match = reader.optional(entry, "match");
  if (!match.is_null() && !match.is_object())
    reader.fail(named + "match is not an object");
  const Json empty = Json::object();
  const Json& how = match.is_null() ? empty : match;
  hole.match_by_rim =
      reader.boolean(reader.optional(how, "by_rim"), named + "match.by_rim", !hole.rim.empty());
  if (reader.boolean(reader.optional(how, "by_winding"), named + "match.by_winding", false)) {
    Winding_match winding;
    winding.center = reader.vector(reader.required(entry, "center", named), named + "center");
    winding.axis = reader.vector(reader.required(entry, "axis", named), named + "axis");
    if (winding.axis == std::array<double, 3>{0, 0, 0})
      reader.fail(named + "axis is zero");
    winding.max_radius = reader.number(reader.required(how, "winding_max_radius", named + "match "),
                                       named + "match.winding_max_radius");
    winding.max_axial = reader.number(reader.required(how, "winding_max_axial", named + "match "),
                                      named + "match.winding_max_axial");
    hole.match_by_winding = winding;
  }
  return hole;
}

} // namespace

bool parse_loop_type(const std::string& name, Loop_type& type)
{
  for (Loop_type candidate :
       {Loop_type::surface, Loop_type::physical, Loop_type::outer, Loop_type::unknown})
    if (name == to_string(candidate)) {
      type = candidate;
      return true;
    }
  return false;
}

Ground_truth_file read_ground_truth(const std::string& path)
{
  const Json json = parse_file(path);
  const Reader reader(path);
  if (!json.is_object())
    reader.fail("the ground truth is not a JSON object");
  const Json& format = reader.optional(json, "format");
  if (format != format_tag)
    reader.fail(std::string("format is ") + (format.is_null() ? "missing" : format.dump()) +
                ", expected \"" + format_tag + "\"");

  Ground_truth_file file;
  const std::int64_t points = reader.integer(reader.required(json, "n_points", ""), "n_points");
  if (points < 1)
    reader.fail("n_points is " + std::to_string(points) + ", expected at least 1");
  file.point_count = static_cast<std::size_t>(points);
  const Json& name = reader.optional(json, "name");
  if (name.is_string())
    file.ground_truth.name = name.get<std::string>();
  const Json& cloud = reader.optional(json, "cloud");
  if (!cloud.is_null())
    file.cloud = (std::filesystem::path(path).parent_path() / reader.text(cloud, "cloud")).string();

  const Json& holes = reader.required(json, "holes", "");
  if (!holes.is_array())
    reader.fail("holes is not an array");
  std::set<std::int64_t> ids;
  for (std::size_t i = 0; i < holes.size(); ++i) {
    Ground_truth_hole hole = read_hole(reader, holes[i], i, file.point_count);
    if (!ids.insert(hole.id).second)
      reader.fail("hole id " + std::to_string(hole.id) + " appears twice");
    file.ground_truth.holes.push_back(std::move(hole));
  }
  return file;
}

Ground_truth_scene read_ground_truth_scene(const std::string& path, const std::string& cloud)
{
  Ground_truth_file truth = read_ground_truth(path);
  Ground_truth_scene scene;
  scene.ground_truth = std::move(truth.ground_truth);
  scene.cloud = cloud.empty() ? truth.cloud : cloud;
  if (scene.cloud.empty())
    throw Input_error(path, "names no cloud; pass --cloud");
  scene.points = read_points(scene.cloud);
  if (scene.points.size() != truth.point_count)
    throw Input_error(scene.cloud, "has " + std::to_string(scene.points.size()) +
                                       " points but the ground truth " + path + " says " +
                                       std::to_string(truth.point_count));
  if (scene.points.size() < 2)
    throw Input_error(scene.cloud, "only 1 point; at least 2 are needed for a spacing");
  return scene;
}

} // namespace holes3d::tools
