#include "generate.h"

#include "arguments.h"
#include "output_file.h"

#include <holes3d/tools/synthetic_scenes.h>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace holes3d::cli {

using namespace holes3d::tools;

namespace {

using Json = nlohmann::ordered_json;

/// At most this many samples of each true rim curve go into the ground truth.
constexpr std::size_t curve_sample_limit = 400;

std::vector<std::string> kind_names()
{
  std::vector<std::string> names;
  for (Scene_kind kind : scene_kinds())
    names.emplace_back(to_string(kind));
  return names;
}

/// An integer >= 0 (no sign, no fraction, no exponent).
std::uint64_t parse_natural(const std::string& option, const std::string& text)
{
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), last, value);
  if (error == std::errc::result_out_of_range)
    throw Usage_error(option + ": '" + text + "' is too large (at most 2^64 - 1)");
  if (error != std::errc() || end != last || text.empty())
    throw Usage_error(option + ": must be an integer >= 0, got '" + text + "'");
  return value;
}

std::vector<std::string> sampling_names()
{
  std::vector<std::string> names;
  for (Scene_sampling sampling : scene_samplings())
    names.emplace_back(to_string(sampling));
  return names;
}

bool ends_with(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void append_float(std::string& bytes, double value)
{
  const float f = static_cast<float>(value);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  for (int shift = 0; shift < 32; shift += 8) // little-endian whatever the host
    bytes.push_back(static_cast<char>((bits >> shift) & 0xffu));
}

std::string ply_bytes(const Scene& scene, const std::string& comment, bool with_normals)
{
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment " << comment << "\nelement vertex "
         << scene.points.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_normals)
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  header << "end_header\n";
  std::string bytes = header.str();
  bytes.reserve(bytes.size() + scene.points.size() * (with_normals ? 24 : 12));
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    for (double c : scene.points[i])
      append_float(bytes, c);
    if (with_normals)
      for (double c : scene.normals[i])
        append_float(bytes, c);
  }
  return bytes;
}

double round_to(double value, double scale)
{
  return std::round(value * scale) / scale;
}

Json vector_json(const std::array<double, 3>& v, double scale = 1e6)
{
  return Json::array({round_to(v[0], scale), round_to(v[1], scale), round_to(v[2], scale)});
}

Json hole_json(const Scene_hole& hole)
{
  Json types = Json::array();
  for (Loop_type type : hole.accept_types)
    types.push_back(to_string(type));
  Json j;
  j["id"] = hole.id;
  j["type"] = to_string(hole.type);
  j["accept_types"] = types;
  j["shape"] = hole.shape;
  j["center"] = vector_json(hole.center);
  j["axis"] = vector_json(hole.axis);
  j["radius"] = hole.radius ? Json(*hole.radius) : Json(nullptr);
  j["rim_role"] = to_string(hole.rim_role);
  j["n_rim"] = hole.rim.size();
  j["rim"] = hole.rim;
  Json match;
  match["by_rim"] = hole.match_by_rim;
  match["by_winding"] = hole.match_by_winding.has_value();
  if (hole.match_by_winding) {
    match["winding_max_radius"] = round_to(hole.match_by_winding->max_radius, 1e6);
    match["winding_max_axial"] = round_to(hole.match_by_winding->max_axial, 1e6);
  }
  j["match"] = match;
  if (!hole.curve.empty()) {
    j["n_curve_samples"] = hole.curve.size();
    Json samples = Json::array();
    const std::size_t count = std::min(hole.curve.size(), curve_sample_limit);
    for (std::size_t i = 0; i < count; ++i)
      samples.push_back(vector_json(hole.curve[i * hole.curve.size() / count], 1e5));
    j["curve_sample"] = samples;
  }
  if (!hole.note.empty())
    j["note"] = hole.note;
  return j;
}

