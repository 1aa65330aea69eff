#include "detection_json.h"

#include "run_record.h"

#include <holes3d/core/option_choices.h>

namespace holes3d::cli {

namespace {

using Json = nlohmann::ordered_json;

Json chain_json(const Dot_chain& chain, double fraction)
{
  return Json{{"first", chain.first}, {"length", chain.length}, {"fraction", fraction}};
}

} // namespace

Json options_json(const Detection_options& options)
{
  Json json;
  json["neighborhood"] = {{"k", options.neighborhood.k},
                          {"epsilon", options.neighborhood.epsilon},
                          {"epsilon_factor", options.neighborhood.epsilon_factor}};
  json["criteria"] = {{"weights",
                       {{"angle", options.criteria.weights.angle},
                        {"half_disc", options.criteria.weights.half_disc},
                        {"shape", options.criteria.weights.shape}}},
                      {"shape_kernel_width", choice_name(options.criteria.shape_kernel_width)},
                      {"gaussian_width_factor", options.criteria.gaussian_width_factor}};
  json["threshold"] = options.threshold;
  json["graph"] = {{"max_total_weight", options.graph.max_total_weight},
                   {"max_probability_weight", options.graph.max_probability_weight},
                   {"loop_length_factor", options.graph.loop_length_factor}};
  json["method"] = to_string(options.method);
  json["boundary"] = to_string(options.boundary);
  json["reduction"] = choice_name(options.reduction);
  json["hole_classification"] = {
      {"surface_rule", to_string(options.hole_classification.surface_rule)},
      {"angle_degrees", options.hole_classification.angle_degrees},
      {"chain_fraction", options.hole_classification.chain_fraction},
      {"dot_median_window", options.hole_classification.dot_median_window}};
  json["hole_plane"] = to_string(options.hole_plane);
  json["rim_normals"] = to_string(options.rim_normals);
  json["patch_rule"] = to_string(options.patch_rule);
  json["outer_occupancy"] = options.outer_occupancy;
  json["min_hole_radius_factor"] = options.min_hole_radius_factor;
  json["rimless_min_radius_factor"] = options.rimless_min_radius_factor;
  json["chain_rule"] = to_string(options.chain_rule);
  json["chain_cover_factor"] = options.chain_cover_factor;
  json["open_chain_factor"] = options.open_chain_factor;
  json["notch_fraction"] = options.notch_fraction;
  json["rim_band_factor"] = options.rim_band_factor;
  json["structured_sampling_irregularity"] = options.structured_sampling_irregularity;
  json["structured_link_threshold"] = options.structured_link_threshold;
  return json;
}

Json metrics_json(const Loop_metrics& metrics)
{
  Json json;
  json["vertex_count"] = metrics.vertex_count;
  json["mean_probability"] = metrics.mean_probability;
  json["interior_points"] = metrics.interior_points;
  json["interior_occupancy"] = metrics.interior_occupancy;
  json["data_side"] = metrics.data_side;
  json["data_side_spread"] = metrics.data_side_spread;
  json["empty_radius"] = metrics.empty_radius;
  json["centre"] = metrics.centre;
  json["length"] = metrics.length;
  json["area"] = metrics.area;
  json["plane_rms"] = metrics.plane_rms;
  json["longest_step"] = metrics.longest_step;
  json["closed"] = metrics.closed;
  json["plane_point"] = metrics.plane_point;
  json["plane_normal"] = metrics.plane_normal;
  return json;
}

Json loop_json(const Detected_loop& loop, std::size_t index)
{
  Json json;
  json["index"] = index;
  json["type"] = to_string(loop.type);
  json["chosen"] = to_string(loop.chosen);
  json["rimless"] = loop.rimless;
  const Hole_classification& c = loop.classification;
  json["classification"] = {{"type", to_string(c.type)},
                            {"hole_normal", c.hole_normal},
                            {"orthogonal_chain", chain_json(c.orthogonal, c.orthogonal_fraction)},
                            {"parallel_chain", chain_json(c.parallel, c.parallel_fraction)},
                            {"dots", c.dots}};
  for (const auto& [name, boundary] :
       {std::pair{"minimal", &loop.minimal}, std::pair{"search", &loop.search},
        std::pair{"constricted", &loop.constricted}})
    if (*boundary)
      json[name] = {{"vertices", (*boundary)->vertices},
                    {"metrics", metrics_json((*boundary)->metrics)}};
  return json;
}

Json diagnostics_json(const Detection& detection)
{
  const Detection_diagnostics& diagnostics = detection.diagnostics;
  Json json;
  json["scale"] = {{"average_spacing", diagnostics.scale.average_spacing},
                   {"epsilon", diagnostics.scale.epsilon},
                   {"k", diagnostics.scale.k}};
  json["sampling_irregularity"] = diagnostics.sampling_irregularity;
  json["betti_0"] = betti_json(diagnostics.betti_0);
  json["betti_1"] = betti_json(diagnostics.betti_1);
  json["graph_edges"] = diagnostics.graph_edges;
  json["boundary_graph_edges"] = diagnostics.boundary_graph_edges;
  json["searches"] = diagnostics.searches;
  json["candidates"] = detection.per_point.candidates.ids.size();
  json["boundary_points"] = detection.per_point.boundary_points.size();
  json["open_chains"] = detection.open_chains;
  json["warnings"] = diagnostics.warnings;
  return json;
}

} // namespace holes3d::cli
