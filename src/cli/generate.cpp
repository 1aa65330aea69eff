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
#include <sstream>
#include <string>
#include <system_error>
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

std::uint64_t parse_seed(const std::string& text)
{
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), last, value);
  if (error == std::errc::result_out_of_range)
    throw Usage_error("--seed: '" + text + "' is too large (at most 2^64 - 1)");
  if (error != std::errc() || end != last || text.empty())
    throw Usage_error("--seed: must be an integer >= 0, got '" + text + "'");
  return value;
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
  gt["generator"] = std::string("holes3d generate ") + to_string(scene.kind);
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
  params["sampling"] = "uniform";
  params["noise_sigma"] = round_to(scene.noise_sigma, 1e7);
  params["noise_sigma_rel"] = scene.noise_sigma_relative;
  params["density_gradient"] = nullptr;
  params["outlier_fraction"] = 0.0;
  params["posed"] = scene.posed;
  gt["params"] = params;
  if (scene.view_direction) {
    Json view;
    view["direction"] = vector_json(*scene.view_direction);
    view["camera"] = nullptr;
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
  gt["boundary_labels"] = scene.boundary_labels;
  return gt.dump() + "\n";
}

std::string format(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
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
                       " (default: per kind, 3000 for pipe to 16000)")
      ->type_name("N");
  command
      ->add_option("--noise", arguments.noise,
                   "Gaussian noise along the normal, sigma as a fraction of the spacing, in [0, "
                   "1] (default: 0.1)")
      ->type_name("SIGMA");
  command->add_option("--seed", arguments.seed, "Random seed, an integer >= 0 (default: 1)")
      ->type_name("S");
  command
      ->add_option("-o,--out", arguments.out,
                   "The cloud, FILE.ply; FILE.normals.ply and FILE.gt.json are written beside it")
      ->required()
      ->type_name("FILE.ply");
  command->add_flag("-q,--quiet", arguments.quiet, "No summary on stderr (the JSON line stays)");
  command->footer(
      "Sampling: uniform random over the surface area; scans keep the points that face the "
      "sensor\n(within 85 degrees) and are not occluded. Rim points: within 1.5 x the spacing "
      "of the true\nrim curve. The same arguments write the same bytes.\n"
      "JSON keys: command kind seed points noise spacing holes {surface physical outer} out "
      "normals\nground_truth.");
  return command;
}

void run_generate(const Generate_arguments& arguments)
{
  const std::vector<std::string> names = kind_names();
  const Scene_kind kind = scene_kinds()[parse_choice("KIND", arguments.kind, names)];
  Scene_options options;
  if (!arguments.points.empty()) {
    options.points = parse_positive_integer("--points", arguments.points);
    if (options.points < minimum_scene_points || options.points > maximum_scene_points)
      throw Usage_error("--points: must be between " + std::to_string(minimum_scene_points) +
                        " and " + std::to_string(maximum_scene_points) + ", got " +
                        arguments.points);
  }
  if (!arguments.noise.empty())
    options.noise = parse_fraction("--noise", arguments.noise);
  if (!arguments.seed.empty())
    options.seed = parse_seed(arguments.seed);
  if (!ends_with(arguments.out, ".ply") || ends_with(arguments.out, ".normals.ply") ||
      std::filesystem::path(arguments.out).filename() == ".ply")
    throw Usage_error("--out: must name a FILE.ply (not FILE.normals.ply), got '" + arguments.out +
                      "'");

  const std::string base = arguments.out.substr(0, arguments.out.size() - 4);
  const std::string name = std::filesystem::path(base).filename().string();
  // Creating the temporaries first proves the paths writable before the work.
  Output_file cloud_file(arguments.out);
  Output_file normals_file(base + ".normals.ply");
  Output_file truth_file(base + ".gt.json");

  const Scene scene = generate_scene(kind, options);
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
  line["spacing"] = round_to(scene.spacing, 1e7);
  line["holes"] = {{"surface", surface}, {"physical", physical}, {"outer", outer}};
  line["out"] = arguments.out;
  line["normals"] = normals_file.path();
  line["ground_truth"] = truth_file.path();
  std::cout << line.dump() << std::endl;
}

} // namespace holes3d::cli