std::string format(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// The command that makes the scene, with the options that differ from the kind's defaults
/// (points, noise and seed have keys of their own).
std::string generator_command(const Scene& scene)
{
  const Scene_options& options = scene.options;
  const Scene_options defaults = default_scene_options(scene.kind);
  std::string command = std::string("holes3d generate ") + to_string(scene.kind);
  if (options.sampling != defaults.sampling)
    command += std::string(" --sampling ") + to_string(options.sampling);
  const std::pair<const char*, std::optional<double> Scene_options::*> numbers[] = {
      {"--view-angle", &Scene_options::view_angle},
      {"--perspective", &Scene_options::perspective},
      {"--thickness", &Scene_options::thickness},
      {"--bend", &Scene_options::bend}};
  for (const auto& [flag, member] : numbers)
    if (options.*member && options.*member != defaults.*member)
      command += std::string(" ") + flag + " " + format(*(options.*member));
  if (options.holes && options.holes != defaults.holes)
    command += " --holes " + std::to_string(*options.holes);
  return command;
}

std::string ground_truth_text(const Scene& scene, const std::string& name, const std::string& cloud,
                              const std::string& normals)
{
  std::size_t surface = 0, physical = 0, outer = 0;
  for (const Scene_hole& hole : scene.holes)
    (hole.type == Loop_type::surface    ? surface
     : hole.type == Loop_type::physical ? physical
                                        : outer)++;
  Json gt;
  gt["format"] = "holebench-gt/1";
  gt["name"] = name;
  gt["generator"] = generator_command(scene);
  gt["seed"] = scene.seed;
  gt["cloud"] = cloud;
  gt["cloud_normals"] = normals;
  gt["n_points"] = scene.points.size();
  gt["spacing"] = round_to(scene.spacing, 1e7);
  gt["spacing_median_nn"] = round_to(scene.spacing_median_nn, 1e7);
  gt["rim_band"] = scene.rim_band;
  gt["n_holes"] = surface + physical;
  gt["n_surface"] = surface;
  gt["n_physical"] = physical;
  gt["n_outer"] = outer;
  Json params;
  params["sampling"] = to_string(scene.options.sampling);
  if (scene.options.sampling == Scene_sampling::grid)
    params["jitter"] = scene.jitter;
  if (scene.options.sampling == Scene_sampling::scanlines) {
    params["aniso"] = scene.anisotropy;
    params["ray_step"] = round_to(scene.ray_step, 1e9);
    params["noise_along"] = "ray";
    params["rim_band_unit"] = "sensor ray";
  }
  params["noise_sigma"] = round_to(scene.noise_sigma, 1e7);
  params["noise_sigma_rel"] = scene.noise_sigma_relative;
  params["density_gradient"] = nullptr;
  params["outlier_fraction"] = 0.0;
  params["posed"] = scene.posed;
  gt["params"] = params;
  if (scene.view_direction) {
    Json view;
    view["direction"] = vector_json(*scene.view_direction);
    view["camera"] = scene.sensor_position ? vector_json(*scene.sensor_position) : Json(nullptr);
    if (scene.options.sampling == Scene_sampling::scanlines)
      view["center"] = vector_json(scene.sensor_center);
    view["grazing_limit_deg"] = scene.grazing_limit_degrees;
    gt["view"] = view;
  } else {
    gt["view"] = nullptr;
  }
  gt["note"] = scene.note;
  Json holes = Json::array();
  for (const Scene_hole& hole : scene.holes)
    holes.push_back(hole_json(hole));
  gt["holes"] = holes;
  gt["outliers"] = Json::array();
  // The per-point labels are written directly: as JSON values, millions of them would take
  // gigabytes. The text is what dump() writes for them.
  std::string text = gt.dump();
  text.pop_back(); // the closing brace
  text += ",\"boundary_labels\":[";
  for (std::size_t i = 0; i < scene.boundary_labels.size(); ++i)
    text += (i == 0 ? "" : ",") + std::to_string(scene.boundary_labels[i]);
  return text + "]}\n";
}

} // namespace

CLI::App* add_generate_command(CLI::App& app, Generate_arguments& arguments)
{
  std::string kinds;
  for (const std::string& name : kind_names())
    kinds += (kinds.empty() ? "" : "|") + name;
  CLI::App* command = app.add_subcommand(
      "generate", "A synthetic scene with exact ground truth: the cloud, a copy with true "
                  "normals and the ground truth (holebench-gt/1) beside it");
  command->add_option("KIND", arguments.kind, "The scene")->required()->type_name(kinds);
  command
      ->add_option("-n,--points", arguments.points,
                   "Points in the cloud, " + std::to_string(minimum_scene_points) + " to " +
                       std::to_string(maximum_scene_points) +
                       "; grid and scanlines: to within 1 % (default: per kind, 3000 for pipe "
                       "to 20000)")
      ->type_name("N");
  command
      ->add_option("--noise", arguments.noise,
                   "Gaussian noise along the normal (along the ray for scanlines), sigma as a "
                   "fraction of the spacing, in [0, 1] (default: 0.1)")
      ->type_name("SIGMA");
  command->add_option("--seed", arguments.seed, "Random seed, an integer >= 0 (default: 1)")
      ->type_name("S");
  command
      ->add_option("--sampling", arguments.sampling,
                   "uniform: random over the area; grid: a jittered grid of equal-area cells; "
                   "scanlines (scans): the sensor's rays, lines twice as far apart as the rays "
                   "on them (default: uniform)")
      ->type_name("uniform|grid|scanlines");
  command
      ->add_option("--view-angle", arguments.view_angle,
                   "Scans: degrees between the view and the plate's normal (0 to 80, default "
                   "35) or the torus axis (0 to 55, default 20)")
      ->type_name("DEG");
  command
      ->add_option("--perspective", arguments.perspective,
                   "Scans: a pinhole sensor at this distance from the object, 2 to 1000 (the "
                   "plate is 1.6 long; default: orthographic)")
      ->type_name("DIST");
  command
      ->add_option("--thickness", arguments.thickness,
                   "Drilled plates: 0.05 to 0.6 (default 0.15); thick_pipe: the wall, 0.04 to "
                   "0.3 (default 0.15)")
      ->type_name("T");
  command
      ->add_option("--bend", arguments.bend,
                   "bent_pipe: degrees between the end axes, 0 to 180 (default 120)")
      ->type_name("DEG");
  command
      ->add_option("--holes", arguments.holes,
                   "spheroid_holes, blob_holes: holes, 1 to 60 (default 30); "
                   "plate_drilled_scan: small missing-data holes on the top, 0 to 40 (default "
                   "0)")
      ->type_name("N");
  command
      ->add_option("-o,--out", arguments.out,
                   "The cloud, FILE.ply; FILE.normals.ply and FILE.gt.json are written beside it")
      ->required()
      ->type_name("FILE.ply");
  command->add_flag("-q,--quiet", arguments.quiet, "No summary on stderr (the JSON line stays)");
  command->footer(
      "Scans keep the points that face the sensor (within 85 degrees of the ray) and are not\n"
      "occluded. Rim points: within 1.5 x the spacing of the true rim curve; scanlines: within "
      "1 ray\nof it in the sensor's grid (the range image's border pixels). The same arguments "
      "write the\nsame bytes.\n"
      "JSON keys: command kind seed points noise sampling spacing holes {surface physical "
      "outer} out\nnormals ground_truth.");
  return command;
}

void run_generate(const Generate_arguments& arguments)
{
  const std::vector<std::string> names = kind_names();
  const Scene_kind kind = scene_kinds()[parse_choice("KIND", arguments.kind, names)];
  Scene_options options;
  if (!arguments.points.empty())
    options.points = parse_positive_integer("--points", arguments.points);
  if (!arguments.noise.empty())
    options.noise = parse_fraction("--noise", arguments.noise);
  if (!arguments.seed.empty())
    options.seed = parse_natural("--seed", arguments.seed);
  if (!arguments.sampling.empty())
    options.sampling =
        scene_samplings()[parse_choice("--sampling", arguments.sampling, sampling_names())];
  const std::pair<const std::string*, std::optional<double> Scene_options::*> numbers[] = {
      {&arguments.view_angle, &Scene_options::view_angle},
      {&arguments.perspective, &Scene_options::perspective},
      {&arguments.thickness, &Scene_options::thickness},
      {&arguments.bend, &Scene_options::bend}};
  const char* flags[] = {"--view-angle", "--perspective", "--thickness", "--bend"};
  for (std::size_t i = 0; i < std::size(numbers); ++i)
    if (!numbers[i].first->empty())
      options.*numbers[i].second = parse_finite_number(flags[i], *numbers[i].first);
  if (!arguments.holes.empty())
    options.holes = parse_natural("--holes", arguments.holes);
  if (!ends_with(arguments.out, ".ply") || ends_with(arguments.out, ".normals.ply") ||
      std::filesystem::path(arguments.out).filename() == ".ply")
    throw Usage_error("--out: must name a FILE.ply (not FILE.normals.ply), got '" + arguments.out +
                      "'");
  // The library names the option first ("view-angle: ..."); here it is a flag.
  const auto usage = [](const std::invalid_argument& error) {
    return Usage_error(std::string("--") + error.what());
  };
  try {
    check_scene_options(kind, options);
  } catch (const std::invalid_argument& error) {
    throw usage(error);
  }

  const std::string base = arguments.out.substr(0, arguments.out.size() - 4);
  const std::string name = std::filesystem::path(base).filename().string();
  // Creating the temporaries first proves the paths writable before the work.
  Output_file cloud_file(arguments.out);
  Output_file normals_file(base + ".normals.ply");
  Output_file truth_file(base + ".gt.json");

  // Some limits show only while the scene is planned (a sensor's grazing limit crossing the
  // plate's side, holes that do not fit).
  const Scene scene = [&] {
    try {
      return generate_scene(kind, options);
    } catch (const std::invalid_argument& error) {
      throw usage(error);
    }
  }();
  const std::string comment =
      std::string("holes3d generate ") + to_string(kind) + " seed " + std::to_string(scene.seed);
  cloud_file.write(ply_bytes(scene, comment, false));
  normals_file.write(ply_bytes(scene, comment + " true normals", true));
  truth_file.write(ground_truth_text(scene, name, name + ".ply", name + ".normals.ply"));
  cloud_file.publish();
  normals_file.publish();
  truth_file.publish();

  std::size_t surface = 0, physical = 0, outer = 0;
  for (const Scene_hole& hole : scene.holes)
    (hole.type == Loop_type::surface    ? surface
     : hole.type == Loop_type::physical ? physical
                                        : outer)++;
  if (!arguments.quiet)
    std::cerr << "  scene             " << to_string(kind) << " (seed " << scene.seed << ")\n"
              << "  points            " << scene.points.size() << "\n"
              << "  spacing           " << format(scene.spacing) << " (median nearest "
              << format(scene.spacing_median_nn) << ")\n"
              << "  noise sigma       " << format(scene.noise_sigma) << "\n"
              << "  holes             " << surface << " surface, " << physical << " physical, "
              << outer << " outer\n"
              << "  written           " << arguments.out << ", " << normals_file.path() << ", "
              << truth_file.path() << std::endl;
  Json line;
  line["command"] = "generate";
  line["kind"] = to_string(kind);
  line["seed"] = scene.seed;
  line["points"] = scene.points.size();
  line["noise"] = scene.noise_sigma_relative;
  line["sampling"] = to_string(scene.options.sampling);
  line["spacing"] = round_to(scene.spacing, 1e7);
  line["holes"] = {{"surface", surface}, {"physical", physical}, {"outer", outer}};
  line["out"] = arguments.out;
  line["normals"] = normals_file.path();
  line["ground_truth"] = truth_file.path();
  std::cout << line.dump() << std::endl;
}

} // namespace holes3d::cli
